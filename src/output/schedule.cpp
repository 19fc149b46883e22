// The print schedule of Table 3-2.

#include <algorithm>
#include <cmath>

#include "frate/output.hpp"

namespace frate {

int frequency_print_factor(const Input& input) {
  const double fq = input.excit.fq;
  if (!(fq > 0.0)) return 10;
  return std::clamp(static_cast<int>(16.0 / fq), 1, 10);
}

int print_interval_steps(const Input& input) {
  return std::max(1, input.contrl.iprint) * frequency_print_factor(input);
}

}  // namespace frate
