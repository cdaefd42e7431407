#pragma once
// The budgets the Pendulum study runs at: `paper` (configs/pendulum.yaml, the authors' runs), `quick` (the
// README's main job, minutes) and `smoke` (the integration test, seconds). A profile is a list of `--set`
// overrides on the config file plus the inference budget; its differences from the paper are its whole text.
#include <string>
#include <vector>

namespace etank::experiments {

struct StudyProfile {
  std::string name;                      // quick | paper | smoke
  std::vector<std::string> overrides;    // `--set` overrides applied on top of the config file
  int inference_episodes = 100;          // episodes for e* and for the inference curves (paper: 100)
  std::string default_seeds;             // used when --seeds is not given
};

// Throws UserError for an unknown name, listing the known profiles.
StudyProfile pendulum_profile(const std::string& name);

}  // namespace etank::experiments
