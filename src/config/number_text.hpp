#pragma once
// Internal to config/: one spelling of a double for YAML files and for error messages.
#include <string>

namespace etank::config {

/// The shortest text that reads back to the same double; YAML's .inf / -.inf for infinities.
std::string number_text(double value);

}  // namespace etank::config
