// Line-printer plots, in the layout of Figures 4.8 to 4.14.

#include "output/printer_plot.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>

#include <fmt/compile.h>
#include <fmt/format.h>

#include "frate/channels.hpp"
#include "frate/listing.hpp"
#include "frate/output.hpp"

namespace frate {

std::string fortran_f(double v, int decimals) {
  if (v == 0.0) return "0.";
  std::string s = fmt::format(FMT_COMPILE("{:.{}f}"), v, decimals);
  if (s.rfind("0.", 0) == 0) s.erase(0, 1);
  else if (s.rfind("-0.", 0) == 0) s.erase(1, 1);
  return s;
}

namespace {

// the scale across the page: five tick labels over the plot width
std::string scale_labels(double lo, double hi, int width, int margin) {
  std::string line(static_cast<std::size_t>(margin + width + 12), ' ');
  int next_free = 0;  // labels never touch: one blank at least between them
  for (int k = 0; k <= 4; ++k) {
    const double v = lo + (hi - lo) * k / 4.0;
    const std::string lab = fortran_e(v, 4);
    const int col = margin + width * k / 4;
    int start = k == 0 ? col : (k == 4 ? col - static_cast<int>(lab.size()) + 1
                                       : col - static_cast<int>(lab.size()) / 2);
    start = std::max(next_free, start);
    next_free = start + static_cast<int>(lab.size()) + 1;
    for (std::size_t i = 0; i < lab.size() && start + i < line.size(); ++i)
      line[static_cast<std::size_t>(start) + i] = lab[i];
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

std::string axis(int width, int margin) {
  std::string line(static_cast<std::size_t>(margin), ' ');
  for (int c = 0; c <= width; ++c) line += (c % (width / 4) == 0) ? '+' : '-';
  return line;
}

}  // namespace

std::size_t printer_plot_size(const PrinterPlot& p) {
  const std::size_t line = static_cast<std::size_t>(std::max(20, p.width)) + 24;  // margin, scale, newline
  return 256 + 80 * p.legends.size() + line * (p.t.size() + 4);
}

void append_printer_plot(std::string& out, const PrinterPlot& p) {
  const int width = std::max(20, p.width - p.width % 4);
  constexpr int margin = 10;  // "  9.5000  " time column
  out += "MULTIPLE PLOT TIME HISTORY\n\n";
  out += p.run_line + "\n\n";
  out += fmt::format("PLOT {}  {}\n", p.group, p.group_title);
  for (std::size_t k = 0; k < p.legends.size(); ++k)
    out += fmt::format("    {}={}\n", k + 1, p.legends[k]);
  out += '\n';

  // the common scale of the four curves
  double lo = 0.0, hi = 0.0;
  bool any = false;
  for (const auto& c : p.curves)
    for (double v : c)
      if (std::isfinite(v)) {
        lo = any ? std::min(lo, v) : v;
        hi = any ? std::max(hi, v) : v;
        any = true;
      }
  if (!any || hi - lo <= 1e-12 * std::max(1.0, std::abs(hi))) {
    const double d = any ? std::max(1e-6, 0.5 * std::abs(hi)) : 1.0;
    lo -= d;
    hi += d;
  }

  out += "  TIME\n";
  out += scale_labels(lo, hi, width, margin) + "\n";
  out += axis(width, margin) + "\n";
  const int zero_col = (lo < 0.0 && hi > 0.0)
                           ? static_cast<int>(std::lround(-lo / (hi - lo) * width))
                           : -1;
  // one row buffer and one cell count for the whole plot
  std::string row(static_cast<std::size_t>(width + 1), ' ');
  std::vector<int> used(static_cast<std::size_t>(width + 1), 0);
  for (std::size_t r = 0; r < p.t.size(); ++r) {
    std::fill(row.begin(), row.end(), ' ');
    std::fill(used.begin(), used.end(), 0);
    row.front() = 'I';
    row.back() = 'I';
    if (zero_col > 0 && zero_col < width) row[static_cast<std::size_t>(zero_col)] = '.';
    for (std::size_t k = 0; k < p.curves.size(); ++k) {
      if (r >= p.curves[k].size() || !std::isfinite(p.curves[k][r])) continue;
      const int col = std::clamp(
          static_cast<int>(std::lround((p.curves[k][r] - lo) / (hi - lo) * width)), 0, width);
      const auto c = static_cast<std::size_t>(col);
      row[c] = used[c]++ ? '*' : static_cast<char>('1' + k);
    }
    // the time right-aligned in 8 columns and a blank, padded (or cut) to the margin
    const std::string tf = fortran_f(p.t[r], 3);
    std::string tcol = tf.size() < 8 ? std::string(8 - tf.size(), ' ') + tf : tf;
    tcol += ' ';
    tcol.resize(static_cast<std::size_t>(margin), ' ');
    out += tcol;
    out += row;
    out += '\n';
  }
  out += axis(width, margin) + "\n";
  out += scale_labels(lo, hi, width, margin) + "\n\n";
}

std::string render_printer_plot(const PrinterPlot& p) {
  std::string out;
  out.reserve(printer_plot_size(p));
  append_printer_plot(out, p);
  return out;
}

namespace {

std::string run_line(const Input& in) {
  const Excit& e = in.excit;
  const double sweep = e.fqdot != 0.0 ? e.fqdot : e.beta;
  std::string motion;
  if (e.din != 0.0) motion = fmt::format("DIN = {}", fortran_f(e.din, 3));
  else if (e.vin != 0.0) motion = fmt::format("VIN = {}", fortran_f(e.vin, 3));
  else motion = fmt::format("GIN = {}", fortran_f(e.gin, 3));
  return fmt::format("{} RUN {} SWEEP RATE = {} INPUT MOTION: {}", program_name(in.program),
                     fortran_f(in.contrl.runo, 2), fortran_f(sweep, 3), motion);
}

}  // namespace

void write_printer_plots(std::ostream& os, const Input& input, const TimeHistory& th) {
  // one plot per group of consecutive channels, each rendered into one buffer reserved up front
  PrinterPlot p;
  p.run_line = run_line(input);
  p.t = th.t;
  p.legends.resize(4);
  std::string out;
  out.reserve(printer_plot_size(p));
  for (std::size_t i = 0; i < th.series.size();) {
    p.group = th.series[i].channel->group;
    p.group_title = std::string(group_title(input, p.group));
    p.legends.clear();
    p.curves.clear();
    for (; i < th.series.size() && th.series[i].channel->group == p.group; ++i) {
      p.legends.emplace_back(th.series[i].channel->title);
      p.curves.push_back(th.series[i].values);
    }
    out.clear();
    append_printer_plot(out, p);
    os << out;
  }
}

}  // namespace frate
