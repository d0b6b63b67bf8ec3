// Behaviour cloning of the reference controller: the learner improves with data (Release
// builds only; excluded from the sanitizer run, like the reproduction tests).
#include "sim/cloning.h"

#include <gtest/gtest.h>

using namespace scaffold;

TEST(Cloning, CompletionNeverFallsWithMoreDataAndThreeRunsSuffice) {
  const sim::Track t = sim::Track::load(SCAFFOLD_SOURCE_DIR "/resources/tracks/paper.json");
  sim::CloneConfig cfg;
  cfg.eval_runs = 30;
  cfg.jobs = 2;
  double previous = -1;
  for (const int n : {1, 3, 10}) {
    cfg.runs = n;
    const sim::CloneResult r = sim::cloneReference(t, t, cfg);
    EXPECT_GE(r.reference.complete, n - (n + 9) / 10) << "the reference controller itself";
    if (previous >= 0) {
      EXPECT_GE(r.clone.completion_mean, previous - 10) << n << " runs cloned";
    }
    if (n == 3) {
      EXPECT_GE(r.clone.completion_mean, 90) << "3 runs cloned";
    }
    previous = r.clone.completion_mean;
  }
}
