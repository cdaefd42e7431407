# etank_policies: the torch-free scripted policies (zero, random, constant, sine).
add_library(etank_policies scripted_policies.cpp)
target_link_libraries(etank_policies PUBLIC etank_core PRIVATE etank_warnings)
etank_library(etank_policies COMPONENT sim)
