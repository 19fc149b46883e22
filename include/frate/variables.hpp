#pragma once
// Access to deck variables by their FORTRAN names, driven by the one variable
// table (src/input/variables.hpp). Used by sweeps and scripts.

#include <string>
#include <string_view>
#include <vector>

#include "frate/input.hpp"

namespace frate {

/// Sets a numeric variable by name, e.g. "FFSB", "K(4)", "PHAS(4)", "COEF(3,2)".
/// Integers and logicals accept a double (logical: non-zero = .TRUE.).
/// Throws InputError for an unknown name (with the nearest known name
/// suggested), an index out of range, or a non-integral value for an integer.
void set_variable(Input& input, std::string_view name, double value);

/// Reads a variable by name, as a double. Same errors as set_variable().
double get_variable(const Input& input, std::string_view name);

/// The model-acceptance checks of Section 3.4 (NMAS, DELTAT, masses and inertias
/// the configuration needs, signs of K and C, NMODES, the fatal defaults).
/// parse_input() calls it; call it again after set_variable(). Throws InputError.
void validate(const Input& input);

}  // namespace frate
