#pragma once
// The one storage schedule: the run options a deck asks for.

#include "frate/input.hpp"
#include "frate/run.hpp"

namespace frate {

/// Every NPRINT = IPRINT·IFQ steps (Table 3-2, print_interval_steps) in STARTM..STOPTM,
/// and every step of STARDB..STOPDB when DEBUG. Throws InputError naming IPRINT (or
/// STOPDB) when the frames would not fit in the memory a run keeps (max_stored_frames).
RunOptions run_options(const Input& input);

}  // namespace frate
