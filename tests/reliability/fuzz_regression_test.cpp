// Replays every fuzz seed (fuzz/corpus/<target>/) and every saved crasher (fuzz/regressions/<target>/)
// through the same harnesses the libFuzzer targets use, so a fixed finding stays fixed in the ordinary
// (GCC, and ASan/UBSan) suite. The checkpoint loader, which the clang fuzz build cannot reach, also gets a
// fixed sweep of seeded mutations of a real checkpoint.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>

#include "fuzz/checkpoint_harness.hpp"
#include "fuzz/checkpoint_mutations.hpp"
#include "fuzz/force_field_harness.hpp"
#include "fuzz/policy_spec_harness.hpp"
#include "fuzz/train_config_harness.hpp"
#include "reliability_support.hpp"

namespace etank::testing_support {
namespace {

using Harness = std::function<void(std::string_view)>;

// Runs each input file of fuzz/<kind>/<target>/; returns how many there were.
int replay(const std::string& target, const Harness& harness) {
  int inputs = 0;
  for (const char* kind : {"corpus", "regressions"}) {
    const fs::path directory = fs::path(ETANK_SOURCE_DIR) / "fuzz" / kind / target;
    if (!fs::is_directory(directory)) continue;
    for (const auto& entry : fs::directory_iterator(directory)) {
      if (!entry.is_regular_file()) continue;
      ++inputs;
      try {
        harness(read_text(entry.path()));
      } catch (const fuzzing::Finding& finding) {
        ADD_FAILURE() << entry.path() << ": " << finding.what();
      }
    }
  }
  return inputs;
}

TEST(FuzzRegression, TrainConfigInputs) { EXPECT_GT(replay("train_config", fuzzing::check_train_config_input), 0); }
TEST(FuzzRegression, ForceFieldInputs) { EXPECT_GT(replay("force_field", fuzzing::check_force_field_input), 0); }
TEST(FuzzRegression, PolicySpecInputs) { EXPECT_GT(replay("policy_spec", fuzzing::check_policy_spec_input), 0); }
TEST(FuzzRegression, CheckpointInputs) { EXPECT_GT(replay("checkpoint", fuzzing::check_checkpoint_input), 0); }

TEST(FuzzRegression, RealCheckpointLoadsThroughTheHarness) {
  // The seed itself must load: otherwise every mutation below would stop at the first check.
  const std::string seed = fuzzing::checkpoint_seed_input();
  auto& h = fuzzing::CheckpointHarness::instance();
  for (const auto& part : fuzzing::split_checkpoint_parts(seed)) ASSERT_FALSE(part.empty());
  fuzzing::check_checkpoint_input(seed);
  EXPECT_EQ(h.buffer.size(), 3u);
}

TEST(FuzzRegression, SeededCheckpointMutationsAreRefusedCleanly) {
  const std::string seed = fuzzing::checkpoint_seed_input();
  const std::uint64_t mutations = std::getenv("ETANK_SANITIZED") ? 300 : 1500;
  for (std::uint64_t i = 0; i < mutations; ++i) {
    try {
      fuzzing::check_checkpoint_input(fuzzing::mutate_checkpoint_input(seed, i));
    } catch (const fuzzing::Finding& finding) {
      ADD_FAILURE() << "mutation " << i << ": " << finding.what();
    }
  }
}

}  // namespace
}  // namespace etank::testing_support
