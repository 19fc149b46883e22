// Lookup over the channel tables.

#include "frate/channels.hpp"

#include <charconv>

#include "frate/model.hpp"

namespace frate {

namespace {

std::string_view title_of(std::span<const std::string_view> titles, int group) {
  if (group < 1 || static_cast<std::size_t>(group) > titles.size()) return {};
  return titles[static_cast<std::size_t>(group - 1)];
}

}  // namespace

const Channel* find_channel(std::span<const Channel> channels, std::string_view name) {
  int g = 0, c = 0;
  const auto dot = name.find('.');
  if (dot != std::string_view::npos) {
    const auto r1 = std::from_chars(name.data(), name.data() + dot, g);
    const auto r2 = std::from_chars(name.data() + dot + 1, name.data() + name.size(), c);
    if (r1.ec != std::errc{} || r2.ec != std::errc{} || r2.ptr != name.data() + name.size()) g = c = 0;
  }
  for (const Channel& ch : channels) {
    if (ch.key == name || (g > 0 && ch.group == g && ch.curve == c)) return &ch;
  }
  return nullptr;
}

std::span<const Channel> all_channels(Program program) { return vehicle_channels(program); }
std::span<const Channel> all_channels(const Input& input) { return vehicle_channels(input); }

std::string_view group_title(Program program, int group) { return title_of(vehicle_group_titles(program), group); }
std::string_view group_title(const Input& input, int group) { return title_of(vehicle_group_titles(input), group); }

std::vector<const Channel*> selected_channels(const Input& input) {
  std::vector<const Channel*> out;
  for (const Channel& ch : all_channels(input)) {
    const auto g = static_cast<std::size_t>(ch.group - 1);
    if (g < input.contrl.iplot.size() && input.contrl.iplot[g] != 0) out.push_back(&ch);
  }
  return out;
}

const Channel* find_channel(Program program, std::string_view name) { return find_channel(all_channels(program), name); }
const Channel* find_channel(const Input& input, std::string_view name) { return find_channel(all_channels(input), name); }

}  // namespace frate
