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
#include "support/test_paths.hpp"

namespace etank::testing_support {
namespace {

using Harness = std::function<void(std::string_view)>;

// Runs each input file of fuzz/<kind>/<target>/; returns how many there were.
int replay(const std::string& target, const Harness& harness) {
  int inputs = 0;
  for (const char* kind : {"corpus", "regressions"}) {
    const fs::path directory = fs::path(etank::test::source_dir()) / "fuzz" / kind / target;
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

// The one-line refusal a saved checkpoint crasher gets ("" if it loads).
std::string checkpoint_refusal(const std::string& regression) {
  const std::string input = read_text(fs::path(etank::test::source_dir()) / "fuzz/regressions/checkpoint" / regression);
  try {
    fuzzing::load_checkpoint_input(input);
  } catch (const UserError& error) {
    return error.what();
  }
  return "";
}

// Refused is not enough for these: each must be refused by the check that was added for it.
TEST(FuzzRegression, ForgedCheckpointsAreRefusedForTheirReason) {
  EXPECT_NE(checkpoint_refusal("tensor_names_a_smaller_record").find("a tensor claims more data than it stores"),
            std::string::npos);
  for (const char* forged : {"afl_unpickler_memo_id_0x712273640", "afl_unpickler_string_length_0xb4000002",
                             "afl_unpickler_string_length_0xffffff0e"}) {
    EXPECT_NE(checkpoint_refusal(forged).find("learner.pt is not a readable tensor archive"), std::string::npos)
        << forged;
  }
}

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
