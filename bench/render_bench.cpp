// What a video costs. Frames per second of the renderer on both tasks (scene update from a copy of the
// state, MuJoCo's render, the overlay, read-back) and of the encoder (ffmpeg: libx264 veryfast on one thread,
// or the GIF's two-pass palette), against the physics they film:
//   BM_RenderFrame/env/width       one frame of the reset state with the full overlay
//   BM_EncodeFrame/format/width    one frame streamed to ffmpeg (the file finished at the end of the run)
//   BM_AgentStep/env               one agent step, for scale: --video adds render + encode per filmed step
//   BM_Episode/env/filmed          one 500-step episode of the zero policy through run_rollout, without (0) or
//                                  with (1) a 320x240 MP4 at the agent's rate, as `evaluate --video` films it:
//                                  the cost of --video on an evaluation
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiments/rollout.hpp"
#include "experiments/rollout_video.hpp"
#include "policies/scripted_policies.hpp"
#include "render/scene_renderer.hpp"
#include "render/video_encoder.hpp"
#include "stack/registry.hpp"

namespace {

using namespace etank;
namespace fs = std::filesystem;

const char* env_name(int index) { return index == 0 ? "pendulum" : "door"; }

render::FrameSize size_of(int width) { return {width, width * 3 / 4}; }

void BM_RenderFrame(benchmark::State& state) {
  stack::EnvConfig config;
  config.name = env_name(static_cast<int>(state.range(0)));
  config.tank_mode = core::TankMode::inference;
  auto env = stack::make_env(config);
  const core::ResetResult reset = env->reset(0);
  const auto& mujoco = dynamic_cast<const sim::MujocoEnv&>(env->unwrapped());
  render::SceneOptions options;
  options.size = size_of(static_cast<int>(state.range(1)));
  render::SceneRenderer renderer(mujoco.model(), options);
  const render::FrameOverlay overlay =
      experiments::rollout_overlay(mujoco, {"zero", "inference"}, 0, 0, 0.0, reset.info);
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(mujoco.data(), overlay).data());
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(config.name);
}
BENCHMARK(BM_RenderFrame)->ArgsProduct({{0, 1}, {320, 640}})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_EncodeFrame(benchmark::State& state) {
  const bool gif = state.range(0) == 1;
  const render::FrameSize size = size_of(static_cast<int>(state.range(1)));
  const fs::path file = fs::temp_directory_path() / ("etank-render-bench-" + std::to_string(::getpid()) +
                                                     (gif ? ".gif" : ".mp4"));
  // A real frame (the Pendulum with its overlay) so the encoder sees what it would see in a rollout.
  auto env = stack::make_env(stack::EnvConfig{});
  const core::ResetResult reset = env->reset(0);
  const auto& mujoco = dynamic_cast<const sim::MujocoEnv&>(env->unwrapped());
  render::SceneOptions options;
  options.size = size;
  render::SceneRenderer renderer(mujoco.model(), options);
  const auto rendered = renderer.render(mujoco.data(), experiments::rollout_overlay(mujoco, {"zero", "off"}, 0, 0, 0.0, reset.info));
  const std::vector<std::uint8_t> frame(rendered.begin(), rendered.end());
  {
    render::VideoEncoder encoder(file, render::VideoSettings{size, 50.0, true});
    for (auto _ : state) encoder.write_frame(frame);
    encoder.commit();  // inside the timing's scope: a GIF's palette pass runs here
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["bytes_per_frame"] = static_cast<double>(fs::file_size(file)) / state.iterations();
  state.SetLabel(gif ? "gif" : "mp4");
  fs::remove(file);
}
BENCHMARK(BM_EncodeFrame)->ArgsProduct({{0, 1}, {320, 640}})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_AgentStep(benchmark::State& state) {
  stack::EnvConfig config;
  config.name = env_name(static_cast<int>(state.range(0)));
  auto env = stack::make_env(config);
  env->reset(0);
  const std::vector<double> action(env->spec().action_size, 0.0);
  int steps = 0;
  for (auto _ : state) {
    const auto result = env->step(action);
    if (result.truncated || result.terminated || ++steps % 200 == 0) env->reset(0);
  }
  state.SetLabel(config.name);
}
BENCHMARK(BM_AgentStep)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_Episode(benchmark::State& state) {
  stack::EnvConfig config;
  config.name = env_name(static_cast<int>(state.range(0)));
  config.tank_mode = core::TankMode::inference;
  const bool filmed = state.range(1) == 1;
  auto env = stack::make_env(config);
  etank::policies::ZeroPolicy policy(env->spec().action_size);
  const fs::path file = fs::temp_directory_path() / ("etank-episode-bench-" + std::to_string(::getpid()) + ".mp4");
  for (auto _ : state) {
    std::optional<experiments::RolloutVideo> video;
    experiments::VideoOptions options;
    options.file = file;
    options.size = size_of(320);
    options.overwrite = true;
    if (filmed) video.emplace(*env, options, experiments::VideoLabels{"zero", "inference"});
    experiments::RolloutOptions rollout;
    rollout.step_sink = video ? &*video : nullptr;
    benchmark::DoNotOptimize(experiments::run_rollout(*env, policy, rollout));
    if (video) video->commit();
  }
  fs::remove(file);
  state.SetLabel(std::string(config.name) + (filmed ? " filmed" : ""));
}
BENCHMARK(BM_Episode)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
