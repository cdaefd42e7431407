// The main of every test binary that runs MuJoCo or torch: the process settings the CLI makes (MuJoCo's
// handlers, torch's pools at one thread) are the program's to make, so the test program makes them too.
#include <gtest/gtest.h>

#include "runtime/process.hpp"

int main(int argc, char** argv) {
  etank::runtime::initialize_process();
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
