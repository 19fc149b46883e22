// libFuzzer target for the study reader: any bytes either parse into a study
// whose first and last cases can be made, or throw frate::Error; never crash,
// hang or allocate without bound (a 10^7-case grid is made lazily).

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "frate/errors.hpp"
#include "frate/sweep.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const frate::Study study = frate::parse_study(text, "fuzz.toml");
    const frate::CaseSource cases(study);
    if (cases.size() > 0) {
      (void)cases.at(0);
      (void)cases.at(cases.size() - 1);
      (void)frate::study_csv_row(study, cases.at(0), nullptr);
    }
  } catch (const frate::Error&) {
    // a clean rejection
  }
  return 0;
}
