# README's tour as a test: the commands it shows run and write what it says (see readme_tour_test.cpp).
etank_add_test(readme_tour_test
  SOURCES readme_tour_test.cpp)
add_dependencies(readme_tour_test etank)
