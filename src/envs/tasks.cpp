#include "envs/tasks.hpp"

#include "envs/cheetah.hpp"
#include "envs/door.hpp"
#include "envs/door_robosuite.hpp"
#include "envs/pendulum.hpp"

namespace etank::envs {

// Add a built-in task here: its name, its MJCF beside it in assets/, its factory.
void add_builtin_tasks(TaskRegistry& registry) {
  const std::string origin = "built-in";
  registry.add({"pendulum", kPendulumAsset, make_pendulum, origin});
  registry.add({"door", kDoorAsset,
                [](const std::filesystem::path& mjcf, const sim::PhysicsOptions& physics) {
                  return make_door(mjcf, physics);
                },
                origin});
  registry.add({"cheetah", kCheetahAsset, make_cheetah, origin});
  registry.add({"door_robosuite", kDoorRobosuiteAsset, make_door_robosuite, origin});
}

std::vector<std::string> task_names() { return task_registry().names(); }

std::unique_ptr<sim::MujocoEnv> make_task(const std::string& name, const sim::PhysicsOptions& physics,
                                          const std::optional<std::filesystem::path>& model_file) {
  return task_registry().make(name, physics, model_file);
}

}  // namespace etank::envs
