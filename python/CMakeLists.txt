# The `etank` Python module: etank/ (the Python package) and _etank (pybind11 bindings over the C++ libraries),
# built when Python 3 with numpy and pybind11 (Debian: python3-dev python3-numpy pybind11-dev) are found.
# In the build tree the package is assembled in ${CMAKE_BINARY_DIR}/python (PYTHONPATH for the tests); it is
# installed into <prefix>/lib/python3/dist-packages/etank.
if(NOT TARGET etank_stack)
  message(STATUS "etank Python module: off (needs the simulator, ETANK_WITH_SIM)")
  return()
endif()
# An instrumented module cannot load into an uninstrumented interpreter (the sanitizer runtime must come first).
if(ETANK_SANITIZE OR ETANK_BUILD_FUZZERS)
  message(STATUS "etank Python module: off in sanitizer and fuzzer builds")
  return()
endif()
# The interpreter Debian's numpy and pybind11 are built for, rather than another one earlier in PATH (pyenv).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module NumPy)
if(Python_FOUND)
  find_package(pybind11 CONFIG)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "etank Python module: off (Python 3 with numpy and pybind11 not found; see scripts/setup)")
  return()
endif()
message(STATUS "etank Python module: on (${Python_EXECUTABLE}, pybind11 ${pybind11_VERSION})")

set(ETANK_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/etank)
set(ETANK_INSTALL_PYTHONDIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/etank)

# NO_EXTRAS: no link-time optimisation of thin bindings (its serial LTRANS link cost more CI time than it saves).
pybind11_add_module(etank_python MODULE NO_EXTRAS etank_module.cpp bindings.cpp tank_bindings.cpp env_bindings.cpp
  task_bindings.cpp)
set_target_properties(etank_python PROPERTIES OUTPUT_NAME _etank LIBRARY_OUTPUT_DIRECTORY ${ETANK_PYTHON_PACKAGE_DIR})
target_compile_definitions(etank_python PRIVATE ETANK_VERSION="${PROJECT_VERSION}")
# runtime::initialize_process() compiled into the module without torch: the module must not load Debian's
# libtorch into a Python process that may hold PyTorch's own (two copies of the same symbols), so it never
# touches torch's threads; MuJoCo's handlers and (on request) OpenBLAS's threads are set as the CLI sets them.
target_sources(etank_python PRIVATE ${PROJECT_SOURCE_DIR}/src/runtime/process.cpp ${PROJECT_SOURCE_DIR}/src/runtime/blas.cpp)
target_link_libraries(etank_python PRIVATE etank_stack etank_render mujoco::mujoco ${CMAKE_DL_LIBS} etank_warnings)
# Installed beside the package, the module finds the libraries in <prefix>/lib.
file(RELATIVE_PATH etank_python_to_lib "/${ETANK_INSTALL_PYTHONDIR}" "/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(etank_python PROPERTIES INSTALL_RPATH "$ORIGIN/${etank_python_to_lib}")

# The Python sources, copied next to the module at build time.
set(etank_python_sources __init__.py envs.py passivize.py tasks.py)
foreach(source IN LISTS etank_python_sources)
  add_custom_command(TARGET etank_python POST_BUILD
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/etank/${source}
                             ${ETANK_PYTHON_PACKAGE_DIR}/${source}
                     VERBATIM)
endforeach()
list(TRANSFORM etank_python_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/etank/)
set_property(TARGET etank_python APPEND PROPERTY LINK_DEPENDS ${etank_python_sources})

install(TARGETS etank_python LIBRARY DESTINATION ${ETANK_INSTALL_PYTHONDIR})
install(FILES ${etank_python_sources} DESTINATION ${ETANK_INSTALL_PYTHONDIR})

# pytest, one CTest test per file; no cache or bytecode written into the source tree.
# The Gymnasium tests run once more against each Gymnasium at hand: the stand-in in tests/gymnasium_standin
# (Gymnasium is no Debian package, so CI has no other), and a real source tree when ETANK_GYMNASIUM_SOURCES names
# the directory holding its gymnasium/ package (Debian's python3-cloudpickle and python3-typing-extensions too).
set(ETANK_GYMNASIUM_SOURCES "" CACHE PATH "A Gymnasium source tree the Python tests also run against (optional)")
if(ETANK_BUILD_TESTS)
  function(etank_add_python_test name test_file python_path)
    add_test(NAME ${name} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs ${test_file})
    set_tests_properties(${name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${python_path};PYTHONDONTWRITEBYTECODE=1;ETANK_ASSETS=${ETANK_ASSET_DIR};ETANK_BINARY=$<TARGET_FILE:etank>;ETANK_TEST_REACHER_PLUGIN=$<TARGET_FILE:reacher_task_plugin>")
  endfunction()
  set(etank_python_path ${CMAKE_BINARY_DIR}/python)
  set(gymnasium_flavours standin)
  set(gymnasium_path_standin ${CMAKE_CURRENT_SOURCE_DIR}/tests/gymnasium_standin)
  if(ETANK_GYMNASIUM_SOURCES)
    list(APPEND gymnasium_flavours gymnasium)
    set(gymnasium_path_gymnasium ${ETANK_GYMNASIUM_SOURCES})
  endif()
  file(GLOB etank_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file IN LISTS etank_python_tests)
    get_filename_component(test_name ${test_file} NAME_WE)
    # the registry's tests need a Gymnasium: only their variants below run them
    if(NOT test_name STREQUAL "test_gymnasium_registry")
      etank_add_python_test(Python.${test_name} ${test_file} ${etank_python_path})
    endif()
    if(test_name MATCHES "^test_gymnasium_")
      foreach(flavour IN LISTS gymnasium_flavours)
        etank_add_python_test(Python.${test_name}.${flavour} ${test_file}
                              "${gymnasium_path_${flavour}}:${etank_python_path}")
      endforeach()
    endif()
  endforeach()
endif()
