#pragma once
// Linear analysis of a generic first-order system ẏ = f(t, y) (issue 14): the Jacobian
// by central differences with Richardson extrapolation, the eigen analysis of A = ∂f/∂y
// (natural frequency, damping ratio, mode shape, dominant DOFs, a name), and the
// frequency response of ẏ = A·y + B·u + Bd·u̇ (u a scalar input and u̇ its rate).
// Nothing here knows the railcar: the model glue is linear_model.hpp. See docs/linear.md.

#include <complex>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace frate::linear {

/// A vector function out = F(x): (n_in) -> (n_out). Must be pure (same x, same out).
using VectorFunction = std::function<void(const double* x, double* out)>;

/// Central-difference Jacobian settings. Column j uses the step
///   h_j = rel_step · max(|x_j|, scale_j)
/// and, with richardson, J = (4·D(h/2) − D(h))/3, D(h) = (F(x+h e_j) − F(x−h e_j))/(2h),
/// which cancels the h² term of the central difference (error O(h⁴)). For a function that
/// is linear within ±h of x (a piecewise-linear element on one branch) both are exact up
/// to rounding; a kink at x itself (e.g. a one-sided damper at zero rate) gives the mean
/// of the two slopes.
struct JacobianOptions {
  double rel_step = 1e-6;
  bool richardson = true;
};

/// ∂F/∂x at x, (n_out x n_in). `scale` (n_in, or empty for all 1) is a typical magnitude
/// of each x_j in its own unit, so that the step is meaningful for x_j = 0.
Eigen::MatrixXd jacobian(const VectorFunction& f, const std::vector<double>& x, int n_out,
                         const std::vector<double>& scale = {}, const JacobianOptions& opt = {});

/// How a system's state vector holds its mechanical DOFs: DOF k has its displacement at
/// y[disp[k]] and its velocity at y[vel[k]] (frate's Appendix B layout: vel 2k, disp 2k+1).
struct DofLayout {
  std::vector<std::string> names;  // (n_dof) e.g. "Z3", "PHI3", "ETA1"
  std::vector<double> mass;        // (n_dof) lb.s²/in, in.lb.s², or 1 for a modal DOF
  std::vector<int> disp, vel;      // (n_dof) indices into y
  /// The Appendix B layout for the given names and masses.
  static DofLayout interleaved(std::vector<std::string> names, std::vector<double> mass);
};

/// One eigenvalue of A (an oscillatory pair is reported once, Im λ > 0).
struct Mode {
  std::complex<double> lambda;            // 1/s
  double frequency_hz = 0.0;              // |λ| / 2π: the undamped natural frequency
  double damped_frequency_hz = 0.0;       // |Im λ| / 2π
  double damping_ratio = 0.0;             // ζ = −Re λ / |λ|
  bool oscillatory = true;                // false for a real root (overdamped / first order)
  /// Displacement part of the eigenvector, divided by the component of the DOF with the
  /// largest share of kinetic energy (m_k·|x_k|²), so that DOF reads 1 + 0j. Units: each
  /// DOF's own (in or rad) per unit of the reference DOF.
  std::vector<std::complex<double>> shape;
  std::vector<double> energy_share;       // m_k·|x_k|² / Σ, sums to 1
  int reference_dof = 0;                  // the DOF the shape is normalised on
  std::vector<int> dominant;              // DOFs with energy_share >= 0.1, largest first
  std::string name;                       // "carbody bounce", "lower sway", ... or "" when unclear
  /// Carbody roll centre above its c.g., in: Re(X3/PHI3) (a point z above the c.g. moves
  /// X3 − z·PHI3); negative below (lower sway). NaN without X3/PHI3 or with PHI3 = 0.
  double roll_centre_in = 0.0;
  double speed_mph_lr = 0.0;              // V = f·Lr: joint passing at f, mph
  double speed_mph_half = 0.0;            // V/2: the joints' second harmonic at f, mph
};

/// Settings of the eigen analysis.
struct ModalOptions {
  double rail_length_ft = 39.0;  // Lr, ft (39-ft jointed rail)
  double min_frequency_hz = 1e-6;  // roots with |λ|/2π below this are left out (rigid modes)
  double dominant_share = 0.1;   // energy share that makes a DOF dominant
};

/// Eigenvalues and mode shapes of A (n x n, n = state size), sorted by natural frequency.
/// Real roots are included with oscillatory = false. Names come from name_mode().
std::vector<Mode> modal_analysis(const Eigen::MatrixXd& a, const DofLayout& layout,
                                 const ModalOptions& opt = {});

/// A name for a mode shape from the dominant DOFs' names (frate's: X1 X2 X3 Z1 Z2 Z3 PHI1
/// PHI2 PHI3 THETA ALPHA ETA1 ZL1 XL1 PHIL1 ..., FRATF1's trailers X4..ALPHAT): carbody
/// bounce / pitch / yaw, lower sway / upper sway / roll (from the roll centre height
/// X3/PHI3), lading i bounce / lateral / roll, truck B/A bounce / roll / lateral, torsion
/// (ETA1) or flexible mode m, trailer bounce / pitch / roll ... "" when nothing is clear.
std::string name_mode(const Mode& mode, const DofLayout& layout);

/// V = f·Lr in mph (Lr in ft): the speed at which joints Lr apart pass at f Hz.
double joint_resonance_mph(double frequency_hz, double rail_length_ft);

/// Complex response X(jω) of ẏ = A·y + B·u + Bd·u̇ to u = e^{jωt}:
///   X = (jω·I − A)⁻¹ · (B + jω·Bd)
/// and of an output z = C·y + D·u + Dd·u̇: Z = C·X + D + jω·Dd. Empty C gives no outputs.
struct FrequencyResponse {
  std::vector<double> frequency_hz;                        // (K)
  std::vector<std::vector<std::complex<double>>> state;    // (K) x (n)
  std::vector<std::vector<std::complex<double>>> output;   // (K) x (n_out)
};

/// Frequencies from `from_hz` to `to_hz`, `points` of them spaced logarithmically
/// (both ends included; points >= 2, 0 < from_hz < to_hz).
std::vector<double> log_frequencies(double from_hz, double to_hz, int points);

/// Throws NumericalError when jω·I − A is singular at a frequency.
FrequencyResponse frequency_response(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                                     const Eigen::VectorXd& bd, const Eigen::MatrixXd& c,
                                     const Eigen::VectorXd& d, const Eigen::VectorXd& dd,
                                     const std::vector<double>& frequency_hz);

}  // namespace frate::linear
