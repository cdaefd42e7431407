#pragma once
// RAII ownership of MuJoCo's model and data, MJCF loading with MuJoCo's own error text, and asset lookup.
#include <mujoco/mujoco.h>

#include <filesystem>
#include <memory>
#include <string_view>

namespace etank::sim {

struct ModelDeleter {
  void operator()(mjModel* model) const { mj_deleteModel(model); }
};
struct DataDeleter {
  void operator()(mjData* data) const { mj_deleteData(data); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Loads an MJCF file. Throws UserError naming the path and quoting MuJoCo's error (missing file, bad XML,
// unknown element, ...).
ModelPtr load_model(const std::filesystem::path& mjcf_path);

DataPtr make_data(const mjModel& model);

// Where the MJCF assets live: $ETANK_ASSETS if set and non-empty, else the source tree's assets/ directory
// (baked in at build time as ETANK_ASSET_DIR).
std::filesystem::path asset_directory();

// asset_directory() / relative_path; throws UserError naming the file and the directory searched when the
// file does not exist. An absolute path is returned as is (after the same existence check).
std::filesystem::path find_asset(const std::filesystem::path& relative_path);

// Id of a named object of the given type (mjOBJ_BODY, mjOBJ_JOINT, ...); throws UserError naming the model
// object kind and the name when it does not exist, listing the names that do.
int require_id(const mjModel& model, mjtObj type, std::string_view name);

// The id of actuator `name` when it drives one hinge or slide joint directly with a torque range: a motor of
// gear 1, no activation dynamics, no bias, ctrllimited — so that a controller's torque reaches the joint
// unchanged (what the tank books). Throws UserError "<who>: actuator 'NAME' must be …" or "… has no ctrlrange
// (<range_use>)".
int require_ranged_joint_motor(const mjModel& model, std::string_view name, std::string_view who,
                               std::string_view range_use);

}  // namespace etank::sim
