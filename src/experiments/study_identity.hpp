#pragma once
// study.json: what a study directory holds (its kind and every setting that changes results). A directory
// is either new, or holds this very study (re-running resumes it), or is refused, so that two different
// studies never mix their runs.
#include <filesystem>
#include <nlohmann/json.hpp>

namespace etank::experiments {

// Creates the directory and writes `identity` to its study.json, or checks that it holds the same study.
// Throws UserError when it holds a different study, or files that are not a study's.
void claim_study_dir(const std::filesystem::path& study_dir, const nlohmann::json& identity);

// The study.json of a study directory; throws UserError when there is none or it is not JSON.
nlohmann::json read_study_identity(const std::filesystem::path& study_dir);

}  // namespace etank::experiments
