#pragma once
// Where an installed etank finds its data (MJCF assets, YAML presets): next to its own binaries, so that a copy
// installed under any prefix (a temporary one, /usr from the Debian package) works from any directory and never
// reads the source tree it was built from.
#include <filesystem>
#include <optional>
#include <string_view>

namespace etank::io {

// The directory `relative` (e.g. "../share/etank/assets") taken from the directory of the shared library or
// program that contains `address` (the address of one of its functions), when that directory exists.
// nullopt when it does not (a build tree) or the module cannot be located.
std::optional<std::filesystem::path> data_directory_near_module(const void* address, std::string_view relative);

// As above from the running program's own directory (/proc/self/exe).
std::optional<std::filesystem::path> data_directory_near_program(std::string_view relative);

}  // namespace etank::io
