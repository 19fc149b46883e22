#pragma once
// The line-printer plot of Section 4.3: four curves drawn with the symbols 1..4,
// '*' where two or more fall on one character cell, time running down the page.

#include <string>
#include <vector>

namespace frate {

struct PrinterPlot {
  std::string run_line;      // "FRATX1 RUN .11 SWEEP RATE = 0. INPUT MOTION: DIN = .500"
  int group = 0;             // "PLOT n"
  std::string group_title;   // "VERTICAL (Z) INPUT MOTION"
  std::vector<std::string> legends;        // one per curve, e.g. "VERTICAL INPUT, ..., INCHES"
  std::vector<double> t;                   // s, one row each
  std::vector<std::vector<double>> curves; // curves[k][row]
  int width = 100;                         // character cells across the scale (even, >= 20)
};

/// Renders one plot: the headings, the legend, the scale, then a row per time.
std::string render_printer_plot(const PrinterPlot& plot);
/// The same, appended to `out`.
void append_printer_plot(std::string& out, const PrinterPlot& plot);
/// An upper bound of the characters one plot renders to (for a reserve).
std::size_t printer_plot_size(const PrinterPlot& plot);

/// FORTRAN F format without a leading zero, as the CDC printed it: ".500", "9.500", "-.250", "0.".
std::string fortran_f(double v, int decimals);

}  // namespace frate
