#pragma once
// Harness for rl::load_checkpoint. Input: the bytes of learner.pt, agent.json, buffer.bin and (optionally)
// manifest.json, separated by kCheckpointPartSeparator. Without a manifest part the harness writes one that
// matches the other parts (sizes and FNV-1a checksums), so mutations reach the tensor unpickler, the JSON
// reader and the replay-buffer reader instead of stopping at the checksum; with one, the fuzzed manifest
// itself is under test. Checks: only UserError escapes.
#include <fmt/format.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "config/train_config.hpp"
#include "fuzz/fuzz_contract.hpp"
#include "rl/agent.hpp"
#include "rl/checkpoint.hpp"
#include "rl/replay_buffer.hpp"

namespace etank::fuzzing {

inline constexpr std::string_view kCheckpointPartSeparator = "\n--etank-part--\n";
inline constexpr std::array<const char*, 4> kCheckpointPartFiles = {"learner.pt", "agent.json", "buffer.bin",
                                                                    "manifest.json"};

// A tiny agent (3 observations, 1 action, one hidden layer of 4) and buffer, made once per process.
struct CheckpointHarness {
  static constexpr std::size_t kObservationSize = 3, kActionSize = 1, kBufferCapacity = 8;
  static config::TrainConfig tiny_config() {
    config::TrainConfig config;
    config.sac.hidden_layers = {4};
    config.sac.batch_size = 2;
    config.sac.buffer_capacity = kBufferCapacity;
    return config;
  }
  std::filesystem::path directory =
      std::filesystem::temp_directory_path() / fmt::format("etank-fuzz-checkpoint-{}", ::getpid());
  rl::SacAgent agent{tiny_config(), kObservationSize, kActionSize, 1};
  rl::ReplayBuffer buffer{kBufferCapacity, kObservationSize, kActionSize};
  CheckpointHarness() { std::filesystem::create_directories(directory); }
  ~CheckpointHarness() {
    std::error_code ignored;
    std::filesystem::remove_all(directory, ignored);
  }
  static CheckpointHarness& instance() {
    static CheckpointHarness harness;
    return harness;
  }
};

inline std::uint64_t manifest_checksum(std::string_view bytes) {  // FNV-1a 64, as rl/checkpoint.cpp
  std::uint64_t hash = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

inline std::vector<std::string_view> split_checkpoint_parts(std::string_view input) {
  std::vector<std::string_view> parts;
  while (parts.size() + 1 < kCheckpointPartFiles.size()) {
    const std::size_t at = input.find(kCheckpointPartSeparator);
    if (at == std::string_view::npos) break;
    parts.push_back(input.substr(0, at));
    input.remove_prefix(at + kCheckpointPartSeparator.size());
  }
  parts.push_back(input);
  return parts;
}

inline void write_bytes(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::string matching_manifest(const std::vector<std::string_view>& parts) {
  nlohmann::json manifest = {{"format", rl::kCheckpointFormat}, {"files", nlohmann::json::object()}};
  for (std::size_t i = 0; i < parts.size() && i < 3; ++i)
    manifest["files"][kCheckpointPartFiles[i]] = {
        {"bytes", parts[i].size()}, {"fnv1a64", fmt::format("{:016x}", manifest_checksum(parts[i]))}};
  return manifest.dump();
}

// A seed input from a real save_checkpoint of the harness's agent and a buffer of three transitions.
inline std::string checkpoint_seed_input() {
  CheckpointHarness& h = CheckpointHarness::instance();
  rl::ReplayBuffer buffer{CheckpointHarness::kBufferCapacity, CheckpointHarness::kObservationSize,
                          CheckpointHarness::kActionSize};
  const std::vector<double> observation(CheckpointHarness::kObservationSize, 0.25);
  const std::vector<double> action(CheckpointHarness::kActionSize, -0.5);
  for (int i = 0; i < 3; ++i) buffer.add({observation, action, 1.0 + i, observation, i == 2, false});
  const std::filesystem::path saved = h.directory / "seed";
  rl::save_checkpoint(saved, h.agent, nlohmann::json{{"epoch", 1}}, &buffer);
  std::string seed;
  for (std::size_t i = 0; i < 3; ++i) {
    std::ifstream in(saved / kCheckpointPartFiles[i], std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (i > 0) seed += kCheckpointPartSeparator;
    seed += bytes.str();
  }
  return seed;
}

// Writes the input's parts as a checkpoint directory and loads it (UserError if it is refused).
inline void load_checkpoint_input(std::string_view input) {
  CheckpointHarness& h = CheckpointHarness::instance();
  const std::vector<std::string_view> parts = split_checkpoint_parts(input);
  for (const char* name : kCheckpointPartFiles) std::filesystem::remove(h.directory / name);
  for (std::size_t i = 0; i < parts.size(); ++i) write_bytes(h.directory / kCheckpointPartFiles[i], parts[i]);
  if (parts.size() < kCheckpointPartFiles.size())
    write_bytes(h.directory / "manifest.json", matching_manifest(parts));
  rl::load_checkpoint(h.directory, h.agent, &h.buffer);
}

inline void check_checkpoint_input(std::string_view input) {
  expect_success_or_user_error([&] { load_checkpoint_input(input); });
}

}  // namespace etank::fuzzing
