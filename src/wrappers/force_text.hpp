#pragma once
// What the force fields share: the MuJoCo environment they push, and the text form of their flags and config keys: "BODY:X,Y,Z" followed by an optional tail
// after a separator character — `--force BODY:FX,FY,FZ[@STEP]`, `--force-periodic BODY:FX,FY,FZ~HZ`.
#include <array>
#include <string>
#include <string_view>

namespace etank::sim {
class MujocoEnv;
}
namespace etank::core {
class Env;
}

namespace etank::wrappers {

// The MuJoCo environment at the bottom of `env` (env.unwrapped()), which a force field pushes. Throws UserError
// naming `who` when the stack is not a MuJoCo one.
sim::MujocoEnv& mujoco_env_below(core::Env& env, std::string_view who);

struct ForceText {
  std::string body;
  std::array<double, 3> components{};  // finite
  bool has_tail = false;
  std::string_view tail;               // the text after the separator (a view into the input)
};

// `flag` and `form` name the flag and its expected form in the one-line UserError for malformed text.
ForceText parse_force_text(std::string_view text, char tail_separator, std::string_view flag, std::string_view form);
[[noreturn]] void malformed_force_text(std::string_view text, std::string_view why, std::string_view flag,
                                       std::string_view form);

}  // namespace etank::wrappers
