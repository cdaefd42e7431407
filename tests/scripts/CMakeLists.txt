# Tests of the scripts/ tools. scripts/import-robosuite-benchmark needs torch for Python (Debian's python3-torch,
# importable by /usr/bin/python3): the test reports itself skipped (77) where it is missing.
find_program(ETANK_DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(ETANK_DEBIAN_PYTHON)
  add_test(NAME scripts.import_robosuite_benchmark
           COMMAND ${ETANK_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/import_robosuite_benchmark_test.py)
  set_tests_properties(scripts.import_robosuite_benchmark PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# The published quick study recomputes from its raw files (scripts/publish-study, recompute-pendulum-summary).
if(ETANK_DEBIAN_PYTHON)
  add_test(NAME scripts.recompute_pendulum_summary
           COMMAND ${ETANK_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/recompute_pendulum_summary_test.py)
  set_tests_properties(scripts.recompute_pendulum_summary PROPERTIES TIMEOUT 300)
endif()
