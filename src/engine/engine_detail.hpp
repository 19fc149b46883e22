#pragma once
// Internals shared by the FRATX1 and FRATF1 derivative code.

#include <array>

#include "elements/truck.hpp"
#include "frate/run.hpp"

namespace frate::detail {

/// Springs 1-12 of both trucks from their kinematics (the one truck model), into
/// ws.force[0..11] and ws.slip_next. In statics mode the sliders are unloaded.
void truck_springs(const Model& m, const std::array<SlipMemory, 2>& slip,
                   const elements::TruckKinematics (&k)[2], Workspace& ws);

/// Rail inputs and creep forces at t into ws (cached per t; zero in statics mode).
void rail_inputs(const Model& m, double t, Workspace& ws);

/// FRATF1: forces and equations of motion. With `elastic` non-null, also adds the elastic
/// energy of every spring (trucks, trailers, hitch roll, ladings) at the same deflections.
void derivatives_fratf1(const Model& m, const std::array<SlipMemory, 2>& slip, double t,
                        const double* y, double* dydt, Workspace& ws, double* elastic = nullptr);
void eom_fratf1(const Model& m, const double* y, const double* f, const double* hunt, double* dydt);

}  // namespace frate::detail
