#pragma once
// What every fuzz harness enforces: the function under test either returns or throws etank::UserError.
// Anything else escaping (std::out_of_range, a YAML or torch exception, ...) would reach the CLI's
// "internal error" branch, so it is a Finding. The libFuzzer entry points abort on a Finding (libFuzzer
// saves the input as a crasher); tests/reliability/fuzz_regression_test.cpp replays the corpus and the
// saved crashers through the same harnesses and fails on one.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>

#include "io/error.hpp"

namespace etank::fuzzing {

struct Finding : std::logic_error {
  using std::logic_error::logic_error;
};

[[noreturn]] inline void finding(const std::string& what) { throw Finding(what); }

// Runs body(); a UserError is an accepted refusal, every other exception is a Finding.
template <class Body>
void expect_success_or_user_error(Body&& body) {
  try {
    body();
  } catch (const Finding&) {
    throw;
  } catch (const etank::UserError&) {
  } catch (const std::exception& error) {
    finding(std::string("a non-UserError exception escaped: ") + error.what());
  } catch (...) {
    finding("a non-std exception escaped");
  }
}

// The libFuzzer side: a Finding aborts so libFuzzer records the input.
template <class Check>
int run_or_abort(Check&& check) {
  try {
    check();
  } catch (const Finding& found) {
    std::fprintf(stderr, "fuzz finding: %s\n", found.what());
    std::abort();
  }
  return 0;
}

}  // namespace etank::fuzzing
