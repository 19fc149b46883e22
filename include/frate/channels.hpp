#pragma once
// Output channels as data: each record is one curve of one IPLOT group
// (Table 4-5 for FRATX1, Table 5-7 for FRATF1) with the function that computes
// it from a stored Frame and the Model.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "frate/input.hpp"
#include "frate/results.hpp"

namespace frate {

struct Model;

struct Channel {
  int group;                 // IPLOT group, 1-based
  int curve;                 // curve number in the group, 1..4
  std::string_view key;      // stable id for CSV/JSON/sweeps, e.g. "g04c1_wheel_b_left_vertical"
  std::string_view title;    // legend text as the listing prints it
  std::string_view unit;     // "in", "lb", "deg", "g", "in.lb"
  double (*value)(const Model&, const FrameView&);
};

/// Every channel of a program, in group/curve order (a vehicle file's: those of four
/// ladings); of one input, those its model gives (a vehicle file's N ladings).
std::span<const Channel> all_channels(Program program);
std::span<const Channel> all_channels(const Input& input);

/// The title of an IPLOT group, e.g. "VERTICAL (Z) INPUT MOTION".
std::string_view group_title(Program program, int group);
std::string_view group_title(const Input& input, int group);

/// The channels of the groups the deck selects (IPLOT(I) non-zero).
std::vector<const Channel*> selected_channels(const Input& input);

/// Finds a channel by key or by "G.C" (group.curve), e.g. "4.1". nullptr when none.
const Channel* find_channel(Program program, std::string_view name);
const Channel* find_channel(const Input& input, std::string_view name);
const Channel* find_channel(std::span<const Channel> channels, std::string_view name);

}  // namespace frate
