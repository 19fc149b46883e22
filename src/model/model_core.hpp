#pragma once
// The engine's view of the model: force elements and precomputed constants,
// read-only. Built by build_model(); see include/frate/model.hpp for the layout.

#include <array>

#include "elements/force_elements.hpp"
#include "elements/truck.hpp"
#include "model/excitation.hpp"

namespace frate {

/// One sprung lading mass (Section 7.1): Z, X, φ on KLAD/CLAD at its c.g.
struct LadingCore {
  double m = 0.0;        // MLAD, lb.s²/in
  double inertia = 0.0;  // INLAD, in.lb.s²
  double hl = 0.0;       // HL, in above the carbody c.g.
  double dlad = 0.0;     // DLAD, in forward (toward truck B)
  double rlad = 0.0;     // RLAD, in lateral
  elements::LinearSpringDamper z, x, phi;  // KLAD/CLAD (3i+1, 3i+2, 3i+3)
  double c_phi = 0.0, c_z = 0.0, c_x = 0.0;  // COEF(2+i), COEF(8+i), COEF(14+i)
  double inv_m = 0.0, inv_inertia = 0.0;     // 1/MLAD, 1/INLAD
};

struct ModelCore {
  std::array<elements::TruckParams, 2> truck;  // B (springs 1-6), A (7-12)
  double half_l = 0.0;     // L/2, in
  double cp_lever = 0.0;   // H/2 + HTRK/2: carbody c.g. to the spring-5 point, in
  double m3 = 0.0;         // M(3), lb.s²/in
  double i3 = 0.0, i4 = 0.0, i5 = 0.0;  // INERT(3..5): roll, pitch, yaw, in.lb.s²
  // reciprocals for the equations of motion: trucks (mass, roll inertia), carbody
  std::array<double, 2> inv_truck_mass{}, inv_truck_inertia{};
  double inv_m3 = 0.0, inv_i3 = 0.0, inv_i4 = 0.0, inv_i5 = 0.0;
  // torsion mode at the trucks (index 0 = B, 1 = A)
  std::array<double, 2> c_phi{};      // COEF(1), COEF(2): section roll
  std::array<double, 2> c_z{};        // COEF(7), COEF(8): centre plate Z
  std::array<double, 2> c_x_kin{};    // COEF(13) + (HTRK/2)·COEF(1): spring-5 point X
  std::array<double, 2> c_x_force{};  // the same, or COEF(13) alone (compat switch)
  double lading_q_sign = -1.0;        // -1 physical, +1 the 1981 "force on the lading" sum
  std::array<LadingCore, 4> lading;
  int n_lading = 0;
  bool has_mode = true;
  double omega2 = 0.0;          // ω², 1/s²
  double two_zeta_omega = 0.0;  // 2ζω, 1/s
  bool modal_lag = false;       // CompatProfile::modal_lag_in_kinematics
  bool slot_slip = false;       // CompatProfile::lading_modal_rate_slot_slip
  double g = 386.0;             // in/s²
  Excitation exc;
};

}  // namespace frate
