// The run loop: statics, then fixed-step RK4 to STOPTM. Storage for every frame is
// allocated before the loop; the loop itself allocates nothing and writes nothing.

#include <array>
#include <cmath>
#include <iterator>
#include <vector>

#include <fmt/format.h>

#include "engine/rk4.hpp"
#include "frate/errors.hpp"
#include "frate/run.hpp"
#include "model/model_core.hpp"

namespace frate {

namespace {

constexpr double time_eps = 1e-9;
constexpr int max_separations = 100;

bool in_window(double t, double from, double to) { return t >= from - time_eps && t <= to + time_eps; }

Frame sized_frame(const Model& m) {
  Frame f;
  f.y.assign(m.n_state(), 0.0);
  f.ydot.assign(m.n_state(), 0.0);
  f.force.assign(m.n_force, 0.0);
  f.zi.assign(6, 0.0);
  f.zid.assign(6, 0.0);
  return f;
}

void fill(Frame& f, double t, const std::vector<double>& y, const std::vector<double>& ydot,
          const Workspace& ws) {
  f.t = t;
  std::copy(y.begin(), y.end(), f.y.begin());
  std::copy(ydot.begin(), ydot.end(), f.ydot.begin());
  std::copy(ws.force.begin(), ws.force.end(), f.force.begin());
  std::copy(ws.zi.begin(), ws.zi.end(), f.zi.begin());
  std::copy(ws.zid.begin(), ws.zid.end(), f.zid.begin());
}

/// Index of the first non-finite or unbounded entry of y or ydot, or -1.
int blown_entry(const std::vector<double>& y, const std::vector<double>& ydot, double limit) {
  // one branch-free pass (NaN fails every comparison), then locate only when needed; the
  // flag is a double, not a bool, so that the compiler vectorizes the pass
  const double* a = y.data();
  const double* b = ydot.data();
  const std::size_t n = y.size();
  double bad = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    bad = std::abs(a[i]) <= limit ? bad : 1.0;
    bad = std::abs(b[i]) <= 1e300 ? bad : 1.0;
  }
  if (bad == 0.0) return -1;
  for (std::size_t i = 0; i < y.size(); ++i)
    if (!(std::abs(y[i]) <= limit) || !(std::abs(ydot[i]) <= 1e300)) return static_cast<int>(i);
  return -1;
}

// springs that are reset to zero instead of pulling (Section 4.1): 1, 3, 4, 7, 9, 10,
// and in FRATF1 the tandem tyres 15, 17, 23, 25 (Table 5-4)
constexpr int separating_springs[] = {0, 2, 3, 6, 8, 9, 14, 16, 22, 24};

}  // namespace

RunOptions default_run_options(const Input& in) {
  RunOptions o;
  o.print_every_steps = in.contrl.iprint > 0 ? in.contrl.iprint : 1;
  o.store_from_s = in.contrl.startm;
  o.store_to_s = in.contrl.stoptm;
  o.debug_frames = in.contrl.debug;
  o.debug_from_s = in.contrl.stardb;
  o.debug_to_s = in.contrl.stopdb;
  return o;
}

Results run(const Input& input, const CompatProfile& compat, const RunOptions& options) {
  const Model m = build_model(input, compat);
  return run(m, options);
}

Results run(const Model& m, const RunOptions& o) {
  Results res;
  State s = static_equilibrium(m);
  res.initial_deflections = initial_deflections(m, s);

  const int n = m.n_state();
  const double h = m.deltat;
  const long n_steps = m.n_steps;
  const int every = o.print_every_steps > 0 ? o.print_every_steps : 1;

  // preallocate every frame the schedule will store
  long n_hist = 0, n_dbg = 0;
  for (long i = 0; i <= n_steps; ++i) {
    const double t = static_cast<double>(i) * h;
    if (i % every == 0 && in_window(t, o.store_from_s, o.store_to_s)) ++n_hist;
    if (o.debug_frames && in_window(t, o.debug_from_s, o.debug_to_s)) ++n_dbg;
  }
  // the stored frames live in memory: refuse a schedule that would not fit
  constexpr long max_frames = 2'000'000;  // about 2.5 GB for FRATX1
  if (n_hist + n_dbg > max_frames)
    throw InputError({m.input.source, 0, 0, "CONTRL", n_hist > n_dbg ? "IPRINT" : "STOPDB"},
                     fmt::format("the run would store {} frames, more than the {} frate keeps in memory; "
                                 "raise IPRINT or STARTM, or shorten the DEBUG window",
                                 n_hist + n_dbg, max_frames));
  res.history.assign(n_hist, sized_frame(m));
  res.debug.assign(n_dbg, sized_frame(m));
  res.separations.reserve(max_separations);
  long i_hist = 0, i_dbg = 0;

  Workspace ws(m);
  Rk4 rk4(n);
  std::vector<double>& y = s.y;
  std::vector<double> k1(n, 0.0);
  // the separating springs of this model, and their forces at the last accepted state
  int n_sep = 0;
  while (n_sep < std::ssize(separating_springs) && separating_springs[n_sep] < m.n_springs) ++n_sep;
  std::array<double, std::size(separating_springs)> prev_force{};
  const int eta = m.dof.eta;
  ws.eta_lag[0] = y[2 * eta + 1];  // the lag starts from the static modal state
  ws.etad_lag[0] = y[2 * eta];

  // the evaluation at t = 0 (k1 of the first step)
  derivatives(m, s.slip, 0.0, y.data(), k1.data(), ws);
  if (m.compat.first_step_uses_initial_forces) {
    // the 1981 force array as initialised: no roll, lateral suspension or lading X/φ forces
    ws.force[4] = ws.force[5] = ws.force[10] = ws.force[11] = 0.0;
    for (int i = 0; i < m.n_lading; ++i) {
      ws.force[m.lading_force(i) + 1] = 0.0;
      ws.force[m.lading_force(i) + 2] = 0.0;
    }
    derivatives_from_forces(m, y.data(), ws.force.data(), ws.hunt.data(), k1.data());
  }
  auto store = [&](long step, double t) {
    // cheapest test first: a run that stores nothing skips the division and the windows
    if (i_hist < n_hist && step % every == 0 && in_window(t, o.store_from_s, o.store_to_s))
      fill(res.history[i_hist++], t, y, k1, ws);
    if (i_dbg < n_dbg && in_window(t, o.debug_from_s, o.debug_to_s))
      fill(res.debug[i_dbg++], t, y, k1, ws);
  };
  auto check = [&](double t) {
    const int bad = blown_entry(y, k1, o.blowup_limit);
    if (bad < 0) return false;
    const int dof = bad / 2;
    Failure f;
    f.t = t;
    f.dof = m.dof_names[dof];
    f.message = fmt::format("the run blew up at t = {:.4f} s: {} {} is {}", t, m.dof_names[dof],
                            bad % 2 == 0 ? "velocity" : "displacement", y[bad]);
    res.failure = f;
    return true;
  };
  store(0, 0.0);
  for (int j = 0; j < n_sep; ++j) prev_force[j] = ws.force[separating_springs[j]];

  auto sys = [&](double t, const double* yy, double* dd) { derivatives(m, s.slip, t, yy, dd, ws); };
  if (!check(0.0)) {
    for (long step = 1; step <= n_steps; ++step) {
      const double t0 = static_cast<double>(step - 1) * h;
      const double t = static_cast<double>(step) * h;
      rk4.step_from(sys, t0, y.data(), h, k1.data());
      s.t = t;
      res.steps = step;
      // the evaluation at the accepted state: printed forces, and k1 of the next step. It is
      // taken at t0 + h, the time of the stepper's last stage, which can differ from
      // step·h in the last bit: so the rail inputs of that stage are reused, not recomputed.
      derivatives(m, s.slip, t0 + h, y.data(), k1.data(), ws);
      s.slip = ws.slip_next;  // commit the slip memory
      for (int j = 0; j < n_sep; ++j) {
        const int k = separating_springs[j];
        const double f = ws.force[k];
        if (prev_force[j] > 0.0 && f == 0.0 && static_cast<int>(res.separations.size()) < max_separations)
          res.separations.push_back({k + 1, t});
        prev_force[j] = f;
      }
      if (check(t)) break;
      store(step, t);
      if (o.cancel && o.cancel->load(std::memory_order_relaxed)) {
        res.interrupted = true;
        break;
      }
    }
  }
  res.history.resize(i_hist);
  res.debug.resize(i_dbg);
  return res;
}

}  // namespace frate
