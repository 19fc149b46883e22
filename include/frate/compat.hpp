#pragma once
// The two fidelity modes. Every way the 1981 programs departed from the model
// their manual documents is one named switch here, set together by the mode.
// The physics reads the switches; nothing else in the code asks which mode ran.
// docs/model.md lists each switch with the printed numbers that show it.

#include <string_view>

#include "frate/input.hpp"

namespace frate {

enum class Fidelity {
  documented,  // default: the model as the manual documents it
  compat1981,  // --compat 1981: reproduces the 1981 printouts, quirks included
};

struct CompatProfile {
  Fidelity fidelity = Fidelity::documented;
  // (the switches are declared by the model work; see docs/model.md)
};

/// The profile for a mode and program.
CompatProfile compat_profile(Fidelity fidelity, Program program);

std::string_view fidelity_name(Fidelity f);  // "documented" / "1981"

}  // namespace frate
