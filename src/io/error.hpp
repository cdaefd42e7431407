#pragma once
// Errors a user can fix (bad config, bad arguments, missing files). The CLI prints what() on one line and
// exits non-zero; anything else escaping to main is a bug and is reported as such.
#include <stdexcept>
#include <string>

namespace etank {

class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace etank
