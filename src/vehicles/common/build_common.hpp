#pragma once
// Assembly helpers both vehicle builders use.

#include <array>

#include "elements/truck.hpp"
#include "frate/compat.hpp"
#include "frate/input.hpp"
#include "frate/model.hpp"
#include "vehicles/common/core.hpp"

namespace frate::vehicles {

constexpr double pi = 3.14159265358979323846;

/// Throws ModelError unless v > 0.
void require_positive(double v, const char* name);

/// The number of ladings n (MLAD(1..n) > 0, numbered from 1), each with INLAD and its
/// vertical KLAD > 0. `max_lading` is how many the configuration carries (FRATX1 its
/// lading slots, 4 in a deck; FRATF1 2 per trailer NMAS includes). Throws ModelError otherwise.
int count_ladings(const Vehic& v, int max_lading);

/// Truck B (b = 0: springs 1-6) or A (b = 1: 7-12) with the CompatProfile's truck switches;
/// f4s is the carbody dead weight on the truck (MCPL's C1), lb.
elements::TruckParams make_truck(const Input& in, const CompatProfile& cp, int b, double f4s);

/// The parts of ModelCore that read the deck the same way in both programs: carbody
/// geometry and inertia, the ladings (without FRATX1's modal coefficients), g. The
/// trucks are made by the caller once the centre-plate loads are known.
ModelCore make_common_core(const Input& in, const CompatProfile& cp, int n_lading);

/// The DOF names, masses and force names both programs give their first 11 DOFs and
/// their ladings (FRATX1 12 + 3i, FRATF1 31 + 3i).
void add_lading_tables(const Vehic& v, int n_lading, Model& m);

/// Model fields every vehicle fills alike: program, profile, the deck, g, DELTAT, steps.
void fill_run_fields(const Input& in, const CompatProfile& cp, Model& m);

}  // namespace frate::vehicles
