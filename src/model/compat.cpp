#include "frate/compat.hpp"

namespace frate {

CompatProfile compat_profile(Fidelity fidelity, Program program) {
  CompatProfile p;
  p.fidelity = fidelity;
  if (fidelity == Fidelity::documented) return p;
  const bool x1 = program == Program::FRATX1;
  // shared by both 1981 programs
  p.degrees_57_296 = true;
  p.g_386 = true;
  p.closed_form_statics = true;
  p.wheel_damper_sees_rail_rate = false;
  if (x1) {
    p.truck_dampers_c1_to_c5 = false;
    p.f5_roll_lever = F5RollLever::spring5_point;
    p.modal_lag_in_kinematics = true;
    p.lading_modal_force_on_lading_sign = true;
    p.modal_force_omits_spring5_lever = true;
    p.lading_modal_rate_slot_slip = true;
    p.static_eta_excludes_lading = true;
    p.first_step_uses_initial_forces = true;
    p.acc_column_zero = true;
  } else {
    p.truck_dampers_c1_to_c5 = true;
    p.f5_roll_lever = F5RollLever::carbody_cg_height;
    p.acc_column_all_over_g = true;
    p.trailer_trig_kinematics = true;
  }
  return p;
}

std::string_view fidelity_name(Fidelity f) {
  return f == Fidelity::documented ? "documented" : "1981";
}

}  // namespace frate
