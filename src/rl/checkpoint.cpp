#include "rl/checkpoint.hpp"

#include <caffe2/serialize/inline_container.h>
#include <caffe2/serialize/read_adapter_interface.h>
#include <torch/csrc/jit/serialization/unpickler.h>
#include <torch/torch.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/error.hpp"
#include "io/output_dir.hpp"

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

// Reads a string in place.
class BytesReader final : public std::streambuf {
 public:
  explicit BytesReader(std::string& bytes) { setg(bytes.data(), bytes.data(), bytes.data() + bytes.size()); }
};

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw CheckpointDamaged(
        fmt::format("checkpoint {}: cannot read {}", path.parent_path().string(), path.filename().string()));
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

std::string learner_bytes(const Learner& learner) {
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

// libtorch 1.13's Unpickler trusts its stream. A forged string length is allocated (and zeroed) before it is
// read: a 10 kB learner.pt asked for ~4 GB (ASan: out-of-memory in Unpickler::readBytes, found by AFL++), a
// forged memo id grows the memo table to that size, and an op on too short a stack or without a MARK
// indexes past the unpickler's vectors. So the opcodes are walked first, as Python's unpickler would run
// them: only those libtorch's unpickler knows, every argument inside the pickle, memo ids in sequence, and
// each op finds the items it takes above the innermost MARK. A pickle that passes makes no allocation
// larger than itself and no access outside the unpickler's stack.
bool pickle_is_well_formed(std::string_view pickle) {
  std::size_t at = 0, depth = 0, memo_size = 0;
  std::vector<std::size_t> marks;
  auto has = [&](std::size_t n) { return pickle.size() - at >= n; };
  auto little_endian = [&](std::size_t n) {  // reads n argument bytes (has(n) checked by the caller)
    std::uint64_t value = 0;
    for (std::size_t i = 0; i < n; ++i) value |= std::uint64_t{static_cast<unsigned char>(pickle[at + i])} << (8 * i);
    at += n;
    return value;
  };
  auto items = [&] { return depth - (marks.empty() ? 0 : marks.back()); };  // above the innermost MARK
  auto take = [&](std::size_t n) {  // an op pops n and pushes one
    if (items() < n) return false;
    depth = depth - n + 1;
    return true;
  };
  // Pops to the innermost MARK and pushes `keep` (0 or 1) items; with keep 0 (APPENDS, SETITEMS) the
  // container is the item below the MARK. `pairs`: keys and values (DICT, SETITEMS).
  auto close_mark = [&](bool pairs, std::size_t keep) {
    if (marks.empty() || (pairs && items() % 2 != 0) || (keep == 0 && marks.back() == 0)) return false;
    depth = marks.back() + keep;
    marks.pop_back();
    return true;
  };
  auto line = [&] {  // GLOBAL's module and name lines
    const std::size_t end = pickle.find('\n', at);
    if (end == std::string_view::npos) return false;
    at = end + 1;
    return true;
  };
  if (pickle.size() < 2 || pickle[0] != '\x80') return false;  // PROTO
  at = 2;
  while (at < pickle.size()) {
    const auto op = static_cast<unsigned char>(pickle[at++]);
    bool ok = true;
    switch (op) {
      case '.': return depth == 1;  // STOP: one value
      case '(': marks.push_back(depth); break;  // MARK
      case ']': case ')': case '}': case 'N': case 0x88: case 0x89: ++depth; break;  // empties, None, bools
      case 'K': case 'h': ok = has(1); at += 1; ++depth; break;                         // BININT1, BINGET
      case 'M': ok = has(2); at += 2; ++depth; break;                                  // BININT2
      case 'J': case 'j': ok = has(4); at += 4; ++depth; break;                         // BININT, LONG_BINGET
      case 'G': ok = has(8); at += 8; ++depth; break;                                  // BINFLOAT
      case 0x8a: ok = has(9) && pickle[at] == 8; at += 9; ++depth; break;               // LONG1 (8 bytes only)
      case 'X': {                                                                      // BINUNICODE
        ok = has(4);
        if (!ok) break;
        const std::uint64_t length = little_endian(4);
        ok = has(length);
        at += ok ? length : 0;
        ++depth;
        break;
      }
      case 'q': case 'r': {  // BINPUT, LONG_BINPUT: memoises the top item
        const std::size_t width = op == 'q' ? 1 : 4;
        ok = has(width) && items() >= 1;
        if (!ok) break;
        const std::uint64_t id = little_endian(width);
        ok = id <= memo_size;
        if (id == memo_size) ++memo_size;
        break;
      }
      case 0x85: ok = take(1); break;  // TUPLE1
      case 0x86: ok = take(2); break;  // TUPLE2
      case 0x87: ok = take(3); break;  // TUPLE3
      case 'Q': ok = take(1); break;   // BINPERSID
      case 'R': case 'b': ok = items() >= 2; depth -= ok ? 1 : 0; break;  // REDUCE, BUILD
      case 0x81: ok = items() >= 1; depth -= ok ? 1 : 0; break;           // NEWOBJ
      case 'c': ok = line() && line(); ++depth; break;                    // GLOBAL
      case 't': case 'l': ok = close_mark(false, 1); break;               // TUPLE, LIST
      case 'd': ok = close_mark(true, 1); break;                          // DICT
      case 'e': ok = close_mark(false, 0); break;                         // APPENDS (onto the list below)
      case 'u': ok = close_mark(true, 0); break;                          // SETITEMS (into the dict below)
      default: return false;  // an op libtorch's unpickler does not know
    }
    if (!ok || at > pickle.size()) return false;
  }
  return false;  // no STOP
}

// What torch::pickle_load does (archive "data", no prefixes: torch::jit::readArchiveAndTensors), through
// the bounded reader, with the pickle checked first and each tensor's real stored bytes kept: the
// unpickler sizes a storage from the element count the pickle states, not from the record behind it, so
// a pickle that names a 4-byte record for a 48-byte tensor made copy_ read past the record.
struct LoadedPickle {
  c10::IValue value;
  std::map<const void*, std::size_t> record_bytes;  // storage data -> bytes actually read for it
};

LoadedPickle pickle_load_checked(const std::string& bytes) {
  caffe2::serialize::PyTorchStreamReader reader(std::make_shared<BoundedReader>(bytes));
  const auto [pickle_data, pickle_size] = reader.getRecord("data.pkl");
  const std::string_view pickle(static_cast<const char*>(pickle_data.get()), pickle_size);
  if (!pickle_is_well_formed(pickle)) throw std::invalid_argument("malformed pickle");
  LoadedPickle loaded;
  std::size_t position = 0;
  auto read_pickle = [&](char* buffer, std::size_t n) -> std::size_t {
    n = std::min(n, pickle.size() - position);
    std::memcpy(buffer, pickle.data() + position, n);
    position += n;
    return n;
  };
  auto read_record = [&](const std::string& name) {
    auto [data, size] = reader.getRecord("data/" + name);
    loaded.record_bytes[data.get()] = size;
    return std::move(data);
  };
  torch::jit::Unpickler unpickler(read_pickle, nullptr, nullptr, read_record, c10::nullopt);
  unpickler.set_version(reader.version());
  loaded.value = unpickler.parse_ivalue();
  return loaded;
}

std::map<std::string, torch::Tensor> learner_state_from(const std::string& bytes, const fs::path& directory) {
  const std::string unreadable =
      fmt::format("checkpoint {}: learner.pt is not a readable tensor archive", directory.string());
  try {
    const LoadedPickle loaded = pickle_load_checked(bytes);
    std::map<std::string, torch::Tensor> state;
    for (const auto& entry : loaded.value.toGenericDict()) {
      const torch::Tensor tensor = entry.value().toTensor();
      // The whole storage, not only the tensor's view of it, must lie in the bytes read for it. (The key is
      // not named: a forged one may hold anything, a newline too.)
      const auto record = loaded.record_bytes.find(tensor.storage().data());
      if (record == loaded.record_bytes.end() || tensor.storage().nbytes() > record->second)
        throw UserError(unreadable + " (a tensor claims more data than it stores)");
      state[entry.key().toStringRef()] = tensor;
    }
    return state;
  } catch (const UserError&) {
    throw;
  } catch (const std::exception&) {  // c10::Error, and std::out_of_range from the unpickler (found by fuzzing)
    throw UserError(unreadable);
  }
}

}  // namespace

namespace {

// Writes the checkpoint's files into `staging` and its manifest last.
void write_checkpoint_files(const fs::path& staging, const SacAgent& agent, const json& trainer_state,
                            const ReplayBuffer* buffer) {
  std::map<std::string, std::string> files;
  files["learner.pt"] = learner_bytes(agent.learner());
  json agent_json = {{"observations", stats_json(agent.observations().stats())},
                     {"rewards", stats_json(agent.rewards().stats())},
                     {"running_return", agent.rewards().running_return()},
                     {"learner", config::to_string(agent.learner().kind())},  // informative: both read learner.pt
                     {"trainer", trainer_state}};
  files["agent.json"] = agent_json.dump(1);
  if (buffer) {
    std::ostringstream bytes;
    buffer->write(bytes);
    files["buffer.bin"] = std::move(bytes).str();
  }
  json manifest = {{"format", kCheckpointFormat}, {"files", json::object()}};
  for (const auto& [name, bytes] : files) {
    io::write_file_atomic(staging / name, bytes);
    manifest["files"][name] = {{"bytes", bytes.size()}, {"fnv1a64", fmt::format("{:016x}", fnv1a64(bytes))}};
  }
  io::write_file_atomic(staging / "manifest.json", manifest.dump(1));
}

}  // namespace

fs::path previous_checkpoint(const fs::path& directory) { return directory.parent_path() / "previous"; }

void save_checkpoint(const fs::path& directory, const SacAgent& agent, const json& trainer_state,
                     const ReplayBuffer* buffer, KeepPrevious keep_previous) {
  const fs::path staging = directory.parent_path() / ("." + directory.filename().string() + ".staging");
  std::error_code error;
  fs::remove_all(staging, error);
  fs::create_directories(staging, error);
  if (error) throw UserError(fmt::format("checkpoint {}: cannot create {}: {}", directory.string(), staging.string(), error.message()));
  try {
    write_checkpoint_files(staging, agent, trainer_state, buffer);
  } catch (const io::WriteError& failure) {
    fs::remove_all(staging, error);  // gives back the space a full disk needs for anything else
    throw io::WriteError(failure.path(), failure.cause(),
                         fmt::format("checkpoint {}: cannot write {}: {}", directory.string(),
                                     failure.path().filename().string(), failure.cause()));
  }
  // Its atomic writes synced the staging directory; the swap never leaves --resume without a checkpoint.
  if (keep_previous == KeepPrevious::yes)
    io::rotate_directory_into_place(staging, directory, previous_checkpoint(directory), "checkpoint");
  else
    io::swap_directory_into_place(staging, directory, "checkpoint");
}

bool checkpoint_has_buffer(const fs::path& directory) { return fs::exists(directory / "buffer.bin"); }

json load_checkpoint(const fs::path& directory, SacAgent& agent, ReplayBuffer* buffer) {
  const std::string where = directory.string();
  if (!fs::is_directory(directory)) throw CheckpointDamaged(fmt::format("checkpoint {}: no such directory", where));
  if (!fs::exists(directory / "manifest.json"))
    throw CheckpointDamaged(fmt::format("checkpoint {}: manifest.json is missing (incomplete or not a checkpoint)", where));
  json manifest;
  try {
    manifest = json::parse(read_bytes(directory / "manifest.json"));
  } catch (const json::exception&) {
    throw CheckpointDamaged(fmt::format("checkpoint {}: manifest.json is corrupt", where));
  }
  // Types are checked before use: nlohmann's value()/get() throw json::type_error on a mismatch.
  if (!manifest.is_object() || !manifest.contains("format") || manifest["format"] != kCheckpointFormat ||
      !manifest.contains("files") || !manifest["files"].is_object())
    throw CheckpointDamaged(fmt::format("checkpoint {}: manifest.json is not an {} manifest", where, kCheckpointFormat));

  std::map<std::string, std::string> files;
  for (const auto& [name, entry] : manifest["files"].items()) {
    // Only the checkpoint's own files: a name like "/dev/zero" or "../x" must not be opened.
    if (name != "learner.pt" && name != "agent.json" && name != "buffer.bin")
      throw CheckpointDamaged(fmt::format("checkpoint {}: manifest.json lists an unknown file '{}'", where, name));
    if (!entry.is_object() || !entry.contains("bytes") || !entry["bytes"].is_number_unsigned() ||
        !entry.contains("fnv1a64") || !entry["fnv1a64"].is_string())
      throw CheckpointDamaged(fmt::format("checkpoint {}: manifest.json has a malformed entry for {}", where, name));
    if (name == "buffer.bin" && !buffer) continue;
    const std::string bytes = read_bytes(directory / name);
    const std::uint64_t expected_size = entry.value("bytes", std::uint64_t{0});
    const std::string expected_hash = entry.value("fnv1a64", "");
    if (bytes.size() != expected_size)
      throw CheckpointDamaged(fmt::format("checkpoint {}: {} is truncated or altered ({} bytes, the manifest says {})", where,
                                  name, bytes.size(), expected_size));
    if (fmt::format("{:016x}", fnv1a64(bytes)) != expected_hash)
      throw CheckpointDamaged(fmt::format("checkpoint {}: {} is corrupt (checksum mismatch)", where, name));
    files[name] = std::move(bytes);
  }
  for (const char* required : {"learner.pt", "agent.json"})
    if (!files.count(required)) throw CheckpointDamaged(fmt::format("checkpoint {}: the manifest lists no {}", where, required));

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
      BytesReader bytes(files["buffer.bin"]);  // not an istringstream: no second copy of a large buffer
      std::istream in(&bytes);
      buffer->read(in);
    }
    return agent_json.at("trainer");
  } catch (const json::exception& error) {
    throw UserError(fmt::format("checkpoint {}: agent.json lacks an entry ({})", where, error.what()));
  }
}

}  // namespace etank::rl
