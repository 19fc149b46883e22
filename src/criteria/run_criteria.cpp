// Criteria over a whole run, until the Simulator's observer feeds the evaluator on
// every step: the run stores every step (print_every_steps = 1 from t = 0) and each
// stored frame is pushed in turn.

#include <type_traits>

#include "frate/criteria.hpp"
#include "frate/model.hpp"
#include "frate/run.hpp"
#include "frate/run_criteria.hpp"

namespace frate::criteria {

namespace {

// a stored frame as a view, whichever way Results keeps its history
template <class F>
FrameView as_view(const F& f) {
  if constexpr (std::is_same_v<std::decay_t<F>, FrameView>) {
    return f;
  } else {
    return FrameView{f.t, f.y, f.ydot, f.force, f.zi, f.zid};
  }
}

}  // namespace

RunOptions every_step_options(const Model& model) {
  RunOptions o = default_run_options(model.input);
  o.print_every_steps = 1;
  o.store_from_s = 0.0;
  o.store_to_s = model.input.contrl.stoptm;
  o.debug_frames = false;
  return o;
}

CriteriaReport evaluate_results(const CriteriaSet& set, const Model& model, const Results& every_step,
                                double speed_ft_per_s, const StaticLoads& statics) {
  CriteriaEvaluator ev(set, model, model.deltat, speed_ft_per_s, statics);
  ev.judge_from(model.input.contrl.startm);
  for (const auto& f : every_step.history) ev.push(as_view(f));
  CriteriaReport r = ev.finish();
  r.interrupted = every_step.interrupted || every_step.failure.has_value();
  return r;
}

CriteriaReport evaluate_run(const CriteriaSet& set, const Model& model, double speed_ft_per_s) {
  const StaticLoads statics = static_loads(model);
  // the evaluator checks the filters and windows before the run is spent
  { CriteriaEvaluator check(set, model, model.deltat, speed_ft_per_s, statics); }
  const Results res = run(model, every_step_options(model));
  return evaluate_results(set, model, res, speed_ft_per_s, statics);
}

}  // namespace frate::criteria
