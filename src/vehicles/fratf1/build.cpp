// FRATF1 assembly (Section 5): flatcar, the two trucks of FRATX1 (the same code), up to
// two highway trailers (tandem + body), up to four flatcar modes from MODAL COEF(46, NMODES),
// ladings in the trailers. Geometry and the modal location map: docs/model.md §14.

#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "frate/errors.hpp"
#include "vehicles/common/build_common.hpp"
#include "vehicles/fratf1/build.hpp"
#include "vehicles/fratf1/fratf1.hpp"

namespace frate::vehicles {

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
  fill_run_fields(in, cp, m);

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
  m.n_lading = n_lad;
  m.n_dof = 31 + 3 * n_lad;
  m.n_springs = 28;
  m.n_force = 28 + 3 * n_lad + 2;  // + the hitch roll moments MH_B, MH_A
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
  add_lading_tables(v, n_lad, m);
  m.force_names.push_back("MHB");
  m.force_names.push_back("MHA");
  FlatcarParams p;
  p.n_modes = n_modes;
  for (int md = 0; md < 4; ++md) {
    const double omega = md < n_modes ? 2.0 * pi * in.modal.rf[md] : 0.0;
    const double zeta = md < n_modes ? in.modal.zeta[md] : 0.0;
    if (md < n_modes) require_positive(in.modal.rf[md], fmt::format("RF({})", md + 1).c_str());
    for (int loc = 0; loc < 46; ++loc) p.coef[md][loc] = md < n_modes ? in.modal.coef[loc + 46 * md] : 0.0;
    p.omega2[md] = omega * omega;
    p.two_zeta_omega[md] = 2.0 * zeta * omega;
  }
  p.trig = cp.trailer_trig_kinematics;
  p.n_trailers = n_trailers;
  p.half_r9 = v.r[8] / 2.0;
  p.or6 = v.or_[5];
  p.half_r1 = v.r[0] / 2.0;
  p.half_r3 = v.r[2] / 2.0;
  ModelCore k = make_common_core(in, cp, n_lad);
  for (int j = 0; j < n_trailers; ++j) {
    TrailerCore& t = p.trailer[j];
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
    t.end_b = v.or_[6 + 2 * j];
    t.end_a = v.or_[7 + 2 * j];
    t.lading_first = 2 * j;
    t.lading_count = std::max(0, std::min(2, n_lad - 2 * j));
    require_positive(t.vl3 + t.vl4, "VL3 + VL4");
    require_positive(t.susp_left.k, "K(18|26)");
    require_positive(t.tyre_left.k, "K(15|23)");
    require_positive(t.hitch_z.k, "K(13|21)");
  }
  const Fratf1Loads loads = fratf1_static_loads(k, p);
  for (int b = 0; b < 2; ++b) {
    k.truck[b] = make_truck(in, cp, b, loads.centre_plate[b]);
    k.inv_truck_mass[b] = 1.0 / k.truck[b].mass;
    k.inv_truck_inertia[b] = 1.0 / k.truck[b].roll_inertia;
  }
  m.vehicle = std::make_shared<Fratf1>(k, p);
  return m;
}

}  // namespace frate::vehicles
