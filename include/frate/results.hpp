#pragma once
// What a run leaves in memory: the stored time history (print schedule of
// Table 3-2), the initial deflections, the separations and the DEBUG blocks.
// Observers (listing, CSV, JSON, plots) read only this and the Model.

#include <optional>
#include <string>
#include <vector>

namespace frate {

/// One stored instant. Arrays use the model's index tables (model.hpp).
struct Frame {
  double t = 0.0;               // s
  std::vector<double> y;        // state, Appendix B order: (vel, disp) per DOF
  std::vector<double> ydot;     // derivative of y at this instant
  std::vector<double> force;    // F(1..n_springs), then the lading forces (3 per lading)
  std::vector<double> zi;       // ZI(1..6) rail inputs, in
  std::vector<double> zid;      // d/dt ZI(1..6), in/s
};

/// A spring that first went to zero force (Section 3.3.6).
struct Separation {
  int spring = 0;     // spring number, 1-based as in Section 4.1
  double t = 0.0;     // s
};

/// A named initial deflection, printed as in Figure 4.6 / 5.6 ("Z(1)", "THETA").
struct InitialDeflection {
  std::string name;
  double value = 0.0;
};

/// Why a run stopped early.
struct Failure {
  double t = 0.0;
  std::string dof;       // DOF name, e.g. "Z3" or "ETA1"
  std::string message;
};

struct Results {
  std::vector<InitialDeflection> initial_deflections;
  std::vector<Separation> separations;      // first 100
  std::vector<Frame> debug;                 // every step in STARDB..STOPDB when DEBUG
  std::vector<Frame> history;               // print schedule in STARTM..STOPTM
  std::optional<Failure> failure;           // set when the run blew up
  bool interrupted = false;                 // RunOptions::cancel stopped the run early
  long steps = 0;                           // integration steps taken
};

}  // namespace frate
