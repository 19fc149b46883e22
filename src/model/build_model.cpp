// Model assembly for FRATX1 (Section 4): masses, geometry, the truck elements,
// the carbody torsion mode of Table 4-6, the ladings and the excitation.
// Every CompatProfile switch that changes a parameter is applied here, once.

#include <cmath>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "frate/errors.hpp"
#include "frate/model.hpp"
#include "model/assembly.hpp"
#include "model/model_core.hpp"

namespace frate {

namespace detail {

void require_positive(double v, const char* name) {
  if (!(v > 0.0)) throw ModelError(fmt::format("{} must be positive for the model, got {}", name, v));
}

int count_ladings(const Vehic& v, int max_lading) {
  int n = 0;
  for (int i = 0; i < 4; ++i)
    if (v.mlad[i] > 0.0) n = i + 1;
  for (int i = 0; i < n; ++i) {
    if (!(v.mlad[i] > 0.0))
      throw ModelError(fmt::format("lading {} has no mass but lading {} has; number ladings from 1", i + 1, n));
    if (i >= max_lading)
      throw ModelError(fmt::format("lading {} rides in the {} trailer, which NMAS = {} leaves out", i + 1,
                                   i < 2 ? "B" : "A", v.nmas));
    require_positive(v.inlad[i], fmt::format("INLAD({})", i + 1).c_str());
    require_positive(v.klad[3 * i], fmt::format("KLAD({})", 3 * i + 1).c_str());
  }
  return n;
}

/// Carbody dead weight on each truck, lading included (MCPL's C1, statics), lb.
/// Moment balance about the trucks; on a symmetric deck both equal (M3 + ΣMLAD)·g/2.
}  // namespace detail

namespace {

using namespace detail;

std::array<double, 2> centre_plate_loads(const Vehic& v, int n_lading, double g) {
  double b = 0.5 * v.m[2] * g;
  double total = v.m[2] * g;
  for (int i = 0; i < n_lading; ++i) {
    const double w = v.mlad[i] * g;
    b += w * (0.5 + v.dlad[i] / v.l);
    total += w;
  }
  return {b, total - b};
}

}  // namespace

namespace detail {

elements::TruckParams make_truck(const Input& in, const CompatProfile& cp, int b, double f4s) {
  const Vehic& v = in.vehic;
  const int o = 6 * b;  // spring offset: 0 for B (1..6), 6 for A (7..12)
  const double dampers = cp.truck_dampers_c1_to_c5 ? 1.0 : 0.0;
  const double klsx = b == 0 ? v.klsb : v.klsa;
  const double clsx = b == 0 ? v.clsb : v.clsa;
  const double ffsx = b == 0 ? v.ffsb : v.ffsa;
  const double chsx = b == 0 ? v.chsb : v.chsa;
  const double r12h = v.r[11] / 2.0;  // R(12)/2, friction snubbers
  const double r11h = v.r[10] / 2.0;  // R(11)/2, hydraulic snubbers
  elements::TruckParams p;
  p.mass = v.m[b];
  p.roll_inertia = v.inert[b];
  p.half_wheel_span = v.r[b == 0 ? 0 : 2] / 2.0;  // R(1)/2 or R(3)/2
  p.haxl_half = v.haxl / 2.0;
  p.htrk_half = v.htrk / 2.0;
  p.f5_roll_lever = cp.f5_roll_lever == F5RollLever::spring5_point ? v.htrk / 2.0
                                                                   : v.h / 2.0 + v.htrk / 2.0;
  p.wheel_left = {v.k[o + 0], dampers * v.c[o + 0]};
  p.lateral = {v.k[o + 1], b == 0 ? v.kfcb : v.kfca, b == 0 ? v.gageb : v.gagea,
               dampers * v.c[o + 1]};
  p.wheel_right = {v.k[o + 2], dampers * v.c[o + 2]};
  p.vertical.k = v.k[o + 3];
  p.vertical.c = dampers * v.c[o + 3];
  p.vertical.hydraulic.c = 2.0 * (2.0 * chsx);  // 2·CHS4, CHS4 = 2·CHSB (Path A-B)
  p.vertical.snubber = {2.0 * klsx, 2.0 * clsx, 2.0 * ffsx};  // KS4, CS4, MFS4
  p.lateral_suspension = {v.k[o + 4], dampers * v.c[o + 4]};
  p.roll.kcp = b == 0 ? v.kcp6 : v.kcp12;
  p.roll.ccp = b == 0 ? v.ccp6 : v.ccp12;
  p.roll.gap = b == 0 ? v.gapb : v.gapa;
  p.roll.k = v.k[o + 5];
  p.roll.c = v.c[o + 5];
  p.roll.hydraulic.c = chsx * r11h * r11h;                            // CHS6
  p.roll.snubber = {klsx * r12h * r12h, clsx * r12h * r12h, ffsx * r12h};  // KS6, CS6, MFS6
  p.roll.mcpl = f4s * v.r[9] / 2.0;                                   // MCPL = C1·R(10)/2
  p.wheel_damper_sees_rail_rate = cp.wheel_damper_sees_rail_rate;
  return p;
}

Excitation make_excitation(const Input& in, double g, double deg) {
  const Excit& e = in.excit;
  Excitation x;
  x.kind = e.sinein ? Excitation::Kind::sine
           : e.recsin ? Excitation::Kind::rectified_sine
           : e.pulse  ? Excitation::Kind::pulse
                      : Excitation::Kind::none;
  for (int i = 0; i < 6; ++i) {
    x.amp[i] = e.amp[i];
    const double ph = e.phas[i] / deg;
    x.sin_ph[i] = std::sin(ph);
    x.cos_ph[i] = std::cos(ph);
  }
  x.fq = e.fq;
  x.fqdot = e.fqdot;
  x.beta_b = e.beta / 60.0;
  x.th_end = 2.0 * pi * e.ndecay;
  x.fin_kind = e.din != 0.0 ? 0 : e.vin != 0.0 ? 1 : e.gin != 0.0 ? 2 : 3;
  x.din = e.din;
  x.vin = e.vin;
  x.gin_accel = g * e.gin;
  x.s1 = e.s1;
  x.s2 = e.s2;
  x.s3 = e.s3;
  if (x.kind == Excitation::Kind::pulse) {
    if (!(e.speed > 0.0) || !(e.pl > 0.0))
      throw ModelError("PULSE needs SPEED > 0 and PL > 0");
    x.pulse_duration = e.pl / e.speed;
    x.pulse_omega = 2.0 * pi * e.speed / e.pl;
    const double delay = (in.vehic.l / 12.0) / e.speed;  // L in inches, SPEED in ft/s
    x.t0_b = e.bfront ? 0.0 : delay;
    x.t0_a = e.bfront ? delay : 0.0;
  }
  x.hunt = e.hunt;
  x.fcrb = e.fcrb;
  x.fcra = e.fcra;
  x.sin_phb = std::sin(e.phasb / deg);
  x.cos_phb = std::cos(e.phasb / deg);
  x.sin_pha = std::sin(e.phasa / deg);
  x.cos_pha = std::cos(e.phasa / deg);
  return x;
}

}  // namespace detail

using namespace detail;

Model build_model(const Input& in, const CompatProfile& cp) {
  if (in.program == Program::FRATF1) return build_fratf1(in, cp);
  const Vehic& v = in.vehic;
  if (v.m.size() < 3 || v.inert.size() < 5 || v.k.size() < 12 || v.c.size() < 12)
    throw ModelError("FRATX1 needs M(3), INERT(5), K(12) and C(12)");
  require_positive(v.m[0], "M(1)");
  require_positive(v.m[1], "M(2)");
  require_positive(v.m[2], "M(3)");
  for (int i = 0; i < 5; ++i) require_positive(v.inert[i], fmt::format("INERT({})", i + 1).c_str());
  require_positive(v.l, "L");
  require_positive(in.contrl.deltat, "DELTAT");
  if (in.modal.nmodes > 1) throw ModelError("FRATX1 has one carbody mode (torsion); NMODES must be 0 or 1");

  Model m;
  m.program = in.program;
  m.compat = cp;
  m.input = in;
  m.g = cp.g_in_per_s2();
  const double deg = cp.deg_per_rad();

  // ladings: 1..n with MLAD > 0
  const int n_lad = count_ladings(v, 4);
  m.n_lading = n_lad;
  m.n_modes = 1;
  m.n_dof = 12 + 3 * n_lad;
  m.n_springs = 12;
  m.n_force = 12 + 3 * n_lad;
  m.deltat = in.contrl.deltat;
  m.n_steps = std::lround(in.contrl.stoptm / in.contrl.deltat);

  // names, masses
  m.dof_names = {"X1", "X2", "X3", "Z1", "Z2", "Z3", "PHI1", "PHI2", "PHI3", "THETA", "ALPHA", "ETA1"};
  m.mass = {v.m[0], v.m[1], v.m[2], v.m[0], v.m[1], v.m[2],
            v.inert[0], v.inert[1], v.inert[2], v.inert[3], v.inert[4], 1.0};
  m.rotational = {0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1};
  for (int k = 1; k <= 12; ++k) m.force_names.push_back(fmt::format("F{}", k));
  for (int i = 0; i < n_lad; ++i) {
    m.dof_names.push_back(fmt::format("ZL{}", i + 1));
    m.dof_names.push_back(fmt::format("XL{}", i + 1));
    m.dof_names.push_back(fmt::format("PHIL{}", i + 1));
    m.mass.insert(m.mass.end(), {v.mlad[i], v.mlad[i], v.inlad[i]});
    m.rotational.insert(m.rotational.end(), {0, 0, 1});
    m.force_names.push_back(fmt::format("FLZ{}", i + 1));
    m.force_names.push_back(fmt::format("FLX{}", i + 1));
    m.force_names.push_back(fmt::format("FLPHI{}", i + 1));
  }

  // torsion mode, Table 4-6: DREF = π/OR(1)/2, SRIN3 = √(INERT(3)/2)
  auto& c = m.torsion_coef;
  const bool has_mode = in.modal.nmodes >= 1;
  if (has_mode) {
    require_positive(std::abs(v.or_[0]), "|OR(1)|");
    const double dref = pi / v.or_[0] / 2.0;
    const double srin3 = std::sqrt(v.inert[2] / 2.0);
    c[0] = std::sin(v.l / 2.0 * dref) / srin3;
    c[1] = std::sin(-v.l / 2.0 * dref) / srin3;
    for (int i = 0; i < 4; ++i) c[2 + i] = std::sin(v.dlad[i] * dref) / srin3;
    c[6] = v.h / 2.0 * (1.0 - std::cos(c[0]));
    c[7] = v.h / 2.0 * (1.0 - std::cos(c[1]));
    for (int i = 0; i < 4; ++i)
      c[8 + i] = -v.hl[i] * (1.0 - std::cos(c[2 + i])) + v.rlad[i] * std::sin(c[2 + i]);
    c[12] = v.h / 2.0 * std::sin(c[0]);
    c[13] = v.h / 2.0 * std::sin(c[1]);
    for (int i = 0; i < 4; ++i)
      c[14 + i] = -v.hl[i] * std::sin(c[2 + i]) + v.rlad[i] * (1.0 - std::cos(c[2 + i]));
  }
  m.omega[0] = has_mode ? 2.0 * pi * in.modal.rf[0] : 0.0;
  m.zeta[0] = has_mode ? in.modal.zeta[0] : 0.0;
  if (has_mode) require_positive(in.modal.rf[0], "RF(1)");

  // the engine's core
  auto core = std::make_shared<ModelCore>();
  ModelCore& k = *core;
  const auto f4s = centre_plate_loads(v, n_lad, m.g);
  k.truck[0] = make_truck(in, cp, 0, f4s[0]);
  k.truck[1] = make_truck(in, cp, 1, f4s[1]);
  k.half_l = v.l / 2.0;
  k.cp_lever = v.h / 2.0 + v.htrk / 2.0;
  k.m3 = v.m[2];
  k.i3 = v.inert[2];
  k.i4 = v.inert[3];
  k.i5 = v.inert[4];
  for (int b = 0; b < 2; ++b) {
    k.inv_truck_mass[b] = 1.0 / k.truck[b].mass;
    k.inv_truck_inertia[b] = 1.0 / k.truck[b].roll_inertia;
  }
  k.inv_m3 = 1.0 / k.m3;
  k.inv_i3 = 1.0 / k.i3;
  k.inv_i4 = 1.0 / k.i4;
  k.inv_i5 = 1.0 / k.i5;
  for (int b = 0; b < 2; ++b) {
    k.c_phi[b] = c[b];
    k.c_z[b] = c[6 + b];
    // the spring-5 point is HTRK/2 below the centre plate plane where COEF13 is taken
    k.c_x_kin[b] = c[12 + b] + v.htrk / 2.0 * c[b];
    k.c_x_force[b] = cp.modal_force_omits_spring5_lever ? c[12 + b] : k.c_x_kin[b];
  }
  k.lading_q_sign = cp.lading_modal_force_on_lading_sign ? 1.0 : -1.0;
  k.n_lading = n_lad;
  for (int i = 0; i < n_lad; ++i) {
    LadingCore& l = k.lading[i];
    l.m = v.mlad[i];
    l.inertia = v.inlad[i];
    l.hl = v.hl[i];
    l.dlad = v.dlad[i];
    l.rlad = v.rlad[i];
    l.z = {v.klad[3 * i], v.clad[3 * i]};
    l.x = {v.klad[3 * i + 1], v.clad[3 * i + 1]};
    l.phi = {v.klad[3 * i + 2], v.clad[3 * i + 2]};
    l.c_phi = c[2 + i];
    l.c_z = c[8 + i];
    l.c_x = c[14 + i];
    l.inv_m = 1.0 / l.m;
    l.inv_inertia = 1.0 / l.inertia;
  }
  k.has_mode = has_mode;
  k.omega2 = m.omega[0] * m.omega[0];
  k.two_zeta_omega = 2.0 * m.zeta[0] * m.omega[0];
  k.modal_lag = cp.modal_lag_in_kinematics;
  k.slot_slip = cp.lading_modal_rate_slot_slip;
  k.g = m.g;
  k.exc = make_excitation(in, m.g, deg);
  m.core = core;
  return m;
}

}  // namespace frate
