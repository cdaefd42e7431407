// Tasks from Python (etank.register_task): the user's MJCF with Python callbacks for the observation and the
// reward (and optionally the reset distribution, metrics and termination), registered in the process's task
// registry (envs/task_registry.hpp) like a built-in task, so that etank.make and gymnasium.make compose it with
// the tank modes and wrappers, and Stable-Baselines3 trains on it.
//
// The callbacks get a read-only view of the simulation (state.qpos, qvel, sensordata, xpos, site_xpos, time,
// sites/bodies by name): numpy arrays over MuJoCo's own memory, valid while the environment lives, updated in
// place (copy what you keep). Each call is checked: a callback that raises is re-raised as RuntimeError naming the
// task and the callback (the original as its __cause__); a wrong-sized or non-finite observation, a non-finite
// reward or one outside the declared reward_range, a reset of the wrong size is a ValueError naming it.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "envs/task_plugin.hpp"
#include "envs/task_registry.hpp"
#include "io/error.hpp"
#include "sim/model.hpp"
#include "sim/mujoco_env.hpp"

namespace etank::python {
namespace {

struct Callbacks {
  py::object observe;
  py::object reward;
  py::object reset;       // None: the model's qpos0 at rest
  py::object metrics;     // None: no metrics
  py::object terminated;  // None: never terminal
};

// Shared by the registry's factory and every environment it builds. The registry outlives the interpreter
// (it is never destroyed), so the references are dropped only while Python still runs, with the GIL held.
using SharedCallbacks = std::shared_ptr<Callbacks>;

SharedCallbacks share(Callbacks callbacks) {
  return SharedCallbacks(new Callbacks(std::move(callbacks)), [](Callbacks* held) {
    if (Py_IsInitialized()) {
      py::gil_scoped_acquire gil;
      delete held;
      return;
    }
    for (py::object* object : {&held->observe, &held->reward, &held->reset, &held->metrics, &held->terminated}) {
      object->release();  // the interpreter is gone: nothing to decrement
    }
    delete held;
  });
}

// A read-only float64 array over `count` × `columns` doubles of MuJoCo's memory.
py::array view_of(const double* values, int count, int columns = 1) {
  std::vector<py::ssize_t> shape{count};
  std::vector<py::ssize_t> strides{static_cast<py::ssize_t>(columns * sizeof(double))};
  if (columns > 1) {
    shape.push_back(columns);
    strides.push_back(sizeof(double));
  }
  py::array array(py::dtype::of<double>(), shape, strides, values, py::none());  // a view: base None, no copy
  array.attr("setflags")(py::arg("write") = false);
  return array;
}

py::array time_view(const mjData& data) {  // a 0-d array: float(state.time) [s]
  py::array array(py::dtype::of<double>(), std::vector<py::ssize_t>{}, std::vector<py::ssize_t>{}, &data.time,
                  py::none());
  array.attr("setflags")(py::arg("write") = false);
  return array;
}

py::dict views_by_name(const mjModel& model, mjtObj type, int count, const double* positions) {
  py::dict views;
  for (int i = 0; i < count; ++i) {
    const char* name = mj_id2name(&model, type, i);
    if (name != nullptr && *name != '\0') views[py::str(name)] = view_of(positions + 3 * i, 3);
  }
  return views;
}

// The object every callback receives (types.SimpleNamespace of views).
py::object state_views(const mjModel& model, const mjData& data) {
  const py::object namespace_type = py::module_::import("types").attr("SimpleNamespace");
  return namespace_type(
      py::arg("qpos") = view_of(data.qpos, model.nq), py::arg("qvel") = view_of(data.qvel, model.nv),
      py::arg("sensordata") = view_of(data.sensordata, model.nsensordata),
      py::arg("xpos") = view_of(data.xpos, model.nbody, 3), py::arg("site_xpos") = view_of(data.site_xpos, model.nsite, 3),
      py::arg("time") = time_view(data),
      py::arg("bodies") = views_by_name(model, mjOBJ_BODY, model.nbody, data.xpos),
      py::arg("sites") = views_by_name(model, mjOBJ_SITE, model.nsite, data.site_xpos));
}

class CallbackTask final : public sim::MujocoEnv {
 public:
  CallbackTask(sim::ModelPtr model, sim::TaskSpec spec, const sim::PhysicsOptions& physics, SharedCallbacks callbacks)
      : sim::MujocoEnv(std::move(model), spec, physics,
                       [](const mjModel& m) { return std::make_unique<sim::IdentityTransducer>(m.nu); }),
        name_(spec.name),
        reward_min_(spec.reward_min),
        reward_max_(spec.reward_max),
        callbacks_(std::move(callbacks)) {
    py::gil_scoped_acquire gil;
    state_ = state_views(this->model(), this->data());
  }

  ~CallbackTask() override {
    py::gil_scoped_acquire gil;
    state_ = py::object();
  }

 private:
  // Calls a user callback with the GIL held; its exception becomes RuntimeError naming the task and callback.
  template <typename... Args>
  py::object call(const py::object& callback, const char* which, Args&&... args) const {
    try {
      return callback(std::forward<Args>(args)...);
    } catch (py::error_already_set& error) {
      const std::string type = py::str(error.type().attr("__name__"));
      const std::string message = py::str(error.value());
      py::raise_from(error, PyExc_RuntimeError,
                     fmt::format("task '{}': the {} callback raised {}: {}", name_, which, type, message).c_str());
      throw py::error_already_set();
    }
  }

  [[noreturn]] void refuse(const std::string& what) const {
    throw py::value_error(fmt::format("task '{}': {} at t = {} s", name_, what, data().time));
  }

  // A callback's array: 1-D, `expected` numbers, all finite.
  DoubleArray checked_array(const py::object& value, std::size_t expected, const char* which, const char* what) const {
    DoubleArray array = DoubleArray::ensure(value);
    if (!array || array.ndim() != 1) {
      refuse(fmt::format("the {} callback returned {}, not a 1-D array of {} numbers", which,
                         std::string(py::repr(value)).substr(0, 80), expected));
    }
    if (static_cast<std::size_t>(array.size()) != expected) {
      refuse(fmt::format("the {} callback returned {} {}, the task declares {}", which, array.size(), what, expected));
    }
    for (py::ssize_t i = 0; i < array.size(); ++i) {
      if (!std::isfinite(array.data()[i])) {
        refuse(fmt::format("the {} callback returned {} {} = {}", which, what, i, array.data()[i]));
      }
    }
    return array;
  }

  void reset_state(mjData& data, std::mt19937_64& rng) override {
    if (callbacks_->reset.is_none()) return;
    const std::uint64_t seed = rng();  // from etank's stream: the episode's seed decides the initial state
    py::gil_scoped_acquire gil;
    const py::object generator = py::module_::import("numpy").attr("random").attr("default_rng")(seed);
    const py::object initial = call(callbacks_->reset, "reset", generator);
    if (initial.is_none()) return;
    if (!py::isinstance<py::sequence>(initial) || py::len(initial) != 2) {
      refuse("the reset callback must return None or (qpos, qvel)");
    }
    const py::sequence pair = initial.cast<py::sequence>();
    const DoubleArray qpos = checked_array(pair[0], model().nq, "reset", "qpos values");
    const DoubleArray qvel = checked_array(pair[1], model().nv, "reset", "qvel values");
    std::copy(qpos.data(), qpos.data() + qpos.size(), data.qpos);
    std::copy(qvel.data(), qvel.data() + qvel.size(), data.qvel);
  }

  void observe(const mjData&, std::span<double> observation) const override {
    py::gil_scoped_acquire gil;
    const DoubleArray values =
        checked_array(call(callbacks_->observe, "observe", state_), observation.size(), "observe", "observation values");
    std::copy(values.data(), values.data() + values.size(), observation.begin());
  }

  double reward(const mjData&, std::span<const double> mean_torque_nm) const override {
    py::gil_scoped_acquire gil;
    const py::object value = call(callbacks_->reward, "reward", state_, copy_of(mean_torque_nm));
    if (!py::isinstance<py::float_>(value) && !py::isinstance<py::int_>(value) &&
        !py::hasattr(value, "__float__")) {
      refuse(fmt::format("the reward callback returned {}, not a number", std::string(py::repr(value)).substr(0, 80)));
    }
    const double reward = value.cast<double>();
    if (!std::isfinite(reward)) refuse(fmt::format("the reward callback returned {}", reward));
    if (reward < reward_min_ || reward > reward_max_) {
      refuse(fmt::format("the reward callback returned {}, outside the declared reward_range ({}, {})", reward,
                         reward_min_, reward_max_));
    }
    return reward;
  }

  void compute_metrics(const mjData&, std::span<double> metrics) const override {
    if (callbacks_->metrics.is_none()) return;
    py::gil_scoped_acquire gil;
    const DoubleArray values = checked_array(call(callbacks_->metrics, "metrics", state_), metrics.size(), "metrics",
                                             "metric values");
    std::copy(values.data(), values.data() + values.size(), metrics.begin());
  }

  bool is_terminal(const mjData&) const override {
    if (callbacks_->terminated.is_none()) return false;
    py::gil_scoped_acquire gil;
    return py::bool_(call(callbacks_->terminated, "terminated", state_)).cast<bool>();
  }

  std::string name_;
  double reward_min_;
  double reward_max_;
  SharedCallbacks callbacks_;
  py::object state_;  // the views every callback receives
};

struct PythonTask {
  sim::TaskSpec spec;
  std::string model_file;
  SharedCallbacks callbacks;
};

std::unique_ptr<sim::MujocoEnv> build(const PythonTask& task, const std::filesystem::path& mjcf,
                                      const sim::PhysicsOptions& physics) {
  if (task.callbacks->metrics.is_none() && !task.spec.metric_names.empty()) {
    throw UserError(fmt::format("task '{}': metric_names given without a metrics callback", task.spec.name));
  }
  return std::make_unique<CallbackTask>(sim::load_model(mjcf), task.spec, physics, task.callbacks);
}

void register_python_task(const std::string& name, const std::string& model_file, std::size_t observation_size,
                          const py::object& observe, const py::object& reward, const py::object& reset,
                          const py::object& metrics, std::vector<std::string> metric_names,
                          const py::object& terminated, double control_dt_s, int max_episode_steps, double reward_min,
                          double reward_max, const std::vector<std::pair<std::string, std::vector<std::string>>>& groups) {
  const auto require_callable = [](const py::object& callback, const char* label, bool optional) {
    if (optional && callback.is_none()) return;
    if (!PyCallable_Check(callback.ptr())) {
      throw py::value_error(fmt::format("register_task: {} must be callable{}", label, optional ? " or None" : ""));
    }
  };
  require_callable(observe, "observe", false);
  require_callable(reward, "reward", false);
  require_callable(reset, "reset", true);
  require_callable(metrics, "metrics", true);
  require_callable(terminated, "terminated", true);
  if (observation_size < 1) throw py::value_error("register_task: observation_size must be >= 1");
  if (max_episode_steps < 1) throw py::value_error("register_task: max_episode_steps must be >= 1");
  if (!(reward_min <= reward_max)) throw py::value_error("register_task: reward_range must be (low, high), low <= high");
  PythonTask task;
  task.spec.name = name;
  task.spec.observation_size = observation_size;
  task.spec.reward_min = reward_min;
  task.spec.reward_max = reward_max;
  task.spec.control_dt_s = control_dt_s;
  task.spec.max_episode_steps = max_episode_steps;
  task.spec.metric_names = std::move(metric_names);
  for (const auto& [group, joints] : groups) task.spec.joint_groups.push_back({group, joints});
  task.model_file = model_file;
  task.callbacks = share({observe, reward, reset, metrics, terminated});
  envs::TaskDefinition definition{name, model_file,
                                  [task](const std::filesystem::path& mjcf, const sim::PhysicsOptions& physics) {
                                    return build(task, mjcf, physics);
                                  },
                                  "Python"};
  // Refused here rather than at the first make: a model etank cannot account, a callback that raises or returns
  // the wrong size. One episode start runs every callback but terminated and reward; one step runs those too.
  {
    std::unique_ptr<sim::MujocoEnv> trial = definition.make(sim::find_asset(model_file), sim::PhysicsOptions{});
    trial->reset(0);
    const std::vector<double> idle(trial->spec().action_size, 0.0);
    trial->step(idle);
  }
  envs::register_task(std::move(definition));
}

}  // namespace

void bind_tasks(py::module_& m) {
  m.def("register_task", &register_python_task, py::kw_only(), py::arg("name"), py::arg("model_file"),
        py::arg("observation_size"), py::arg("observe"), py::arg("reward"), py::arg("reset"), py::arg("metrics"),
        py::arg("metric_names"), py::arg("terminated"), py::arg("control_dt_s"), py::arg("max_episode_steps"),
        py::arg("reward_min"), py::arg("reward_max"), py::arg("joint_groups"),
        "Registers a task on an MJCF file with Python callbacks (etank.register_task documents them).");
  m.def(
      "load_plugin",
      [](const std::string& path) { return envs::load_task_plugin(path, envs::task_registry()); }, py::arg("path"),
      "Loads a C++ task plugin (as `etank --plugin`) and returns the names of the tasks it added.");
}

}  // namespace etank::python
