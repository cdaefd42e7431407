// YAML ⇄ TrainConfig. One list of fields (visit_fields) drives reading, unknown-key detection and writing,
// so a key added to the struct cannot be forgotten by one of them.
#include "config/train_config.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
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
  v.section("tank");
  v.field("mode", c.tank.mode);
  v.field("initial_energy_j", c.tank.initial_energy_j);
  v.field("threshold_j", c.tank.threshold_j);
  v.field("rule", c.tank.rule);
  v.section("sac");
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
  v.field("epochs", c.schedule.epochs);
  v.field("steps_per_epoch", c.schedule.steps_per_epoch);
  v.field("steps_per_trajectory", c.schedule.steps_per_trajectory);
  v.field("steps_before_training", c.schedule.steps_before_training);
  v.field("gradient_steps", c.schedule.gradient_steps);
  v.section("exploration");
  v.field("mode", c.exploration.mode);
  v.field("log_std_init", c.exploration.log_std_init);
  v.field("full_std", c.exploration.full_std);
  v.field("use_expln", c.exploration.use_expln);
  v.field("learn_features", c.exploration.learn_features);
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
  v.field("eval_episodes", c.run.eval_episodes);
  v.done();
}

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

  void finish_section() {
    if (section_.empty() || !node_ || !node_.IsMap()) return;
    for (const auto& entry : node_) {
      const std::string key = entry.first.as<std::string>();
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

// Shortest text that reads back to the same double.
std::string number_text(double value) { return fmt::format("{}", value); }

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
  void field(const std::string& key, const std::vector<int>& value) {
    out_ << YAML::Key << key << YAML::Value << YAML::Flow << value;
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

void require_one_of(const std::string& key, const std::string& value, const std::vector<std::string>& choices) {
  if (std::find(choices.begin(), choices.end(), value) == choices.end())
    range_error(key, "'" + value + "'", fmt::format("must be one of {}", fmt::join(choices, ", ")));
}

}  // namespace

void validate(const TrainConfig& c) {
  require_one_of("env.name", c.env.name, {"pendulum", "door"});
  require_one_of("tank.mode", c.tank.mode, {"off", "inference", "extended_termination", "extended_state"});
  require_one_of("tank.rule", c.tank.rule, {"no_refill", "exact"});
  if (!(std::isfinite(c.tank.threshold_j) && c.tank.threshold_j >= 0.0))
    range_error("tank.threshold_j", number_text(c.tank.threshold_j), "must be a finite number >= 0");
  if (!(std::isfinite(c.tank.initial_energy_j) && c.tank.initial_energy_j > c.tank.threshold_j))
    range_error("tank.initial_energy_j", number_text(c.tank.initial_energy_j),
                fmt::format("must be finite and > tank.threshold_j ({})", number_text(c.tank.threshold_j)));

  require_positive("sac.actor_lr", c.sac.actor_lr);
  require_positive("sac.critic_lr", c.sac.critic_lr);
  require_one_of("sac.lr_schedule", c.sac.lr_schedule, {"constant", "linear"});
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

  require_at_least("schedule.epochs", c.schedule.epochs, 1);
  require_at_least("schedule.steps_per_epoch", c.schedule.steps_per_epoch, 1);
  require_at_least("schedule.steps_per_trajectory", c.schedule.steps_per_trajectory, 1);
  require_at_least("schedule.steps_before_training", c.schedule.steps_before_training, 0);
  require_at_least("schedule.gradient_steps", c.schedule.gradient_steps, 0);

  require_one_of("exploration.mode", c.exploration.mode, {"gsde", "gaussian"});
  require_one_of("exploration.warmup", c.exploration.warmup, {"policy", "random"});
  if (!(std::isfinite(c.exploration.log_std_init) && std::fabs(c.exploration.log_std_init) <= 20.0))
    range_error("exploration.log_std_init", number_text(c.exploration.log_std_init), "must be in [-20, 20]");
  if (!(std::isfinite(c.exploration.action_noise_std) && c.exploration.action_noise_std >= 0.0))
    range_error("exploration.action_noise_std", number_text(c.exploration.action_noise_std), "must be >= 0");

  require_positive("normalization.observation_clip", c.normalization.observation_clip);
  require_positive("normalization.reward_clip", c.normalization.reward_clip);

  require_at_least("run.threads", c.run.threads, 0);
  if (c.run.threads > 256) range_error("run.threads", std::to_string(c.run.threads), "must be <= 256");
  require_at_least("run.checkpoint_every_epochs", c.run.checkpoint_every_epochs, 1);
  require_at_least("run.eval_episodes", c.run.eval_episodes, 0);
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
  auto differ = [](const std::string& key, const auto& a, const auto& b) -> std::string {
    if (a == b) return "";
    return fmt::format("{} differs from the saved run's ({} vs {})", key, fmt::format("{}", b), fmt::format("{}", a));
  };
  for (const std::string& message :
       {differ("env.name", saved.env.name, requested.env.name),
        differ("tank.mode", saved.tank.mode, requested.tank.mode),
        differ("sac.hidden_layers", fmt::format("[{}]", fmt::join(saved.sac.hidden_layers, ", ")),
               fmt::format("[{}]", fmt::join(requested.sac.hidden_layers, ", "))),
        differ("sac.buffer_capacity", saved.sac.buffer_capacity, requested.sac.buffer_capacity),
        differ("exploration.mode", saved.exploration.mode, requested.exploration.mode),
        differ("exploration.full_std", saved.exploration.full_std, requested.exploration.full_std),
        differ("normalization.observations", saved.normalization.observations, requested.normalization.observations),
        differ("normalization.rewards", saved.normalization.rewards, requested.normalization.rewards),
        differ("schedule.steps_per_epoch", saved.schedule.steps_per_epoch, requested.schedule.steps_per_epoch)})
    if (!message.empty()) return message;
  if (requested.schedule.epochs < saved.schedule.epochs)
    return fmt::format("schedule.epochs ({}) is below the saved run's ({})", requested.schedule.epochs,
                       saved.schedule.epochs);
  return "";
}

}  // namespace etank::config
