#pragma once
// A study as data: stages of tasks and the stages each waits for. A study (the Pendulum study, a sweep)
// builds a plan; a launcher (the local process pool, Slurm) runs it. Every task is an ordinary `etank`
// command that completes one output directory, so a plan can be run anywhere the study directory is visible,
// resumed from its files, and inspected with `etank status`.
#include <filesystem>
#include <string>
#include <vector>

namespace etank::experiments {

struct StudyTask {
  std::string name;                      // for messages and logs, e.g. "train phi_inf seed 7"
  std::filesystem::path output;          // the directory (or file) the task completes
  std::vector<std::string> args;         // etank arguments for a fresh start (no program name)
  std::vector<std::string> resume_args;  // when non-empty and `output` holds checkpoints/: continue instead
};

struct StudyStage {
  std::string name;                      // unique in the plan, e.g. "train phi_inf"
  std::vector<StudyTask> tasks;          // independent of each other: run in parallel
  std::vector<std::string> after;        // names of the stages that must complete first
};

struct StudyPlan {
  std::filesystem::path study_dir;       // absolute
  std::vector<std::string> command;      // the etank arguments that made the plan: the resume command
  std::vector<StudyStage> stages;        // every stage after the stages it waits for
};

// The command line that made the plan (`etank reproduce pendulum …`), shell-quoted where needed: running it
// again resumes the study.
std::string study_command_line(const StudyPlan& plan);

// "train phi_inf" → "train_phi_inf": the stage's name in file and job names.
std::string slug(const std::string& name);

// plan.json in the study directory: written (atomically) by every launch, read by `etank study-task` and
// `etank status`. Reading throws UserError naming the file when it is missing or malformed.
void write_plan(const StudyPlan& plan);
StudyPlan read_plan(const std::filesystem::path& study_dir);

// The stage with this name or slug; throws UserError listing the plan's stages when there is none.
const StudyStage& find_stage(const StudyPlan& plan, const std::string& name_or_slug);

// Asserts the plan is well formed (programmer errors): unique stage names, `after` names earlier stages.
void check_plan(const StudyPlan& plan);

}  // namespace etank::experiments
