#pragma once
// The classic printout, in the layout of Figures 4.6/4.7 and 5.6/5.7.

#include <string>
#include <string_view>

#include "frate/input.hpp"

namespace frate {

/// The input listing: "INPUT PARAMETERS FOR FRATX1, RUN NO. .11", each group
/// with its values in the manual's E format, SHAPE and PULSE lines, and the
/// lading parameters. `mode_line` (e.g. "FIDELITY: COMPAT 1981") is printed
/// under the heading when not empty.
std::string input_listing(const Input& input, std::string_view mode_line = {});

/// FORTRAN E format as the CDC printed it: ".2228E+02", "-.7500E+02", "0.".
std::string fortran_e(double v, int digits = 4);

}  // namespace frate

namespace frate {

struct Model;
struct Results;

/// The run part of the classic printout (Section 3.3.6, Figs. 4.6-4.7): the torsion
/// mode shape, "THE INITIAL DEFLECTIONS ARE", the separation list (first 100), the
/// DEBUG blocks ("DEBUG AT TIME = ...", ZI(I), the F/ACC/VEL/DISP rows, the lading
/// rows, MODE ETADD ETAD ETA) and, when the run blew up, the reason.
std::string run_listing(const Model& model, const Results& results);

}  // namespace frate
