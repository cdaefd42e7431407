// TrainConfig → YAML (the config.yaml a run saves beside its checkpoints), and whether a saved run can be
// resumed with a requested configuration (compared through that text, key by key).
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "config/config_fields.hpp"
#include "config/number_text.hpp"
#include "config/train_config.hpp"

namespace etank::config {
namespace {

using fields::enum_text;
using fields::is_config_enum;
using fields::visit_fields;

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

}  // namespace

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

}  // namespace etank::config
