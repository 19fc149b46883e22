// The FRATF1 output channels of Table 5-7 (placeholder until the FRATF1 model lands).

#include "output/channels_table.hpp"

namespace frate {

std::span<const Channel> fratf1_channels() { return {}; }
std::span<const std::string_view> fratf1_group_titles() { return {}; }

}  // namespace frate
