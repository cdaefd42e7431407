#pragma once
// Harness for the `--force BODY:FX,FY,FZ[@STEP]` parser. Checks: only UserError escapes; an accepted field
// has a body name, finite forces and a step >= 0; to_string → parse_force_field reads back the same field.
#include <cmath>
#include <string>
#include <string_view>

#include "fuzz/fuzz_contract.hpp"
#include "wrappers/force_field.hpp"

namespace etank::fuzzing {

inline bool same_force_field(const wrappers::ForceFieldConfig& a, const wrappers::ForceFieldConfig& b) {
  return a.body == b.body && a.force_n == b.force_n && a.torque_nm == b.torque_nm && a.start_step == b.start_step;
}

inline void check_force_field_input(std::string_view text) {
  expect_success_or_user_error([&] {
    const wrappers::ForceFieldConfig field = wrappers::parse_force_field(text);
    if (field.body.empty() || field.start_step < 0) finding("accepted an empty body or a step < 0");
    for (double component : field.force_n)
      if (!std::isfinite(component)) finding("accepted a non-finite force");
    const std::string written = wrappers::to_string(field);
    wrappers::ForceFieldConfig reread;
    try {
      reread = wrappers::parse_force_field(written);
    } catch (const UserError& error) {
      finding("to_string output '" + written + "' does not parse: " + error.what());
    }
    if (!same_force_field(field, reread)) finding("to_string → parse_force_field changed the field: " + written);
  });
}

}  // namespace etank::fuzzing
