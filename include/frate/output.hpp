#pragma once
// Observers of a finished run: the channel table of the stored history, and the
// files a user reads: CSV, JSON summary, line-printer plots, pictures.

#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "frate/channels.hpp"
#include "frate/compat.hpp"
#include "frate/input.hpp"
#include "frate/results.hpp"
#include "frate/run_options.hpp"  // the print schedule (print_interval_steps)

namespace frate {

struct Model;

/// One channel over the stored history, with its statistics.
struct ChannelSeries {
  const Channel* channel = nullptr;
  std::vector<double> values;   // one per stored frame
  double min = 0.0, max = 0.0;  // over the stored frames
  double rms = 0.0;
  double t_peak = 0.0;          // s, time of the largest |value|
};

/// The selected channels evaluated at every stored frame (STARTM..STOPTM).
struct TimeHistory {
  std::vector<double> t;
  std::vector<ChannelSeries> series;
};

/// Evaluates `channels` at every frame of results.history.
TimeHistory tabulate(const Model& model, const Results& results,
                     const std::vector<const Channel*>& channels);

/// A channel's CSV column, "<key>_<unit>".
std::string csv_column_name(const Channel& ch);

/// The CSV's head: "# <note>" when a note is given, then "time_s,<key>_<unit>...".
void write_csv_head(std::ostream& out, const std::vector<const Channel*>& channels, const std::string& note);

/// CSV: the head, then one row per stored frame: the step's time and each value in the
/// shortest form that reads back to the same double (frate/numbers.hpp).
void write_csv(const TimeHistory& th, std::ostream& out, const std::string& note = "");

/// Where summary.json's channel statistics come from, when not from th's frames:
/// StepStatistics (every accepted step in STARTM..STOPTM), and the schedule stored.
struct SummaryStatistics {
  std::vector<ChannelSeries> series;  // per channel of th, in order
  std::size_t steps = 0;              // the steps they are over
  double from_s = 0.0, to_s = 0.0;    // the window
};
struct StoredSchedule {
  int every_steps = 1;                // frames stored every N steps
  std::string rule;                   // schedule_rule() or the command option
};

/// The JSON summary: run parameters, the storage schedule, initial deflections,
/// separations, the failure if any, and per channel min, max, RMS and time of peak, from
/// `every_step` when given (and "statistics" says so), else from th's stored frames.
/// Times are step_time()s (frate/numbers.hpp).
nlohmann::json summary_json(const Input& input, const CompatProfile& profile,
                            const Results& results, const TimeHistory& th,
                            const SummaryStatistics* every_step = nullptr, const StoredSchedule* stored = nullptr);

/// The classic line-printer plots of the selected groups (Section 4.3,
/// Figures 4.8 to 4.14), one after another, written to `os` a plot at a time.
void write_printer_plots(std::ostream& os, const Input& input, const TimeHistory& th);

/// One SVG (and PNG with set_png_pictures) per selected group in `dir` (plot_NN_<title>.svg/png).
/// Returns the paths written, without extension.
std::vector<std::string> write_group_pictures(const Input& input, const TimeHistory& th,
                                              const std::string& dir);

}  // namespace frate
