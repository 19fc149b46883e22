#pragma once
// Rail inputs: what the track does to the car at one instant. The engine asks a
// RailInput for the sample at each evaluation time and knows nothing else about it;
// the 1981 sources (SINEIN, RECSIN, PULSE, HUNT) and measured or generated track
// geometry are implementations chosen when the model is built.
//
// Layout of ZI (Section 6, both programs): truck b (0 = B, the leading truck at
// y = +L/2; 1 = A, L behind it) owns ZI(3b+1..3b+3) = zi[3b + 0] left rail vertical,
// zi[3b + 1] lateral, zi[3b + 2] right rail vertical; inches, positive up / toward
// the car's +x side as the truck springs read them (elements/truck.hpp).

#include <array>
#include <memory>
#include <string>

namespace frate {

/// One instant of rail input.
struct RailSample {
  std::array<double, 6> zi{};     // ZI(1..6), in
  std::array<double, 6> zid{};    // d/dt ZI(1..6), in/s
  std::array<double, 2> creep{};  // lateral creep (hunting) force on trucks B, A, lb
};

/// A source of rail input. Implementations are immutable values: evaluate() is a pure
/// function of t (the same t gives the same sample, on every thread), allocates nothing
/// and does no I/O, so the engine may call it at any stage time, in any order.
class RailInput {
 public:
  virtual ~RailInput() = default;
  /// The sample at time t (s since the start of the run).
  virtual void evaluate(double t, RailSample& out) const = 0;
  /// One line for the listing and summary.json, e.g. "RECSIN, FQ = 0.3009 Hz".
  virtual std::string describe() const = 0;
};

}  // namespace frate
