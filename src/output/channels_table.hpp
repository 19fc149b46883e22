#pragma once
// The per-program channel tables behind frate/channels.hpp.

#include <span>
#include <string_view>

#include "frate/channels.hpp"

namespace frate {

std::span<const Channel> fratx1_channels();
std::span<const std::string_view> fratx1_group_titles();
std::span<const Channel> fratf1_channels();            // empty until the FRATF1 model lands
std::span<const std::string_view> fratf1_group_titles();

}  // namespace frate
