#pragma once
// Criteria over a run (criteria.hpp): a Simulator observer calls
// CriteriaEvaluator::push() on every accepted step.

#include <atomic>

#include "frate/criteria.hpp"
#include "frate/results.hpp"
#include "frate/run.hpp"
#include "frate/simulator.hpp"

namespace frate::criteria {

/// The observer that feeds an evaluator every accepted frame (RunOptions::observer).
class CriteriaFeed final : public StepObserver {
 public:
  explicit CriteriaFeed(CriteriaEvaluator& ev) : ev_(ev) {}
  void on_frame(long, const FrameView& frame) override { ev_.push(frame); }

 private:
  CriteriaEvaluator& ev_;
};

/// The deck's run options, storing every step from t = 0 to STOPTM (no DEBUG).
RunOptions every_step_options(const Model& model);

/// Feeds every stored frame of `every_step` (a run with every_step_options()) to an
/// evaluator. The report is marked interrupted when the run failed or was cancelled.
CriteriaReport evaluate_results(const CriteriaSet& set, const Model& model, const Results& every_step,
                                double speed_ft_per_s, const StaticLoads& statics);

/// Runs the model through a Simulator whose observer pushes every accepted step (the
/// initial frame included) into an evaluator, and evaluates the set; nothing else is
/// stored. Throws InputError for a criterion the run cannot carry (checked before the
/// run). The report is marked interrupted when the run failed or `cancel` stopped it.
CriteriaReport evaluate_run(const CriteriaSet& set, const Model& model, double speed_ft_per_s,
                            const std::atomic<bool>* cancel = nullptr);

}  // namespace frate::criteria
