#pragma once
// Internals shared by the FRATX1 and FRATF1 derivative code.

#include <array>
#include <cmath>

#include "elements/truck.hpp"
#include "frate/run.hpp"
#include "model/model_core.hpp"

namespace frate::detail {

inline elements::TruckMemory truck_memory(const SlipMemory& s) { return {s.disr4, {s.disr6, s.side6}}; }

/// Springs 1-12 of both trucks from their kinematics (the one truck model), into
/// ws.force[0..11] and ws.slip_next. In statics mode the sliders are unloaded.
/// Defined here so that both programs' derivatives inline it.
inline void truck_springs(const ModelCore& c, const std::array<SlipMemory, 2>& slip,
                          const elements::TruckKinematics (&k)[2], Workspace& ws) {
  for (int b = 0; b < 2; ++b) {
    elements::TruckMemory mem = truck_memory(slip[b]);
    if (ws.statics) {  // sliders unloaded: the zero-force deflection follows the state
      const elements::TruckKinematics& tk = k[b];
      mem.disr4 = tk.z - tk.z_cp;
      const double d6 = tk.phi - tk.phi_cp;
      const double gap = c.truck[b].roll.gap;
      if (std::abs(d6) > gap) mem.roll = {d6 - gap * elements::sign_of(d6), d6 > 0 ? 1 : -1};
    }
    const elements::TruckForces tf = elements::truck_forces(c.truck[b], k[b], mem);
    for (int j = 0; j < 6; ++j) ws.force[6 * b + j] = tf.f[j];
    ws.slip_next[b] = {tf.next.disr4, tf.next.roll.disr, tf.next.roll.side};
  }
}

/// Rail inputs and creep forces at t into ws (cached per t; zero in statics mode).
void rail_inputs(const Model& m, double t, Workspace& ws);

/// FRATF1: forces and equations of motion. With `elastic` non-null, also adds the elastic
/// energy of every spring (trucks, trailers, hitch roll, ladings) at the same deflections.
void derivatives_fratf1(const Model& m, const std::array<SlipMemory, 2>& slip, double t,
                        const double* y, double* dydt, Workspace& ws, double* elastic = nullptr);
void eom_fratf1(const Model& m, const double* y, const double* f, const double* hunt, double* dydt);

}  // namespace frate::detail
