// Progress of a sweep on standard error.

#include <cmath>
#include <ostream>

#include <fmt/format.h>

#include "frate/sweep.hpp"

namespace frate {

namespace {

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0.0) return "?";
  const long t = std::lround(s);
  if (t < 60) return fmt::format("{} s", t);
  if (t < 3600) return fmt::format("{}:{:02d} min", t / 60, t % 60);
  return fmt::format("{}:{:02d}:{:02d} h", t / 3600, (t / 60) % 60, t % 60);
}

}  // namespace

std::string format_progress(int done, int total, double elapsed_s) {
  std::string s = fmt::format("{}/{} cases", done, total);
  if (done > 0 && elapsed_s > 0.0) {
    const double rate = done / elapsed_s;
    s += rate >= 10.0 ? fmt::format(", {:.0f} cases/s", rate) : fmt::format(", {:.2g} cases/s", rate);
    if (done < total) s += fmt::format(", ETA {}", format_duration((total - done) / rate));
    else s += fmt::format(", {}", format_duration(elapsed_s));
  }
  return s;
}

ProgressMeter::ProgressMeter(std::ostream& out, bool terminal, int total)
    : out_(out), terminal_(terminal), total_(total) {}

void ProgressMeter::update(int done, double elapsed_s) {
  if (terminal_) {
    if (done == last_done_ && elapsed_s - last_line_s_ < 1.0) return;
    out_ << "\r" << format_progress(done, total_, elapsed_s) << "\x1b[K" << std::flush;
    last_done_ = done;
    last_line_s_ = elapsed_s;
    return;
  }
  // a plain line at each new tenth, or after 30 s without one
  const int decile = total_ > 0 ? (10 * done) / total_ : 10;
  if (done >= total_) return;  // finish() writes the last line
  if (decile > last_decile_ || elapsed_s - last_line_s_ >= 30.0) {
    out_ << format_progress(done, total_, elapsed_s) << '\n' << std::flush;
    last_decile_ = decile;
    last_line_s_ = elapsed_s;
  }
}

void ProgressMeter::finish(int done, double elapsed_s) {
  if (terminal_) out_ << "\r" << format_progress(done, total_, elapsed_s) << "\x1b[K\n" << std::flush;
  else out_ << format_progress(done, total_, elapsed_s) << '\n' << std::flush;
}

}  // namespace frate
