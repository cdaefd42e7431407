find_package(nlohmann_json REQUIRED)
etank_add_test(door_test
  SOURCES door_model_test.cpp joint_velocity_transducer_test.cpp door_env_test.cpp door_expert_test.cpp
  LIBS etank_stack etank_experiments)
etank_add_test(door_robosuite_test
  SOURCES door_robosuite_test.cpp
  LIBS etank_stack)
etank_add_test(door_cli_test
  SOURCES door_cli_test.cpp
  LIBS etank_io nlohmann_json::nlohmann_json)
add_dependencies(door_cli_test etank)
