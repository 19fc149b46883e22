#pragma once
// The assembled model: masses, geometry, force elements, the carbody torsion mode,
// the index tables and the CompatProfile. Immutable once built; the run state lives
// in run.hpp's State. build_model() is the only place that reads Input for physics.
//
// State layout (Appendix B): y[2k] = velocity, y[2k+1] = displacement of DOF k
// (VAR(2k-1), VAR(2k) in FORTRAN's 1-based numbering). FRATX1 DOF order:
//   0 X1  1 X2  2 X3  3 Z1  4 Z2  5 Z3  6 PHI1  7 PHI2  8 PHI3  9 THETA  10 ALPHA  11 ETA1
//   then per lading i = 1..n_lading: ZL(i), XL(i), PHIL(i)  (12 + 3(i-1) + 0, 1, 2)
// FRATF1 (Table 5-1): the same 0..10, then 11 X4 12 X5 13 Z4 14 Z5 15 PHI4 16 PHI5
//   17 THETAV 18 ALPHAV 19 X6 20 X7 21 Z6 22 Z7 23 PHI6 24 PHI7 25 THETAT 26 ALPHAT,
//   27..30 ETA1..ETA4, then the ladings from 31 (1-2 in the B trailer, 3-4 in the A).
// Truck B is body 1 (y = +L/2), truck A body 2, the carbody body 3. Use DofIndex, never
// the numbers above.

#include <array>
#include <memory>
#include <span>
#include <string_view>
#include <string>
#include <vector>

#include "frate/compat.hpp"
#include "frate/curving_load.hpp"
#include "frate/input.hpp"
#include "frate/rail_input.hpp"
#include "frate/vehicle.hpp"

namespace frate {

/// DOF indices (0-based), Appendix B order. The first 11 are common to both programs.
/// FRATF1 (Table 5-1): then X4 X5 Z4 Z5 PHI4 PHI5 THETAV ALPHAV (B tandem 4, B trailer 5),
/// X6 X7 Z6 Z7 PHI6 PHI7 THETAT ALPHAT (A tandem 6, A trailer 7), ETA1..ETA4, ladings.
/// Trailer indices are -1 in FRATX1.
struct DofIndex {
  int x_b = 0, x_a = 1, x_c = 2;        // X1, X2, X3: lateral, in
  int z_b = 3, z_a = 4, z_c = 5;        // Z1, Z2, Z3: vertical, in
  int phi_b = 6, phi_a = 7, phi_c = 8;  // PHI1, PHI2, PHI3: roll, rad
  int theta = 9, alpha = 10;            // carbody pitch, yaw, rad
  int eta = 11;                         // ETA1 (FRATX1: torsion mode; FRATF1: 27), unit modal mass;
                                        // mode m (0-based) is eta + m
  int lading = 12;                      // first lading DOF; lading i (0-based): lading + 3i + {0 z, 1 x, 2 phi}
  // FRATF1 trailers, index 0 = B (tandem 4, body 5), 1 = A (tandem 6, body 7)
  int x_tandem[2] = {-1, -1}, x_body[2] = {-1, -1};
  int z_tandem[2] = {-1, -1}, z_body[2] = {-1, -1};
  int phi_tandem[2] = {-1, -1}, phi_body[2] = {-1, -1};
  int pitch_body[2] = {-1, -1}, yaw_body[2] = {-1, -1};  // THETAV/ALPHAV, THETAT/ALPHAT
};

/// The six springs of a truck, F(6b+1..6b+6) for truck b (0 = B, 1 = A), Section 4.1.
enum class TruckSpring : int {
  wheel_left = 0,          // F1: left wheel/rail vertical
  lateral = 1,             // F2: wheel/rail lateral (flange)
  wheel_right = 2,         // F3: right wheel/rail vertical
  vertical = 3,            // F4: centre plate / vertical suspension
  lateral_suspension = 4,  // F5: lateral suspension
  roll = 5,                // F6: roll moment at the centre plate
};

/// Force array index table: force[k] for k < n_springs is F(k+1) of Section 4.1 (FRATX1)
/// or Tables 4-2/5-4 (FRATF1); then per lading i (0-based) force[n_springs + 3i + {0, 1, 2}]
/// = FLz, FLx, FLphi, the forces on the lading (lb, lb, in.lb), positive as the manual prints
/// them; FRATF1 then appends the hitch roll moments MHB, MHA (in.lb, never printed).
struct Model {
  Program program{};                 // the kind that built it (vehicle_registry.hpp)
  CompatProfile compat;
  Input input;                        // the deck the model was built from (the listing echoes it)

  int n_modes = 1;                    // carbody modes (FRATX1: the torsion mode; FRATF1: NMODES)
  int n_lading = 0;                   // lading masses, 0..4 (a vehicle file: 0..max_lading_slots)
  int n_dof = 12;                     // FRATX1 12 + 3·n_lading; FRATF1 31 + 3·n_lading
  int n_springs = 12;                 // F(1..12); FRATF1 F(1..28)
  int n_force = 12;                   // n_springs + 3·n_lading
  DofIndex dof;

  std::vector<std::string> dof_names;    // (n_dof) "X1".."ETA1","ZL1","XL1","PHIL1",...
  std::vector<std::string> force_names;  // (n_force) "F1".."F12","FLZ1","FLX1","FLPHI1",...
  std::vector<double> mass;              // (n_dof) lb.s²/in or in.lb.s²; 1 for a mode
  std::vector<char> rotational;          // (n_dof) 1 for roll/pitch/yaw DOFs and modes

  double g = 386.0;                       // in/s², from the CompatProfile
  double deltat = 0.005;                  // s
  long n_steps = 0;                       // round(STOPTM/DELTAT)
  /// The train speed the rail input implies, ft/s at t = 0, and its ramp, ft/s²
  /// (rail::implied_speed: TSPEED on a track file, 2·39 ft·FQ for RECSIN, --speed-mph);
  /// 0 when unknown. Set by the factory; the criteria's distance windows read it.
  double speed_ft_per_s = 0.0;
  double accel_ft_per_s2 = 0.0;

  std::shared_ptr<const Vehicle> vehicle;   // the physics: derivatives, statics, channels
  std::shared_ptr<const RailInput> rail;    // what the track does (SINEIN, RECSIN, PULSE, HUNT, ...)
  /// The bodies' c.g. DOFs with their stations along the car (set by the factory), and the
  /// curve they are on: null on straight track (frate/curving_load.hpp, docs/curving.md).
  std::vector<BodyDof> body_dofs;
  std::shared_ptr<const CurvingInput> curving;

  int n_state() const { return 2 * n_dof; }
  static int vel(int dof_k) { return 2 * dof_k; }      // y index of DOF k's velocity
  static int disp(int dof_k) { return 2 * dof_k + 1; }  // y index of DOF k's displacement
  int lading_z(int i) const { return dof.lading + 3 * i; }
  int lading_x(int i) const { return dof.lading + 3 * i + 1; }
  int lading_phi(int i) const { return dof.lading + 3 * i + 2; }
  int lading_force(int i) const { return n_springs + 3 * i; }  // FLz; +1 FLx, +2 FLphi
  static int truck_spring(int b, TruckSpring s) { return 6 * b + static_cast<int>(s); }
};

/// The model factory: the vehicle the deck's program names (src/vehicles/), with the
/// rail input its EXCIT group describes. Throws ModelError when the deck cannot make a
/// model (a mass or inertia the model needs is zero; NMODES > 1 for FRATX1; OR(1) = 0
/// with a torsion mode; a FRATF1 lading without its trailer).
Model build_model(const Input& input, const CompatProfile& compat);

/// The same with another rail input (a track file, a test's own source).
Model build_model(const Input& input, const CompatProfile& compat, std::shared_ptr<const RailInput> rail);

/// The channels and group titles of a program's vehicle, without building a model.
std::span<const Channel> vehicle_channels(Program program);
std::span<const std::string_view> vehicle_group_titles(Program program);
/// Those of one input's vehicle (a vehicle file's lading groups): its model's.
std::span<const Channel> vehicle_channels(const Input& input);
std::span<const std::string_view> vehicle_group_titles(const Input& input);

}  // namespace frate
