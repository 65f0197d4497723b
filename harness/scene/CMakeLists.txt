# What a render looks at and into, as data: cameras fitted to a model, the
# paper's light, render target and colour formats, how silhouettes are
# found (silhouette_method.h), a user's own shader files composed
# with their includes (user_shader.h). GL-free: the suite, the
# ground truth and the GL renderer share it.
add_library(gooch_scene STATIC camera.cpp target_spec.cpp silhouette_method.cpp user_shader.cpp)
gooch_target_defaults(gooch_scene)
target_link_libraries(gooch_scene PUBLIC gooch_models gooch_lighting gooch_core glm::glm)
