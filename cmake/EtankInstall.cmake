# The installed package (`cmake --install build --prefix P`, and the Debian package CPack builds from it):
#   P/bin/etank                                  the CLI (RPATH $ORIGIN/../lib)
#   P/lib/libetank_<folder>.so.0.2.0             one shared library per folder, SONAME libetank_<folder>.so.0.2
#   P/include/etank/<folder>/*.hpp               the public headers in the source layout
#   P/share/etank/{assets,configs}               the MJCF models and YAML presets, found at run time relative to
#                                                the installed libraries and CLI (not the source tree)
#   P/lib/cmake/etank/                           find_package(etank 0.2 CONFIG COMPONENTS tank|sim|rl)
#   P/lib/pkgconfig/etank-tank.pc                the tank for build systems without CMake
# Components: tank (etank::tank, no dependency at all), sim (core, io, config, runtime, sim, envs, wrappers, stack,
# policies: MuJoCo, fmt, nlohmann_json), rl (rl_data, rl, experiments: libtorch).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(ETANK_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/etank")
set(ETANK_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/etank")
# Relative paths, so that the installed tree works wherever it is copied (a temporary prefix, /usr in the .deb).
file(RELATIVE_PATH ETANK_LIB_TO_DATA "/${CMAKE_INSTALL_LIBDIR}" "/${ETANK_INSTALL_DATADIR}")
file(RELATIVE_PATH ETANK_BIN_TO_DATA "/${CMAKE_INSTALL_BINDIR}" "/${ETANK_INSTALL_DATADIR}")
file(RELATIVE_PATH etank_bin_to_lib "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_LIBDIR}")
# $ORIGIN/../lib serves the CLI in bin/ and the libraries in lib/ alike (lib/../lib).
set(CMAKE_INSTALL_RPATH "$ORIGIN/${etank_bin_to_lib}")

# etank_library(TARGET COMPONENT tank|sim|rl [HEADERS folder]): the SONAME, the include directories for the
# build tree and for the installed package (<prefix>/include for <etank/tank/energy_tank.hpp>, and
# <prefix>/include/etank for the headers' own "tank/…" includes), the export as etank::<name>, and the headers of
# src/<folder>/ (default: the target's name without etank_).
function(etank_library target)
  cmake_parse_arguments(ARG "" "COMPONENT;HEADERS" "" ${ARGN})
  string(REGEX REPLACE "^etank_" "" name ${target})
  if(NOT ARG_HEADERS)
    set(ARG_HEADERS ${name})
  endif()
  get_target_property(type ${target} TYPE)
  set(scope PUBLIC)
  if(type STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  else()
    # 0.x: every minor version may change the ABI, so the SONAME carries major.minor.
    set_target_properties(${target} PROPERTIES VERSION ${PROJECT_VERSION}
                                               SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
    # A shared library's exported functions are interposable by default, so GCC neither inlines one into
    # another nor calls it directly (every call goes through the PLT): a multi-port tank's gate + update cost
    # 810 instructions per tick that way (callgrind). Nothing of etank is meant to be interposed.
    target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
  endif()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  # The headers use C++20 (std::span): a consumer linking etank::<name> compiles with at least C++20.
  target_compile_features(${target} ${scope} cxx_std_20)
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/etank>)
  add_library(etank::${name} ALIAS ${target})
  install(TARGETS ${target} EXPORT etank-${ARG_COMPONENT}-targets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  if(NOT ARG_HEADERS STREQUAL "NONE")
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/${ARG_HEADERS}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/etank/${ARG_HEADERS}
            FILES_MATCHING PATTERN "*.hpp")
  endif()
  set_property(GLOBAL APPEND PROPERTY ETANK_EXPORTED_COMPONENTS ${ARG_COMPONENT})
endfunction()

# Called once at the end of the top-level CMakeLists: data, package files, pkg-config, CPack.
function(etank_install_package)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION ${ETANK_INSTALL_DATADIR}/assets)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION ${ETANK_INSTALL_DATADIR}/configs)

  get_property(components GLOBAL PROPERTY ETANK_EXPORTED_COMPONENTS)
  list(REMOVE_DUPLICATES components)
  foreach(component IN LISTS components)
    install(EXPORT etank-${component}-targets NAMESPACE etank:: DESTINATION ${ETANK_INSTALL_CMAKEDIR})
  endforeach()
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/etank-config.cmake.in
                                ${PROJECT_BINARY_DIR}/etank-config.cmake
                                INSTALL_DESTINATION ${ETANK_INSTALL_CMAKEDIR})
  # 0.x: a 0.2 request accepts 0.2.*, not 0.3 (minor versions may break the API).
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/etank-config-version.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/etank-config.cmake ${PROJECT_BINARY_DIR}/etank-config-version.cmake
          ${PROJECT_SOURCE_DIR}/cmake/etank-mujoco-includes.cmake
          DESTINATION ${ETANK_INSTALL_CMAKEDIR})

  # pkg-config: the prefix is found from the .pc file's own place, so a moved prefix still works.
  set(pc_dir "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
  file(RELATIVE_PATH pc_to_prefix "/${pc_dir}" "/")
  string(REGEX REPLACE "/$" "" pc_to_prefix "${pc_to_prefix}")
  configure_file(${PROJECT_SOURCE_DIR}/cmake/etank-tank.pc.in ${PROJECT_BINARY_DIR}/etank-tank.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/etank-tank.pc DESTINATION ${pc_dir})

  # The Debian package: `cpack --config build/release/CPackConfig.cmake` → etank_0.2.0_amd64.deb. The
  # libraries' Debian dependencies are computed by dpkg-shlibdeps; gnuplot draws the studies' figures.
  set(CPACK_GENERATOR DEB)
  set(CPACK_PACKAGE_NAME etank)
  set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
  set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Passive learning with virtual energy tanks: library, CLI, MJCF tasks")
  set(CPACK_PACKAGE_CONTACT "etank developers <etank@localhost>")
  set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  set(CPACK_DEBIAN_PACKAGE_SECTION science)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  # dpkg-shlibdeps runs in the staging root: etank's own libraries are found there, not asked of Debian.
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS usr/${CMAKE_INSTALL_LIBDIR})
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "gnuplot-nox")
  # What find_package(etank COMPONENTS sim rl) needs at build time, and the Python module's numpy.
  set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libmujoco-dev, libfmt-dev, nlohmann-json3-dev, libtorch-dev, python3-numpy")
  include(CPack)
endfunction()
