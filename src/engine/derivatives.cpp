// The one place where railcar physics meets the integrator: kinematics -> forces
// (the elements) -> equations of motion. Reconstruction FRATX1.md §5-§7, §14.

#include <cmath>
#include <vector>

#include "elements/truck.hpp"
#include "engine/engine_detail.hpp"
#include "frate/errors.hpp"
#include "frate/run.hpp"
#include "model/model_core.hpp"

namespace frate {

namespace {

/// FRATX1's DOF layout (model.hpp): build_model never changes it, so the FRATX1 code
/// indexes the state by these constants instead of reading m.dof at every evaluation.
constexpr DofIndex fx{};
/// The lading DOFs and forces of FRATX1: lading i's z, x, φ are DOF 12 + 3i + {0, 1, 2}
/// and force 12 + 3i + {0, 1, 2} (after the 12 truck springs).
constexpr int lading_dof(int i) { return fx.lading + 3 * i; }
constexpr int fx_springs = 12;
constexpr int lading_force(int i) { return fx_springs + 3 * i; }

/// What every spring sees: the two trucks' attachment motions and each lading's
/// relative deflection (carbody point - lading), z/x/φ and rates.
struct Kinematics {
  elements::TruckKinematics truck[2];
  double lad_d[4][3];   // filled for the model's ladings only
  double lad_dd[4][3];
};

/// Carbody points (reconstruction FRATX1.md §5, §6):
///   centre plate   z = Z3 ± (L/2)θ + COEF(7|8)·η*
///   spring-5 point x = X3 + (H/2 + HTRK/2)φ3 ± (L/2)α + (COEF(13|14) + (HTRK/2)COEF(1|2))·η*
///   section roll   φ = φ3 + COEF(1|2)·η*
///   lading i       z = Z3 + RLAD·φ3 + DLAD·θ + COEF(8+i)·η*
///                  x = X3 - HL·φ3 + DLAD·α + COEF(14+i)·η*,  φ = φ3 + COEF(2+i)·η*
/// η* = η, or the lagged modal state when the compat switch asks (ek, ekd).
/// Always inlined (it has two callers): in derivatives() the Kinematics then stays local.
[[gnu::always_inline]] inline void kinematics(const ModelCore& c, const double* y, const double* zi,
                                              const double* zid, double ek, double ekd,
                                              Kinematics& out) {
  constexpr const DofIndex& d = fx;
  auto vel = [y](int k) { return y[2 * k]; };
  auto dis = [y](int k) { return y[2 * k + 1]; };
  const double x3 = dis(d.x_c), z3 = dis(d.z_c), p3 = dis(d.phi_c), th = dis(d.theta), al = dis(d.alpha);
  const double x3d = vel(d.x_c), z3d = vel(d.z_c), p3d = vel(d.phi_c), thd = vel(d.theta), ald = vel(d.alpha);
  for (int b = 0; b < 2; ++b) {
    const double s = b == 0 ? 1.0 : -1.0;  // B truck at y = +L/2
    elements::TruckKinematics& k = out.truck[b];
    detail::truck_own_motion(d, b, y, zi, zid, k);
    k.z_cp = z3 + s * c.half_l * th + c.c_z[b] * ek;
    k.zd_cp = z3d + s * c.half_l * thd + c.c_z[b] * ekd;
    k.x_cp = x3 + c.cp_lever * p3 + s * c.half_l * al + c.c_x_kin[b] * ek;
    k.xd_cp = x3d + c.cp_lever * p3d + s * c.half_l * ald + c.c_x_kin[b] * ekd;
    k.phi_cp = p3 + c.c_phi[b] * ek;
    k.phid_cp = p3d + c.c_phi[b] * ekd;
  }
  for (int i = 0; i < c.n_lading; ++i) {
    const LadingCore& l = c.lading[i];
    const int iz = lading_dof(i), ix = iz + 1, ip = iz + 2;
    double zcd = z3d + l.rlad * p3d + l.dlad * thd;
    double xcd = x3d - l.hl * p3d + l.dlad * ald;
    if (c.slot_slip) {
      zcd += (l.c_z - l.c_x) * ekd;  // the 1981 slot slip: X modal rate in the Z damper
    } else {
      zcd += l.c_z * ekd;
      xcd += l.c_x * ekd;
    }
    out.lad_d[i][0] = z3 + l.rlad * p3 + l.dlad * th + l.c_z * ek - dis(iz);
    out.lad_d[i][1] = x3 - l.hl * p3 + l.dlad * al + l.c_x * ek - dis(ix);
    out.lad_d[i][2] = p3 + l.c_phi * ek - dis(ip);
    out.lad_dd[i][0] = zcd - vel(iz);
    out.lad_dd[i][1] = xcd - vel(ix);
    out.lad_dd[i][2] = p3d + l.c_phi * ekd - vel(ip);
  }
}

/// The FRATX1 equations of motion from the force table (model.hpp), in dydt.
inline void eom_fratx1(const ModelCore& c, const double* y, const double* f, const double* hunt,
                       double* dydt) {
  constexpr const DofIndex& d = fx;
  const double g = c.g;
  const int n = lading_dof(c.n_lading);  // n_dof
  // kinematic rows: d(disp)/dt = vel
  for (int k = 0; k < n; ++k) dydt[2 * k + 1] = y[2 * k];

  detail::truck_eom(c, d, f, hunt, dydt);

  // carbody: F4, F5, F6 of each truck act on it at the centre plates (y = ±L/2)
  const double f4 = f[3], f5 = f[4], f6 = f[5], f10 = f[9], f11 = f[10], f12 = f[11];
  const detail::CentrePlateLoads cp = detail::centre_plate_loads(c, f);
  double fx_ = cp.fx, fz = cp.fz, mphi = cp.mphi, mtheta = cp.mtheta, malpha = cp.malpha;
  double q = c.c_z[0] * f4 + c.c_z[1] * f10 + c.c_x_force[0] * f5 + c.c_x_force[1] * f11 +
             c.c_phi[0] * f6 + c.c_phi[1] * f12;
  double q_lad = 0.0;
  // ladings: the forces on the lading, and their reactions on the carbody
  for (int i = 0; i < c.n_lading; ++i) {
    const LadingCore& l = c.lading[i];
    const double* fl = f + lading_force(i);  // z, x, phi
    fx_ -= fl[1];
    fz -= fl[0];
    mphi += l.hl * fl[1] - l.rlad * fl[0] - fl[2];
    mtheta -= l.dlad * fl[0];
    malpha -= l.dlad * fl[1];
    q_lad += l.c_z * fl[0] + l.c_x * fl[1] + l.c_phi * fl[2];
    const int k = lading_dof(i);
    dydt[2 * k] = fl[0] * l.inv_m - g;
    dydt[2 * (k + 1)] = fl[1] * l.inv_m;
    dydt[2 * (k + 2)] = fl[2] * l.inv_inertia;
  }
  dydt[2 * d.x_c] = fx_ * c.inv_m3;
  dydt[2 * d.z_c] = fz * c.inv_m3 - g;
  dydt[2 * d.phi_c] = mphi * c.inv_i3;
  dydt[2 * d.theta] = mtheta * c.inv_i4;
  dydt[2 * d.alpha] = malpha * c.inv_i5;
  // torsion mode, unit modal mass: η̈ = Q - 2ζωη̇ - ω²η
  if (c.has_mode) {
    q += c.lading_q_sign * q_lad;
    dydt[2 * d.eta] = q - c.two_zeta_omega * y[2 * d.eta] - c.omega2 * y[2 * d.eta + 1];
  } else {
    dydt[2 * d.eta] = 0.0;
    dydt[2 * d.eta + 1] = 0.0;
  }
}

}  // namespace

Workspace::Workspace(const Model& m) : force(m.n_force, 0.0) {}

namespace detail {

void rail_inputs(const Model& m, double t, Workspace& ws) {
  if (ws.statics) {
    ws.zi.fill(0.0);
    ws.zid.fill(0.0);
    ws.hunt.fill(0.0);
    ws.cached_t = -1e300;
  } else if (t != ws.cached_t) {
    m.core->exc.evaluate(t, ws.zi.data(), ws.zid.data(), ws.hunt.data());
    ws.cached_t = t;
  }
}

}  // namespace detail

void derivatives_from_forces(const Model& m, const double* y, const double* f,
                             const double* hunt, double* dydt) {
  const ModelCore& c = *m.core;
  if (c.fratf1) {
    detail::eom_fratf1(m, y, f, hunt, dydt);
    return;
  }
  eom_fratx1(c, y, f, hunt, dydt);
}

void derivatives(const Model& m, const std::array<SlipMemory, 2>& slip, double t,
                 const double* y, double* dydt, Workspace& ws) {
  const ModelCore& c = *m.core;
  if (c.fratf1) {
    detail::derivatives_fratf1(m, slip, t, y, dydt, ws);
    return;
  }
  constexpr const DofIndex& d = fx;

  // rail inputs and creep forces: a function of t only
  detail::rail_inputs(m, t, ws);

  // the modal state the springs see (lagged by one evaluation when the switch asks)
  const double eta = y[2 * d.eta + 1], etad = y[2 * d.eta];
  double ek = eta, ekd = etad;
  if (c.modal_lag && !ws.statics) {
    ek = ws.eta_lag[0];
    ekd = ws.etad_lag[0];
    ws.eta_lag[0] = eta;
    ws.etad_lag[0] = etad;
  }
  if (!c.has_mode) ek = ekd = 0.0;

  Kinematics k;
  kinematics(c, y, ws.zi.data(), ws.zid.data(), ek, ekd, k);

  // trucks: springs 1-6 and 7-12
  detail::truck_springs(c, slip, k.truck, ws);

  // ladings: springs at the lading c.g., forces on the lading
  for (int i = 0; i < c.n_lading; ++i) {
    const LadingCore& l = c.lading[i];
    double* fl = ws.force.data() + lading_force(i);
    fl[0] = l.z.force(k.lad_d[i][0], k.lad_dd[i][0]);
    fl[1] = l.x.force(k.lad_d[i][1], k.lad_dd[i][1]);
    fl[2] = l.phi.force(k.lad_d[i][2], k.lad_dd[i][2]);
  }

  eom_fratx1(c, y, ws.force.data(), ws.hunt.data(), dydt);
}

Energy energy(const Model& m, const State& s, double t) {
  const ModelCore& c = *m.core;
  const DofIndex& d = m.dof;
  const double* y = s.y.data();
  Energy e;
  for (int k = 0; k < m.n_dof; ++k) e.kinetic += 0.5 * m.mass[k] * y[2 * k] * y[2 * k];
  if (c.fratf1) {
    for (int b = 0; b < 2; ++b) e.gravity += c.truck[b].mass * c.g * y[2 * (b == 0 ? d.z_b : d.z_a) + 1];
    e.gravity += c.m3 * c.g * y[2 * d.z_c + 1];
    for (int j = 0; j < c.n_trailers; ++j)
      e.gravity += c.g * (c.trailer[j].m_tandem * y[2 * d.z_tandem[j] + 1] + c.trailer[j].m_body * y[2 * d.z_body[j] + 1]);
    for (int i = 0; i < c.n_lading; ++i) e.gravity += c.lading[i].m * c.g * y[2 * m.lading_z(i) + 1];
    for (int md = 0; md < c.n_modes; ++md) e.elastic += 0.5 * c.omega2_m[md] * y[2 * (d.eta + md) + 1] * y[2 * (d.eta + md) + 1];
    Workspace ws(m);
    std::vector<double> dydt(m.n_state());
    detail::derivatives_fratf1(m, s.slip, t, y, dydt.data(), ws, &e.elastic);
    return e;
  }
  const int tz[2] = {d.z_b, d.z_a};
  for (int b = 0; b < 2; ++b) e.gravity += c.truck[b].mass * c.g * y[2 * tz[b] + 1];
  e.gravity += c.m3 * c.g * y[2 * d.z_c + 1];
  for (int i = 0; i < c.n_lading; ++i) e.gravity += c.lading[i].m * c.g * y[2 * m.lading_z(i) + 1];
  if (c.has_mode) e.elastic += 0.5 * c.omega2 * y[2 * d.eta + 1] * y[2 * d.eta + 1];
  std::array<double, 6> zi{}, zid{}, hunt{};
  c.exc.evaluate(t, zi.data(), zid.data(), hunt.data());
  Kinematics k;
  kinematics(c, y, zi.data(), zid.data(), y[2 * d.eta + 1], y[2 * d.eta], k);
  for (int b = 0; b < 2; ++b) e.elastic += elements::truck_energy(c.truck[b], k.truck[b], detail::truck_memory(s.slip[b]));
  for (int i = 0; i < c.n_lading; ++i) {
    const LadingCore& l = c.lading[i];
    e.elastic += l.z.energy(k.lad_d[i][0]) + l.x.energy(k.lad_d[i][1]) + l.phi.energy(k.lad_d[i][2]);
  }
  return e;
}

}  // namespace frate
