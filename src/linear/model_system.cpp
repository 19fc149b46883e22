// The one adapter between the generic numerics (linear.hpp, dense_integrator.hpp) and the
// core: the model's pure derivative, fed its rail input by a RailInput that returns the
// sample the linearisation sets, and with the modal lag of the 1981 profile taken as the
// current modal state (a pure function of y). docs/linear.md.

#include "frate/linear_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "frate/channels.hpp"
#include "frate/errors.hpp"
#include "frate/output.hpp"
#include "frate/model.hpp"
#include "frate/run.hpp"

namespace frate {

namespace {

/// A rail input that returns whatever sample its owner last set: the linearisation's ZI.
class SetSample final : public RailInput {
 public:
  RailSample sample;
  void evaluate(double, RailSample& out) const override { out = sample; }
  std::string describe() const override { return "linearisation input"; }
};

/// The memory that makes the derivative a function of (t, y) alone: the committed memory,
/// its lagging slots (the 1981 modal lag) set from y itself (Vehicle::lag_free). `scratch`
/// is sized already: nothing is allocated.
const Memory& lag_free(const Model& m, const Memory& committed, const double* y, Memory& scratch) {
  scratch.slot = committed.slot;
  m.vehicle->lag_free(m, y, scratch);
  return scratch;
}

/// The model on the branches asked for, rebuilt from its deck through the public API.
/// Slipping: KLSB = KLSA = 0, so KS4 = 2·KLSB and KS6 = KLSB·(R(12)/2)² vanish (the slider
/// force is saturated, so a small motion changes it by nothing); the local dampers CS
/// (CLSB, CLSA) remain. Side-bearing contact: GAPB = GAPA = 0, so that d6 = 0 is on the
/// contact branch F = K(6)·d + C(6)·ḋ + snubbers (elements::TruckRoll).
Model branch_model(const Model& m, const LinearizeOptions& opt) {
  if (!opt.slipping && !opt.side_bearing_contact) return m;
  Input in = m.input;
  if (opt.slipping) in.vehic.klsb = in.vehic.klsa = 0.0;
  if (opt.side_bearing_contact) in.vehic.gapb = in.vehic.gapa = 0.0;
  Model b = build_model(in, m.compat, m.rail);
  b.curving = m.curving;  // the same curve (m.rail already holds its cross-level)
  b.deltat = m.deltat;
  b.n_steps = m.n_steps;
  return b;
}

/// The branches at the equilibrium: the separating springs, then the vehicle's own.
std::vector<BranchState> equilibrium_branches(const Model& m, const State& eq, const Eigen::VectorXd& f0,
                                              bool slipping) {
  std::vector<BranchState> out;
  for (int k : m.vehicle->separating_springs()) {
    out.push_back({m.force_names[k] + " (separating)",
                   f0[k] > 0.0 ? fmt::format("in contact, {:.0f} lb", f0[k]) : "separated: no stiffness"});
  }
  const std::span<const double> force0(f0.data(), static_cast<std::size_t>(f0.size()));
  for (BranchState& b : m.vehicle->equilibrium_branches(m, eq, force0, slipping)) out.push_back(std::move(b));
  return out;
}

/// Evaluations of the force table at (t, y) for the event functions, cached so that all
/// events of one accepted step share one derivative evaluation.
struct EventCache {
  const Model* m = nullptr;
  const Memory* memory = nullptr;  // the committed memory
  Workspace ws;
  Memory scratch;
  std::vector<double> y, dydt;
  double t = -1e300;
  bool valid = false;
  explicit EventCache(const Model& model)
      : ws(model), scratch(model.vehicle->memory_layout()), y(model.n_state()), dydt(model.n_state()) {}
  const Workspace& at(double tt, const double* yy) {
    const std::size_t n = y.size();
    if (!valid || tt != t || std::memcmp(yy, y.data(), n * sizeof(double)) != 0) {
      std::copy(yy, yy + n, y.begin());
      t = tt;
      derivatives(*m, lag_free(*m, *memory, y.data(), scratch), t, y.data(), dydt.data(), ws);
      valid = true;
    }
    return ws;
  }
};

}  // namespace

LinearModel linearize(const Model& m0, const LinearizeOptions& opt) {
  LinearModel lm;
  lm.slipping = opt.slipping;
  lm.equilibrium = static_equilibrium(m0);
  lm.side_bearing_contact = opt.side_bearing_contact;
  Model m = branch_model(m0, opt);
  auto input = std::make_shared<SetSample>();
  m.rail = input;
  const int n = m.n_state(), nf = m.n_force;
  lm.layout = linear::DofLayout::interleaved(m.dof_names, m.mass);
  lm.force_names = m.force_names;

  // x = [y (n), ZI(1..6), dZI/dt(1..6)] -> [dy/dt (n), F (n_force)]
  Workspace ws(m);
  ws.statics = false;  // excitation comes from the sample below, the sliders keep their memory
  const Memory committed = lm.equilibrium.memory;
  Memory scratch = committed;
  auto eval = [&](const double* x, double* out) {
    std::copy(x + n, x + n + 6, input->sample.zi.begin());
    std::copy(x + n + 6, x + n + 12, input->sample.zid.begin());
    ws.cached_t = -1e300;  // a new sample: evaluate the rail input again
    derivatives(m, lag_free(m, committed, x, scratch), 0.0, x, out, ws);
    std::copy(ws.force.begin(), ws.force.end(), out + n);
  };
  std::vector<double> x0(n + 12, 0.0), scale(n + 12, 1.0);
  for (int k = 0; k < m.n_dof; ++k) {
    x0[2 * k + 1] = lm.equilibrium.y[2 * k + 1];  // velocities zero
    const double s = m.rotational[k] && k != m.dof.eta && m.dof_names[k].rfind("ETA", 0) != 0 ? 0.01 : 1.0;
    scale[2 * k] = scale[2 * k + 1] = s;  // 1 in, 0.01 rad (modal amplitudes: 1)
  }
  linear::JacobianOptions jo;
  jo.rel_step = opt.rel_step;
  const Eigen::MatrixXd jac = linear::jacobian(eval, x0, n + nf, scale, jo);
  lm.a = jac.block(0, 0, n, n);
  lm.b_zi = jac.block(0, n, n, 6);
  lm.b_zid = jac.block(0, n + 6, n, 6);
  lm.c_force = jac.block(n, 0, nf, n);
  lm.d_zi = jac.block(n, n, nf, 6);
  lm.d_zid = jac.block(n, n + 6, nf, 6);
  std::vector<double> out(n + nf);
  eval(x0.data(), out.data());
  lm.force0 = Eigen::Map<const Eigen::VectorXd>(out.data() + n, nf);
  lm.branches = equilibrium_branches(m, lm.equilibrium, lm.force0, opt.slipping);
  if (m.compat.modal_lag_in_kinematics)
    lm.branches.push_back({"modal lag (compat 1981)", "left out: the derivative is linearised as a pure function"});
  return lm;
}

std::vector<linear::Mode> model_modes(const LinearModel& lm, const linear::ModalOptions& opt) {
  return linear::modal_analysis(lm.a, lm.layout, opt);
}

linear::FrequencyResponse model_frequency_response(const LinearModel& lm, int input,
                                                   const std::vector<double>& frequency_hz) {
  if (input < 1 || input > 6) throw Error(fmt::format("rail input ZI({}) does not exist: 1..6", input));
  const int j = input - 1;
  return linear::frequency_response(lm.a, lm.b_zi.col(j), lm.b_zid.col(j), lm.c_force, lm.d_zi.col(j),
                                    lm.d_zid.col(j), frequency_hz);
}

ReferenceRun reference_run(const Model& m, const RunOptions& o, const linear::DenseOptions& dense) {
  ReferenceRun rr;
  Results& res = rr.results;
  State s = static_equilibrium(m);
  res.initial_deflections = initial_deflections(m, s);
  const int n = m.n_state();
  const double h = m.deltat;
  const int every = o.print_every_steps > 0 ? o.print_every_steps : 1;
  std::vector<double> times;
  for (long i = 0; i <= m.n_steps; ++i) {
    const double t = static_cast<double>(i) * h;
    if (i % every == 0 && in_window(t, o.store_from_s, o.store_to_s)) times.push_back(t);
  }
  res.history = FrameBlock(n, m.n_force);
  res.history.reserve(times.size());

  Workspace ws(m);
  const MemoryLayout layout = m.vehicle->memory_layout();
  Memory scratch(layout);
  auto pure = [&](double t, const double* y, double* dydt) {
    derivatives(m, lag_free(m, s.memory, y, scratch), t, y, dydt, ws);
  };
  std::vector<double> ydot(static_cast<std::size_t>(n));
  auto observer = [&](double t, const double* y) {
    if (res.history.size() >= times.size()) return;
    pure(t, y, ydot.data());
    res.history.push({t, {y, static_cast<std::size_t>(n)}, ydot, ws.force, ws.rail.zi, ws.rail.zid});
  };
  std::vector<double> rates(n);
  EventCache cache(m);
  cache.m = &m;
  cache.memory = &s.memory;
  auto hook = [&](double t, const double* y) {
    pure(t, y, rates.data());
    const bool changed = !ws.next.same_committed(s.memory, layout);
    s.memory.slot = ws.next.slot;  // commit at the accepted step, as the fixed-step run does
    if (changed) cache.valid = false;
    return changed;
  };

  // the events: separations (and re-contacts), flange contact, side-bearing contact, centre plate lift
  std::vector<linear::EventFunction> ev;
  struct Meaning {
    std::string falling, rising;
    int spring;
  };
  std::vector<Meaning> meaning;
  using Dir = linear::EventFunction::Direction;
  for (int k : m.vehicle->separating_springs()) {
    ev.push_back({m.force_names[k], [&cache, k](double t, const double* y) { return cache.at(t, y).force[k]; },
                  Dir::either});
    meaning.push_back({m.force_names[k] + " separation", m.force_names[k] + " contact", k + 1});
  }
  for (const VehicleEvent& e : m.vehicle->events(m)) {
    if (e.reads_evaluation) {
      ev.push_back({e.name, [&cache, g = e.g](double t, const double* y) { return g(y, cache.at(t, y)); },
                    Dir::either});
    } else {
      ev.push_back({e.name, [&cache, g = e.g](double, const double* y) { return g(y, cache.ws); }, Dir::either});
    }
    meaning.push_back({e.falling, e.rising, 0});
  }

  std::vector<double> y = s.y;
  // a spring already separated at the start is a separation at t = 0 (the fixed-step run
  // lists it at its first step, Section 3.3.6)
  {
    const Workspace& w0 = cache.at(0.0, y.data());
    for (int k : m.vehicle->separating_springs())
      if (w0.force[static_cast<std::size_t>(k)] == 0.0) {
        rr.events.push_back({m.force_names[static_cast<std::size_t>(k)] + " separation", k + 1, 0.0});
        res.separations.push_back({k + 1, 0.0});
      }
  }
  const double t_end = static_cast<double>(m.n_steps) * h;
  rr.report = linear::integrate_dense(pure, 0.0, t_end, y, times, observer, ev, hook, dense);
  for (const linear::EventHit& e : rr.report.events) {
    const Meaning& mm = meaning[e.event];
    rr.events.push_back({e.falling ? mm.falling : mm.rising, e.falling ? mm.spring : 0, e.t});
    if (e.falling && mm.spring > 0 && res.separations.size() < 100) res.separations.push_back({mm.spring, e.t});
  }
  res.steps = rr.report.steps;
  res.interrupted = rr.report.interrupted;  // the frames up to then are kept
  return rr;
}

Convergence converge(const Model& m, const RunOptions& o, double tolerance, const linear::DenseOptions& dense) {
  Convergence cv;
  cv.tolerance = tolerance;
  cv.reference = reference_run(m, o, dense);
  if (cv.reference.results.interrupted) {
    cv.interrupted = true;  // no RK4 run to compare: the reference's frames are what ran
    return cv;
  }
  if (m.compat.modal_lag_in_kinematics)
    cv.note = "compat 1981: the RK4 runs carry the 1981 one-evaluation modal lag and the reference does not, "
              "so the errors include the lag; run the documented model to measure the step error alone";
  const std::vector<const Channel*> channels = selected_channels(m.input);
  const TimeHistory ref = tabulate(m, cv.reference.results, channels);
  std::array<TimeHistory, 3> th;
  for (int i = 0; i < 3; ++i) {
    const int f = 1 << i;
    Model mi = m;
    mi.deltat = m.deltat / f;
    mi.n_steps = m.n_steps * f;
    RunOptions oi = o;
    oi.print_every_steps = (o.print_every_steps > 0 ? o.print_every_steps : 1) * f;
    oi.debug_frames = false;
    const Results r = run(mi, oi);
    if (r.interrupted) {
      cv.interrupted = true;  // the runs at the coarser steps are kept; no comparison
      cv.channels.clear();
      return cv;
    }
    if (r.failure) throw NumericalError(r.failure->t, r.failure->dof,
                                        fmt::format("DELTAT = {} s: {}", mi.deltat, r.failure->message));
    cv.deltat[i] = mi.deltat;
    cv.steps[i] = r.steps;
    th[i] = tabulate(mi, r, channels);
    if (th[i].t.size() != ref.t.size())
      throw Error(fmt::format("DELTAT = {} s stored {} frames, the reference {}", mi.deltat, th[i].t.size(), ref.t.size()));
  }
  double worst = -1.0;
  bool ok[3] = {true, true, true};
  for (std::size_t c = 0; c < channels.size(); ++c) {
    ChannelConvergence cc;
    cc.key = std::string(channels[c]->key);
    cc.unit = std::string(channels[c]->unit);
    for (double v : ref.series[c].values) cc.scale = std::max(cc.scale, std::abs(v));
    const double allowed = tolerance * (cc.scale > 0.0 ? cc.scale : 1.0);
    for (int i = 0; i < 3; ++i) {
      double e = 0.0;
      for (std::size_t j = 0; j < ref.t.size(); ++j)
        e = std::max(e, std::abs(th[i].series[c].values[j] - ref.series[c].values[j]));
      cc.max_error[i] = e;
      if (!(e <= allowed)) ok[i] = false;
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    cc.order = cc.max_error[1] > 0.0 && cc.max_error[0] > 0.0 ? std::log2(cc.max_error[0] / cc.max_error[1]) : nan;
    cc.order_fine = cc.max_error[2] > 0.0 && cc.max_error[1] > 0.0 ? std::log2(cc.max_error[1] / cc.max_error[2]) : nan;
    const double rel = cc.max_error[0] / (cc.scale > 0.0 ? cc.scale : 1.0);
    if (rel > worst) {
      worst = rel;
      cv.worst_channel = cc.key;
    }
    cv.channels.push_back(std::move(cc));
  }
  for (int i = 0; i < 3; ++i)
    if (ok[i]) {
      cv.largest_ok_deltat = cv.deltat[i];
      break;
    }
  return cv;
}

}  // namespace frate
