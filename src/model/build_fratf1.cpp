// FRATF1 assembly (Section 5): flatcar, the two trucks of FRATX1 (the same code), up to
// two highway trailers (tandem + body), up to four flatcar modes from MODAL COEF(46, NMODES),
// ladings in the trailers. Geometry and the modal location map: docs/model.md §14.

#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "frate/errors.hpp"
#include "model/assembly.hpp"

namespace frate::detail {

Fratf1Loads fratf1_static_loads(const ModelCore& c) {
  Fratf1Loads o;
  const double g = c.g;
  double total = c.m3 * g, moment = 0.0;
  for (int j = 0; j < c.n_trailers; ++j) {
    const TrailerCore& t = c.trailer[j];
    // the trailer as a beam on hitch and tandem: H = (W_body·VL3 + Σ W_l·(VL3 + DLAD))/(VL3 + VL4)
    double w = t.m_body * g, h = t.m_body * g * t.vl3;
    for (int i = t.lading_first; i < t.lading_first + t.lading_count; ++i) {
      const double wl = c.lading[i].m * g;
      w += wl;
      h += wl * (t.vl3 + c.lading[i].dlad);
    }
    h /= (t.vl3 + t.vl4);
    o.hitch[j] = h;
    o.tandem[j] = w - h;
    o.tyre[j] = (w - h + t.m_tandem * g) / 2.0;
    total += h + 2.0 * o.tyre[j];
    moment += t.vl1 * h + t.vl2 * 2.0 * o.tyre[j];
  }
  // the flatcar's force and moment balance on the two centre plates
  const double l = 2.0 * c.half_l;
  o.centre_plate[0] = total / 2.0 + moment / l;
  o.centre_plate[1] = total - o.centre_plate[0];
  return o;
}

Model build_fratf1(const Input& in, const CompatProfile& cp) {
  const Vehic& v = in.vehic;
  if (v.m.size() < 7 || v.inert.size() < 13 || v.k.size() < 28 || v.c.size() < 28)
    throw ModelError("FRATF1 needs M(7), INERT(13), K(28) and C(28)");
  const int n_trailers = v.nmas >= 7 ? 2 : v.nmas >= 5 ? 1 : 0;
  require_positive(v.m[0], "M(1)");
  require_positive(v.m[1], "M(2)");
  require_positive(v.m[2], "M(3)");
  for (int i = 0; i < 5; ++i) require_positive(v.inert[i], fmt::format("INERT({})", i + 1).c_str());
  for (int j = 0; j < n_trailers; ++j) {
    require_positive(v.m[3 + 2 * j], fmt::format("M({})", 4 + 2 * j).c_str());
    require_positive(v.m[4 + 2 * j], fmt::format("M({})", 5 + 2 * j).c_str());
    for (int i = 0; i < 4; ++i)
      require_positive(v.inert[5 + 4 * j + i], fmt::format("INERT({})", 6 + 4 * j + i).c_str());
  }
  require_positive(v.l, "L");
  require_positive(in.contrl.deltat, "DELTAT");
  const int n_modes = in.modal.nmodes;
  if (n_modes < 0 || n_modes > 4) throw ModelError("FRATF1 takes NMODES = 0..4");
  if (in.modal.coef.size() < 46u * 4u) throw ModelError("FRATF1 needs COEF(46,4)");

  Model m;
  m.program = in.program;
  m.compat = cp;
  m.input = in;
  m.g = cp.g_in_per_s2();
  const double deg = cp.deg_per_rad();

  // ladings 1-2 ride in the B trailer, 3-4 in the A trailer
  const int n_lad = count_ladings(v, 2 * n_trailers);

  // layout (Appendix B, Table 5-1)
  DofIndex& d = m.dof;
  for (int j = 0; j < 2; ++j) {
    const int o = 11 + 8 * j;
    d.x_tandem[j] = o;
    d.x_body[j] = o + 1;
    d.z_tandem[j] = o + 2;
    d.z_body[j] = o + 3;
    d.phi_tandem[j] = o + 4;
    d.phi_body[j] = o + 5;
    d.pitch_body[j] = o + 6;
    d.yaw_body[j] = o + 7;
  }
  d.eta = 27;
  d.lading = 31;
  m.n_modes = n_modes;
  m.n_trailers = n_trailers;
  m.n_lading = n_lad;
  m.n_dof = 31 + 3 * n_lad;
  m.n_springs = 28;
  m.n_force = 28 + 3 * n_lad + 2;  // + the hitch roll moments MH_B, MH_A
  m.deltat = in.contrl.deltat;
  m.n_steps = std::lround(in.contrl.stoptm / in.contrl.deltat);
  m.dof_names = {"X1", "X2", "X3", "Z1", "Z2", "Z3", "PHI1", "PHI2", "PHI3", "THETA", "ALPHA",
                 "X4", "X5", "Z4", "Z5", "PHI4", "PHI5", "THETAV", "ALPHAV",
                 "X6", "X7", "Z6", "Z7", "PHI6", "PHI7", "THETAT", "ALPHAT",
                 "ETA1", "ETA2", "ETA3", "ETA4"};
  auto mass_or_one = [](double x) { return x > 0.0 ? x : 1.0; };  // absent trailers: frozen DOFs
  m.mass = {v.m[0], v.m[1], v.m[2], v.m[0], v.m[1], v.m[2],
            v.inert[0], v.inert[1], v.inert[2], v.inert[3], v.inert[4]};
  m.rotational = {0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1};
  for (int j = 0; j < 2; ++j) {
    const double mt = mass_or_one(v.m[3 + 2 * j]), mb = mass_or_one(v.m[4 + 2 * j]);
    m.mass.insert(m.mass.end(), {mt, mb, mt, mb, mass_or_one(v.inert[5 + 4 * j]), mass_or_one(v.inert[6 + 4 * j]),
                                 mass_or_one(v.inert[7 + 4 * j]), mass_or_one(v.inert[8 + 4 * j])});
    m.rotational.insert(m.rotational.end(), {0, 0, 0, 0, 1, 1, 1, 1});
  }
  m.mass.insert(m.mass.end(), {1.0, 1.0, 1.0, 1.0});
  m.rotational.insert(m.rotational.end(), {1, 1, 1, 1});
  for (int k = 1; k <= 28; ++k) m.force_names.push_back(fmt::format("F{}", k));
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
  m.force_names.push_back("MHB");
  m.force_names.push_back("MHA");
  m.modal_coef.assign(in.modal.coef.begin(), in.modal.coef.begin() + 46 * 4);
  for (int k = 0; k < 4; ++k) {
    m.omega[k] = k < n_modes ? 2.0 * pi * in.modal.rf[k] : 0.0;
    m.zeta[k] = k < n_modes ? in.modal.zeta[k] : 0.0;
    if (k < n_modes) require_positive(in.modal.rf[k], fmt::format("RF({})", k + 1).c_str());
  }

  auto core = std::make_shared<ModelCore>();
  ModelCore& k = *core;
  k.fratf1 = true;
  k.g = m.g;
  k.n_modes = n_modes;
  for (int md = 0; md < 4; ++md) {
    for (int loc = 0; loc < 46; ++loc) k.coef[md][loc] = md < n_modes ? in.modal.coef[loc + 46 * md] : 0.0;
    k.omega2_m[md] = m.omega[md] * m.omega[md];
    k.two_zeta_omega_m[md] = 2.0 * m.zeta[md] * m.omega[md];
  }
  k.has_mode = n_modes > 0;
  k.half_l = v.l / 2.0;
  k.cp_lever = v.h / 2.0 + v.htrk / 2.0;
  k.h_half = v.h / 2.0;
  k.m3 = v.m[2];
  k.i3 = v.inert[2];
  k.i4 = v.inert[3];
  k.i5 = v.inert[4];
  k.inv_m3 = 1.0 / k.m3;
  k.inv_i3 = 1.0 / k.i3;
  k.inv_i4 = 1.0 / k.i4;
  k.inv_i5 = 1.0 / k.i5;
  k.trig = cp.trailer_trig_kinematics;
  k.n_trailers = n_trailers;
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
    l.inv_m = 1.0 / l.m;
    l.inv_inertia = 1.0 / l.inertia;
  }
  for (int j = 0; j < n_trailers; ++j) {
    TrailerCore& t = k.trailer[j];
    const int o = 12 + 8 * j;  // K(13) or K(21), 0-based
    t.m_tandem = v.m[3 + 2 * j];
    t.m_body = v.m[4 + 2 * j];
    t.i_tandem = v.inert[5 + 4 * j];
    t.i_roll = v.inert[6 + 4 * j];
    t.i_pitch = v.inert[7 + 4 * j];
    t.i_yaw = v.inert[8 + 4 * j];
    t.vl1 = j == 0 ? v.vl1 : v.vl1r;
    t.vl2 = j == 0 ? v.vl2 : v.vl2r;
    t.vl3 = j == 0 ? v.vl3 : v.vl3r;
    t.vl4 = j == 0 ? v.vl4 : v.vl4r;
    t.vh_half = (j == 0 ? v.vh : v.vhr) / 2.0;
    t.vh1_half = (j == 0 ? v.vh1 : v.vh1r) / 2.0;
    t.half_r5 = v.r[4 + 2 * j] / 2.0;
    t.half_r6 = v.r[5 + 2 * j] / 2.0;
    t.hitch_z = {v.k[o], v.c[o]};
    t.hitch_x = {v.k[o + 1], v.c[o + 1]};
    t.tyre_left = {v.k[o + 2], v.c[o + 2]};
    t.tyre_x = {v.k[o + 3], v.c[o + 3]};
    t.tyre_right = {v.k[o + 4], v.c[o + 4]};
    t.susp_left = {v.k[o + 5], v.c[o + 5]};
    t.susp_x = {v.k[o + 6], v.c[o + 6]};
    t.susp_right = {v.k[o + 7], v.c[o + 7]};
    t.hitch_roll = {j == 0 ? v.xzkmom : v.xrkmom, j == 0 ? v.xzcmom : v.xrcmom};
    if (j == 0) {  // Table 5-8 locations (FRATF1.md §3), 0-based
      t.loc_hitch_z = 0, t.loc_hitch_x = 4, t.loc_hitch_phi = 11;
      t.loc_tyre_left = 5, t.loc_tyre_right = 10, t.loc_tyre_x = 9;
    } else {
      t.loc_hitch_z = 12, t.loc_hitch_x = 13, t.loc_hitch_phi = 14;
      t.loc_tyre_left = 15, t.loc_tyre_right = 17, t.loc_tyre_x = 16;
    }
    t.spring0 = 12 + 8 * j;
    t.lading_first = 2 * j;
    t.lading_count = std::max(0, std::min(2, n_lad - 2 * j));
    require_positive(t.vl3 + t.vl4, "VL3 + VL4");
    require_positive(t.susp_left.k, "K(18|26)");
    require_positive(t.tyre_left.k, "K(15|23)");
    require_positive(t.hitch_z.k, "K(13|21)");
  }
  const Fratf1Loads loads = fratf1_static_loads(k);
  k.truck[0] = make_truck(in, cp, 0, loads.centre_plate[0]);
  k.truck[1] = make_truck(in, cp, 1, loads.centre_plate[1]);
  for (int b = 0; b < 2; ++b) {
    k.inv_truck_mass[b] = 1.0 / k.truck[b].mass;
    k.inv_truck_inertia[b] = 1.0 / k.truck[b].roll_inertia;
  }
  k.exc = make_excitation(in, m.g, deg);
  m.core = core;
  return m;
}

}  // namespace frate::detail
