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

/// What a run stores. The caller (CLI, output code) fills it.
struct RunOptions {
  int print_every_steps = 1;   // NPRINT: store a history Frame every N steps
  double store_from_s = 0.0;   // STARTM, s
  double store_to_s = 0.0;     // STOPTM, s
  bool debug_frames = false;   // DEBUG: store every step in STARDB..STOPDB
  double debug_from_s = 0.0;   // STARDB, s
  double debug_to_s = 0.0;     // STOPDB, s
  double blowup_limit = 1e6;   // |state| beyond this (in, in/s, rad) stops the run
  /// When set and true, the run stops after the step in progress and returns what it
  /// has with Results::interrupted set (a signal handler sets it; nothing else is needed).
  const std::atomic<bool>* cancel = nullptr;
};

/// NPRINT = IPRINT steps, STARTM..STOPTM, and DEBUG from STARDB..STOPDB.
RunOptions default_run_options(const Input& input);

/// Slip memory of one truck's friction snubbers, committed at accepted steps.
struct SlipMemory {
  double disr4 = 0.0;  // vertical snubber zero-force deflection, in
  double disr6 = 0.0;  // roll snubber zero-force deflection beyond contact, rad
  int side6 = 0;       // side of side-bearing contact the roll memory belongs to
};

/// The run state: time, the state vector (model.hpp layout) and the slip memory.
struct State {
  double t = 0.0;
  std::vector<double> y;              // (n_state)
  std::array<SlipMemory, 2> slip{};   // truck B, truck A
};

/// Scratch of one derivative evaluation. Holds what the last evaluation computed
/// (forces, rail inputs, the slip memory to commit) and, when the CompatProfile asks
/// for it, the lagged modal state of the previous evaluation (FRATX1.md §14).
struct Workspace {
  explicit Workspace(const Model& m);
  std::vector<double> force;          // (n_force) model.hpp force table
  std::array<double, 6> zi{};         // ZI(1..6), in
  std::array<double, 6> zid{};        // d/dt ZI(1..6), in/s
  std::array<double, 2> hunt{};       // creep forces on trucks B, A, lb
  std::array<SlipMemory, 2> slip_next{};
  std::array<double, 4> eta_lag{};    // modal state seen by the kinematics (lag switch)
  std::array<double, 4> etad_lag{};
  bool statics = false;               // statics: no excitation, no modal lag, sliders unloaded
  // rail input cache: inputs depend on t only, and RK4 evaluates each t twice
  double cached_t = -1e300;
};

/// dy/dt at (t, y), with the committed slip memory. Fills ws.force, ws.zi, ws.slip_next.
void derivatives(const Model& m, const std::array<SlipMemory, 2>& slip, double t,
                 const double* y, double* dydt, Workspace& ws);

/// dy/dt from a given force array (the model.hpp table) instead of the kinematics:
/// the equations of motion alone.
void derivatives_from_forces(const Model& m, const double* y, const double* force,
                             const double* hunt, double* dydt);

/// The static state: the 1981 closed form when compat.closed_form_statics, else
/// Newton on the accelerations with velocities zero and no excitation.
/// Sets the slip memory so the snubbers are unloaded. Throws NumericalError when
/// Newton does not converge.
State static_equilibrium(const Model& m);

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

/// Builds the model, solves the statics and integrates to STOPTM.
/// A blow-up (NaN, or |state| > blowup_limit) ends the run with Results.failure set;
/// the history so far is kept. Throws ModelError / InputError for a bad deck.
Results run(const Input& input, const CompatProfile& compat, const RunOptions& options);

/// The same with an already built model.
Results run(const Model& model, const RunOptions& options);

}  // namespace frate
