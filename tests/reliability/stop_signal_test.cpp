// Repeated stop signals: copies of one request that arrive together (a process group signalled, `timeout`
// signalling its child and then its group, Slurm signalling every process of a job, a study passing its
// request on) are one request, so the command stops cleanly, says so, and leaves no partial directory; only a
// second signal more than runtime::kRepeatedStopSignalWindowMs later ends it at once.
#include <gtest/gtest.h>

#include <random>

#include "process_support.hpp"
#include "reliability_support.hpp"
#include "runtime/interrupt.hpp"

namespace etank::testing_support {
namespace {

using namespace std::chrono_literals;

TEST(StopSignals, CopiesWithinTheWindowAreOneRequestALaterOneEndsAtOnce) {
  using runtime::StopSignalAction;
  EXPECT_EQ(runtime::stop_signal_action(-1, 5000), StopSignalAction::request_stop);
  EXPECT_EQ(runtime::stop_signal_action(5000, 5000), StopSignalAction::same_request);
  EXPECT_EQ(runtime::stop_signal_action(5000, 5000 + runtime::kRepeatedStopSignalWindowMs), StopSignalAction::same_request);
  EXPECT_EQ(runtime::stop_signal_action(5000, 5001 + runtime::kRepeatedStopSignalWindowMs), StopSignalAction::end_now);
}

// The handlers themselves, in a child process (a death test): two signals back to back leave it running with
// the request set; a third after the window ends it by that signal.
TEST(StopSignals, TheHandlerTakesTwoSignalsTogetherAsOneRequest) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        runtime::install_interrupt_handlers();
        ::raise(SIGINT);
        ::raise(SIGTERM);
        std::_Exit(runtime::interrupt_requested() && runtime::interrupt_signal() == SIGINT ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
  EXPECT_EXIT(
      {
        runtime::install_interrupt_handlers();
        ::raise(SIGINT);
        std::this_thread::sleep_for(std::chrono::milliseconds(runtime::kRepeatedStopSignalWindowMs + 200));
        ::raise(SIGINT);
        std::_Exit(0);  // not reached: the second request ends the process
      },
      ::testing::KilledBySignal(SIGINT), "second stop signal");
}

// `etank evaluate` of the Door's scripted expert (the report), its process group signalled twice back to
// back at seeded random moments while it works: every time it says it was interrupted, exits 128 + signal and
// leaves neither the results directory nor its staging directory.
TEST(StopSignals, AGroupSignalledTwiceStopsEvaluateCleanlyEveryTime) {
  const fs::path ws = fresh_directory("stop_signals");
  std::mt19937_64 rng(20261222);
  std::uniform_int_distribution<int> delay_ms(0, 400);
  constexpr int kTries = 6;
  for (int attempt = 0; attempt < kTries; ++attempt) {
    const int signal = attempt % 2 == 0 ? SIGINT : SIGTERM;
    const fs::path out = ws / ("eval" + std::to_string(attempt)), log = ws / ("eval" + std::to_string(attempt) + ".log");
    const pid_t pid = spawn_etank_session({"evaluate", "--env", "door", "--policy", "scripted:door", "--episodes",
                                           "50", "--out", out.string()},
                                          log);
    ASSERT_GT(pid, 0);
    // At work: its staging directory is there (the environment and policy are built).
    const fs::path staging = ws / (".eval" + std::to_string(attempt) + ".partial-" + std::to_string(pid));
    ASSERT_TRUE(eventually([&] { return fs::exists(staging); }, 2min)) << read_text(log);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(rng)));
    ::kill(-pid, signal);
    ::kill(-pid, signal);
    const int status = wait_or_kill(pid, 1min);
    ASSERT_NE(status, -1) << "evaluate did not stop: " << read_text(log);
    const std::string output = read_text(log);
    ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status) << " at attempt " << attempt << ":\n"
                                   << output;
    EXPECT_EQ(WEXITSTATUS(status), 128 + signal) << output;
    EXPECT_NE(output.find("etank: interrupted at episode"), std::string::npos) << output;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(staging));
  }
  for (const auto& entry : fs::directory_iterator(ws))
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
  if (!HasFailure()) fs::remove_all(ws);
}

}  // namespace
}  // namespace etank::testing_support
