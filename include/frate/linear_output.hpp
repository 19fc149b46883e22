#pragma once
// What `frate modes`, `frate fresp` and `frate converge` print and write (issue 14):
// tables, modes.json, CSV, plots. Files are whole or absent (temp name + rename).

#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "frate/linear.hpp"
#include "frate/linear_model.hpp"

namespace frate {


/// The modes table: frequency, damping, name, dominant DOFs, resonance speeds; then the
/// branch assumptions.
std::string modes_table(const LinearModel& lm, const std::vector<linear::Mode>& modes,
                        const linear::ModalOptions& opt);

/// modes.json: the assumptions, the branches, and per mode λ, f, ζ, name, dominant DOFs,
/// energy shares, the shape (magnitude and phase per DOF), the resonance speeds.
nlohmann::json modes_json(const Model& m, const LinearModel& lm, const std::vector<linear::Mode>& modes,
                          const linear::ModalOptions& opt);

/// fresp.csv: frequency_hz, then per DOF "<name>_mag,<name>_phase_deg" (in or rad per in
/// of ZI), then per force "<name>_mag,<name>_phase_deg" (lb or in.lb per in).
void write_fresp_csv(const LinearModel& lm, const linear::FrequencyResponse& fr, std::ostream& out);

/// The convergence table and its CSV (one row per channel).
std::string convergence_table(const Convergence& cv);
void write_convergence_csv(const Convergence& cv, std::ostream& out);

/// Plots (SVG; PNG too with set_png_pictures): the magnitudes of the carbody DOFs and the ladings'
/// bounce; the convergence errors. Return the paths written, without extension; empty
/// when built without PLplot.
std::vector<std::string> write_fresp_plots(const LinearModel& lm, const linear::FrequencyResponse& fr,
                                           int input, const std::string& dir);
std::vector<std::string> write_convergence_plot(const Convergence& cv, const std::string& dir);

/// One picture per oscillatory mode (the first `max_modes`): the end view of the carbody and
/// truck B at rest and displaced by the mode's shape (real part, scaled for the eye), from the
/// deck's H, HTRK, HAXL and R(1); the carbody's width (120 in) is nominal. Files
/// mode_NN.png/svg in `dir`. Returns the paths written, without extension.
std::vector<std::string> write_mode_pictures(const Model& m, const LinearModel& lm,
                                             const std::vector<linear::Mode>& modes, const std::string& dir,
                                             int max_modes = 12);

}  // namespace frate
