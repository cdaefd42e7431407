// Process-wide settings belong to the program: library code leaves them alone, and the one initialisation
// call makes all of them. This binary's main does NOT initialise the process (plain gtest_main), so the tests
// see the defaults a host program (e.g. Python) would have.
#include <ATen/Parallel.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <vector>

#include "io/error.hpp"
#include "runtime/platform.hpp"
#include "runtime/process.hpp"
#include "stack/registry.hpp"

namespace etank::runtime {
namespace {

TEST(ProcessSettings, BuildingAndSteppingAnEnvironmentLeavesMujocoHandlersAlone) {
  ASSERT_EQ(mju_user_warning, nullptr);
  ASSERT_EQ(mju_user_error, nullptr);
  auto env = stack::make_env(stack::EnvConfig{});
  env->reset(0);
  const std::vector<double> action(env->spec().action_size, 0.3);
  env->step(action);
  EXPECT_EQ(mju_user_warning, nullptr);
  EXPECT_EQ(mju_user_error, nullptr);
}

TEST(ProcessSettings, InitialisationSetsTheHandlersAndBothTorchPools) {
  at::set_num_threads(2);
  initialize_process();
  EXPECT_NE(mju_user_warning, nullptr);
  EXPECT_NE(mju_user_error, nullptr);
  EXPECT_EQ(at::get_num_threads(), 1);
  EXPECT_EQ(at::get_num_interop_threads(), 1);
  // MuJoCo's fatal errors become UserErrors instead of "Press Enter to exit" on standard input.
  EXPECT_THROW(mju_error("deliberate"), UserError);
}

TEST(ProcessSettings, ThePlatformRecordNamesTheBlasKernelAndTheBuild) {
  const nlohmann::json platform = describe_platform();
  EXPECT_TRUE(platform["blas"]["is_openblas"].get<bool>()) << platform.dump();
  EXPECT_FALSE(platform["blas"]["openblas_core"].get<std::string>().empty());
  EXPECT_FALSE(platform["etank"]["commit"].get<std::string>().empty());
  EXPECT_EQ(platform["torch"]["intra_op_threads"].get<int>(), at::get_num_threads());
}

}  // namespace
}  // namespace etank::runtime
