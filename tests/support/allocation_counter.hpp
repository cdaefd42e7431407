#pragma once
// Counts calls to the global operator new in the binary that links allocation_counter.cpp, so that a test
// can assert that a hot path allocates nothing. Link it only into a test binary of its own: it replaces the
// global allocation functions for the whole program.
namespace etank::testing_support {

long allocations_so_far();

}  // namespace etank::testing_support
