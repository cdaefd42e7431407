// YAML → TrainConfig: reading a file and --set overrides, refusing unknown and replaced keys. The list of fields
// (config_fields.hpp) drives this reader and the writer (train_config_writer.cpp), so a key added to the struct
// cannot be forgotten by one of them; the ranges are checked in train_config_validation.cpp.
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

#include "config/config_fields.hpp"
#include "config/number_text.hpp"
#include "io/error.hpp"

namespace etank::config {
namespace {

using fields::enum_from;
using fields::enum_text;
using fields::is_config_enum;
using fields::names_of;
using fields::visit_fields;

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

}  // namespace

// Shortest text that reads back to the same double (YAML spells infinity .inf).
std::string number_text(double value) {
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  return fmt::format("{}", value);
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

std::string_view to_string(ExplorationMode value) { return enum_text(value); }
std::string_view to_string(LrSchedule value) { return enum_text(value); }
std::string_view to_string(Warmup value) { return enum_text(value); }
std::string_view to_string(UpdateOrder value) { return enum_text(value); }
std::string_view to_string(SdeResample value) { return enum_text(value); }
std::string_view to_string(RunPolicy value) { return enum_text(value); }
std::string_view to_string(LearnerKind value) { return enum_text(value); }
std::string_view to_string(TrainingLoop value) { return enum_text(value); }

}  // namespace etank::config
