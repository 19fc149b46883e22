// The engine's view of the physics: the model's vehicle and rail input, nothing else.

#include "frate/curving_load.hpp"
#include "frate/model.hpp"
#include "frate/run.hpp"

namespace frate {

Workspace::Workspace(const Model& m)
    : force(static_cast<std::size_t>(m.n_force), 0.0), next(m.vehicle ? Memory(m.vehicle->memory_layout()) : Memory{}) {}

// a vehicle without lagging memory or a 1981 first-step force array
void Vehicle::lag_free(const Model&, const double*, Memory&) const {}
bool Vehicle::first_step_forces(const Model&, double*) const { return false; }

void derivatives(const Model& m, const Memory& mem, double t, const double* y, double* dydt, Workspace& ws) {
  m.vehicle->derivatives(m, mem, t, y, dydt, ws);
  apply_curving(m, t, dydt);
}

void derivatives_from_forces(const Model& m, const double* y, const double* force, const double* creep,
                             double* dydt) {
  m.vehicle->rates_from_forces(m, y, force, creep, dydt);
}

Energy energy(const Model& m, const State& s, double t) { return m.vehicle->energy(m, s, t); }

std::vector<InitialDeflection> initial_deflections(const Model& m, const State& s) {
  return m.vehicle->initial_deflections(m, s);
}

}  // namespace frate
