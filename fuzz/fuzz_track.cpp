// libFuzzer target for the track geometry reader: any bytes either parse into a
// geometry whose rail channels can be formed and interpolated, or throw frate::Error;
// never crash, hang or allocate without bound.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "frate/errors.hpp"
#include "frate/track_geometry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const frate::TrackGeometry g = frate::parse_track_geometry(text, "fuzz.csv");
    (void)g.rail_channels();
    (void)g.length_in();
  } catch (const frate::Error&) {
    // a clean rejection
  }
  return 0;
}
