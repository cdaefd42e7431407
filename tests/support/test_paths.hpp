#pragma once
// Where the tests find the source tree and this build's etank binary. The values live in a file the build
// generates (tests/CMakeLists.txt: test_paths.cpp), not in compile definitions: an absolute path on each test
// file's command line makes every test a ccache miss in another checkout (CI's clean clone) although nothing
// in it changed; one generated file is then the only miss.
namespace etank::test {

const char* source_dir();    ///< the source tree's root (configs/, README.md, fuzz/), absolute
const char* etank_binary();  ///< the etank CLI of this build, absolute

}  // namespace etank::test
