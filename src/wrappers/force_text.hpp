#pragma once
// The text form shared by the force-field flags and config keys: "BODY:X,Y,Z" followed by an optional tail
// after a separator character — `--force BODY:FX,FY,FZ[@STEP]`, `--force-periodic BODY:FX,FY,FZ~HZ`.
#include <array>
#include <string>
#include <string_view>

namespace etank::wrappers {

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
