// A run: a Simulator and an observer that stores the print schedule and the DEBUG
// window. Storage for every frame is reserved before the first step; the loop itself
// allocates nothing and writes nothing.

#include <cmath>

#include <fmt/format.h>

#include "frate/errors.hpp"
#include "frate/run.hpp"
#include "frate/simulator.hpp"

namespace frate {

namespace {

/// Stores the frames the options ask for.
class Recorder final : public StepObserver {
 public:
  Recorder(const RunOptions& o, StoredFrames n, Results& r)
      : o_(o), n_(n), r_(r), every_(o.print_every_steps > 0 ? o.print_every_steps : 1) {}
  void on_frame(long step, const FrameView& f) override {
    if (o_.observer) o_.observer->on_frame(step, f);
    // cheapest test first: a run that stores nothing skips the division and the windows
    if (static_cast<long>(r_.history.size()) < n_.history && step % every_ == 0 &&
        in_window(f.t, o_.store_from_s, o_.store_to_s))
      r_.history.push(f);
    if (static_cast<long>(r_.debug.size()) < n_.debug && in_window(f.t, o_.debug_from_s, o_.debug_to_s))
      r_.debug.push(f);
  }

 private:
  const RunOptions& o_;
  StoredFrames n_;
  Results& r_;
  long every_;
};

std::vector<std::string> column_names(const Model& m, const char* vel, const char* disp) {
  std::vector<std::string> out;
  for (const std::string& d : m.dof_names) {
    out.push_back(d + vel);
    out.push_back(d + disp);
  }
  return out;
}

}  // namespace

Results run(const Input& input, const CompatProfile& compat, const RunOptions& options) {
  const Model m = build_model(input, compat);
  return run(m, options);
}

Results run(const Model& m, const RunOptions& o) {
  Results res;
  const StoredFrames n = stored_frames(m.n_steps, m.deltat, o);
  // the stored frames live in memory: refuse a schedule that would not fit
  if (n.history + n.debug > max_stored_frames)
    throw CapacityError(fmt::format("the run would store {} frames, more than the {} a run keeps in memory",
                                    n.history + n.debug, max_stored_frames));
  res.history = FrameBlock(m.n_state(), m.n_force);
  res.debug = FrameBlock(m.n_state(), m.n_force);
  res.history.reserve(static_cast<std::size_t>(n.history));
  res.debug.reserve(static_cast<std::size_t>(n.debug));
  res.state_names = column_names(m, "'", "");
  res.rate_names = column_names(m, "''", "'");
  res.force_names = m.force_names;
  for (const char* f : {"ZI({})", "ZI'({})"})
    for (int i = 1; i <= 6; ++i) res.input_names.push_back(fmt::format(fmt::runtime(f), i));

  Simulator sim(m, o.blowup_limit);
  res.initial_deflections = m.vehicle->initial_deflections(m, sim.state());
  Recorder rec(o, n, res);
  rec.on_frame(0, sim.frame());
  if (!sim.failure()) {
    sim.advance_to(m.n_steps, rec, o.cancel);
    res.interrupted = !sim.failure() && sim.step_count() < m.n_steps;
  }
  res.steps = sim.step_count();
  res.separations = sim.separations();
  res.failure = sim.failure();
  return res;
}

}  // namespace frate
