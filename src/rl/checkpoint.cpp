#include "rl/checkpoint.hpp"

#include <caffe2/serialize/inline_container.h>
#include <caffe2/serialize/read_adapter_interface.h>
#include <torch/csrc/jit/serialization/import_read.h>
#include <torch/torch.h>

#include <fmt/format.h>

#include <fcntl.h>
#include <stdio.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/error.hpp"

namespace etank::rl {
namespace fs = std::filesystem;
using nlohmann::json;
namespace {

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t hash = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(fmt::format("checkpoint {}: cannot read {}", path.parent_path().string(), path.filename().string()));
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

json stats_json(const RunningMeanStd& stats) { return {{"mean", stats.mean}, {"var", stats.var}, {"count", stats.count}}; }

void stats_from(const json& j, RunningMeanStd& stats, const std::string& what) {
  const auto mean = j.at("mean").get<std::vector<double>>();
  const auto var = j.at("var").get<std::vector<double>>();
  if (mean.size() != stats.mean.size() || var.size() != stats.var.size())
    throw UserError(fmt::format("checkpoint: {} statistics have {} entries, this run needs {}", what, mean.size(),
                                stats.mean.size()));
  stats.mean = mean;
  stats.var = var;
  stats.count = j.at("count").get<double>();
}

std::string learner_bytes(const SacLearner& learner) {
  c10::Dict<std::string, torch::Tensor> dict;
  for (const auto& [name, tensor] : learner.state()) dict.insert(name, tensor.detach().clone());
  const std::vector<char> bytes = torch::pickle_save(c10::IValue(dict));
  return std::string(bytes.begin(), bytes.end());
}

// torch::pickle_load's own reader (libtorch 1.13) copies n bytes from any position without a bounds check, so
// a malformed archive makes miniz read outside the buffer (ASan: heap-buffer-overflow / use-after-free in
// mz_zip_reader_init, found by the checkpoint mutations). This reader clamps: miniz sees a short read and
// refuses the archive with a c10::Error.
class BoundedReader final : public caffe2::serialize::ReadAdapterInterface {
 public:
  explicit BoundedReader(const std::string& bytes) : bytes_(bytes) {}
  size_t size() const override { return bytes_.size(); }
  size_t read(uint64_t pos, void* buf, size_t n, const char* /*what*/ = "") const override {
    if (pos >= bytes_.size()) return 0;
    n = std::min<size_t>(n, bytes_.size() - pos);
    std::memcpy(buf, bytes_.data() + pos, n);
    return n;
  }

 private:
  const std::string& bytes_;
};

// What torch::pickle_load does (archive "data", no prefixes), with the bounded reader.
c10::IValue pickle_load_bounded(const std::string& bytes) {
  caffe2::serialize::PyTorchStreamReader reader(std::make_shared<BoundedReader>(bytes));
  return torch::jit::readArchiveAndTensors("data", "", "", c10::nullopt, c10::nullopt, c10::nullopt, reader);
}

std::map<std::string, torch::Tensor> learner_state_from(const std::string& bytes, const fs::path& directory) {
  try {
    const c10::IValue value = pickle_load_bounded(bytes);
    std::map<std::string, torch::Tensor> state;
    for (const auto& entry : value.toGenericDict()) state[entry.key().toStringRef()] = entry.value().toTensor();
    return state;
  } catch (const std::exception&) {  // c10::Error, and std::out_of_range from the unpickler (found by fuzzing)
    throw UserError(fmt::format("checkpoint {}: learner.pt is not a readable tensor archive", directory.string()));
  }
}

// Swaps `staging` in as `destination`. With an old checkpoint there, renameat2(RENAME_EXCHANGE) swaps the
// two directories in one step: two renames (old aside, new in) would leave no `destination` at all if the
// process were killed between them, and --resume would find no checkpoint. The old one, now at `staging`,
// is removed afterwards (a kill before that leaves a stale staging directory the next save clears).
void swap_in(const fs::path& staging, const fs::path& destination) {
  std::error_code error;
  if (fs::exists(destination)) {
    if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, destination.c_str(), RENAME_EXCHANGE) != 0)
      throw UserError(fmt::format("checkpoint {}: cannot swap the new one in: {}", destination.string(),
                                  std::strerror(errno)));
    fs::remove_all(staging, error);
    return;
  }
  fs::rename(staging, destination, error);
  if (error) throw UserError(fmt::format("checkpoint {}: cannot move the new one in: {}", destination.string(), error.message()));
}

}  // namespace

void save_checkpoint(const fs::path& directory, const SacAgent& agent, const json& trainer_state,
                     const ReplayBuffer* buffer) {
  const fs::path staging = directory.parent_path() / ("." + directory.filename().string() + ".staging");
  std::error_code error;
  fs::remove_all(staging, error);
  fs::create_directories(staging, error);
  if (error) throw UserError(fmt::format("checkpoint {}: cannot create {}: {}", directory.string(), staging.string(), error.message()));

  std::map<std::string, std::string> files;
  files["learner.pt"] = learner_bytes(agent.learner());
  json agent_json = {{"observations", stats_json(agent.observations().stats())},
                     {"rewards", stats_json(agent.rewards().stats())},
                     {"running_return", agent.rewards().running_return()},
                     {"trainer", trainer_state}};
  files["agent.json"] = agent_json.dump(1);
  if (buffer) {
    std::ostringstream bytes;
    buffer->write(bytes);
    files["buffer.bin"] = bytes.str();
  }
  json manifest = {{"format", kCheckpointFormat}, {"files", json::object()}};
  for (const auto& [name, bytes] : files) {
    io::write_file_atomic(staging / name, bytes);
    manifest["files"][name] = {{"bytes", bytes.size()}, {"fnv1a64", fmt::format("{:016x}", fnv1a64(bytes))}};
  }
  io::write_file_atomic(staging / "manifest.json", manifest.dump(1));
  swap_in(staging, directory);
}

bool checkpoint_has_buffer(const fs::path& directory) { return fs::exists(directory / "buffer.bin"); }

json load_checkpoint(const fs::path& directory, SacAgent& agent, ReplayBuffer* buffer) {
  const std::string where = directory.string();
  if (!fs::is_directory(directory)) throw UserError(fmt::format("checkpoint {}: no such directory", where));
  if (!fs::exists(directory / "manifest.json"))
    throw UserError(fmt::format("checkpoint {}: manifest.json is missing (incomplete or not a checkpoint)", where));
  json manifest;
  try {
    manifest = json::parse(read_bytes(directory / "manifest.json"));
  } catch (const json::exception&) {
    throw UserError(fmt::format("checkpoint {}: manifest.json is corrupt", where));
  }
  // Types are checked before use: nlohmann's value()/get() throw json::type_error on a mismatch.
  if (!manifest.is_object() || !manifest.contains("format") || manifest["format"] != kCheckpointFormat ||
      !manifest.contains("files") || !manifest["files"].is_object())
    throw UserError(fmt::format("checkpoint {}: manifest.json is not an {} manifest", where, kCheckpointFormat));

  std::map<std::string, std::string> files;
  for (const auto& [name, entry] : manifest["files"].items()) {
    // Only the checkpoint's own files: a name like "/dev/zero" or "../x" must not be opened.
    if (name != "learner.pt" && name != "agent.json" && name != "buffer.bin")
      throw UserError(fmt::format("checkpoint {}: manifest.json lists an unknown file '{}'", where, name));
    if (!entry.is_object() || !entry.contains("bytes") || !entry["bytes"].is_number_unsigned() ||
        !entry.contains("fnv1a64") || !entry["fnv1a64"].is_string())
      throw UserError(fmt::format("checkpoint {}: manifest.json has a malformed entry for {}", where, name));
    if (name == "buffer.bin" && !buffer) continue;
    const std::string bytes = read_bytes(directory / name);
    const std::uint64_t expected_size = entry.value("bytes", std::uint64_t{0});
    const std::string expected_hash = entry.value("fnv1a64", "");
    if (bytes.size() != expected_size)
      throw UserError(fmt::format("checkpoint {}: {} is truncated or altered ({} bytes, the manifest says {})", where,
                                  name, bytes.size(), expected_size));
    if (fmt::format("{:016x}", fnv1a64(bytes)) != expected_hash)
      throw UserError(fmt::format("checkpoint {}: {} is corrupt (checksum mismatch)", where, name));
    files[name] = bytes;
  }
  for (const char* required : {"learner.pt", "agent.json"})
    if (!files.count(required)) throw UserError(fmt::format("checkpoint {}: the manifest lists no {}", where, required));

  try {
    agent.learner().load_state(learner_state_from(files["learner.pt"], directory));
  } catch (const c10::Error&) {  // e.g. a generator state of the wrong type
    throw UserError(fmt::format("checkpoint {}: learner.pt holds tensors this learner cannot take", where));
  }
  try {
    const json agent_json = json::parse(files["agent.json"]);
    stats_from(agent_json.at("observations"), agent.observations().stats(), "observation");
    stats_from(agent_json.at("rewards"), agent.rewards().stats(), "reward");
    agent.rewards().set_running_return(agent_json.at("running_return").get<double>());
    if (buffer && files.count("buffer.bin")) {
      std::istringstream in(files["buffer.bin"]);
      buffer->read(in);
    }
    return agent_json.at("trainer");
  } catch (const json::exception& error) {
    throw UserError(fmt::format("checkpoint {}: agent.json lacks an entry ({})", where, error.what()));
  }
}

}  // namespace etank::rl
