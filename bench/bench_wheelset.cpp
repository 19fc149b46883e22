// The wheelset vehicle's cost (docs/hunting.md): one derivative evaluation, and one RK4 step,
// of the Wickens wheelset linear, and with the flange and Johnson–Vermeulen saturation.

#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "frate/compat.hpp"
#include "frate/input.hpp"
#include "frate/rk4.hpp"
#include "frate/run.hpp"
#include "frate/wheelset.hpp"

namespace {

using namespace frate;

// 0: examples/vehicles/wickens-wheelset.toml; 1: its flange variant with μ = 0.3
Model wheelset(const benchmark::State& st) {
  Input in = read_input(st.range(0) == 0 ? FRATE_SOURCE_DIR "/examples/vehicles/wickens-wheelset.toml"
                                         : FRATE_SOURCE_DIR "/examples/vehicles/wickens-wheelset-flange.toml");
  if (st.range(0) == 1) {
    auto d = std::make_shared<WheelsetDescription>(*wheelset_description(in));
    d->mu = 0.3;
    in.vehicle = std::move(d);
  }
  return build_model(in, compat_profile(Fidelity::documented, in.program));
}

void BM_WheelsetDerivatives(benchmark::State& st) {
  const Model m = wheelset(st);
  Workspace ws(m);
  const Memory mem(m.vehicle->memory_layout());
  std::vector<double> y = {1.0, 0.4, 0.01, 0.001}, dydt(4);
  double t = 0.0;
  for (auto _ : st) {
    t += 1e-4;
    derivatives(m, mem, t, y.data(), dydt.data(), ws);
    benchmark::DoNotOptimize(dydt.data());
  }
}
BENCHMARK(BM_WheelsetDerivatives)->Arg(0)->Arg(1)->ArgName("nonlinear");

void BM_WheelsetRk4Step(benchmark::State& st) {
  const Model m = wheelset(st);
  Workspace ws(m);
  const Memory mem(m.vehicle->memory_layout());
  Rk4 rk(m.n_state());
  auto sys = [&](double t, const double* y, double* d) { derivatives(m, mem, t, y, d, ws); };
  std::vector<double> y = {0.0, 0.05, 0.0, 0.0};
  double t = 0.0;
  for (auto _ : st) {
    rk.step(sys, t, y.data(), m.deltat);
    t += m.deltat;
    benchmark::DoNotOptimize(y.data());
  }
}
BENCHMARK(BM_WheelsetRk4Step)->Arg(0)->Arg(1)->ArgName("nonlinear");

}  // namespace
