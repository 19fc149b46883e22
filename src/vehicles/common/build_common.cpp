// Assembly helpers both vehicle builders use (build_common.hpp).

#include "vehicles/common/build_common.hpp"

#include <cmath>

#include <fmt/format.h>

#include "frate/errors.hpp"

namespace frate::vehicles {

void require_positive(double v, const char* name) {
  if (!(v > 0.0)) throw ModelError(fmt::format("{} must be positive for the model, got {}", name, v));
}

int count_ladings(const Vehic& v, int max_lading) {
  int n = 0;
  for (int i = 0; i < v.lading_slots(); ++i)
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

ModelCore make_common_core(const Input& in, const CompatProfile& cp, int n_lading) {
  const Vehic& v = in.vehic;
  ModelCore k;
  k.g = cp.g_in_per_s2();
  k.half_l = v.l / 2.0;
  k.h_half = v.h / 2.0;
  k.cp_lever = v.h / 2.0 + v.htrk / 2.0;
  k.m3 = v.m[2];
  k.inv_m3 = 1.0 / k.m3;
  k.inv_i3 = 1.0 / v.inert[2];
  k.inv_i4 = 1.0 / v.inert[3];
  k.inv_i5 = 1.0 / v.inert[4];
  k.bx = v.bx;
  k.by = v.by;
  k.bz = v.bz;
  k.n_lading = n_lading;
  // the geometry of every lading slot (the channels report the carbody point where a lading
  // would ride), the springs and masses of those present
  k.lading.resize(static_cast<std::size_t>(v.lading_slots()));
  for (std::size_t i = 0; i < k.lading.size(); ++i) {
    k.lading[i].hl = v.hl[i];
    k.lading[i].dlad = v.dlad[i];
    k.lading[i].rlad = v.rlad[i];
  }
  for (int i = 0; i < n_lading; ++i) {
    LadingCore& l = k.lading[i];
    l.m = v.mlad[i];
    l.z = {v.klad[3 * i], v.clad[3 * i]};
    l.x = {v.klad[3 * i + 1], v.clad[3 * i + 1]};
    l.phi = {v.klad[3 * i + 2], v.clad[3 * i + 2]};
    l.inv_m = 1.0 / l.m;
    l.inv_inertia = 1.0 / v.inlad[i];
  }
  return k;
}

void add_lading_tables(const Vehic& v, int n_lading, Model& m) {
  for (int i = 0; i < n_lading; ++i) {
    m.dof_names.push_back(fmt::format("ZL{}", i + 1));
    m.dof_names.push_back(fmt::format("XL{}", i + 1));
    m.dof_names.push_back(fmt::format("PHIL{}", i + 1));
    m.mass.insert(m.mass.end(), {v.mlad[i], v.mlad[i], v.inlad[i]});
    m.rotational.insert(m.rotational.end(), {0, 0, 1});
    m.force_names.push_back(fmt::format("FLZ{}", i + 1));
    m.force_names.push_back(fmt::format("FLX{}", i + 1));
    m.force_names.push_back(fmt::format("FLPHI{}", i + 1));
  }
}

void fill_run_fields(const Input& in, const CompatProfile& cp, Model& m) {
  m.program = in.program;
  m.compat = cp;
  m.input = in;
  m.g = cp.g_in_per_s2();
  m.deltat = in.contrl.deltat;
  m.n_steps = std::lround(in.contrl.stoptm / in.contrl.deltat);
}

}  // namespace frate::vehicles
