// YAML ⇄ TrainConfig. One list of fields (visit_fields) drives reading, unknown-key detection and writing,
// so a key added to the struct cannot be forgotten by one of them.
#include "config/train_config.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <optional>
#include <type_traits>
#include <utility>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "io/error.hpp"

namespace etank::config {
namespace {

template <class Config, class Visitor>
void visit_fields(Config& c, Visitor& v) {
  v.section("env");
  v.field("name", c.env.name);
  v.field("force", c.env.force);
  v.field("periodic_force", c.env.periodic_force);
  v.field("passivity_tolerance_j", c.env.passivity_tolerance_j);
  v.section("tank");
  v.field("mode", c.tank.mode);
  v.field("initial_energy_j", c.tank.initial_energy_j);
  v.field("threshold_j", c.tank.threshold_j);
  v.field("rule", c.tank.rule);
  v.field("max_energy_j", c.tank.max_energy_j);
  v.field("smooth_band_j", c.tank.smooth_band_j);
  v.field("smooth_profile", c.tank.smooth_profile);
  v.field("power_limit_w", c.tank.power_limit_w);
  v.field("refill_stop_j", c.tank.refill_stop_j);
  v.field("ports", c.tank.ports);
  v.section("sac");
  v.field("learner", c.sac.learner);
  v.field("actor_lr", c.sac.actor_lr);
  v.field("critic_lr", c.sac.critic_lr);
  v.field("lr_schedule", c.sac.lr_schedule);
  v.field("gamma", c.sac.gamma);
  v.field("tau", c.sac.tau);
  v.field("target_update_period", c.sac.target_update_period);
  v.field("batch_size", c.sac.batch_size);
  v.field("buffer_capacity", c.sac.buffer_capacity);
  v.field("hidden_layers", c.sac.hidden_layers);
  v.field("initial_alpha", c.sac.initial_alpha);
  v.field("target_entropy_auto", c.sac.target_entropy_auto);
  v.field("target_entropy", c.sac.target_entropy);
  v.section("schedule");
  v.field("training_episodes", c.schedule.training_episodes);
  v.field("training_episode_steps", c.schedule.training_episode_steps);
  v.field("learning_starts", c.schedule.learning_starts);
  v.field("train_freq", c.schedule.train_freq);
  v.field("gradient_steps", c.schedule.gradient_steps);
  v.field("update_order", c.schedule.update_order);
  v.section("evaluation");
  v.field("every_episodes", c.evaluation.every_episodes);
  v.field("episodes", c.evaluation.episodes);
  v.field("episode_steps", c.evaluation.episode_steps);
  v.field("policy", c.evaluation.policy);
  v.section("exploration");
  v.field("mode", c.exploration.mode);
  v.field("log_std_init", c.exploration.log_std_init);
  v.field("full_std", c.exploration.full_std);
  v.field("use_expln", c.exploration.use_expln);
  v.field("learn_features", c.exploration.learn_features);
  v.field("sde_resample", c.exploration.sde_resample);
  v.field("warmup", c.exploration.warmup);
  v.field("action_noise_std", c.exploration.action_noise_std);
  v.section("normalization");
  v.field("observations", c.normalization.observations);
  v.field("rewards", c.normalization.rewards);
  v.field("observation_clip", c.normalization.observation_clip);
  v.field("reward_clip", c.normalization.reward_clip);
  v.section("run");
  v.field("seed", c.run.seed);
  v.field("threads", c.run.threads);
  v.field("checkpoint_every_epochs", c.run.checkpoint_every_epochs);
  v.field("buffer_checkpoint", c.run.buffer_checkpoint);
  v.done();
}

// Keys of the schedule before it followed the authors' (SB3) semantics: refused, naming what replaced them,
// because reading them with a new meaning would change a run silently.
struct ReplacedKey {
  const char* section;
  const char* key;
  const char* replacement;
};
constexpr std::array<ReplacedKey, 6> kReplacedKeys = {{
    {"schedule", "epochs", "schedule.training_episodes (an epoch is one training episode)"},
    {"schedule", "steps_per_epoch", "schedule.training_episode_steps (the length of a training episode)"},
    {"schedule", "steps_per_trajectory",
     "schedule.train_freq (env steps collected per rollout; the episode length is schedule.training_episode_steps "
     "and evaluation.episode_steps)"},
    {"schedule", "steps_before_training", "schedule.learning_starts"},
    {"run", "eval_episodes", "evaluation.episodes (and evaluation.every_episodes)"},
    {"run", "eval_every", "evaluation.every_episodes"},
}};

// Every enum of the configuration with its names: read, written and listed in errors from one table each.
template <class E, std::size_t N>
using NameTable = std::array<std::pair<E, std::string_view>, N>;

constexpr NameTable<ExplorationMode, 2> names_table(ExplorationMode) {
  return {{{ExplorationMode::gsde, "gsde"}, {ExplorationMode::gaussian, "gaussian"}}};
}
constexpr NameTable<LrSchedule, 2> names_table(LrSchedule) {
  return {{{LrSchedule::constant, "constant"}, {LrSchedule::linear, "linear"}}};
}
constexpr NameTable<Warmup, 2> names_table(Warmup) { return {{{Warmup::policy, "policy"}, {Warmup::random, "random"}}}; }
constexpr NameTable<UpdateOrder, 2> names_table(UpdateOrder) {
  return {{{UpdateOrder::after_rollout, "after_rollout"}, {UpdateOrder::interleaved, "interleaved"}}};
}
constexpr NameTable<SdeResample, 2> names_table(SdeResample) {
  return {{{SdeResample::rollout, "rollout"}, {SdeResample::episode, "episode"}}};
}
constexpr NameTable<RunPolicy, 2> names_table(RunPolicy) { return {{{RunPolicy::best, "best"}, {RunPolicy::last, "last"}}}; }
constexpr NameTable<LearnerKind, 2> names_table(LearnerKind) {
  return {{{LearnerKind::autograd, "autograd"}, {LearnerKind::fused, "fused"}}};
}
// The tank's own enums keep their names in tank/ (dependency-free); the table is built from them.
NameTable<tank::TankMode, tank::kTankModes.size()> names_table(tank::TankMode) {
  NameTable<tank::TankMode, tank::kTankModes.size()> table{};
  for (std::size_t i = 0; i < table.size(); ++i) table[i] = {tank::kTankModes[i], tank::to_string(tank::kTankModes[i])};
  return table;
}
NameTable<tank::UpdateRule, 2> names_table(tank::UpdateRule) {
  return {{{tank::UpdateRule::no_refill, tank::to_string(tank::UpdateRule::no_refill)},
           {tank::UpdateRule::exact, tank::to_string(tank::UpdateRule::exact)}}};
}
NameTable<tank::GateProfile, 2> names_table(tank::GateProfile) {
  return {{{tank::GateProfile::cosine, tank::to_string(tank::GateProfile::cosine)},
           {tank::GateProfile::linear, tank::to_string(tank::GateProfile::linear)}}};
}

template <class E>
std::string names_of() {
  std::string names;
  for (const auto& [value, name] : names_table(E{})) names += (names.empty() ? "" : ", ") + std::string(name);
  return names;
}

template <class E>
std::optional<E> enum_from(std::string_view text) {
  for (const auto& [value, name] : names_table(E{}))
    if (name == text) return value;
  return std::nullopt;
}

template <class E>
std::string_view enum_text(E value) {
  for (const auto& [entry, name] : names_table(E{}))
    if (entry == value) return name;
  return "?";
}

template <class T>
constexpr bool is_config_enum = std::is_enum_v<T>;

std::string scalar_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  std::ostringstream out;
  out << node;
  return out.str();
}

// Reads every field present in the YAML tree; remembers which keys it knew so leftovers are reported.
class Reader {
 public:
  Reader(const YAML::Node& root, std::string source) : root_(root), source_(std::move(source)) {}

  void section(const std::string& name) {
    finish_section();
    section_ = name;
    sections_.push_back(name);
    keys_.clear();
    node_ = root_[name];
    if (node_ && !node_.IsMap() && !node_.IsNull())
      fail(fmt::format("section '{}' must be a mapping of key: value", name));
  }

  template <class T>
  void field(const std::string& key, T& out) {
    keys_.push_back(key);
    if (!node_ || !node_.IsMap()) return;
    const YAML::Node value = node_[key];
    if (!value) return;
    read_value(key, value, out);
  }
  template <class T>
  void field(const std::string& key, std::optional<T>& out) {
    keys_.push_back(key);
    if (!node_ || !node_.IsMap()) return;
    const YAML::Node value = node_[key];
    if (!value || value.IsNull()) {
      if (value) out.reset();
      return;
    }
    T inner{};
    read_value(key, value, inner);
    out = inner;
  }

  void done() {
    finish_section();
    for (const auto& entry : root_) {
      const std::string name = entry.first.as<std::string>();
      if (std::find(sections_.begin(), sections_.end(), name) == sections_.end())
        fail(fmt::format("unknown section '{}'; valid sections: {}", name, fmt::join(sections_, ", ")));
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw UserError(fmt::format("config {}: {}", source_, what));
  }
  [[noreturn]] void type_error(const std::string& key, const YAML::Node& value, const char* expected) const {
    fail(fmt::format("{}.{}: expected {}, got '{}'", section_, key, expected, scalar_text(value)));
  }

  template <class E>
    requires is_config_enum<E>
  void read_value(const std::string& key, const YAML::Node& value, E& out) const {
    const std::optional<E> parsed = value.IsScalar() ? enum_from<E>(value.Scalar()) : std::nullopt;
    if (!parsed) fail(fmt::format("{}.{} = '{}': must be one of {}", section_, key, scalar_text(value), names_of<E>()));
    out = *parsed;
  }
  void read_value(const std::string& key, const YAML::Node& value, std::string& out) const {
    if (!value.IsScalar()) type_error(key, value, "a string");
    out = value.Scalar();
  }
  void read_value(const std::string& key, const YAML::Node& value, double& out) const {
    if (!value.IsScalar() || !YAML::convert<double>::decode(value, out)) type_error(key, value, "a number");
  }
  void read_value(const std::string& key, const YAML::Node& value, bool& out) const {
    if (!value.IsScalar() || !YAML::convert<bool>::decode(value, out)) type_error(key, value, "true or false");
  }
  void read_value(const std::string& key, const YAML::Node& value, int& out) const {
    if (!value.IsScalar() || !YAML::convert<int>::decode(value, out)) type_error(key, value, "an integer");
  }
  void read_value(const std::string& key, const YAML::Node& value, std::int64_t& out) const {
    double as_double = 0.0;  // accept 1e6 for capacities: integral values written in scientific notation
    if (value.IsScalar() && YAML::convert<std::int64_t>::decode(value, out)) return;
    if (value.IsScalar() && YAML::convert<double>::decode(value, as_double) && std::isfinite(as_double) &&
        as_double == std::floor(as_double) && std::fabs(as_double) < 9e15) {
      out = static_cast<std::int64_t>(as_double);
      return;
    }
    type_error(key, value, "an integer");
  }
  void read_value(const std::string& key, const YAML::Node& value, std::uint64_t& out) const {
    if (!value.IsScalar() || value.Scalar().starts_with('-') || !YAML::convert<std::uint64_t>::decode(value, out))
      type_error(key, value, "a non-negative integer");
  }
  void read_value(const std::string& key, const YAML::Node& value, std::vector<int>& out) const {
    if (!value.IsSequence()) type_error(key, value, "a list of integers like [256, 256]");
    out.clear();
    for (const auto& item : value) {
      int size = 0;
      if (!item.IsScalar() || !YAML::convert<int>::decode(item, size))
        type_error(key, value, "a list of integers like [256, 256]");
      out.push_back(size);
    }
  }

  // A list of {name, dofs, power_limit_w} maps, or one string in the --tank-ports syntax. Each port's checks
  // (names, dofs, limits) are validate()'s, naming tank.ports.
  void read_value(const std::string& key, const YAML::Node& value, std::vector<tank::TankPort>& out) const {
    constexpr const char* kExpected = "a list of ports like [{name: arm, dofs: 7, power_limit_w: 50}] or 'arm:7@50'";
    out.clear();
    if (value.IsScalar()) {
      try {
        out = tank::parse_tank_ports(value.Scalar());
      } catch (const std::invalid_argument& error) {
        fail(fmt::format("{}.{}: {}", section_, key, error.what()));
      }
      return;
    }
    if (!value.IsSequence()) type_error(key, value, kExpected);
    for (std::size_t i = 0; i < value.size(); ++i) {
      const YAML::Node item = value[i];
      const std::string where = fmt::format("{}.{}[{}]", section_, key, i);
      if (!item.IsMap()) fail(fmt::format("{}: expected {{name: NAME, dofs: N, power_limit_w: W}}, got '{}'", where, scalar_text(item)));
      tank::TankPort port;
      for (const auto& entry : item) {
        const std::string field = entry.first.as<std::string>();
        const YAML::Node& field_value = entry.second;
        if (field == "name") {
          if (!field_value.IsScalar()) fail(fmt::format("{}.name: expected a string", where));
          port.name = field_value.Scalar();
        } else if (field == "dofs") {
          int dofs = 0;
          if (!field_value.IsScalar() || !YAML::convert<int>::decode(field_value, dofs) || dofs < 0)
            fail(fmt::format("{}.dofs: expected a number of joints >= 1, got '{}'", where, scalar_text(field_value)));
          port.dofs = static_cast<std::size_t>(dofs);
        } else if (field == "power_limit_w") {
          if (field_value.IsNull()) continue;
          double limit = 0.0;
          if (!field_value.IsScalar() || !YAML::convert<double>::decode(field_value, limit))
            fail(fmt::format("{}.power_limit_w: expected a number, got '{}'", where, scalar_text(field_value)));
          port.power_limit_w = limit;
        } else {
          fail(fmt::format("{}: unknown key '{}'; a port has name, dofs, power_limit_w", where, field));
        }
      }
      if (!item["dofs"]) fail(fmt::format("{}: needs dofs (the port's number of joints)", where));
      out.push_back(std::move(port));
    }
  }

  void finish_section() {
    if (section_.empty() || !node_ || !node_.IsMap()) return;
    for (const auto& entry : node_) {
      const std::string key = entry.first.as<std::string>();
      for (const ReplacedKey& replaced : kReplacedKeys) {
        if (section_ == replaced.section && key == replaced.key)
          fail(fmt::format("{}.{} belongs to an older schedule and was replaced by {}; see README \"Training "
                           "schedule\"",
                           section_, key, replaced.replacement));
      }
      if (std::find(keys_.begin(), keys_.end(), key) == keys_.end())
        fail(fmt::format("unknown key '{}.{}'; valid keys of section {}: {}", section_, key, section_,
                         fmt::join(keys_, ", ")));
    }
  }

  YAML::Node root_;
  std::string source_;
  std::string section_;
  YAML::Node node_;
  std::vector<std::string> sections_;
  std::vector<std::string> keys_;
};

// Shortest text that reads back to the same double (YAML spells infinity .inf).
std::string number_text(double value) {
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  return fmt::format("{}", value);
}

class Writer {
 public:
  Writer() { out_ << YAML::BeginMap; }
  void section(const std::string& name) {
    if (open_) out_ << YAML::EndMap;
    out_ << YAML::Key << name << YAML::Value << YAML::BeginMap;
    open_ = true;
  }
  void field(const std::string& key, const std::string& value) {
    out_ << YAML::Key << key << YAML::Value << YAML::DoubleQuoted << value;
  }
  void field(const std::string& key, double value) { out_ << YAML::Key << key << YAML::Value << number_text(value); }
  void field(const std::string& key, bool value) { out_ << YAML::Key << key << YAML::Value << value; }
  void field(const std::string& key, int value) { out_ << YAML::Key << key << YAML::Value << value; }
  void field(const std::string& key, std::int64_t value) { out_ << YAML::Key << key << YAML::Value << value; }
  void field(const std::string& key, std::uint64_t value) { out_ << YAML::Key << key << YAML::Value << value; }
  template <class E>
    requires is_config_enum<E>
  void field(const std::string& key, E value) {
    out_ << YAML::Key << key << YAML::Value << std::string(enum_text(value));
  }
  template <class T>
  void field(const std::string& key, const std::optional<T>& value) {
    if (value) {
      field(key, *value);
    } else {
      out_ << YAML::Key << key << YAML::Value << YAML::Null;
    }
  }
  void field(const std::string& key, const std::vector<int>& value) {
    out_ << YAML::Key << key << YAML::Value << YAML::Flow << value;
  }
  void field(const std::string& key, const std::vector<tank::TankPort>& ports) {
    out_ << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const tank::TankPort& port : ports) {
      out_ << YAML::BeginMap << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << port.name;
      out_ << YAML::Key << "dofs" << YAML::Value << port.dofs;
      if (port.power_limit_w) out_ << YAML::Key << "power_limit_w" << YAML::Value << number_text(*port.power_limit_w);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndSeq;
  }
  void done() {
    if (open_) out_ << YAML::EndMap;
    out_ << YAML::EndMap;
  }
  std::string text() const { return std::string(out_.c_str()) + "\n"; }

 private:
  YAML::Emitter out_;
  bool open_ = false;
};

void apply_override(YAML::Node& root, const std::string& assignment, const std::string& source) {
  const auto equals = assignment.find('=');
  const std::string path = assignment.substr(0, equals);
  const auto dot = path.find('.');
  if (equals == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 == path.size() ||
      path.find('.', dot + 1) != std::string::npos || equals + 1 == assignment.size())
    throw UserError(fmt::format("config {}: override '{}' must look like section.key=value", source, assignment));
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(equals + 1));
  } catch (const YAML::Exception& error) {
    throw UserError(fmt::format("config {}: override '{}': {}", source, assignment, error.msg));
  }
  const std::string section = path.substr(0, dot);
  if (!root[section] || root[section].IsNull()) root[section] = YAML::Node(YAML::NodeType::Map);
  if (!root[section].IsMap())  // yaml-cpp would throw BadSubscript assigning a key into a scalar or list
    throw UserError(fmt::format("config {}: override '{}': section '{}' must be a mapping of key: value", source,
                                assignment, section));
  root[section][path.substr(dot + 1)] = value;
}

[[noreturn]] void range_error(const std::string& key, const std::string& value, const std::string& rule) {
  throw UserError(fmt::format("config: {} = {}: {}", key, value, rule));
}

void require_positive(const std::string& key, double value) {
  if (!(std::isfinite(value) && value > 0.0)) range_error(key, number_text(value), "must be a finite number > 0");
}

void require_at_least(const std::string& key, std::int64_t value, std::int64_t minimum) {
  if (value < minimum) range_error(key, std::to_string(value), fmt::format("must be >= {}", minimum));
}

void require_in(const std::string& key, std::int64_t value, std::int64_t minimum, std::int64_t maximum) {
  if (value < minimum || value > maximum)
    range_error(key, std::to_string(value), fmt::format("must be in [{}, {}]", minimum, maximum));
}

}  // namespace

void validate(const TrainConfig& c) {
  if (c.env.name.empty()) range_error("env.name", "''", "must name an environment");
  if (!(std::isfinite(c.env.passivity_tolerance_j) && c.env.passivity_tolerance_j >= 0.0))
    range_error("env.passivity_tolerance_j", number_text(c.env.passivity_tolerance_j), "must be a finite number >= 0");
  if (!(std::isfinite(c.tank.threshold_j) && c.tank.threshold_j >= 0.0))
    range_error("tank.threshold_j", number_text(c.tank.threshold_j), "must be a finite number >= 0");
  if (!(std::isfinite(c.tank.initial_energy_j) && c.tank.initial_energy_j > c.tank.threshold_j))
    range_error("tank.initial_energy_j", number_text(c.tank.initial_energy_j),
                fmt::format("must be finite and > tank.threshold_j ({})", number_text(c.tank.threshold_j)));
  if (c.tank.max_energy_j) {
    if (c.tank.rule != tank::UpdateRule::exact)
      range_error("tank.max_energy_j", number_text(*c.tank.max_energy_j), "is only meaningful with tank.rule = exact");
    if (!(std::isfinite(*c.tank.max_energy_j) && *c.tank.max_energy_j >= c.tank.initial_energy_j))
      range_error("tank.max_energy_j", number_text(*c.tank.max_energy_j), "must be finite and >= tank.initial_energy_j");
  }
  if (!(std::isfinite(c.tank.smooth_band_j) && c.tank.smooth_band_j >= 0.0))
    range_error("tank.smooth_band_j", number_text(c.tank.smooth_band_j), "must be a finite number >= 0");
  if (c.tank.power_limit_w && !(std::isfinite(*c.tank.power_limit_w) && *c.tank.power_limit_w > 0.0))
    range_error("tank.power_limit_w", number_text(*c.tank.power_limit_w), "must be a finite number > 0");
  if (c.tank.refill_stop_j) {
    const double stop = *c.tank.refill_stop_j;
    if (c.tank.rule != tank::UpdateRule::exact)
      range_error("tank.refill_stop_j", number_text(stop), "is only meaningful with tank.rule = exact");
    if (!(std::isfinite(stop) && stop > c.tank.threshold_j))
      range_error("tank.refill_stop_j", number_text(stop), "must be finite and > tank.threshold_j");
    if (c.tank.max_energy_j && stop > *c.tank.max_energy_j)
      range_error("tank.refill_stop_j", number_text(stop), "must be <= tank.max_energy_j");
  }
  if (!c.tank.ports.empty()) {
    try {
      tank::validate_ports(c.tank.ports);
    } catch (const std::invalid_argument& error) {
      range_error("tank.ports", fmt::format("'{}'", tank::to_string(c.tank.ports)), error.what());
    }
  }

  require_positive("sac.actor_lr", c.sac.actor_lr);
  require_positive("sac.critic_lr", c.sac.critic_lr);
  if (!(c.sac.gamma >= 0.0 && c.sac.gamma <= 1.0)) range_error("sac.gamma", number_text(c.sac.gamma), "must be in [0, 1]");
  if (!(c.sac.tau > 0.0 && c.sac.tau <= 1.0)) range_error("sac.tau", number_text(c.sac.tau), "must be in (0, 1]");
  require_at_least("sac.target_update_period", c.sac.target_update_period, 1);
  require_at_least("sac.batch_size", c.sac.batch_size, 1);
  require_at_least("sac.buffer_capacity", c.sac.buffer_capacity, 1);
  if (c.sac.batch_size > c.sac.buffer_capacity)
    range_error("sac.batch_size", std::to_string(c.sac.batch_size),
                fmt::format("must not exceed sac.buffer_capacity ({})", c.sac.buffer_capacity));
  if (c.sac.hidden_layers.empty()) range_error("sac.hidden_layers", "[]", "needs at least one layer");
  for (int size : c.sac.hidden_layers)
    if (size < 1 || size > 65536)
      range_error("sac.hidden_layers", fmt::format("[{}]", fmt::join(c.sac.hidden_layers, ", ")),
                  "every layer size must be in [1, 65536]");
  require_positive("sac.initial_alpha", c.sac.initial_alpha);
  if (!std::isfinite(c.sac.target_entropy))
    range_error("sac.target_entropy", number_text(c.sac.target_entropy), "must be finite");

  // Bounded so that step counters and the total (training_episodes × training_episode_steps) fit comfortably.
  require_in("schedule.training_episodes", c.schedule.training_episodes, 1, 10'000'000);
  require_in("schedule.training_episode_steps", c.schedule.training_episode_steps, 1, 100'000'000);
  require_at_least("schedule.learning_starts", c.schedule.learning_starts, 0);
  require_in("schedule.train_freq", c.schedule.train_freq, 1, c.schedule.training_episode_steps);
  if (c.schedule.training_episode_steps % c.schedule.train_freq != 0)
    range_error("schedule.train_freq", std::to_string(c.schedule.train_freq),
                fmt::format("must divide schedule.training_episode_steps ({}) so that every epoch ends with a "
                            "rollout", c.schedule.training_episode_steps));
  require_in("schedule.gradient_steps", c.schedule.gradient_steps, 0, 1'000'000);

  require_at_least("evaluation.every_episodes", c.evaluation.every_episodes, 0);
  require_at_least("evaluation.episodes", c.evaluation.episodes, 1);
  require_in("evaluation.episode_steps", c.evaluation.episode_steps, 1, 100'000'000);
  if (c.evaluation.policy == RunPolicy::best && c.evaluation.every_episodes == 0)
    range_error("evaluation.policy", "best",
                "needs evaluations to pick from (evaluation.every_episodes > 0); use evaluation.policy = last");

  if (!(std::isfinite(c.exploration.log_std_init) && std::fabs(c.exploration.log_std_init) <= 20.0))
    range_error("exploration.log_std_init", number_text(c.exploration.log_std_init), "must be in [-20, 20]");
  if (!(std::isfinite(c.exploration.action_noise_std) && c.exploration.action_noise_std >= 0.0))
    range_error("exploration.action_noise_std", number_text(c.exploration.action_noise_std), "must be >= 0");

  if (!(c.normalization.observation_clip > 0.0))
    range_error("normalization.observation_clip", number_text(c.normalization.observation_clip),
                "must be > 0 (.inf: no clipping)");
  require_positive("normalization.reward_clip", c.normalization.reward_clip);

  require_in("run.threads", c.run.threads, 0, 256);
  require_at_least("run.checkpoint_every_epochs", c.run.checkpoint_every_epochs, 1);
}

TrainConfig parse_train_config(const std::string& yaml_text, const std::string& source,
                               const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& error) {
    throw UserError(fmt::format("config {}: not valid YAML: {}", source, error.what()));
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw UserError(fmt::format("config {}: the top level must be a mapping of sections", source));
  TrainConfig config;
  try {
    for (const auto& assignment : overrides) apply_override(root, assignment, source);
    Reader reader(root, source);
    visit_fields(config, reader);
  } catch (const YAML::Exception& error) {  // e.g. a key that is itself a list or mapping (found by fuzzing)
    throw UserError(fmt::format("config {}: {}", source, error.msg));
  }
  validate(config);
  return config;
}

TrainConfig load_train_config(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw UserError(fmt::format("config {}: cannot open the file", path));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_train_config(text.str(), path, overrides);
}

std::string to_yaml(const TrainConfig& config) {
  Writer writer;
  visit_fields(config, writer);
  return writer.text();
}

std::string resume_incompatibility(const TrainConfig& saved, const TrainConfig& requested) {
  if (requested.schedule.training_episodes < saved.schedule.training_episodes)
    return fmt::format("schedule.training_episodes ({}) is below the saved run's ({})",
                       requested.schedule.training_episodes, saved.schedule.training_episodes);
  TrainConfig extended = saved;
  extended.schedule.training_episodes = requested.schedule.training_episodes;
  extended.run.threads = requested.run.threads;  // a resource, not a setting of the run
  extended.sac.learner = requested.sac.learner;  // how the same maths is computed; both read the checkpoints
  if (to_yaml(extended) == to_yaml(requested)) return "";
  // Name the first differing key: compare the resolved texts line by line (one key per line).
  std::istringstream a(to_yaml(extended)), b(to_yaml(requested));
  std::string section, line_a, line_b;
  while (std::getline(a, line_a) && std::getline(b, line_b)) {
    if (!line_a.empty() && line_a[0] != ' ') section = line_a.substr(0, line_a.find(':'));
    if (line_a != line_b) {
      const auto trim = [](const std::string& line) { return line.substr(line.find_first_not_of(' ')); };
      return fmt::format("{}.{} differs from the saved run's ({} vs {})", section,
                         trim(line_a).substr(0, trim(line_a).find(':')), trim(line_b), trim(line_a));
    }
  }
  return "the configuration differs from the saved run's";
}

std::string_view to_string(ExplorationMode value) { return enum_text(value); }
std::string_view to_string(LrSchedule value) { return enum_text(value); }
std::string_view to_string(Warmup value) { return enum_text(value); }
std::string_view to_string(UpdateOrder value) { return enum_text(value); }
std::string_view to_string(SdeResample value) { return enum_text(value); }
std::string_view to_string(RunPolicy value) { return enum_text(value); }
std::string_view to_string(LearnerKind value) { return enum_text(value); }

}  // namespace etank::config
