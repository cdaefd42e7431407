#pragma once
// How much memory this process may still take before something kills it: the smallest of what the machine
// has available (MemAvailable in /proc/meminfo), what its cgroup still allows (memory.max − memory.current,
// at every level up to the root; cgroup v1's limit_in_bytes − usage_in_bytes) and what the Slurm job asked for
// (--mem / --mem-per-cpu, seen as SLURM_MEM_PER_NODE or SLURM_MEM_PER_CPU × SLURM_CPUS_ON_NODE, less what this
// process already holds). Read when a command is about to allocate something large, so that it can refuse
// with the figures instead of being OOM-killed an hour later.
#include <cstdint>
#include <string>

namespace etank::runtime {

struct MemoryAvailable {
  std::uint64_t bytes = 0;
  std::string source;  // which limit it is, e.g. "MemAvailable in /proc/meminfo"
  bool known = false;  // false when no source could be read (then bytes is meaningless)
};

MemoryAvailable available_memory();

// The same with the files and environment given, for tests: meminfo is /proc/meminfo's text, cgroup_limits
// pairs of (limit, usage) in bytes (UINT64_MAX: no limit), slurm_limit_bytes 0 when the job set none,
// resident_bytes what this process holds now.
struct MemorySources {
  std::string meminfo;
  std::uint64_t cgroup_limit = UINT64_MAX, cgroup_usage = 0;
  std::string cgroup_file;             // where the limit was read, for the message
  std::uint64_t slurm_limit_bytes = 0;
  std::string slurm_variable;          // e.g. "SLURM_MEM_PER_NODE=100 MB"
  std::uint64_t resident_bytes = 0;
};
MemoryAvailable smallest_available(const MemorySources& sources);

// "1.5 GiB", "820 MiB": sizes in messages.
std::string format_bytes(std::uint64_t bytes);

}  // namespace etank::runtime
