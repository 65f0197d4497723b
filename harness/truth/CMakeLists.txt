# The ground-truth renderer: an independent CPU ray caster in double precision
# (Embree 3 finds the triangle, double precision does the rest). GL-free: its
# camera is the scene layer's (harness/scene/camera.h).
find_package(embree 3 REQUIRED)
add_library(gooch_truth STATIC embree_scene.cpp truth_renderer.cpp)
gooch_target_defaults(gooch_truth)
target_link_libraries(gooch_truth
  PUBLIC gooch_scene gooch_models gooch_lighting gooch_image gooch_core glm::glm
  PRIVATE embree Threads::Threads)
