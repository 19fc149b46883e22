// The model factory: the registered kind (frate/vehicle_registry.hpp) the input names
// builds the vehicle; the factory adds the rail input and the shared 1981 quirks.

#include "frate/channels.hpp"
#include "frate/compat.hpp"
#include "frate/model.hpp"
#include "frate/vehicle_registry.hpp"
#include "rail/factory.hpp"

namespace frate {

Model build_model(const Input& in, const CompatProfile& cp, std::shared_ptr<const RailInput> rail) {
  Model m = vehicle_kind(in.program).build(in, cp);
  m.rail = std::move(rail);
  const rail::TrainSpeed v = rail::implied_speed(in.excit);
  m.speed_ft_per_s = v.v0_ft_per_s;
  m.accel_ft_per_s2 = v.accel_ft_per_s2;
  return m;
}

Model build_model(const Input& in, const CompatProfile& cp) {
  return build_model(in, cp, rail::make_rail_input(in, cp.g_in_per_s2(), cp.deg_per_rad()));
}

std::span<const Channel> vehicle_channels(Program program) { return vehicle_kind(program).channels(); }

std::span<const std::string_view> vehicle_group_titles(Program program) {
  return vehicle_kind(program).group_titles();
}

std::span<const Channel> vehicle_channels(const Input& input) {
  const VehicleKind& k = vehicle_kind(input.program);
  return k.input_channels ? k.input_channels(input) : k.channels();
}

std::span<const std::string_view> vehicle_group_titles(const Input& input) {
  const VehicleKind& k = vehicle_kind(input.program);
  return k.input_group_titles ? k.input_group_titles(input) : k.group_titles();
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
  if (const auto own = vehicle_kind(program).compat_1981) own(p);
  return p;
}

std::string_view fidelity_name(Fidelity f) {
  return f == Fidelity::documented ? "documented" : "1981";
}

}  // namespace frate
