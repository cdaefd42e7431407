#include "runtime/memory.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace etank::runtime {
namespace fs = std::filesystem;
namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// "MemAvailable:   22990000 kB" → bytes; 0 when absent.
std::uint64_t meminfo_field(const std::string& meminfo, const std::string& field) {
  const auto at = meminfo.find(field + ":");
  if (at == std::string::npos) return 0;
  std::istringstream line(meminfo.substr(at + field.size() + 1));
  std::uint64_t kib = 0;
  line >> kib;
  return kib * 1024;
}

// A cgroup file's number; UINT64_MAX for "max" and cgroup v1's "no limit" (a page-rounded INT64_MAX).
std::uint64_t limit_value(const fs::path& path) {
  std::ifstream in(path);
  std::string text;
  if (!(in >> text) || text == "max") return UINT64_MAX;
  try {
    const std::uint64_t value = std::stoull(text);
    return value >= (std::uint64_t{1} << 62) ? UINT64_MAX : value;
  } catch (const std::exception&) {
    return UINT64_MAX;
  }
}

std::uint64_t usage_value(const fs::path& path) {
  const std::uint64_t value = limit_value(path);
  return value == UINT64_MAX ? 0 : value;
}

// The tightest cgroup level above this process: the one whose limit leaves the least room.
void read_cgroup(MemorySources& sources) {
  std::istringstream lines(read_text("/proc/self/cgroup"));
  for (std::string line; std::getline(lines, line);) {
    // v2: "0::/path"; v1: "N:memory:/path" (possibly among other controllers, "N:cpu,memory:/path").
    const auto first = line.find(':'), second = line.find(':', first + 1);
    if (first == std::string::npos || second == std::string::npos) continue;
    const std::string controllers = line.substr(first + 1, second - first - 1);
    const fs::path group = line.substr(second + 1);
    const bool v2 = controllers.empty();
    if (!v2 && ("," + controllers + ",").find(",memory,") == std::string::npos) continue;
    const fs::path root = v2 ? fs::path("/sys/fs/cgroup") : fs::path("/sys/fs/cgroup/memory");
    for (fs::path level = group; ; level = level.parent_path()) {
      const fs::path directory = root / level.relative_path();
      const fs::path limit_file = directory / (v2 ? "memory.max" : "memory.limit_in_bytes");
      const std::uint64_t limit = limit_value(limit_file);
      const std::uint64_t usage = usage_value(directory / (v2 ? "memory.current" : "memory.usage_in_bytes"));
      const std::uint64_t room = limit > usage ? limit - usage : 0;
      const std::uint64_t best = sources.cgroup_limit > sources.cgroup_usage ? sources.cgroup_limit - sources.cgroup_usage : 0;
      if (limit != UINT64_MAX && room < best) {
        sources.cgroup_limit = limit;
        sources.cgroup_usage = usage;
        sources.cgroup_file = limit_file.string();
      }
      if (level == level.root_path() || level.empty() || !level.has_relative_path()) break;
    }
  }
}

// Slurm's environment in MB (its --mem units): per node, or per CPU times the CPUs on this node.
void read_slurm(MemorySources& sources) {
  const auto number = [](const char* name) -> std::uint64_t {
    const char* text = std::getenv(name);
    return text ? std::strtoull(text, nullptr, 10) : 0;
  };
  if (const std::uint64_t per_node = number("SLURM_MEM_PER_NODE"); per_node > 0) {
    sources.slurm_limit_bytes = per_node << 20;
    sources.slurm_variable = fmt::format("SLURM_MEM_PER_NODE={} MB", per_node);
  } else if (const std::uint64_t per_cpu = number("SLURM_MEM_PER_CPU"); per_cpu > 0) {
    const std::uint64_t cpus = std::max<std::uint64_t>(1, number("SLURM_CPUS_ON_NODE"));
    sources.slurm_limit_bytes = (per_cpu * cpus) << 20;
    sources.slurm_variable = fmt::format("SLURM_MEM_PER_CPU={} MB × SLURM_CPUS_ON_NODE={}", per_cpu, cpus);
  }
}

std::uint64_t resident_bytes() {
  return meminfo_field(read_text("/proc/self/status"), "VmRSS");  // same "NAME: N kB" form
}

}  // namespace

std::string format_bytes(std::uint64_t bytes) {
  const double value = static_cast<double>(bytes);
  if (value >= 1024.0 * 1024 * 1024) return fmt::format("{:.1f} GiB", value / (1024.0 * 1024 * 1024));
  if (value >= 1024.0 * 1024) return fmt::format("{:.0f} MiB", value / (1024.0 * 1024));
  return fmt::format("{:.0f} KiB", value / 1024.0);
}

MemoryAvailable smallest_available(const MemorySources& s) {
  MemoryAvailable smallest;
  const auto consider = [&](std::uint64_t bytes, std::string source) {
    if (!smallest.known || bytes < smallest.bytes) smallest = {bytes, std::move(source), true};
  };
  if (const std::uint64_t machine = meminfo_field(s.meminfo, "MemAvailable"); machine > 0)
    consider(machine, "MemAvailable in /proc/meminfo");
  if (s.cgroup_limit != UINT64_MAX)
    consider(s.cgroup_limit > s.cgroup_usage ? s.cgroup_limit - s.cgroup_usage : 0,
             fmt::format("the cgroup limit {} less its use {} ({})", format_bytes(s.cgroup_limit),
                         format_bytes(s.cgroup_usage), s.cgroup_file));
  if (s.slurm_limit_bytes > 0)
    consider(s.slurm_limit_bytes > s.resident_bytes ? s.slurm_limit_bytes - s.resident_bytes : 0,
             fmt::format("the Slurm job's memory, {} ({}), less this process's {}", format_bytes(s.slurm_limit_bytes),
                         s.slurm_variable, format_bytes(s.resident_bytes)));
  return smallest;
}

MemoryAvailable available_memory() {
  MemorySources sources;
  sources.meminfo = read_text("/proc/meminfo");
  read_cgroup(sources);
  read_slurm(sources);
  sources.resident_bytes = resident_bytes();
  return smallest_available(sources);
}

}  // namespace etank::runtime
