// Sweep throughput: cases per second of the FRATX1 example (a rock-and-roll
// speed grid, 19 s of simulated time per case) on 1 and 2 workers, the
// speed-up, and the per-case overhead of a sweep beyond a plain run.
//
//   frate_bench --benchmark_filter=Sweep

#include <benchmark/benchmark.h>

#include <malloc.h>
#include <time.h>

#include <chrono>
#include <string>
#include <vector>

#include "frate/compat.hpp"
#include "frate/input.hpp"
#include "frate/model.hpp"
#include "frate/run.hpp"
#include "frate/run_options.hpp"
#include "frate/sweep.hpp"

namespace {

const std::string k_deck = std::string(FRATE_SOURCE_DIR) + "/examples/fradx1.nml";

// 16 speeds, peak roll and minimum wheel load, as in examples/rock_and_roll.toml
frate::Study bench_study() {
  return frate::parse_study(R"t(
[set]
DEBUG = false
[track]
joints = "staggered"
[variables]
speed_mph = "12:19.5:0.5"
[[metric]]
channel = "3.4"
stat = "peak"
[[metric]]
kind = "min_wheel_load"
)t", "bench.toml");
}

frate::Input bench_deck() {
  frate::Input in = frate::read_input(k_deck);
  in.contrl.debug = false;
  return in;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// one plain run of the example deck (at 16 mph): the baseline
void BM_SweepBaselineSingleRun(benchmark::State& state) {
  const frate::Study study = bench_study();
  const frate::Input in = frate::case_input(bench_deck(), study, {1, {16.0}});
  const frate::CompatProfile profile = frate::compat_profile(frate::Fidelity::documented, in.program);
  for (auto _ : state) {
    const frate::Model m = frate::build_model(in, profile);
    frate::Results r = frate::run(m, frate::run_options(in));
    benchmark::DoNotOptimize(r.history.state().data());
  }
  state.counters["runs_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SweepBaselineSingleRun)->Unit(benchmark::kMillisecond)->UseRealTime();

// the whole grid through the pool
void BM_Sweep(benchmark::State& state) {
  const int jobs = static_cast<int>(state.range(0));
  const frate::Study study = bench_study();
  const auto cases = frate::expand_cases(study);
  const frate::CaseRunner runner = frate::make_case_runner(bench_deck(), study);
  for (auto _ : state) {
    auto r = frate::run_cases(cases, runner, jobs);
    benchmark::DoNotOptimize(r.data());
  }
  state.counters["cases_per_s"] = benchmark::Counter(static_cast<double>(state.iterations() * cases.size()),
                                                     benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Sweep)->ArgName("jobs")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// the figures side by side: the same cases as plain runs, on 1 worker and on 2
void BM_SweepSpeedupAndOverhead(benchmark::State& state) {
  const frate::Study study = bench_study();
  const frate::Input base = bench_deck();
  const auto cases = frate::expand_cases(study);
  const frate::CaseRunner runner = frate::make_case_runner(base, study);
  const frate::CompatProfile profile = frate::compat_profile(frate::Fidelity::documented, base.program);
  std::vector<frate::Input> inputs;
  for (const auto& c : cases) inputs.push_back(frate::case_input(base, study, c));
  double plain = 0.0, one = 0.0, two = 0.0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    for (const auto& in : inputs) {
      frate::Results r = frate::run(frate::build_model(in, profile), frate::run_options(in));
      benchmark::DoNotOptimize(r.history.state().data());
    }
    plain += seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(frate::run_cases(cases, runner, 1).data());
    one += seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(frate::run_cases(cases, runner, 2).data());
    two += seconds_since(t0);
  }
  const double n = static_cast<double>(state.iterations() * cases.size());
  state.counters["cases_per_s_1"] = n / one;
  state.counters["cases_per_s_2"] = n / two;
  state.counters["speedup_2"] = one / two;
  state.counters["plain_run_ms"] = 1e3 * plain / n;
  state.counters["overhead_us_per_case"] = 1e6 * (one - plain) / n;
}
BENCHMARK(BM_SweepSpeedupAndOverhead)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

// the overhead again in CPU time of the calling thread, which other load on the
// machine disturbs much less than wall time: one case through the runner against
// the plain build_model + run of the same deck
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void BM_SweepCaseOverheadCpu(benchmark::State& state) {
  const frate::Study study = bench_study();
  const frate::Input base = bench_deck();
  const auto cases = frate::expand_cases(study);
  const frate::CaseRunner runner = frate::make_case_runner(base, study);
  const frate::CompatProfile profile = frate::compat_profile(frate::Fidelity::documented, base.program);
  double plain = 0.0, swept = 0.0;
  std::size_t k = 0;
  for (auto _ : state) {
    const frate::Case& c = cases[k++ % cases.size()];
    const frate::Input in = frate::case_input(base, study, c);
    double t0 = thread_cpu_s();
    frate::Results r = frate::run(frate::build_model(in, profile), frate::run_options(in));
    benchmark::DoNotOptimize(r.history.state().data());
    plain += thread_cpu_s() - t0;
    t0 = thread_cpu_s();
    benchmark::DoNotOptimize(runner(c).data());
    swept += thread_cpu_s() - t0;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["plain_run_cpu_ms"] = 1e3 * plain / n;
  state.counters["sweep_case_cpu_ms"] = 1e3 * swept / n;
  state.counters["overhead_cpu_us"] = 1e6 * (swept - plain) / n;
}
BENCHMARK(BM_SweepCaseOverheadCpu)->Unit(benchmark::kMillisecond)->Iterations(64);

// one integration per case (issue 25): the same cases with one criteria set and with
// three, side by side in thread CPU time; the ratio near 1 says the sets share one run
frate::Study criteria_study(int sets) {
  std::string text = "[set]\nDEBUG = false\n[track]\njoints = \"staggered\"\n[variables]\nspeed_mph = [14, 16, 18, 20]\n";
  const char* names[] = {"fra-part238-appendix-c", "aar-chapter-xi", "fra-213-333"};
  for (int k = 0; k < sets; ++k) text += std::string("[[metric]]\nkind = \"criteria\"\nset = \"") + names[k] + "\"\n";
  if (sets == 0) text += "[[metric]]\nkind = \"separations\"\n";  // the integration alone
  return frate::parse_study(text, "criteria.toml");
}

void BM_SweepCriteriaSets(benchmark::State& state) {
  // the heap thresholds the frate command sets (app/main.cpp), so that a case's memory is not
  // returned to the kernel and faulted in again at the next case
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  const frate::Input base = bench_deck();
  const frate::Study none = criteria_study(0), one = criteria_study(1), three = criteria_study(3);
  const auto cases = frate::expand_cases(one);
  const frate::CaseRunner run_none = frate::make_case_runner(base, none);
  const frate::CaseRunner run_one = frate::make_case_runner(base, one);
  const frate::CaseRunner run_three = frate::make_case_runner(base, three);
  double t_none = 0.0, t_one = 0.0, t_three = 0.0;
  std::size_t k = 0;
  for (auto _ : state) {
    const frate::Case& c = cases[k++ % cases.size()];
    double t0 = thread_cpu_s();
    benchmark::DoNotOptimize(run_none(c).data());
    t_none += thread_cpu_s() - t0;
    t0 = thread_cpu_s();
    benchmark::DoNotOptimize(run_one(c).data());
    t_one += thread_cpu_s() - t0;
    t0 = thread_cpu_s();
    benchmark::DoNotOptimize(run_three(c).data());
    t_three += thread_cpu_s() - t0;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["no_set_cpu_ms"] = 1e3 * t_none / n;
  state.counters["one_set_cpu_ms"] = 1e3 * t_one / n;
  state.counters["three_sets_cpu_ms"] = 1e3 * t_three / n;
  state.counters["three_over_one"] = t_three / t_one;
}
BENCHMARK(BM_SweepCriteriaSets)->Unit(benchmark::kMillisecond)->Iterations(32);

// one of the three studies alone (sets:0, 1 or 3), for a profiler's counts of each:
//   valgrind --tool=callgrind frate_bench --benchmark_filter=SweepCriteriaSetsAlone/sets:3
void BM_SweepCriteriaSetsAlone(benchmark::State& state) {
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  const frate::Study study = criteria_study(static_cast<int>(state.range(0)));
  const auto cases = frate::expand_cases(study);
  const frate::CaseRunner run = frate::make_case_runner(bench_deck(), study);
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(run(cases[k++ % cases.size()]).data());
}
BENCHMARK(BM_SweepCriteriaSetsAlone)->ArgName("sets")->Arg(0)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond)->Iterations(8);

}  // namespace
