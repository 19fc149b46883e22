// The pool: results in case order and identical whatever the worker count;
// failing cases recorded, the sweep goes on.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "frate/errors.hpp"
#include "frate/sweep.hpp"

namespace frate {
namespace {

std::vector<Case> make_cases(int n) {
  std::vector<Case> cases;
  for (int i = 0; i < n; ++i) cases.push_back({i + 1, {0.5 * i, std::sin(i)}});
  return cases;
}

// a fake case: a pure function of the values; it sleeps a pseudo-random while
// so that the cases finish out of order, and fails on some ids
std::vector<double> fake(const Case& c) {
  std::this_thread::sleep_for(std::chrono::microseconds((c.id * 7919) % 13 * 150));
  if (c.id % 11 == 0) throw InputError({"deck", 3, 0, "VEHIC", "K(4)"}, "negative");
  if (c.id % 13 == 0) throw NumericalError(1.25, "Z3", "unbounded");
  if (c.id == 17) throw std::runtime_error("boom");
  return {c.values[0] * c.values[1], std::exp(c.values[1]), static_cast<double>(c.id)};
}

TEST(SweepPool, SameResultsForAnyWorkerCount) {
  const auto cases = make_cases(60);
  const auto one = run_cases(cases, fake, 1);
  ASSERT_EQ(one.size(), cases.size());
  for (int jobs : {2, 3, 8, 64, 0}) {
    const auto many = run_cases(cases, fake, jobs);
    ASSERT_EQ(many.size(), one.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
      EXPECT_EQ(many[i].id, one[i].id);
      EXPECT_EQ(many[i].status, one[i].status);
      EXPECT_EQ(many[i].message, one[i].message);
      EXPECT_EQ(many[i].metrics, one[i].metrics);  // bit for bit
    }
  }
}

TEST(SweepPool, FailuresAreRecordedAndTheSweepGoesOn) {
  const auto r = run_cases(make_cases(30), fake, 4);
  EXPECT_EQ(r[10].id, 11);
  EXPECT_EQ(r[10].status, CaseStatus::input_error);
  EXPECT_EQ(r[10].message, "deck:3: group VEHIC, variable K(4): negative");
  EXPECT_TRUE(r[10].metrics.empty());
  EXPECT_EQ(r[12].status, CaseStatus::blow_up);
  EXPECT_NE(r[12].message.find("Z3"), std::string::npos);
  EXPECT_EQ(r[16].status, CaseStatus::error);
  EXPECT_EQ(r[16].message, "boom");
  EXPECT_EQ(r[29].status, CaseStatus::ok);
  EXPECT_EQ(r[29].metrics.size(), 3u);
  int ok = 0;
  for (const auto& x : r) ok += x.status == CaseStatus::ok;
  EXPECT_EQ(ok, 30 - 2 - 2 - 1);
}

TEST(SweepPool, ProgressTicksOnTheCallingThreadAndEndsAtTotal) {
  const auto me = std::this_thread::get_id();
  std::vector<int> seen;
  bool same_thread = true;
  (void)run_cases(make_cases(20), fake, 3, [&](int done) {
    same_thread = same_thread && std::this_thread::get_id() == me;
    seen.push_back(done);
  });
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(same_thread);
  EXPECT_EQ(seen.back(), 20);
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_LE(seen[i - 1], seen[i]);
}

TEST(SweepPool, UsesSeveralThreads) {
  std::atomic<int> running{0}, most{0};
  auto slow = [&](const Case&) {
    const int now = ++running;
    int m = most.load();
    while (now > m && !most.compare_exchange_weak(m, now)) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    --running;
    return std::vector<double>{1.0};
  };
  (void)run_cases(make_cases(8), slow, 4);
  EXPECT_GE(most.load(), 2);
}

TEST(SweepPool, EmptyStudy) {
  EXPECT_TRUE(run_cases({}, fake, 4).empty());
}

}  // namespace
}  // namespace frate
