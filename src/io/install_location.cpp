#include "io/install_location.hpp"

#include <dlfcn.h>

#include <system_error>

namespace etank::io {
namespace {

std::optional<std::filesystem::path> existing_directory(const std::filesystem::path& module_file,
                                                        std::string_view relative) {
  std::error_code error;
  const std::filesystem::path module = std::filesystem::canonical(module_file, error);
  if (error) return std::nullopt;
  const std::filesystem::path candidate = module.parent_path() / relative;
  if (!std::filesystem::is_directory(candidate, error)) return std::nullopt;
  std::filesystem::path directory = std::filesystem::canonical(candidate, error);
  if (error) return std::nullopt;
  return directory;
}

}  // namespace

std::optional<std::filesystem::path> data_directory_near_module(const void* address, std::string_view relative) {
  Dl_info info{};
  if (dladdr(address, &info) == 0 || info.dli_fname == nullptr || *info.dli_fname == '\0') return std::nullopt;
  return existing_directory(info.dli_fname, relative);
}

std::optional<std::filesystem::path> data_directory_near_program(std::string_view relative) {
  return existing_directory("/proc/self/exe", relative);
}

}  // namespace etank::io
