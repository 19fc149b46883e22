// The model view of output channels, over frate::Model's index tables.

#include "output/model_view.hpp"

#include "frate/model.hpp"

namespace frate::view {

double gravity(const Model& m) { return m.g; }
double deg_per_rad(const Model& m) { return m.compat.deg_per_rad(); }

int lading_dof(const Model& m, int lading, int component) {
  if (lading < 1 || lading > m.n_lading) return 0;
  return m.dof.lading + 3 * (lading - 1) + component + 1;
}

int fratf1_dof(const Model& m, int appendix_b) {
  // Appendix B: 1..11 trucks and flatcar, 12..19 B tandem and trailer, 20..27 the A
  // ones (X4 X5 Z4 Z5 PHI4 PHI5 THETAV ALPHAV), 28..31 the modes
  const DofIndex& d = m.dof;
  int k = -1;
  if (appendix_b >= 1 && appendix_b <= 11) {
    k = appendix_b - 1;
  } else if (appendix_b >= 12 && appendix_b <= 27) {
    const int t = (appendix_b - 12) / 8;  // 0 = B trailer, 1 = A trailer
    const int slots[8] = {d.x_tandem[t], d.x_body[t], d.z_tandem[t], d.z_body[t],
                          d.phi_tandem[t], d.phi_body[t], d.pitch_body[t], d.yaw_body[t]};
    k = slots[(appendix_b - 12) % 8];
  } else if (appendix_b >= 28 && appendix_b <= 31 && appendix_b - 28 < m.n_modes) {
    k = d.eta + (appendix_b - 28);
  }
  return (k >= 0 && k < m.n_dof) ? k + 1 : 0;
}

namespace {
double at(std::span<const double> v, int i) {
  return (i >= 0 && static_cast<std::size_t>(i) < v.size()) ? v[static_cast<std::size_t>(i)] : 0.0;
}
}  // namespace

double disp(const Model&, const FrameView& f, int dof) { return dof > 0 ? at(f.y, Model::disp(dof - 1)) : 0.0; }
double vel(const Model&, const FrameView& f, int dof) { return dof > 0 ? at(f.y, Model::vel(dof - 1)) : 0.0; }
double acc(const Model&, const FrameView& f, int dof) { return dof > 0 ? at(f.ydot, Model::vel(dof - 1)) : 0.0; }
double spring_force(const Model&, const FrameView& f, int spring) { return at(f.force, spring - 1); }
double zi(const FrameView& f, int i) { return at(f.zi, i - 1); }

}  // namespace frate::view
