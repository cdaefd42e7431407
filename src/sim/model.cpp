#include "sim/model.hpp"

#include <fmt/format.h>

#include <array>
#include <cstdlib>
#include <string>
#include <system_error>

#include "io/error.hpp"
#include "io/install_location.hpp"

#ifndef ETANK_ASSET_DIR
#error "ETANK_ASSET_DIR must be defined by the build (the source tree's assets/ directory)"
#endif
#ifndef ETANK_INSTALLED_ASSETS_FROM_LIB
#error "ETANK_INSTALLED_ASSETS_FROM_LIB must be defined by the build (installed assets relative to the library)"
#endif

namespace etank::sim {

ModelPtr load_model(const std::filesystem::path& mjcf_path) {
  std::error_code ignored;
  if (!std::filesystem::is_regular_file(mjcf_path, ignored)) {
    throw UserError(fmt::format("cannot load MJCF '{}': no such file", mjcf_path.string()));
  }
  std::array<char, 1024> error{};
  mjModel* model = mj_loadXML(mjcf_path.c_str(), nullptr, error.data(), static_cast<int>(error.size()));
  if (model == nullptr) {
    std::string message(error.data());
    for (char& c : message) {
      if (c == '\n' || c == '\r') c = ' ';  // the CLI reports errors on one line
    }
    while (!message.empty() && message.back() == ' ') message.pop_back();
    throw UserError(fmt::format("cannot load MJCF '{}': {}", mjcf_path.string(), message));
  }
  return ModelPtr(model);
}

DataPtr make_data(const mjModel& model) {
  mjData* data = mj_makeData(&model);
  if (data == nullptr) throw std::bad_alloc();
  return DataPtr(data);
}

std::filesystem::path asset_directory() {
  if (const char* from_env = std::getenv("ETANK_ASSETS"); from_env != nullptr && *from_env != '\0') {
    return std::filesystem::path(from_env);
  }
  // An installed library finds the assets installed with it (<prefix>/share/etank/assets), a build tree's the
  // source tree's.
  if (auto installed = io::data_directory_near_module(reinterpret_cast<const void*>(&asset_directory),
                                                      ETANK_INSTALLED_ASSETS_FROM_LIB)) {
    return *installed;
  }
  return std::filesystem::path(ETANK_ASSET_DIR);
}

std::filesystem::path find_asset(const std::filesystem::path& relative_path) {
  const std::filesystem::path path =
      relative_path.is_absolute() ? relative_path : asset_directory() / relative_path;
  std::error_code ignored;
  if (!std::filesystem::is_regular_file(path, ignored)) {
    throw UserError(
        fmt::format("asset '{}' not found (looked for '{}'; set ETANK_ASSETS to the assets "
                    "directory)",
                    relative_path.string(), path.string()));
  }
  return path;
}

int require_id(const mjModel& model, mjtObj type, std::string_view name) {
  const std::string name_string(name);
  const int id = mj_name2id(&model, type, name_string.c_str());
  if (id >= 0) return id;
  const char* kind = type == mjOBJ_BODY       ? "body"
                     : type == mjOBJ_JOINT    ? "joint"
                     : type == mjOBJ_ACTUATOR ? "actuator"
                     : type == mjOBJ_SITE     ? "site"
                                              : "object";
  const int count = type == mjOBJ_BODY       ? model.nbody
                    : type == mjOBJ_JOINT    ? model.njnt
                    : type == mjOBJ_ACTUATOR ? model.nu
                    : type == mjOBJ_SITE     ? model.nsite
                                             : 0;
  std::string known;
  for (int i = 0; i < count; ++i) {
    const char* other = mj_id2name(&model, type, i);
    if (other == nullptr || *other == '\0') continue;
    known += known.empty() ? "" : ", ";
    known += other;
  }
  throw UserError(
      fmt::format("the model has no {} named '{}' (known: {})", kind, name, known.empty() ? "none" : known));
}

int require_ranged_joint_motor(const mjModel& model, std::string_view name, std::string_view who,
                               std::string_view range_use) {
  const int actuator = require_id(model, mjOBJ_ACTUATOR, name);
  const int joint = model.actuator_trnid[2 * actuator];
  const bool joint_motor = model.actuator_trntype[actuator] == mjTRN_JOINT &&
                           model.actuator_dyntype[actuator] == mjDYN_NONE &&
                           model.actuator_biastype[actuator] == mjBIAS_NONE &&
                           model.actuator_gear[6 * actuator] == 1.0 &&
                           (model.jnt_type[joint] == mjJNT_HINGE || model.jnt_type[joint] == mjJNT_SLIDE);
  if (!joint_motor) {
    throw UserError(fmt::format("{}: actuator '{}' must be a motor with gear 1 on a hinge or slide joint", who, name));
  }
  if (!model.actuator_ctrllimited[actuator]) {
    throw UserError(fmt::format("{}: actuator '{}' has no ctrlrange ({})", who, name, range_use));
  }
  return actuator;
}

}  // namespace etank::sim
