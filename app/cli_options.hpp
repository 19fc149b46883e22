#pragma once
// The option values every subcommand shares: --program and --compat (CLI11 has
// checked them against their lists already).

#include <optional>
#include <string>

#include "frate/compat.hpp"
#include "frate/input.hpp"

namespace frate::cli {

/// --program: empty, inferred from the deck; else FRATX1 or FRATF1.
inline std::optional<Program> program_option(const std::string& s) {
  if (s.empty()) return std::nullopt;
  return s == "FRATF1" ? Program::FRATF1 : Program::FRATX1;
}

/// --compat: "1981" is the 1981 profile; empty, the documented model.
inline Fidelity fidelity_option(const std::string& s) {
  return s == "1981" ? Fidelity::compat1981 : Fidelity::documented;
}

}  // namespace frate::cli
