// tune_primitive PRIMITIVE SCENARIO [EVALUATIONS]: tunes the primitive's precisions on one
// scenario with the elitist CMA-ES for EVALUATIONS candidates (default 24), success judged on
// the trajectory alone (no physics, as `nidplan tune --motion-only`), and prints the best
// precisions and their success rate.

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "nidplan/motion/motion_primitive.h"
#include "nidplan/tuning/primitive_tuning.h"

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: %s PRIMITIVE SCENARIO [EVALUATIONS]\n", argv[0]);
    return 2;
  }
  try {
    namespace tuning = nidplan::tuning;
    const nidplan::motion::MotionPrimitive base =
        nidplan::motion::MotionPrimitive::fromFile(argv[1]);
    nidplan::sim::TrialSettings trial;
    trial.physics = false;
    const tuning::TrialContext context = tuning::TrialContext::load(base, {argv[2]}, "", trial);

    tuning::TuningSettings settings = tuning::primitiveSettings(base, context);
    settings.evaluations = argc > 3 ? std::stoul(argv[3]) : 24;
    settings.restarts = 1;
    settings.lambda = 6;
    const nidplan::util::ParameterSet tunables = base.tunables();
    const tuning::TuningResult result = tuning::tune(tuning::scenarioEvaluation(context, base),
                                                     tuning::searchBox(tunables), settings);

    const tuning::BestCandidate& best = result.best();
    std::printf("%s: %zu evaluations, best gamma %.4g\n", base.action().c_str(), result.evaluations,
                best.gamma);
    for (std::size_t i = 0; i < tunables.size(); ++i)
      std::printf("precision %s = %.4g (bounds %g to %g)\n", tunables[i].name.c_str(),
                  std::pow(10.0, best.y[static_cast<Eigen::Index>(i)]), tunables[i].min,
                  tunables[i].max);
    std::printf("success rate: %.2f\n", best.measures.s);
    return 0;
  } catch (const std::exception& e) {
    // the library's errors name the file and line of bad input
    std::fprintf(stderr, "tune_primitive: %s\n", e.what());
    return 1;
  }
}
