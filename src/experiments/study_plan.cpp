#include "experiments/study_plan.hpp"

#include "experiments/command_output.hpp"

#include <cassert>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "experiments/study_files.hpp"
#include "io/atomic_file.hpp"
#include "io/error.hpp"

namespace etank::experiments {

namespace fs = std::filesystem;
using nlohmann::json;

std::string slug(const std::string& name) {
  std::string s = name;
  for (char& c : s) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                       c == '.' || c == '_';
    if (!plain) c = '_';
  }
  return s;
}

namespace {

json task_to_json(const StudyTask& t) {
  return {{"name", t.name}, {"output", t.output.string()}, {"args", t.args}, {"resume_args", t.resume_args}};
}

StudyTask task_from_json(const json& j) {
  return {j.at("name").get<std::string>(), fs::path(j.at("output").get<std::string>()),
          j.at("args").get<std::vector<std::string>>(), j.at("resume_args").get<std::vector<std::string>>()};
}

}  // namespace

void check_plan(const StudyPlan& plan) {
  std::set<std::string> seen;
  for (const auto& stage : plan.stages) {
    for ([[maybe_unused]] const auto& before : stage.after) assert(seen.count(slug(before)) == 1);
    [[maybe_unused]] const bool unique = seen.insert(slug(stage.name)).second;
    assert(unique);
  }
}

std::string study_command_line(const StudyPlan& plan) {
  std::string command = "etank";
  for (const auto& arg : plan.command)
    command += " " + (arg.find_first_of(" '\"$") == std::string::npos ? arg : shell_quote(arg));
  return command;
}

void write_plan(const StudyPlan& plan) {
  check_plan(plan);
  json stages = json::array();
  for (const auto& stage : plan.stages) {
    json tasks = json::array();
    for (const auto& t : stage.tasks) tasks.push_back(task_to_json(t));
    stages.push_back({{"name", stage.name}, {"after", stage.after}, {"tasks", tasks}});
  }
  const json j{{"study_dir", plan.study_dir.string()}, {"command", plan.command}, {"stages", stages}};
  io::write_file_atomic(plan_file(plan.study_dir), j.dump(2) + "\n");
}

StudyPlan read_plan(const fs::path& study_dir) {
  const fs::path path = plan_file(study_dir);
  std::ifstream in(path);
  if (!in) throw UserError(study_dir.string() + " is not a study directory (no " + path.filename().string() + ")");
  try {
    const json j = json::parse(in);
    StudyPlan plan{fs::path(j.at("study_dir").get<std::string>()), j.at("command").get<std::vector<std::string>>(),
                   {}};
    for (const auto& s : j.at("stages")) {
      StudyStage stage{s.at("name").get<std::string>(), {}, s.at("after").get<std::vector<std::string>>()};
      for (const auto& t : s.at("tasks")) stage.tasks.push_back(task_from_json(t));
      plan.stages.push_back(std::move(stage));
    }
    return plan;
  } catch (const json::exception& e) {
    throw UserError(path.string() + " is not a study plan: " + e.what());
  }
}

const StudyStage& find_stage(const StudyPlan& plan, const std::string& name_or_slug) {
  std::string known;
  for (const auto& stage : plan.stages) {
    if (stage.name == name_or_slug || slug(stage.name) == name_or_slug) return stage;
    known += (known.empty() ? "" : ", ") + slug(stage.name);
  }
  throw UserError("the study in " + plan.study_dir.string() + " has no stage '" + name_or_slug + "' (stages: " + known +
                  ")");
}

}  // namespace etank::experiments
