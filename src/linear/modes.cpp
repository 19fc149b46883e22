// Eigen analysis of A = ∂f/∂y: natural frequency, damping ratio, mode shapes in the mass
// metric, dominant DOFs and a name from the DOF names. docs/linear.md §2.

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include <fmt/format.h>

#include "frate/errors.hpp"
#include "frate/linear.hpp"

namespace frate::linear {

DofLayout DofLayout::interleaved(std::vector<std::string> names, std::vector<double> mass) {
  DofLayout l;
  const int n = static_cast<int>(names.size());
  l.names = std::move(names);
  l.mass = std::move(mass);
  for (int k = 0; k < n; ++k) {
    l.vel.push_back(2 * k);
    l.disp.push_back(2 * k + 1);
  }
  return l;
}

double joint_resonance_mph(double frequency_hz, double rail_length_ft) {
  return frequency_hz * rail_length_ft * 15.0 / 22.0;  // ft/s to mph: 3600/5280
}

namespace {

/// What a DOF is: a group of like DOFs (trucks' bounce, ladings' roll, ...) and its member.
struct DofRole {
  std::string group;   // "truck bounce", "carbody sway", "lading roll", ...
  std::string member;  // "B", "A", "1".."4", or "" for a single DOF
};

DofRole role_of(const std::string& n, bool flatcar) {
  auto starts = [&](const char* p) { return n.rfind(p, 0) == 0; };
  if (n == "X3" || n == "PHI3") return {"carbody sway", ""};
  if (n == "Z3") return {"carbody bounce", ""};
  if (n == "THETA") return {"carbody pitch", ""};
  if (n == "ALPHA") return {"carbody yaw", ""};
  if (n == "Z1" || n == "Z2") return {"truck bounce", n == "Z1" ? "B" : "A"};
  if (n == "PHI1" || n == "PHI2") return {"truck roll", n == "PHI1" ? "B" : "A"};
  if (n == "X1" || n == "X2") return {"truck lateral", n == "X1" ? "B" : "A"};
  if (n == "Z4" || n == "Z6") return {"tandem bounce", n == "Z4" ? "B" : "A"};
  if (n == "Z5" || n == "Z7") return {"trailer bounce", n == "Z5" ? "B" : "A"};
  if (n == "PHI4" || n == "PHI6") return {"tandem roll", n == "PHI4" ? "B" : "A"};
  if (n == "PHI5" || n == "PHI7") return {"trailer roll", n == "PHI5" ? "B" : "A"};
  if (n == "X4" || n == "X6") return {"tandem lateral", n == "X4" ? "B" : "A"};
  if (n == "X5" || n == "X7") return {"trailer lateral", n == "X5" ? "B" : "A"};
  if (n == "THETAV" || n == "THETAT") return {"trailer pitch", n == "THETAV" ? "B" : "A"};
  if (n == "ALPHAV" || n == "ALPHAT") return {"trailer yaw", n == "ALPHAV" ? "B" : "A"};
  if (starts("ETA")) return {flatcar ? "flatcar flexible mode " + n.substr(3) : "carbody torsion", ""};
  if (starts("PHIL")) return {"lading roll", n.substr(4)};
  if (starts("ZL")) return {"lading bounce", n.substr(2)};
  if (starts("XL")) return {"lading lateral", n.substr(2)};
  return {n + " mode", ""};
}

int index_of(const DofLayout& l, const char* name) {
  for (std::size_t k = 0; k < l.names.size(); ++k)
    if (l.names[k] == name) return static_cast<int>(k);
  return -1;
}

/// The name of one group's motion in this mode.
std::string group_name(const std::string& group, const Mode& mode, const DofLayout& l,
                       const std::vector<int>& members) {
  if (group == "carbody sway") {
    // roll centre height above the c.g.: a point z above it moves X3 - z·PHI3 (dz = x·φ,
    // dx = -z·φ), so the centre is at z = X3/PHI3; below the c.g. is the lower sway
    const int ix = index_of(l, "X3"), ip = index_of(l, "PHI3");
    const double sx = ix >= 0 ? mode.energy_share[ix] : 0.0, sp = ip >= 0 ? mode.energy_share[ip] : 0.0;
    // a roll centre more than ten radii of gyration away is a translation; within a
    // quarter of one, a roll about the c.g. (energy shares (ρ/z)² and (z/ρ)²)
    if (sp < 0.01 * (sx + sp)) return "carbody lateral";
    if (sx < 0.06 * (sx + sp)) return "carbody roll";
    const double z_rc = (mode.shape[ix] / mode.shape[ip]).real();
    return z_rc < 0.0 ? "lower sway" : "upper sway";
  }
  if (members.empty() || members.size() == 1) {
    if (members.empty()) return group;
    const DofRole r = role_of(l.names[members[0]], false);
    if (r.member.empty()) return group;
    const auto sp = group.find(' ');
    return group.substr(0, sp) + " " + r.member + group.substr(sp);  // "truck B bounce"
  }
  // two or more like DOFs: in phase (every one with the largest), anti-phase (two), or mixed
  const auto sp = group.find(' ');
  const std::string plural = group.substr(0, sp) + "s" + group.substr(sp);  // "trucks bounce"
  bool in_phase = true;
  for (std::size_t i = 1; i < members.size(); ++i)
    if ((mode.shape[members[i]] / mode.shape[members[0]]).real() < 0.0) in_phase = false;
  if (in_phase) return plural + " in phase";
  return plural + (members.size() == 2 ? " in anti-phase" : " in mixed phase");
}

}  // namespace

std::string name_mode(const Mode& mode, const DofLayout& l) {
  const bool flatcar = index_of(l, "THETAV") >= 0;
  // energy share of each group, and its members with a real share
  std::map<std::string, double> share;
  std::map<std::string, std::vector<int>> members;
  for (std::size_t k = 0; k < l.names.size(); ++k) {
    const DofRole r = role_of(l.names[k], flatcar);
    share[r.group] += mode.energy_share[k];
    if (mode.energy_share[k] >= 0.1) members[r.group].push_back(static_cast<int>(k));
  }
  for (auto& [g, v] : members)
    std::sort(v.begin(), v.end(), [&](int a, int b) { return mode.energy_share[a] > mode.energy_share[b]; });
  std::vector<std::pair<double, std::string>> ranked;
  for (const auto& [g, s] : share) ranked.emplace_back(s, g);
  std::sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  if (ranked.empty() || ranked[0].first < 0.3) return "";
  std::string name = group_name(ranked[0].second, mode, l, members[ranked[0].second]);
  if (ranked.size() > 1 && ranked[1].first >= 0.3)
    name += " + " + group_name(ranked[1].second, mode, l, members[ranked[1].second]);
  return name;
}

std::vector<Mode> modal_analysis(const Eigen::MatrixXd& a, const DofLayout& l, const ModalOptions& opt) {
  using cd = std::complex<double>;
  const int n_dof = static_cast<int>(l.names.size());
  if (a.rows() != a.cols() || l.mass.size() != l.names.size() || l.disp.size() != l.names.size())
    throw Error("modal analysis: the matrix is not square or the DOF layout is inconsistent");
  if (!a.allFinite()) throw NumericalError(0.0, "", "modal analysis: the Jacobian has a NaN or an infinity");
  Eigen::EigenSolver<Eigen::MatrixXd> es(a, true);
  if (es.info() != Eigen::Success) throw NumericalError(0.0, "", "modal analysis: the eigen solver did not converge");
  const Eigen::VectorXcd ev = es.eigenvalues();
  const Eigen::MatrixXcd vec = es.eigenvectors();
  std::vector<Mode> modes;
  for (int i = 0; i < ev.size(); ++i) {
    const cd lam = ev[i];
    const double mag = std::abs(lam);
    if (mag / (2.0 * std::numbers::pi) < opt.min_frequency_hz) continue;
    // a pair once: Im > 0; a real root (|Im| tiny against |λ|) once
    const bool real_root = std::abs(lam.imag()) <= 1e-9 * mag;
    if (!real_root && lam.imag() < 0.0) continue;
    Mode m;
    m.lambda = real_root ? cd(lam.real(), 0.0) : lam;
    m.oscillatory = !real_root;
    m.frequency_hz = mag / (2.0 * std::numbers::pi);
    m.damped_frequency_hz = std::abs(m.lambda.imag()) / (2.0 * std::numbers::pi);
    m.damping_ratio = -lam.real() / mag;
    std::vector<cd> x(n_dof);
    std::vector<double> e(n_dof);
    double total = 0.0;
    for (int k = 0; k < n_dof; ++k) {
      x[k] = vec(l.disp[k], i);
      e[k] = l.mass[k] * std::norm(x[k]);
      total += e[k];
    }
    if (!(total > 0.0)) continue;  // a root of the velocity rows alone (no displacement)
    for (double& v : e) v /= total;
    m.reference_dof = static_cast<int>(std::max_element(e.begin(), e.end()) - e.begin());
    const cd ref = x[m.reference_dof];
    for (cd& v : x) v /= ref;
    x[m.reference_dof] = 1.0;
    m.shape = std::move(x);
    m.energy_share = std::move(e);
    for (int k = 0; k < n_dof; ++k)
      if (m.energy_share[k] >= opt.dominant_share) m.dominant.push_back(k);
    std::sort(m.dominant.begin(), m.dominant.end(),
              [&](int p, int q) { return m.energy_share[p] > m.energy_share[q]; });
    m.name = name_mode(m, l);
    {
      const int ix = index_of(l, "X3"), ip = index_of(l, "PHI3");
      m.roll_centre_in = ix >= 0 && ip >= 0 && std::abs(m.shape[ip]) > 0.0 ? (m.shape[ix] / m.shape[ip]).real()
                                                                            : std::numeric_limits<double>::quiet_NaN();
    }
    m.speed_mph_lr = joint_resonance_mph(m.frequency_hz, opt.rail_length_ft);
    m.speed_mph_half = 0.5 * m.speed_mph_lr;
    modes.push_back(std::move(m));
  }
  std::sort(modes.begin(), modes.end(), [](const Mode& p, const Mode& q) {
    if (p.oscillatory != q.oscillatory) return p.oscillatory;
    return p.frequency_hz < q.frequency_hz;
  });
  return modes;
}

}  // namespace frate::linear
