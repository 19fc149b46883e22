// libFuzzer target from a deck through model building to a short run: any
// bytes that read as a deck must build a model and run 40 steps, or throw
// frate::Error; never crash. The run is cut to 40 steps so that each input
// costs milliseconds.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "frate/run_options.hpp"
#include "frate/compat.hpp"
#include "frate/errors.hpp"
#include "frate/input.hpp"
#include "frate/model.hpp"
#include "frate/output.hpp"
#include "frate/run.hpp"
#include "frate/variables.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    frate::Input in = frate::parse_input(text, "fuzz.nml");
    // a short run: 40 steps, every one stored, no DEBUG window
    in.contrl.startm = 0.0;
    in.contrl.stoptm = std::min(in.contrl.stoptm, 40.0 * in.contrl.deltat);
    in.contrl.debug = false;
    frate::validate(in);
    for (const frate::Fidelity fid : {frate::Fidelity::documented, frate::Fidelity::compat1981}) {
      const frate::Model model = frate::build_model(in, frate::compat_profile(fid, in.program));
      (void)frate::run(model, frate::run_options(in));
    }
  } catch (const frate::Error&) {
    // a clean rejection, or a run that failed numerically
  }
  return 0;
}
