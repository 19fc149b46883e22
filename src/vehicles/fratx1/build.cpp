// FRATX1 assembly (Section 4): masses, geometry, the truck elements, the carbody torsion
// mode of Table 4-6 and the ladings (every slot the input carries). Every CompatProfile
// switch that changes a parameter is applied here, once.

#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "frate/errors.hpp"
#include "vehicles/common/build_common.hpp"
#include "vehicles/fratx1/build.hpp"
#include "vehicles/fratx1/fratx1.hpp"

namespace frate::vehicles {

namespace {

/// Carbody dead weight on each truck, lading included (MCPL's C1, statics), lb.
/// Moment balance about the trucks; on a symmetric deck both equal (M3 + ΣMLAD)·g/2.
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

/// Table 4-6's terms of lading slot i, from its position: the section roll at its DLAD,
/// COEF(3+i), and its z and x, COEF(9+i), COEF(15+i) (i 0-based; the same forms for a slot
/// beyond the deck's four). DREF = π/OR(1)/2, SRIN3 = √(INERT(3)/2).
struct LadingCoef {
  double phi, z, x;
};
LadingCoef lading_coefficients(const Vehic& v, std::size_t i) {
  const double dref = pi / v.or_[0] / 2.0;
  const double srin3 = std::sqrt(v.inert[2] / 2.0);
  const double c = std::sin(v.dlad[i] * dref) / srin3;
  return {c, -v.hl[i] * (1.0 - std::cos(c)) + v.rlad[i] * std::sin(c),
          -v.hl[i] * std::sin(c) + v.rlad[i] * (1.0 - std::cos(c))};
}

/// Table 4-6, COEF(1..18): the trucks' terms and those of lading slots 1-4.
std::array<double, 18> torsion_coefficients(const Vehic& v) {
  std::array<double, 18> c{};
  require_positive(std::abs(v.or_[0]), "|OR(1)|");
  const double dref = pi / v.or_[0] / 2.0;
  const double srin3 = std::sqrt(v.inert[2] / 2.0);
  c[0] = std::sin(v.l / 2.0 * dref) / srin3;
  c[1] = std::sin(-v.l / 2.0 * dref) / srin3;
  c[6] = v.h / 2.0 * (1.0 - std::cos(c[0]));
  c[7] = v.h / 2.0 * (1.0 - std::cos(c[1]));
  c[12] = v.h / 2.0 * std::sin(c[0]);
  c[13] = v.h / 2.0 * std::sin(c[1]);
  for (std::size_t i = 0; i < 4; ++i) {
    const LadingCoef l = lading_coefficients(v, i);
    c[2 + i] = l.phi;
    c[8 + i] = l.z;
    c[14 + i] = l.x;
  }
  return c;
}

}  // namespace

Model build_fratx1(const Input& in, const CompatProfile& cp) {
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
  fill_run_fields(in, cp, m);

  // ladings: 1..n with MLAD > 0
  const int n_lad = count_ladings(v, v.lading_slots());
  m.n_lading = n_lad;
  m.n_modes = 1;
  m.n_dof = 12 + 3 * n_lad;
  m.n_springs = fx_springs;
  m.n_force = fx_springs + 3 * n_lad;

  // names, masses
  m.dof_names = {"X1", "X2", "X3", "Z1", "Z2", "Z3", "PHI1", "PHI2", "PHI3", "THETA", "ALPHA", "ETA1"};
  m.mass = {v.m[0], v.m[1], v.m[2], v.m[0], v.m[1], v.m[2],
            v.inert[0], v.inert[1], v.inert[2], v.inert[3], v.inert[4], 1.0};
  m.rotational = {0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1};
  for (int k = 1; k <= fx_springs; ++k) m.force_names.push_back(fmt::format("F{}", k));
  add_lading_tables(v, n_lad, m);

  // torsion mode
  TorsionMode t;
  t.present = in.modal.nmodes >= 1;
  if (t.present) {
    t.coef = torsion_coefficients(v);
    require_positive(in.modal.rf[0], "RF(1)");
  }
  t.omega = t.present ? 2.0 * pi * in.modal.rf[0] : 0.0;
  t.zeta = t.present ? in.modal.zeta[0] : 0.0;
  const auto& c = t.coef;
  for (int b = 0; b < 2; ++b) {
    t.c_phi[b] = c[b];
    t.c_z[b] = c[6 + b];
    // the spring-5 point is HTRK/2 below the centre plate plane where COEF13 is taken
    t.c_x_kin[b] = c[12 + b] + v.htrk / 2.0 * c[b];
    t.c_x_force[b] = cp.modal_force_omits_spring5_lever ? c[12 + b] : t.c_x_kin[b];
  }
  t.lading_q_sign = cp.lading_modal_force_on_lading_sign ? 1.0 : -1.0;
  t.omega2 = t.omega * t.omega;
  t.two_zeta_omega = 2.0 * t.zeta * t.omega;
  t.modal_lag = cp.modal_lag_in_kinematics;
  t.slot_slip = cp.lading_modal_rate_slot_slip;

  ModelCore k = make_common_core(in, cp, n_lad);
  const auto f4s = centre_plate_loads(v, n_lad, m.g);
  for (int b = 0; b < 2; ++b) {
    k.truck[b] = make_truck(in, cp, b, f4s[b]);
    k.inv_truck_mass[b] = 1.0 / k.truck[b].mass;
    k.inv_truck_inertia[b] = 1.0 / k.truck[b].roll_inertia;
  }
  for (std::size_t i = 0; t.present && i < k.lading.size(); ++i) {
    const LadingCoef l = lading_coefficients(v, i);
    k.lading[i].c_phi = l.phi;
    k.lading[i].c_z = l.z;
    k.lading[i].c_x = l.x;
  }
  FloorEnds ends;
  ends.y = {std::abs(v.or_[0]), -std::abs(v.or_[1])};
  ends.z = FloorEnds::floor_above_rail_in - (v.haxl + v.htrk + v.h / 2.0);
  if (t.present)
    for (int b = 0; b < 2; ++b) ends.c_phi[b] = std::sin(ends.y[b] * pi / v.or_[0] / 2.0) / std::sqrt(v.inert[2] / 2.0);
  m.vehicle = std::make_shared<Fratx1>(k, t, ends);
  return m;
}

}  // namespace frate::vehicles
