#pragma once
// The two fidelity modes. Every way the 1981 programs departed from the model
// their manual documents is one named switch here, set together by the mode.
// The physics reads the switches; nothing else in the code asks which mode ran.
// docs/model.md lists each switch with the printed numbers that show it. FRATX1.md and
// FRATF1.md are the reconstruction of the 1981 equations, in shared/manual/reconstruction/
// beside the checkout (../shared from the repository root).

#include <string_view>

#include "frate/input.hpp"

namespace frate {

enum class Fidelity {
  documented,  // default: the model as the manual documents it
  compat1981,  // --compat 1981: reproduces the 1981 printouts, quirks included
};

/// Where the truck roll equation applies the lateral suspension force F5/F11.
enum class F5RollLever {
  spring5_point,      // HTRK/2: the lever of spring 5's own kinematics (consistent)
  carbody_cg_height,  // H/2 + HTRK/2: FRATF1 1981 (non-conservative)
};

/// One switch per departure of the 1981 programs from the documented model.
/// The defaults are the documented model; compat_profile() sets the 1981 ones.
struct CompatProfile {
  Fidelity fidelity = Fidelity::documented;

  // truck
  /// The truck dampers C(1)..C(5) act (Table 4-2). FRATX1 1981 ignored them: even 2 % of
  /// the deck values loses printed t=.005 values (shared/manual/reconstruction/FRATX1.md §13 item 1).
  bool truck_dampers_c1_to_c5 = true;
  /// The wheel/rail dampers C(1..3), C(7..9) see the rail input rate as well as the truck
  /// velocity. FRATF1 1981's printed F1(.005) needs the truck velocity only (FRATF1.md §5).
  bool wheel_damper_sees_rail_rate = true;
  /// Lever of F5/F11 in the truck roll equation (FRATF1.md §5 "truck roll equation").
  F5RollLever f5_roll_lever = F5RollLever::spring5_point;

  // torsion / modal bookkeeping (read by the FRATX1 model; FRATF1's modes need none of them)
  /// The modal deflections and rates in the spring kinematics are those of the state
  /// given to the previous derivative evaluation (FRATX1.md §14 item 1: 57 -> 80 of 81).
  bool modal_lag_in_kinematics = false;
  /// The modal force sums the lading forces with the sign of the force ON the lading
  /// (physically opposite). FRATX1 1981: ETADD(0) = -0.93865 = 7500·ΣCOEF(9..12).
  bool lading_modal_force_on_lading_sign = false;
  /// The modal force uses COEF13/COEF14 for F5/F11, leaving out the spring-5 modal lever
  /// (HTRK/2)·COEF1 that the kinematics contain (FRATX1.md §13 table: +lever term 161/188).
  bool modal_force_omits_spring5_lever = false;
  /// The lading's modal X rate COEF(14+i)·η̇ lands in the Z damper (with minus sign) and
  /// the X damper has none: a slot slip in the 1981 code (FRATX1.md §14 item 3).
  bool lading_modal_rate_slot_slip = false;

  // statics and first step
  /// Static state from the 1981 closed form (FRATX1.md §3) instead of a Newton solve.
  bool closed_form_statics = false;
  /// In the closed form, η0 = (COEF7 + COEF8)·F4s/ω², leaving out the lading (printed .012630).
  bool static_eta_excludes_lading = false;
  /// k1 of the first step, and the t=0 DEBUG block, use the force array as the 1981
  /// initialisation set it: F5 = F6 = F11 = F12 = 0, lading X/φ = 0 (FRATX1.md §8).
  bool first_step_uses_initial_forces = false;

  // constants and printing
  /// Degrees converted with 57.296 (CDC constant; ZI(4) -1.8994E-01 needs it).
  bool degrees_57_296 = false;
  /// g = 386.0 in/s² (Fig. 7.2: 7500/386 = 19.43) instead of 9.80665/0.0254.
  bool g_386 = false;
  /// FRATX1 1981 prints its ACCELERATION column as 0.
  bool acc_column_zero = false;
  /// FRATF1 1981 prints DER/386 in the ACCELERATION column for every DOF, rotations and
  /// modes included (row 7 at t=0: 59.49 rad/s² / 386 = .15413; FRATF1.md §1).
  bool acc_column_all_over_g = false;

  // FRATF1 trailers
  /// Trailer and flatcar-top points use trigonometric pitch (z = y·sinθ + h·(1-cosθ)) and
  /// the statics θV = atan(D/(VL3+VL4)) (FRATF1.md §4 A-2, §5 A-4), while the equations of
  /// motion keep linear levers. Documented: linear kinematics, consistent with the levers.
  bool trailer_trig_kinematics = false;

  double g_in_per_s2() const { return g_386 ? 386.0 : 9.80665 / 0.0254; }
  double deg_per_rad() const { return degrees_57_296 ? 57.296 : 57.29577951308232; }
};

/// The profile for a mode and program.
CompatProfile compat_profile(Fidelity fidelity, Program program);

std::string_view fidelity_name(Fidelity f);  // "documented" / "1981"

}  // namespace frate
