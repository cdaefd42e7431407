# etank_core: the small interfaces every layer shares — the environment contract (Env) and the policy (Policy).
# Header-only, no dependency: the tasks, wrappers, learner and studies all see them without an arrow upwards.
add_library(etank_core INTERFACE)
etank_library(etank_core COMPONENT sim)
