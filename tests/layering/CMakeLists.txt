# The layer order is a test: every #include of src/ against ARCHITECTURE.md's arrows.
add_test(NAME Layering.EveryIncludeFollowsTheLayerOrder
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/src -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
