// Tables, JSON, CSV and plots of the linear analysis and the convergence study.

#include "frate/linear_output.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <fmt/format.h>

#include "frate/numbers.hpp"

#include "frate/errors.hpp"
#include "frate/pictures.hpp"

namespace frate {

namespace fs = std::filesystem;

namespace {

std::string dominant_list(const linear::Mode& md, const linear::DofLayout& l) {
  std::string s;
  for (std::size_t i = 0; i < md.dominant.size() && i < 4; ++i)
    s += fmt::format("{}{} {:.0f}%", i ? ", " : "", l.names[md.dominant[i]], 100.0 * md.energy_share[md.dominant[i]]);
  return s;
}

double phase_deg(std::complex<double> z) { return std::arg(z) * 180.0 / std::numbers::pi; }

}  // namespace

std::string modes_table(const LinearModel& lm, const std::vector<linear::Mode>& modes,
                        const linear::ModalOptions& opt) {
  std::string s;
  s += fmt::format("NATURAL MODES ABOUT THE STATIC EQUILIBRIUM (friction sliders {}; {}rail input zero)\n",
                   lm.slipping ? "SLIPPING" : "STUCK", lm.side_bearing_contact ? "side bearings in contact; " : "");
  s += fmt::format("{:>3}  {:>9}  {:>7}  {:>9}  {:>9}  {:<34}  {}\n", "#", "f, Hz", "zeta", "V=f*Lr", "V/2",
                   "name", "dominant DOFs (kinetic energy share)");
  s += fmt::format("{:>3}  {:>9}  {:>7}  {:>9}  {:>9}\n", "", "", "", "mph", "mph");
  int i = 0;
  for (const linear::Mode& md : modes) {
    if (!md.oscillatory) continue;
    std::string name = md.name.empty() ? "-" : md.name;
    if (name.find("sway") != std::string::npos && std::isfinite(md.roll_centre_in))
      name += fmt::format(" (rc {:+.0f} in)", md.roll_centre_in);
    s += fmt::format("{:>3}  {:>9.4f}  {:>7.4f}  {:>9.2f}  {:>9.2f}  {:<34}  {}\n", ++i, md.frequency_hz,
                     md.damping_ratio, md.speed_mph_lr, md.speed_mph_half, name, dominant_list(md, lm.layout));
  }
  int n_real = 0;
  for (const linear::Mode& md : modes) n_real += md.oscillatory ? 0 : 1;
  if (n_real > 0) {
    s += fmt::format("\nREAL ROOTS (overdamped or first-order motions): {}\n", n_real);
    for (const linear::Mode& md : modes)
      if (!md.oscillatory)
        s += fmt::format("     lambda = {:>12.4f} 1/s  (time constant {:.4g} s)  {}  {}\n", md.lambda.real(),
                         -1.0 / md.lambda.real(), md.name.empty() ? "-" : md.name, dominant_list(md, lm.layout));
  }
  s += "rc: the carbody roll centre above (+) or below (-) its c.g.\n";
  s += fmt::format("\nJOINTED RAIL: Lr = {} ft; V = f*Lr puts the joint passing frequency on the mode, V/2 its "
                   "second harmonic.\nBRANCHES AT THE EQUILIBRIUM:\n",
                   opt.rail_length_ft);
  for (const BranchState& b : lm.branches) s += fmt::format("  {:<36} {}\n", b.element, b.branch);
  return s;
}

nlohmann::json modes_json(const Model& m, const LinearModel& lm, const std::vector<linear::Mode>& modes,
                          const linear::ModalOptions& opt) {
  using nlohmann::json;
  json j;
  j["program"] = std::string(m.vehicle->name());
  j["deck"] = m.input.source;
  j["fidelity"] = m.compat.fidelity == Fidelity::compat1981 ? "compat1981" : "documented";
  j["friction_sliders"] = lm.slipping ? "slipping" : "stuck";
  j["truck_roll_branch"] = lm.side_bearing_contact ? "side-bearing contact" : "as at equilibrium";
  j["rail_length_ft"] = opt.rail_length_ft;
  j["method"] = "central differences with Richardson extrapolation about the static equilibrium, "
                "velocities and rail input zero; eigenvalues of A = df/dy (Eigen)";
  json br = json::array();
  for (const BranchState& b : lm.branches) br.push_back({{"element", b.element}, {"branch", b.branch}});
  j["branches"] = br;
  json eq = json::object();
  for (std::size_t k = 0; k < lm.layout.names.size(); ++k) eq[lm.layout.names[k]] = lm.equilibrium.y[2 * k + 1];
  j["equilibrium"] = eq;
  json arr = json::array();
  for (const linear::Mode& md : modes) {
    json o;
    o["oscillatory"] = md.oscillatory;
    o["lambda"] = {md.lambda.real(), md.lambda.imag()};
    o["frequency_hz"] = md.frequency_hz;
    o["damped_frequency_hz"] = md.damped_frequency_hz;
    o["damping_ratio"] = md.damping_ratio;
    o["name"] = md.name;
    if (std::isfinite(md.roll_centre_in)) o["roll_centre_above_cg_in"] = md.roll_centre_in;
    o["reference_dof"] = lm.layout.names[md.reference_dof];
    json dom = json::array();
    for (int k : md.dominant) dom.push_back({{"dof", lm.layout.names[k]}, {"energy_share", md.energy_share[k]}});
    o["dominant"] = dom;
    json shape = json::object();
    for (std::size_t k = 0; k < md.shape.size(); ++k)
      shape[lm.layout.names[k]] = {{"re", md.shape[k].real()},       {"im", md.shape[k].imag()},
                                   {"magnitude", std::abs(md.shape[k])}, {"phase_deg", phase_deg(md.shape[k])},
                                   {"energy_share", md.energy_share[k]}};
    o["shape"] = shape;
    o["speed_mph_f_times_lr"] = md.speed_mph_lr;
    o["speed_mph_half"] = md.speed_mph_half;
    arr.push_back(o);
  }
  j["modes"] = arr;
  return j;
}

void write_fresp_csv(const LinearModel& lm, const linear::FrequencyResponse& fr, std::ostream& out) {
  out << "frequency_hz";
  for (const std::string& n : lm.layout.names) out << ',' << n << "_mag," << n << "_phase_deg";
  for (const std::string& n : lm.force_names) out << ',' << n << "_mag," << n << "_phase_deg";
  out << '\n';
  for (std::size_t i = 0; i < fr.frequency_hz.size(); ++i) {
    out << shortest(fr.frequency_hz[i]);
    for (std::size_t k = 0; k < lm.layout.names.size(); ++k) {
      const auto z = fr.state[i][lm.layout.disp[k]];
      out << ',' << shortest(std::abs(z)) << ',' << shortest(phase_deg(z));
    }
    for (const auto& z : fr.output[i]) out << ',' << shortest(std::abs(z)) << ',' << shortest(phase_deg(z));
    out << '\n';
  }
  if (!out) throw IoError("cannot write the frequency response CSV");
}

std::string convergence_table(const Convergence& cv) {
  std::string s;
  s += fmt::format("CONVERGENCE OF THE FIXED-STEP RK4 AGAINST THE DOPRI5 REFERENCE ({} accepted steps, {} "
                   "evaluations)\n",
                   cv.reference.report.steps, cv.reference.report.evaluations);
  s += fmt::format("tolerance: {} of each channel's largest |value|\n", cv.tolerance);
  s += fmt::format("{:<40} {:>6} {:>11} {:>11} {:>11} {:>11} {:>6} {:>6}\n", "channel", "unit", "scale",
                   fmt::format("e({:g})", cv.deltat[0]), fmt::format("e({:g})", cv.deltat[1]),
                   fmt::format("e({:g})", cv.deltat[2]), "p1", "p2");
  for (const ChannelConvergence& c : cv.channels)
    s += fmt::format("{:<40} {:>6} {:>11.4g} {:>11.4g} {:>11.4g} {:>11.4g} {:>6.2f} {:>6.2f}\n", c.key, c.unit,
                     c.scale, c.max_error[0], c.max_error[1], c.max_error[2], c.order, c.order_fine);
  s += fmt::format("p1 = log2(e(DELTAT)/e(DELTAT/2)), p2 = log2(e(DELTAT/2)/e(DELTAT/4))\n");
  if (cv.largest_ok_deltat > 0.0)
    s += fmt::format("largest DELTAT tried with every channel within tolerance: {:g} s\n", cv.largest_ok_deltat);
  else
    s += fmt::format("no DELTAT tried keeps every channel within tolerance (worst: {})\n", cv.worst_channel);
  s += fmt::format("largest error relative to scale at DELTAT: {}\n", cv.worst_channel);
  if (!cv.note.empty()) s += "note: " + cv.note + "\n";
  return s;
}

void write_convergence_csv(const Convergence& cv, std::ostream& out) {
  out << fmt::format("channel,unit,scale,error_dt_{:g},error_dt_{:g},error_dt_{:g},order_p1,order_p2\n",
                     cv.deltat[0], cv.deltat[1], cv.deltat[2]);
  for (const ChannelConvergence& c : cv.channels)
    out << fmt::format("{},{},{},{},{},{},{},{}\n", c.key, c.unit, shortest(c.scale), shortest(c.max_error[0]),
                       shortest(c.max_error[1]), shortest(c.max_error[2]), shortest(c.order), shortest(c.order_fine));
  if (!out) throw IoError("cannot write the convergence CSV");
}

std::vector<std::string> write_fresp_plots(const LinearModel& lm, const linear::FrequencyResponse& fr, int input,
                                           const std::string& dir) {
  if (!have_pictures()) return {};
  std::vector<std::string> out;
  auto plot = [&](const std::vector<std::string>& dofs, const std::string& title, const std::string& file) {
    PlotSpec spec;
    spec.title = title;
    spec.x_label = "frequency, Hz";
    spec.y_label = fmt::format("|transfer| per in of ZI({})", input);
    // the frequencies are log-spaced: decades on both axes, the phase under the magnitude
    spec.log_x = spec.log_y = true;
    spec.lower_y_label = "phase, deg";
    for (const std::string& d : dofs) {
      for (std::size_t k = 0; k < lm.layout.names.size(); ++k) {
        if (lm.layout.names[k] != d) continue;
        Curve c, phase;
        c.label = phase.label = d;
        c.x = phase.x = fr.frequency_hz;
        for (const auto& st : fr.state) {
          c.y.push_back(std::abs(st[lm.layout.disp[k]]));
          phase.y.push_back(std::arg(st[lm.layout.disp[k]]) * 180.0 / std::numbers::pi);
        }
        spec.curves.push_back(std::move(c));
        spec.lower.push_back(std::move(phase));
      }
    }
    if (spec.curves.empty()) return;
    const std::string base = (fs::path(dir) / file).string();
    write_plot(spec, base);
    out.push_back(base);
  };
  plot({"Z3", "X3"}, fmt::format("carbody translations from ZI({})", input), "fresp_carbody_translation");
  plot({"PHI3", "THETA", "ALPHA"}, fmt::format("carbody rotations (rad) from ZI({})", input), "fresp_carbody_rotation");
  plot({"Z1", "Z2", "PHI1", "PHI2"}, fmt::format("trucks from ZI({})", input), "fresp_trucks");
  plot({"ZL1", "ZL2", "ZL3", "ZL4"}, fmt::format("lading bounce from ZI({})", input), "fresp_lading");
  return out;
}

std::vector<std::string> write_convergence_plot(const Convergence& cv, const std::string& dir) {
  if (!have_pictures()) return {};
  PlotSpec spec;
  spec.title = "RK4 error against the dopri5 reference";
  spec.x_label = "DELTAT, s";
  spec.y_label = "max error / channel scale";
  spec.log_x = spec.log_y = true;
  for (const ChannelConvergence& c : cv.channels) {
    Curve cu;
    cu.label = c.key;
    for (int i = 0; i < 3; ++i) {
      const double rel = c.max_error[i] / (c.scale > 0.0 ? c.scale : 1.0);
      if (!(rel > 0.0)) continue;
      cu.x.push_back(cv.deltat[i]);
      cu.y.push_back(rel);
    }
    if (cu.x.size() >= 2) spec.curves.push_back(std::move(cu));
  }
  if (spec.curves.empty()) return {};
  const std::string base = (fs::path(dir) / "converge").string();
  write_plot(spec, base);
  return {base};
}

std::vector<std::string> write_mode_pictures(const Model& m, const LinearModel& lm,
                                             const std::vector<linear::Mode>& modes, const std::string& dir,
                                             int max_modes) {
  if (!have_pictures()) return {};
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(fmt::format("cannot create {}: {}", dir, ec.message()));
  const Vehic& v = m.input.vehic;
  // heights above the rail: axle HAXL, centre plate HAXL + HTRK, carbody c.g. H/2 above it
  const double z_axle = v.haxl, z_cp = v.haxl + v.htrk, z_cg = z_cp + 0.5 * v.h, z_truck = v.haxl + 0.5 * v.htrk;
  const double half_car = 60.0, half_truck = 0.5 * v.r[0];
  auto idx = [&](const char* name) {
    for (std::size_t k = 0; k < lm.layout.names.size(); ++k)
      if (lm.layout.names[k] == name) return static_cast<int>(k);
    return -1;
  };
  const int ix3 = idx("X3"), iz3 = idx("Z3"), ip3 = idx("PHI3"), ix1 = idx("X1"), iz1 = idx("Z1"), ip1 = idx("PHI1");
  // a box (x0..x1, z0..z1) of a body with c.g. (0, zc) moved by (X, Z, φ): dx = X - (z - zc)φ, dz = Z + xφ
  auto box = [](double x0, double x1, double z0, double z1, double zc, double X, double Z, double ph, Curve& c) {
    const double px[5] = {x0, x1, x1, x0, x0}, pz[5] = {z0, z0, z1, z1, z0};
    for (int i = 0; i < 5; ++i) {
      c.x.push_back(px[i] + X - (pz[i] - zc) * ph);
      c.y.push_back(pz[i] + Z + px[i] * ph);
    }
  };
  std::vector<std::string> out;
  int n = 0;
  for (const linear::Mode& md : modes) {
    if (!md.oscillatory || n >= max_modes) continue;
    ++n;
    auto re = [&](int k) { return k >= 0 ? md.shape[k].real() : 0.0; };
    // scale: the largest corner motion of either body reads 15 % of the carbody height
    double peak = 0.0;
    for (double z : {z_cp, z_cp + v.h})
      for (double x : {-half_car, half_car})
        peak = std::max({peak, std::abs(re(ix3) - (z - z_cg) * re(ip3)), std::abs(re(iz3) + x * re(ip3))});
    for (double x : {-half_truck, half_truck})
      peak = std::max({peak, std::abs(re(ix1)) + std::abs(v.htrk * re(ip1)), std::abs(re(iz1) + x * re(ip1))});
    const double s = peak > 0.0 ? 0.15 * v.h / peak : 0.0;
    PlotSpec spec;
    spec.title = fmt::format("mode {}: {:.3f} Hz, zeta {:.3f}, {} (end view, truck B)", n, md.frequency_hz,
                             md.damping_ratio, md.name.empty() ? "-" : md.name);
    spec.x_label = "lateral, in";
    spec.y_label = "height above rail, in";
    spec.width_px = 900;
    spec.height_px = 900;
    Curve rest_car{"at rest", {}, {}}, rest_truck{"", {}, {}}, car{"carbody", {}, {}}, truck{"truck B", {}, {}};
    box(-half_car, half_car, z_cp, z_cp + v.h, z_cg, 0, 0, 0, rest_car);
    box(-half_truck, half_truck, z_axle - 6.0, z_cp, z_truck, 0, 0, 0, rest_truck);
    box(-half_car, half_car, z_cp, z_cp + v.h, z_cg, s * re(ix3), s * re(iz3), s * re(ip3), car);
    box(-half_truck, half_truck, z_axle - 6.0, z_cp, z_truck, s * re(ix1), s * re(iz1), s * re(ip1), truck);
    rest_truck.label = "at rest (truck)";
    spec.curves = {rest_car, rest_truck, car, truck};
    const std::string base = (fs::path(dir) / fmt::format("mode_{:02d}", n)).string();
    write_plot(spec, base);
    out.push_back(base);
  }
  return out;
}

}  // namespace frate
