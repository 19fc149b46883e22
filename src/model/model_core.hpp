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

/// One FRATF1 highway trailer: tandem (body 4|6) and trailer body (5|7), springs 13-20
/// (B) or 21-28 (A) of Table 5-4, and the hitch roll restraint (FRATF1.md §5, §6).
struct TrailerCore {
  double m_tandem = 0.0, m_body = 0.0;   // M(4), M(5), lb.s²/in
  double i_tandem = 0.0;                 // INERT(6): tandem roll, in.lb.s²
  double i_roll = 0.0, i_pitch = 0.0, i_yaw = 0.0;  // INERT(7..9): trailer roll, pitch, yaw
  double vl1 = 0.0, vl2 = 0.0;   // VL1, VL2: hitch and tandem y on the flatcar, in
  double vl3 = 0.0, vl4 = 0.0;   // VL3: trailer c.g. to tandem suspension, VL4: c.g. to hitch, in
  double vh_half = 0.0;          // VH/2: trailer c.g. above its bottom, in
  double vh1_half = 0.0;         // VH1/2: tandem c.g. above the flatcar top, in
  double half_r5 = 0.0, half_r6 = 0.0;  // R(5)/2 tyres, R(6)/2 tandem/trailer attachments
  elements::LinearSpringDamper hitch_z, hitch_x;        // 13, 14
  elements::CompressionOnly tyre_left, tyre_right;      // 15, 17
  elements::LinearSpringDamper tyre_x;                  // 16
  elements::LinearSpringDamper susp_left, susp_right;   // 18, 20
  elements::LinearSpringDamper susp_x;                  // 19
  elements::LinearSpringDamper hitch_roll;              // XZKMOM, XZCMOM
  // modal locations (0-based) of Table 5-8 / FRATF1.md §3
  int loc_hitch_z = 0, loc_hitch_x = 4, loc_hitch_phi = 11;
  int loc_tyre_left = 5, loc_tyre_right = 10, loc_tyre_x = 9;
  int spring0 = 12;  // force index of F13 (B) or F21 (A)
  int lading_first = 0, lading_count = 0;  // ladings carried (0-based model lading index)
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

  // FRATF1: flatcar with up to 4 modes and up to 2 trailers
  bool fratf1 = false;
  int n_modes = 1;
  std::array<std::array<double, 46>, 4> coef{};  // coef[mode][loc]
  std::array<double, 4> omega2_m{}, two_zeta_omega_m{};
  double h_half = 0.0;                // H/2: flatcar c.g. to its top surface, in
  std::array<TrailerCore, 2> trailer;
  int n_trailers = 0;
  bool trig = false;                  // CompatProfile::trailer_trig_kinematics
};

}  // namespace frate
