// A run streamed to its CSV as it goes (frate/streaming.hpp).

#include "frate/streaming.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace frate {

StreamingHistory::StreamingHistory(const Model& m, const RunOptions& schedule, std::vector<const Channel*> channels,
                                   std::ostream& csv)
    : m_(m), o_(schedule), channels_(std::move(channels)), csv_(csv) {
  const std::size_t n = channels_.size();
  min_.assign(n, std::numeric_limits<double>::infinity());
  max_.assign(n, -std::numeric_limits<double>::infinity());
  sum2_.assign(n, 0.0);
  peak_.assign(n, -1.0);
  t_peak_.assign(n, 0.0);
  csv_ << "time_s";
  for (const Channel* ch : channels_) csv_ << ',' << csv_column_name(*ch);
  csv_ << '\n';
}

void StreamingHistory::on_frame(long step, const FrameView& f) {
  const long every = o_.print_every_steps > 0 ? o_.print_every_steps : 1;
  if (step % every != 0 || !in_window(f.t, o_.store_from_s, o_.store_to_s)) return;
  csv_ << fmt::format("{:.6f}", f.t);
  for (std::size_t c = 0; c < channels_.size(); ++c) {
    const double v = channels_[c]->value(m_, f);
    csv_ << fmt::format(",{:.9g}", v);
    min_[c] = std::min(min_[c], v);
    max_[c] = std::max(max_[c], v);
    sum2_[c] += v * v;
    if (std::abs(v) > peak_[c]) {
      peak_[c] = std::abs(v);
      t_peak_[c] = f.t;
    }
  }
  csv_ << '\n';
  ++rows_;
  last_t_ = f.t;
}

TimeHistory StreamingHistory::statistics() const {
  TimeHistory th;
  for (std::size_t c = 0; c < channels_.size(); ++c) {
    ChannelSeries s;
    s.channel = channels_[c];
    s.min = rows_ ? min_[c] : 0.0;
    s.max = rows_ ? max_[c] : 0.0;
    s.rms = rows_ ? std::sqrt(sum2_[c] / static_cast<double>(rows_)) : 0.0;
    s.t_peak = t_peak_[c];
    th.series.push_back(std::move(s));
  }
  return th;
}

}  // namespace frate
