// One table of malformed inputs across the CLI, configs, MJCF paths, checkpoints, TorchScript files and
// environment actions. Every case runs the built etank binary under `timeout` in a scratch workspace and
// must: exit with 2 (etank's user-error code), print exactly one line that names the problem, neither
// crash (exit >= 128) nor hang (timeout's 124), and leave the workspace exactly as it was (no new, partial
// or rewritten output directory, no staging leftovers).
#include <gtest/gtest.h>
#include <torch/script.h>

#include <functional>
#include <ostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "../cli/cli_runner.hpp"
#include "reliability_support.hpp"
#include "support/test_paths.hpp"

namespace etank::testing_support {
namespace {

struct BadInput {
  std::string name;
  std::string arguments;          // "{ws}" stands for the case's workspace directory
  std::string expected_message;   // a fragment the one line must contain
  std::function<void(const fs::path& ws)> prepare = {};
  std::string environment = "";   // VAR=value prefix, "{ws}" substituted too
};

// ctest lists cases by name rather than as raw bytes.
void PrintTo(const BadInput& input, std::ostream* out) { *out << input.name; }

std::string substitute(std::string text, const fs::path& ws) {
  for (std::size_t at; (at = text.find("{ws}")) != std::string::npos;) text.replace(at, 4, ws.string());
  return text;
}

std::function<void(const fs::path&)> file(const std::string& name, const std::string& content) {
  return [=](const fs::path& ws) { write_text(ws / name, content); };
}

void save_torchscript(const fs::path& path, const std::string& forward_body) {
  torch::jit::Module module("BadPolicy");
  module.define("def forward(self, x):\n    " + forward_body + "\n");
  module.save(path.string());
}

std::function<void(const fs::path&)> torchscript(const std::string& forward_body) {
  return [=](const fs::path& ws) { save_torchscript(ws / "policy.pt", forward_body); };
}

// A PATH of its own ({ws}/bin): `timeout`, which runs each case, and the given scripts (name, text).
std::function<void(const fs::path&)> tools_only(std::vector<std::pair<std::string, std::string>> scripts) {
  return [=](const fs::path& ws) {
    fs::create_directories(ws / "bin");
    fs::create_symlink("/usr/bin/timeout", ws / "bin" / "timeout");
    for (const auto& [name, text] : scripts) {
      write_text(ws / "bin" / name, text);
      fs::permissions(ws / "bin" / name, fs::perms::owner_all);
    }
  };
}

// A run directory, then one change that breaks it.
std::function<void(const fs::path&)> broken_run(std::function<void(const fs::path& run)> damage) {
  return [=](const fs::path& ws) { damage(make_run_directory(ws / "run")); };
}

void truncate_half(const fs::path& path) { fs::resize_file(path, fs::file_size(path) / 2); }

void flip_middle_byte(const fs::path& path) {
  std::string bytes = read_text(path);
  bytes[bytes.size() / 2] ^= 0x20;
  write_text(path, bytes);
}

const std::string kEval = "evaluate --episodes 1 --out {ws}/out ";
const std::string kTrain = "train --out {ws}/out --config {ws}/c.yaml ";

std::vector<BadInput> bad_inputs() {
  return {
      // The CLI itself.
      {"unknown_subcommand", "fly", "subcommand"},
      {"evaluate_without_out", "evaluate --policy zero", "--out"},
      {"evaluate_zero_episodes", "evaluate --episodes 0 --out {ws}/out", "--episodes 0"},
      {"evaluate_episodes_not_a_number", "evaluate --episodes many --out {ws}/out", "many"},
      {"evaluate_unknown_env", kEval + "--env moon", "moon"},
      {"evaluate_unknown_tank_mode", kEval + "--tank sometimes", "sometimes"},
      {"evaluate_negative_tank_init", kEval + "--tank inference --tank-init -1", "--tank-init"},
      {"evaluate_unknown_tank_rule", kEval + "--tank-rule refill_always", "refill_always"},
      {"evaluate_negative_passivity_tol", kEval + "--passivity-tol -1", "--passivity-tol"},
      {"evaluate_negative_smooth_band", kEval + "--tank inference --tank-smooth-band -0.5", "smooth_band_j = -0.5"},
      {"evaluate_unknown_smooth_profile", kEval + "--tank inference --tank-smooth-profile sine", "sine"},
      {"evaluate_zero_power_limit", kEval + "--tank inference --tank-power-limit 0", "power_limit_w = 0"},
      {"evaluate_refill_stop_without_exact_rule", kEval + "--tank inference --tank-refill-stop 5",
       "refill_stop_j = 5 is only meaningful with the exact rule"},
      {"evaluate_refill_stop_above_max", kEval + "--tank-rule exact --tank-init 2 --tank-max 3 --tank-refill-stop 4",
       "must be <= max_energy_j"},
      // --tank-ports: the Door's ports are its joint groups arm (7 joints) and gripper (2), in that order
      {"tank_ports_wrong_size", kEval + "--env door --tank-ports arm:6,gripper:2",
       "group 'arm' of environment 'door' has 7 joints"},
      {"tank_ports_unknown_name", kEval + "--env door --tank-ports hand:7,gripper:2",
       "'hand': environment 'door' has no joint group of that name (its ports: arm:7,gripper:2)"},
      {"tank_ports_repeated_name", kEval + "--env door --tank-ports arm:7,arm:2", "'arm' is named twice"},
      {"tank_ports_zero_dofs", kEval + "--env door --tank-ports arm:0,gripper:2", "'arm' has 0 dofs"},
      {"tank_ports_missing_group", kEval + "--env door --tank-ports arm:7", "leave group 'gripper'"},
      {"tank_ports_out_of_order", kEval + "--env door --tank-ports gripper:2,arm:7", "'gripper' is out of order"},
      {"tank_ports_malformed", kEval + "--env door --tank-ports arm", "--tank-ports: tank port 'arm' must look like"},
      {"tank_ports_bad_limit", kEval + "--env door --tank-ports arm:7@-5,gripper:2", "power_limit_w = -5"},
      {"tank_ports_on_pendulum", kEval + "--tank-ports arm:7,gripper:2", "environment 'pendulum' has no joint group"},
      {"evaluate_out_holds_files", "evaluate --episodes 1 --out {ws}/taken", "taken", file("taken/x", "x")},
      // --force
      {"force_without_body", kEval + "--force 1,2,3", "--force"},
      {"force_two_components", kEval + "--force rod:1,2", "three force components"},
      {"force_not_a_number", kEval + "--force rod:1,x,3", "'x' is not a finite number"},
      {"force_infinite", kEval + "--force rod:inf,0,0", "'inf' is not a finite number"},
      {"force_negative_step", kEval + "--force rod:1,0,0@-4", "step '-4'"},
      {"force_unknown_body", kEval + "--force elbow:1,0,0", "elbow"},
      {"force_on_the_world", kEval + "--force world:1,0,0", "world body"},
      {"force_that_diverges", kEval + "--policy zero --force rod:1e30,1e30,1e30", "environment 'pendulum'"},
      // --policy
      {"policy_unknown", kEval + "--policy clever", "unknown policy 'clever'"},
      {"seed_negative_evaluate", kEval + "--policy zero --seed -1", "'-1' is not a non-negative integer"},
      {"seed_negative_train", kTrain + "--seed -1", "'-1' is not a non-negative integer", file("c.yaml", "")},
      {"policy_run_directory_missing", kEval + "--policy {ws}/runs/does-not-exist", "no such directory"},
      {"policy_directory_not_a_run", kEval + "--policy {ws}/notes/", "not a training run directory",
       file("notes/readme.txt", "not a run")},
      {"policy_constant_out_of_range", kEval + "--policy constant:2", "outside [-1, 1]"},
      {"policy_constant_nan", kEval + "--policy constant:nan", "'nan' is not a finite number"},
      {"policy_constant_wrong_size", kEval + "--policy constant:0.1,0.2", "2 values given"},
      {"policy_sine_one_value", kEval + "--policy sine:0.5", "2 values"},
      {"policy_door_expert_on_pendulum", kEval + "--policy scripted:door", "scripted:door"},
      // --video (the results directory is not made either: nothing half-written)
      {"video_unknown_extension", kEval + "--video {ws}/clip.avi", "unknown extension '.avi', use .mp4"},
      {"video_directory_missing", kEval + "--video {ws}/no/such/clip.mp4", "does not exist"},
      {"video_path_is_a_directory", kEval + "--video {ws}/taken.mp4", "is a directory", file("taken.mp4/x", "x")},
      {"video_file_exists", kEval + "--video {ws}/clip.mp4", "already exists", file("clip.mp4", "mine")},
      {"video_size_above_offscreen_buffer", kEval + "--video {ws}/clip.mp4 --video-size 1280x720",
       "exceeds model 'pendulum''s offscreen buffer 640x480"},
      {"video_size_malformed", kEval + "--video {ws}/clip.mp4 --video-size big", "'big' is not WIDTHxHEIGHT"},
      {"video_size_odd_for_mp4", kEval + "--video {ws}/clip.mp4 --video-size 321x240", "even width and height"},
      {"video_zero_fps", kEval + "--video {ws}/clip.mp4 --video-fps 0", "frame rate 0"},
      {"video_more_episodes_than_run", kEval + "--video {ws}/clip.mp4 --video-episodes 2", "--video-episodes 2"},
      {"video_unknown_camera", kEval + "--video {ws}/clip.mp4 --camera top", "camera 'top' is not in model"},
      {"video_option_without_video", kEval + "--video-size 320x240", "requires --video"},
      // No EGL vendor (glvnd reads the list from this variable): as on a machine without Mesa's EGL.
      {"video_without_opengl", kEval + "--video {ws}/clip.mp4", "no OpenGL for offscreen rendering", {},
       "__EGL_VENDOR_LIBRARY_FILENAMES={ws}/no-vendor.json"},
      {"video_without_ffmpeg", kEval + "--video {ws}/clip.mp4", "ffmpeg is not on PATH", tools_only({}),
       "PATH={ws}/bin"},
      // An ffmpeg that fails: the error quotes it, and neither the video nor the results appear.
      {"video_ffmpeg_fails", kEval + "--video {ws}/clip.mp4", "Unknown encoder 'libx264'",
       tools_only({{"ffmpeg", "#!/bin/sh\necho \"Unknown encoder 'libx264'\" >&2\nexit 1\n"}}),
       "PATH={ws}/bin"},
      // bench learner: refused at parsing, before any measurement or child process starts
      {"bench_learner_zero_repetitions", "bench learner --repetitions 0", "--repetitions"},
      {"bench_learner_zero_updates", "bench learner --updates 0", "--updates"},
      {"bench_learner_negative_batch", "bench learner --batch -4", "--batch"},
      {"bench_learner_negative_hidden_size", "bench learner --hidden 256,-1", "--hidden"},
      {"bench_learner_zero_processes", "bench learner --processes 0", "--processes"},
      {"bench_learner_zero_blas_threads", "bench learner --blas-threads 0", "--blas-threads"},
      // task-energy and reproduce
      {"task_energy_with_gate", "task-energy --policy zero --tank inference --out {ws}/out", "--tank must be off"},
      {"task_energy_negative_margin", "task-energy --policy zero --margin -1 --out {ws}/out", "--margin"},
      {"task_energy_zero_episodes", "task-energy --policy zero --episodes 0 --out {ws}/out", "--episodes 0"},
      {"reproduce_unknown_profile", "reproduce pendulum --profile huge --out {ws}/out", "huge"},
      {"reproduce_bad_seeds", "reproduce pendulum --profile smoke --seeds 1,one --out {ws}/out", "one"},
      {"reproduce_zero_jobs", "reproduce pendulum --jobs 0 --out {ws}/out", "--jobs"},
      // launchers and sweeps: refused before anything is submitted or written
      {"reproduce_unknown_launcher", "reproduce pendulum --profile smoke --launcher pbs --out {ws}/out",
       "unknown launcher"},
      {"slurm_not_installed", "reproduce pendulum --profile smoke --launcher slurm --out {ws}/out",
       "sbatch not found on PATH", tools_only({}), "PATH={ws}/bin"},
      {"slurm_not_reachable", "reproduce pendulum --profile smoke --launcher slurm --out {ws}/out",
       "Slurm is not reachable",
       tools_only({{"sbatch", "#!/bin/sh\nexit 0\n"},
                   {"squeue", "#!/bin/sh\nexit 0\n"},
                   {"sinfo", "#!/bin/sh\necho 'Unable to contact slurm controller (connect failure)' >&2\nexit 1\n"}}),
       "PATH={ws}/bin"},
      {"slurm_unknown_partition",
       "reproduce pendulum --profile smoke --launcher slurm --slurm-partition gpu --out {ws}/out",
       "no such partition (this cluster has: debug)",
       tools_only({{"sbatch", "#!/bin/sh\necho 9\n"}, {"squeue", "#!/bin/sh\nexit 0\n"}, {"sinfo", "#!/bin/sh\necho 'debug*'\n"}}),
       "PATH={ws}/bin"},
      {"sweep_malformed_grid", "sweep --config {ws}/c.yaml --out {ws}/out --grid sac.actor_lr", "expected KEY=V1,V2",
       file("c.yaml", "")},
      {"sweep_grid_empty_value", "sweep --config {ws}/c.yaml --out {ws}/out --grid sac.actor_lr=0.1,,0.2",
       "an empty value", file("c.yaml", "")},
      {"sweep_e0_scale_not_positive", "sweep --config {ws}/c.yaml --out {ws}/out --e0-scale 0.5,0",
       "0 is not positive", file("c.yaml", "")},
      {"sweep_e0_scale_not_a_number", "sweep --config {ws}/c.yaml --out {ws}/out --e0-scale 0.5,half",
       "'half'", file("c.yaml", "")},
      {"sweep_nothing_to_sweep", "sweep --config {ws}/c.yaml --out {ws}/out", "needs something to sweep",
       file("c.yaml", "")},
      {"status_not_a_study", "status {ws}", "is not a study directory"},
      {"train_tank_init_from_missing", kTrain + "--tank extended_termination --tank-init-from {ws}/none",
       "did the task-energy stage run?", file("c.yaml", "")},
      {"train_tank_init_scale_alone", kTrain + "--tank-init-scale 2", "--tank-init-scale scales",
       file("c.yaml", "")},
      {"reproduce_missing_config", "reproduce pendulum --profile smoke --config {ws}/none.yaml --out {ws}/out",
       "none.yaml"},
      // MJCF paths (the assets directory is $ETANK_ASSETS)
      {"mjcf_missing", kEval + "--policy zero", "pendulum.xml", {}, "ETANK_ASSETS={ws}"},
      {"mjcf_malformed", kEval + "--policy zero", "pendulum.xml",
       file("pendulum.xml", "<mujoco><worldbody><body name='rod'>"), "ETANK_ASSETS={ws}"},
      {"mjcf_position_actuator", kEval + "--policy zero", "bias",
       file("pendulum.xml",
            "<mujoco><option timestep='0.002'/><worldbody><body name='rod'><joint name='hinge' type='hinge'/>"
            "<geom type='capsule' size='0.05' fromto='0 0 0 0 0 1'/></body></worldbody>"
            "<actuator><position joint='hinge' kp='10'/></actuator></mujoco>"),
       "ETANK_ASSETS={ws}"},
      // Training configs
      {"config_missing", "train --out {ws}/out --config {ws}/none.yaml", "cannot open"},
      {"config_not_yaml", kTrain, "not valid YAML", file("c.yaml", "sac: [1, 2\n")},
      {"config_top_level_list", kTrain, "top level", file("c.yaml", "- 1\n- 2\n")},
      {"config_unknown_section", kTrain, "unknown section 'optimizer'", file("c.yaml", "optimizer: {lr: 1}\n")},
      {"config_unknown_key", kTrain, "unknown key 'sac.learning_rate'", file("c.yaml", "sac: {learning_rate: 1}\n")},
      {"config_wrong_type", kTrain, "schedule.training_episodes: expected an integer",
       file("c.yaml", "schedule: {training_episodes: many}\n")},
      {"config_old_schedule_key", kTrain, "replaced by schedule.training_episodes",
       file("c.yaml", "schedule: {epochs: 3}\n")},
      {"config_gamma_out_of_range", kTrain, "sac.gamma", file("c.yaml", "sac: {gamma: 2}\n")},
      {"config_empty_hidden_layers", kTrain, "sac.hidden_layers", file("c.yaml", "sac: {hidden_layers: []}\n")},
      {"config_nan_learning_rate", kTrain, "sac.actor_lr", file("c.yaml", "sac: {actor_lr: .nan}\n")},
      {"config_negative_smooth_band", kTrain, "tank.smooth_band_j", file("c.yaml", "tank: {smooth_band_j: -1}\n")},
      {"config_unknown_smooth_profile", kTrain, "sine", file("c.yaml", "tank: {smooth_profile: sine}\n")},
      {"config_negative_power_limit", kTrain, "tank.power_limit_w", file("c.yaml", "tank: {power_limit_w: -3}\n")},
      {"config_refill_stop_no_refill", kTrain, "tank.refill_stop_j", file("c.yaml", "tank: {refill_stop_j: 2}\n")},
      {"config_tank_ports_zero_dofs", kTrain, "tank.ports", file("c.yaml", "tank: {ports: [{name: arm, dofs: 0}]}\n")},
      {"config_tank_ports_unknown_key", kTrain, "tank.ports[0]: unknown key 'joints'",
       file("c.yaml", "tank: {ports: [{name: arm, joints: 7}]}\n")},
      {"config_tank_ports_not_the_doors", kTrain + "--env door", "group 'arm' of environment 'door' has 7 joints",
       file("c.yaml", "tank: {ports: 'arm:6,gripper:2'}\n")},
      {"train_tank_ports_flag_repeated_name", kTrain + "--tank-ports a:1,a:1", "'a' is named twice", file("c.yaml", "")},
      {"config_override_syntax", kTrain + "--set epochs=3", "section.key=value", file("c.yaml", "")},
      {"config_override_unknown_key", kTrain + "--set run.speed=3", "run.speed", file("c.yaml", "")},
      {"config_override_wrong_type", kTrain + "--set run.seed=-1", "run.seed", file("c.yaml", "")},
      // `etank train` arguments
      {"train_out_holds_files", kTrain, "already holds files", [](const fs::path& ws) {
         write_text(ws / "c.yaml", "");
         write_text(ws / "out" / "notes.txt", "mine");
       }},
      {"train_resume_not_a_run", "train --resume {ws}", "not a training run directory"},
      {"train_overwrite_not_a_run", kTrain + "--overwrite", "not a training run directory (no config.yaml), so it is left",
       [](const fs::path& ws) {
         write_text(ws / "c.yaml", "");
         write_text(ws / "out" / "notes.txt", "mine");
       }},
      {"train_overwrite_with_resume", "train --resume {ws}/run --overwrite", "--overwrite would change the run",
       broken_run([](const fs::path&) {})},
      {"task_energy_tank_budget", "task-energy --policy zero --tank-init 5 --out {ws}/out", "--tank-init"},
      {"train_too_many_threads", kTrain + "--threads 300", "--threads 300", file("c.yaml", "")},
      {"train_without_config", "train --out {ws}/out", "--config"},
      // Checkpoints (a real run directory, then damaged)
      {"checkpoint_truncated", "train --resume {ws}/run", "learner.pt is truncated",
       broken_run([](const fs::path& run) { truncate_half(run / "checkpoints/latest/learner.pt"); })},
      {"checkpoint_flipped_byte", kEval + "--policy {ws}/run", "agent.json is corrupt",
       broken_run([](const fs::path& run) { flip_middle_byte(run / "checkpoints/latest/agent.json"); })},
      {"checkpoint_without_manifest", kEval + "--policy {ws}/run", "manifest.json is missing",
       broken_run([](const fs::path& run) { fs::remove(run / "checkpoints/latest/manifest.json"); })},
      {"checkpoint_manifest_garbage", kEval + "--policy {ws}/run", "manifest.json is corrupt",
       broken_run([](const fs::path& run) { write_text(run / "checkpoints/latest/manifest.json", "{\"files\": ["); })},
      {"checkpoint_manifest_wrong_types", kEval + "--policy {ws}/run", "manifest.json",
       broken_run([](const fs::path& run) {
         write_text(run / "checkpoints/latest/manifest.json",
                    R"({"format": "etank-checkpoint-1", "files": {"learner.pt": 12, "agent.json": "x"}})");
       })},
      {"checkpoint_escaping_file_name", kEval + "--policy {ws}/run", "manifest.json",
       broken_run([](const fs::path& run) {
         write_text(run / "checkpoints/latest/manifest.json",
                    R"({"format": "etank-checkpoint-1", "files": {"/etc/hostname": {"bytes": 1, "fnv1a64": "0"}}})");
       })},
      {"checkpoint_other_network_shape", kEval + "--policy {ws}/run", "has shape",
       broken_run([](const fs::path& run) {
         config::TrainConfig wider = tiny_train_config();
         wider.sac.hidden_layers = {16};
         write_text(run / "config.yaml", config::to_yaml(wider));
       })},
      {"checkpoint_for_other_env", kEval + "--env door --policy {ws}/run", "has shape",
       broken_run([](const fs::path&) {})},
      // TorchScript files
      {"torchscript_missing", kEval + "--policy torchscript:{ws}/none.pt", "none.pt"},
      {"torchscript_garbage", kEval + "--policy torchscript:{ws}/policy.pt", "policy.pt",
       file("policy.pt", "this is not a zip archive")},
      {"torchscript_empty", kEval + "--policy torchscript:{ws}/policy.pt", "policy.pt", file("policy.pt", "")},
      {"torchscript_wrong_output_size", kEval + "--policy torchscript:{ws}/policy.pt", "policy.pt",
       torchscript("return x")},
      {"torchscript_forward_fails", kEval + "--policy torchscript:{ws}/policy.pt", "policy.pt",
       torchscript("return x.view(7, 7)")},
      // The interpreter's first line says only that an operation failed: the message must carry the cause.
      {"torchscript_wrong_input_size", kEval + "--policy torchscript:{ws}/policy.pt",
       "shapes cannot be multiplied (1x3 and 5x1)", torchscript("return torch.mm(x, torch.ones([5, 1]))")},
      // Environment actions: a policy whose actions are not finite never reaches the physics.
      {"action_nan", kEval + "--policy torchscript:{ws}/policy.pt", "nan",
       torchscript("return torch.full_like(x[..., 0:1], float('nan'))")},
      {"action_inf", kEval + "--policy torchscript:{ws}/policy.pt", "inf",
       torchscript("return torch.full_like(x[..., 0:1], float('inf'))")},
  };
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, FailsWithOneLineAndLeavesNothingBehind) {
  const BadInput& input = GetParam();
  const fs::path ws = fresh_directory(input.name);
  if (input.prepare) input.prepare(ws);
  const auto before = snapshot(ws);
  const std::string command = "cd " + ws.string() + " && " + substitute(input.environment, ws) +
                              " timeout -k 5 120 " + etank::test::etank_binary() + " " + substitute(input.arguments, ws);
  const CommandResult result = run_command(command);
  EXPECT_NE(result.exit_code, 124) << "hung: " << command;
  EXPECT_LT(result.exit_code, 128) << "crashed: " << command << "\n" << result.output;
  EXPECT_EQ(result.exit_code, 2) << command << "\n" << result.output;
  EXPECT_EQ(line_count(result.output), 1u) << command << "\n" << result.output;
  EXPECT_NE(result.output.find(input.expected_message), std::string::npos)
      << "expected '" << input.expected_message << "' in: " << result.output;
  EXPECT_EQ(result.output.find("internal error"), std::string::npos) << result.output;
  const auto after = snapshot(ws);
  for (const auto& [path, content] : after)
    EXPECT_TRUE(before.count(path) && before.at(path) == content) << "new or rewritten: " << path;
  for (const auto& [path, content] : before) EXPECT_TRUE(after.count(path)) << "removed: " << path;
  if (!HasFailure()) fs::remove_all(ws);
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInputTest, ::testing::ValuesIn(bad_inputs()),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

TEST(BadInputTable, HasAtLeastFortyDistinctCases) {
  std::set<std::string> names;
  for (const auto& input : bad_inputs()) EXPECT_TRUE(names.insert(input.name).second) << input.name;
  EXPECT_GE(names.size(), 40u);
}

}  // namespace
}  // namespace etank::testing_support
