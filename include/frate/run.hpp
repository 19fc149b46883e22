#pragma once
// A run as a library call: static equilibrium, then fixed-step RK4 to STOPTM, storing
// the print schedule, the DEBUG window, the separations and the initial deflections.
// Nothing is allocated and nothing is written inside the integration loop.

#include <array>
#include <atomic>
#include <vector>

#include "frate/compat.hpp"
#include "frate/input.hpp"
#include "frate/model.hpp"
#include "frate/results.hpp"

namespace frate {

class StepObserver;

/// What a run stores: the print schedule and the DEBUG window, in steps and seconds.
/// run_options(Input) (frate/run_options.hpp) builds it from a deck: NPRINT steps between
/// stored frames, STARTM..STOPTM, DEBUG in STARDB..STOPDB.
struct RunOptions {
  int print_every_steps = 1;   // NPRINT: store a history frame every N steps
  double store_from_s = 0.0;   // STARTM, s
  double store_to_s = 0.0;     // STOPTM, s
  bool debug_frames = false;   // DEBUG: store every step in STARDB..STOPDB
  double debug_from_s = 0.0;   // STARDB, s
  double debug_to_s = 0.0;     // STOPDB, s
  double blowup_limit = 1e6;   // |state| beyond this (in, in/s, rad) stops the run
  /// When set and true, the run stops after the step in progress and returns what it
  /// has with Results::interrupted set (a signal handler sets it; nothing else is needed).
  const std::atomic<bool>* cancel = nullptr;
  /// When set, also sees every accepted frame, step 0 included, as the run goes (safety
  /// criteria, streamed outputs): frate/simulator.hpp.
  StepObserver* observer = nullptr;
};

/// The layout of a vehicle's Memory, as the vehicle declares it (Vehicle::memory_layout()).
struct MemoryLayout {
  int size = 0;        // slots
  /// Slots [stage_from, stage_to) advance at every evaluation (the stages of one step each
  /// see the previous evaluation's, as the 1981 modal lag does); the others are committed
  /// at accepted steps only (the snubbers' slip memory).
  int stage_from = 0, stage_to = 0;
};

/// What a vehicle keeps between evaluations: a block of numbers the vehicle declares and
/// sizes (FRATX1: the snubbers' slip memory of each truck, then the 1981 modal lag;
/// FRATF1: the slip memory). It is an argument of the derivative and comes back in
/// Workspace::next; nothing is hidden anywhere else. Sized once, before a run: copying
/// one into another of the same size allocates nothing.
struct Memory {
  std::vector<double> slot;
  Memory() = default;
  explicit Memory(const MemoryLayout& l) : slot(static_cast<std::size_t>(l.size), 0.0) {}
  /// Takes the slots that advance at every evaluation from `next` (no allocation).
  void advance_stage(const Memory& next, const MemoryLayout& l) {
    const double* from = next.slot.data();
    for (int i = l.stage_from; i < l.stage_to; ++i) slot.data()[i] = from[i];
  }
  /// Whether the slots committed at accepted steps (all but the stage slots) equal `o`'s.
  bool same_committed(const Memory& o, const MemoryLayout& l) const {
    for (int i = 0; i < l.size; ++i) {
      if ((i < l.stage_from || i >= l.stage_to) && slot.data()[i] != o.slot.data()[i]) return false;
    }
    return true;
  }
};

/// The run state: time, the state vector (model.hpp layout) and the vehicle's memory.
struct State {
  double t = 0.0;
  std::vector<double> y;  // (n_state)
  Memory memory;          // committed at accepted steps (the stage slots: at every evaluation)
};

/// Scratch and outputs of one derivative evaluation: what it computed (forces, rail
/// inputs) and the memory to commit if its state is accepted. Holds no memory of its own:
/// the same arguments give the same results whatever the workspace saw before.
struct Workspace {
  explicit Workspace(const Model& m);
  std::vector<double> force;          // (n_force) model.hpp force table
  RailSample rail;                    // ZI(1..6), their rates, the creep forces on trucks B, A
  Memory next;                        // the vehicle's memory after this evaluation
  bool statics = false;               // statics: no rail input, no modal lag, sliders unloaded
  bool statics_rail = false;          // with statics: the rail input at t all the same (static_equilibrium_at)
  // rail input cache: a pure function of t, and RK4 evaluates each t twice
  double cached_t = -1e300;
};

/// dy/dt at (t, y) with the memory `mem`: Model::vehicle's derivative. Pure; fills
/// ws.force, ws.rail, ws.next.
void derivatives(const Model& m, const Memory& mem, double t, const double* y, double* dydt, Workspace& ws);

/// dy/dt from a given force array (the model.hpp table) instead of the kinematics:
/// the equations of motion alone.
void derivatives_from_forces(const Model& m, const double* y, const double* force,
                             const double* creep, double* dydt);

/// The rail sample at t into ws.rail (cached per t; zero in statics mode). Inline: every
/// derivative evaluation calls it.
inline void rail_inputs(const Model& m, double t, Workspace& ws) {
  if (ws.statics && !ws.statics_rail) {
    ws.rail = RailSample{};
    ws.cached_t = -1e300;
  } else if (t != ws.cached_t) {
    m.rail->evaluate(t, ws.rail);
    ws.cached_t = t;
  }
}

/// The static state: the vehicle's closed form when compat.closed_form_statics, else
/// Newton on the accelerations with velocities zero and no rail input. Sets the memory
/// the vehicle keeps so its sliders are unloaded, with no lag (Vehicle::lag_free).
/// Throws NumericalError naming the worst DOF when Newton does not converge.
State static_equilibrium(const Model& m);

/// The same on the track as it is at time t: the curving loads at t and, `with_rail`, the
/// rail input at t (a car standing on a spiral's twist: docs/curving.md), by a damped Newton
/// (backtracking on the residual, for the kinks a curving load drives the elements through).
/// The memory is the sliders' unloaded one. Throws NumericalError as static_equilibrium().
State static_equilibrium_at(const Model& m, double t, bool with_rail = true);

/// The frame of a static state: velocities zero, no rail input, sliders unloaded
/// (what the static wheel loads and the linearisation start from).
struct StaticFrame {
  std::vector<double> y, ydot, force;
  RailSample rail;
  FrameView view() const { return {0.0, y, ydot, force, rail.zi, rail.zid}; }
};
/// With `with_rail`, the frame at s.t on the track as it is then (static_equilibrium_at).
StaticFrame static_frame(const Model& m, const State& s, bool with_rail = false);

/// Largest |generalized force residual| at a state with velocities zero and no
/// excitation, lb or in.lb (mode rows scaled by the car weight's lever of 1 in).
double static_residual(const Model& m, const State& s);

/// Mechanical energy of a state, in.lb: kinetic (including ½η̇²), elastic (springs at
/// the committed slip memory, and ½ω²η²) and gravity (Σ m·g·z). Conserved by the
/// documented model of either program when every damper is zero and the snubbers do not
/// slip (the FRATF1 trig kinematics of compat 1981 are not conservative).
struct Energy {
  double kinetic = 0.0;
  double elastic = 0.0;
  double gravity = 0.0;
  double total() const { return kinetic + elastic + gravity; }
};
Energy energy(const Model& m, const State& s, double t = 0.0);

/// The initial deflections as Figure 4.6 prints them: Z(1), Z(2), Z(3), THETA, ZLAD(i).
std::vector<InitialDeflection> initial_deflections(const Model& m, const State& s);

/// Builds the model, solves the statics and integrates to STOPTM: a loop over a
/// Simulator (frate/simulator.hpp) with an observer that stores the schedule.
/// A blow-up (NaN, or |state| > blowup_limit) ends the run with Results.failure set;
/// the history so far is kept. Throws ModelError for a deck that makes no model, and
/// CapacityError when the options would store more frames than a run keeps in memory.
Results run(const Input& input, const CompatProfile& compat, const RunOptions& options);

/// The same with an already built model.
Results run(const Model& model, const RunOptions& options);

/// The schedule's window test: t in [from, to] to within 1e-9 s (step·DELTAT round-off).
inline bool in_window(double t, double from, double to) { return t >= from - 1e-9 && t <= to + 1e-9; }

/// Frames a run may keep in memory (history + DEBUG).
inline constexpr long max_stored_frames = 2'000'000;

/// How many history and DEBUG frames `options` store for `model`.
struct StoredFrames {
  long history = 0, debug = 0;
};
StoredFrames stored_frames(long n_steps, double deltat, const RunOptions& options);

}  // namespace frate
