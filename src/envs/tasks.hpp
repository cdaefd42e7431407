#pragma once
// The one list of tasks: each a name, its MJCF beside it in assets/ and its factory. A task is the bottom of an
// environment stack (MujocoEnv: physics, tank, gate, monitor); stack/registry.hpp composes the wrappers on top.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/mujoco_env.hpp"

namespace etank::envs {

std::vector<std::string> task_names();

// Builds the task `name` on its own MJCF, or on `model_file` (relative to the assets directory, or absolute)
// when given. Throws UserError for an unknown name (listing the known ones) or a missing or malformed model.
std::unique_ptr<sim::MujocoEnv> make_task(const std::string& name, const sim::PhysicsOptions& physics,
                                          const std::optional<std::filesystem::path>& model_file = std::nullopt);

}  // namespace etank::envs
