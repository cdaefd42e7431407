# The tasks beyond the paper's two (the Pendulum's and the Door's tests live in sim/ and door/).
etank_add_test(envs_test
  SOURCES cheetah_env_test.cpp cheetah_config_test.cpp
  LIBS etank_stack)
# Replaces global operator new to count allocations: a binary of its own so no other test is affected.
etank_add_test(envs_allocation_test
  SOURCES cheetah_allocation_test.cpp ../support/allocation_counter.cpp
  LIBS etank_stack)
etank_add_test(envs_cli_test
  SOURCES cheetah_cli_test.cpp
  LIBS etank_io)
add_dependencies(envs_cli_test etank)
if(TARGET etank_rl)
  etank_add_test(envs_train_cli_test
    SOURCES cheetah_train_cli_test.cpp
    LIBS etank_io)
  add_dependencies(envs_train_cli_test etank)
endif()

# Tasks from outside: the example plugin (examples/custom_task), built here from the same source so that the
# registry's tests and every-task test run it on every build; check-install builds it against the installed
# package as a user would.
add_library(reacher_task_plugin MODULE ${PROJECT_SOURCE_DIR}/examples/custom_task/reacher_task.cpp)
target_link_libraries(reacher_task_plugin PRIVATE etank_envs etank_warnings)
# The source includes <etank/envs/…> as against the installed headers: the same layout over src/.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/installed_layout)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR}/installed_layout/etank SYMBOLIC)
target_include_directories(reacher_task_plugin PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/installed_layout)
target_compile_definitions(reacher_task_plugin PRIVATE
  REACHER_MJCF="${PROJECT_SOURCE_DIR}/examples/custom_task/reacher.xml")
set(plugin_paths
  ETANK_TEST_REACHER_PLUGIN="$<TARGET_FILE:reacher_task_plugin>"
  ETANK_TEST_NOT_A_PLUGIN="$<TARGET_FILE:etank_io>")
etank_add_test(task_registry_test
  SOURCES task_registry_test.cpp
  LIBS etank_stack)
target_compile_definitions(task_registry_test PRIVATE ${plugin_paths})
add_dependencies(task_registry_test reacher_task_plugin)
# Counts global operator new (a binary of its own).
etank_add_test(every_task_test
  SOURCES every_task_test.cpp ../support/allocation_counter.cpp
  LIBS etank_stack)
target_compile_definitions(every_task_test PRIVATE ${plugin_paths})
add_dependencies(every_task_test reacher_task_plugin)
etank_add_test(plugin_cli_test
  SOURCES plugin_cli_test.cpp
  LIBS etank_io)
target_compile_definitions(plugin_cli_test PRIVATE ${plugin_paths})
add_dependencies(plugin_cli_test etank reacher_task_plugin)
if(TARGET etank_rl)
  etank_add_test(plugin_train_cli_test
    SOURCES plugin_train_cli_test.cpp
    LIBS etank_io)
  target_compile_definitions(plugin_train_cli_test PRIVATE ${plugin_paths})
  add_dependencies(plugin_train_cli_test etank reacher_task_plugin)
endif()
