// The wheelset vehicle's cost (docs/hunting.md): one derivative evaluation, and one RK4 step,
// of the Wickens wheelset linear, and with the flange and Johnson–Vermeulen saturation, and
// of the two-axle truck (two such wheelsets and a frame, docs/hunting.md §1.1).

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

// 0: examples/vehicles/wickens-wheelset.toml; 1: its flange variant with μ = 0.3;
// 2: examples/vehicles/two-axle-truck.toml
Model wheelset(const benchmark::State& st) {
  Input in = read_input(st.range(0) == 0   ? FRATE_SOURCE_DIR "/examples/vehicles/wickens-wheelset.toml"
                        : st.range(0) == 1 ? FRATE_SOURCE_DIR "/examples/vehicles/wickens-wheelset-flange.toml"
                                           : FRATE_SOURCE_DIR "/examples/vehicles/two-axle-truck.toml");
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
  std::vector<double> y(static_cast<std::size_t>(m.n_state()), 0.0), dydt(y.size());
  y[0] = 1.0, y[1] = 0.4, y[2] = 0.01, y[3] = 0.001;
  double t = 0.0;
  for (auto _ : st) {
    t += 1e-4;
    derivatives(m, mem, t, y.data(), dydt.data(), ws);
    benchmark::DoNotOptimize(dydt.data());
  }
}
BENCHMARK(BM_WheelsetDerivatives)->Arg(0)->Arg(1)->Arg(2)->ArgName("case");

void BM_WheelsetRk4Step(benchmark::State& st) {
  const Model m = wheelset(st);
  Workspace ws(m);
  const Memory mem(m.vehicle->memory_layout());
  Rk4 rk(m.n_state());
  auto sys = [&](double t, const double* y, double* d) { derivatives(m, mem, t, y, d, ws); };
  std::vector<double> y(static_cast<std::size_t>(m.n_state()), 0.0);
  y[1] = 0.05;
  double t = 0.0;
  for (auto _ : st) {
    rk.step(sys, t, y.data(), m.deltat);
    t += m.deltat;
    benchmark::DoNotOptimize(y.data());
  }
}
BENCHMARK(BM_WheelsetRk4Step)->Arg(0)->Arg(1)->Arg(2)->ArgName("case");

}  // namespace
