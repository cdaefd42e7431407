add_library(etank_tank
  energy_tank.cpp
  task_energy.cpp
  passivity_monitor.cpp
  energy_books.cpp
  gate_shaping.cpp
  multi_port_tank.cpp
  tank_ports.cpp
  configured_tank.cpp
  energy_window.cpp)
target_link_libraries(etank_tank PRIVATE etank_warnings)
etank_library(etank_tank COMPONENT tank)
# An API page of the tank's headers (build/<type>/docs/api/html, target etank_tank_docs) when Doxygen is
# installed; nothing requires it. The headers' comments are written for it (///, \throws, \pre, \return).
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(DOXYGEN_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/docs/api)
  set(DOXYGEN_GENERATE_LATEX NO)
  set(DOXYGEN_FILE_PATTERNS *.hpp)
  set(DOXYGEN_STRIP_FROM_PATH ${PROJECT_SOURCE_DIR}/src)
  doxygen_add_docs(etank_tank_docs ${CMAKE_CURRENT_SOURCE_DIR} COMMENT "etank::tank API page")
endif()
