// One picture per selected IPLOT group: its four curves against time.

#include <cctype>

#include <fmt/format.h>

#include "frate/output.hpp"
#include "frate/pictures.hpp"
#include "output/printer_plot.hpp"

namespace frate {

namespace {

// "VERTICAL (Z) INPUT MOTION" -> "vertical_z_input_motion"
std::string slug(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (std::isalnum(static_cast<unsigned char>(c))) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty() && out.back() != '_') out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

}  // namespace

std::vector<std::string> write_group_pictures(const Input& input, const TimeHistory& th,
                                              const std::string& dir) {
  std::vector<std::string> written;
  std::size_t i = 0;
  while (i < th.series.size()) {
    const int group = th.series[i].channel->group;
    PlotSpec spec;
    const std::string title(group_title(input, group));
    spec.title = fmt::format("{} run {}: plot {}, {}", program_name(input.program),
                             fortran_f(input.contrl.runo, 2), group, title);
    spec.x_label = "time, s";
    std::string units;
    for (; i < th.series.size() && th.series[i].channel->group == group; ++i) {
      const ChannelSeries& s = th.series[i];
      spec.curves.push_back({std::string(s.channel->title), th.t, s.values});
      const std::string u(s.channel->unit);
      if (units.find(u) == std::string::npos) units += (units.empty() ? "" : ", ") + u;
    }
    spec.y_label = units;
    const std::string base = fmt::format("{}/plot_{:02}_{}", dir, group, slug(title));
    write_plot(spec, base);
    written.push_back(base);
  }
  return written;
}

}  // namespace frate
