// The model factory: the one place that turns a program name into a vehicle. Adding a
// vehicle: a folder under src/vehicles/ with its Vehicle implementation and builder, and a
// branch in each function below (docs/architecture.md).

#include "frate/channels.hpp"
#include "frate/compat.hpp"
#include "frate/model.hpp"
#include "rail/factory.hpp"
#include "vehicles/fratf1/build.hpp"
#include "vehicles/fratf1/fratf1.hpp"
#include "vehicles/fratx1/build.hpp"
#include "vehicles/fratx1/fratx1.hpp"

namespace frate {

Model build_model(const Input& in, const CompatProfile& cp, std::shared_ptr<const RailInput> rail) {
  Model m = in.program == Program::FRATF1 ? vehicles::build_fratf1(in, cp) : vehicles::build_fratx1(in, cp);
  m.rail = std::move(rail);
  return m;
}

Model build_model(const Input& in, const CompatProfile& cp) {
  return build_model(in, cp, rail::make_rail_input(in, cp.g_in_per_s2(), cp.deg_per_rad()));
}

std::span<const Channel> vehicle_channels(Program program) {
  return program == Program::FRATF1 ? vehicles::fratf1_channels() : vehicles::fratx1_channels();
}

std::span<const std::string_view> vehicle_group_titles(Program program) {
  return program == Program::FRATF1 ? vehicles::fratf1_group_titles() : vehicles::fratx1_group_titles();
}

CompatProfile compat_profile(Fidelity fidelity, Program program) {
  CompatProfile p;
  p.fidelity = fidelity;
  if (fidelity == Fidelity::documented) return p;
  // shared by both 1981 programs
  p.degrees_57_296 = true;
  p.g_386 = true;
  p.closed_form_statics = true;
  p.wheel_damper_sees_rail_rate = false;
  if (program == Program::FRATX1) {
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
