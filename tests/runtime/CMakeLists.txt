# A main that does not initialise the process: these tests check what library code leaves alone.
add_executable(runtime_test process_test.cpp)
target_link_libraries(runtime_test PRIVATE etank_runtime etank_stack ${TORCH_LIBRARIES} GTest::gtest GTest::gtest_main
                                           etank_warnings)
add_test(NAME runtime_test COMMAND runtime_test)
set_tests_properties(runtime_test PROPERTIES ENVIRONMENT "ETANK_ASSETS=${ETANK_ASSET_DIR}")
