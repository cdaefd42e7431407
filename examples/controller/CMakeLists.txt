# A downstream project: a robot controller that takes etank's energy tank from the installed package.
# Not part of etank's build; scripts/check-install builds it against an installed etank:
#   cmake -S examples/controller -B build/controller -DCMAKE_PREFIX_PATH=<etank prefix>
#   cmake --build build/controller && build/controller/impedance_controller
cmake_minimum_required(VERSION 3.20)
project(etank_controller_example LANGUAGES CXX)

# etank::tank links nothing but the C++ standard library (no MuJoCo, no torch, no fmt) and brings the C++20
# its headers need.
find_package(etank 0.2 CONFIG REQUIRED COMPONENTS tank)

add_executable(impedance_controller impedance_controller.cpp)
target_link_libraries(impedance_controller PRIVATE etank::tank)
target_compile_options(impedance_controller PRIVATE -Wall -Wextra)
