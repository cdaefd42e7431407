#include "experiments/study_identity.hpp"

#include <fstream>
#include <system_error>

#include "io/atomic_file.hpp"
#include "io/error.hpp"
#include "io/output_dir.hpp"

namespace etank::experiments {

namespace fs = std::filesystem;
using nlohmann::json;

json read_study_identity(const fs::path& study_dir) {
  const fs::path path = study_dir / "study.json";
  std::ifstream in(path);
  if (!in) throw UserError(study_dir.string() + " is not a study directory (no study.json)");
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    throw UserError(path.string() + " is not valid JSON: is this a study directory?");
  }
}

void claim_study_dir(const fs::path& study_dir, const json& identity) {
  const std::string kind = identity.at("study").get<std::string>();
  if (fs::exists(study_dir / "study.json")) {
    const json existing = read_study_identity(study_dir);
    if (existing != identity) {
      throw UserError(study_dir.string() + " holds a different study (" + existing.dump() + "); choose another --out");
    }
    return;
  }
  if (io::directory_has_entries(study_dir)) {
    throw UserError(study_dir.string() + " is not empty and holds no " + kind + " study; choose another --out");
  }
  std::error_code error;
  fs::create_directories(study_dir, error);
  if (error) throw UserError("cannot create " + study_dir.string() + ": " + error.message());
  io::write_file_atomic(study_dir / "study.json", identity.dump(2) + "\n");
}

}  // namespace etank::experiments
