#include "rl/loop_state.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>
#include <string>

#include "io/error.hpp"

namespace etank::rl {
using nlohmann::json;
namespace {

// std::mt19937_64's own text form: exact, and portable across standard libraries.
std::string rng_text(const std::mt19937_64& rng) {
  std::ostringstream out;
  out << rng;
  return out.str();
}

void rng_from(const json& j, const char* key, std::mt19937_64& rng) {
  std::istringstream in(j.at(key).get<std::string>());
  in >> rng;
  if (!in) throw UserError(fmt::format("checkpoint: random state '{}' is unreadable", key));
}

}  // namespace

json to_json(const LoopState& s) {
  return {{"epoch", s.epoch}, {"env_steps", s.env_steps}, {"grad_steps", s.grad_steps}, {"wall_s", s.wall_s},
          {"best_score", std::isfinite(s.best_score) ? json(s.best_score) : json(nullptr)},
          {"env_rng", rng_text(s.env_rng)}, {"sample_rng", rng_text(s.sample_rng)},
          {"explore_rng", rng_text(s.explore_rng)}};
}

void from_json(const json& j, LoopState& s) {
  s.epoch = j.at("epoch").get<int>();
  s.env_steps = j.at("env_steps").get<std::int64_t>();
  s.grad_steps = j.at("grad_steps").get<std::int64_t>();
  s.wall_s = j.at("wall_s").get<double>();
  s.best_score = j.at("best_score").is_null() ? -std::numeric_limits<double>::infinity() : j.at("best_score").get<double>();
  rng_from(j, "env_rng", s.env_rng);
  rng_from(j, "sample_rng", s.sample_rng);
  rng_from(j, "explore_rng", s.explore_rng);
}

}  // namespace etank::rl
