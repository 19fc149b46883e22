#pragma once
// The rail input a deck's EXCIT group describes.

#include <memory>

#include "frate/input.hpp"
#include "frate/rail_input.hpp"
#include "rail/sources.hpp"

namespace frate::rail {

/// TRACK (a geometry file), else SINEIN or RECSIN, else PULSE; plus HUNT when set;
/// NoInput when none is.
/// g (in/s²) scales GIN; PHAS, PHASB, PHASA are divided by deg_per_rad (the profile's).
/// Throws ModelError for a PULSE without SPEED or PL.
/// The phase and SHAPE envelope of EXCIT (FQ, FQDOT, BETA, NDECAY, S1..S3).
Phase phase_of(const Excit& e);

std::shared_ptr<const RailInput> make_rail_input(const Input& in, double g, double deg_per_rad);

}  // namespace frate::rail
