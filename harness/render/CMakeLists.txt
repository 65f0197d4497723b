# Render passes: shader sources, programs, the offscreen target, uploaded
# meshes and the passes that draw a case (cameras and target specs are the
# GL-free scene layer's).
add_library(gooch_render STATIC
  shader_source.cpp
  program.cpp
  render_target.cpp
  gpu_mesh.cpp
  surface_pass.cpp
  line_pass.cpp
  backface_silhouette_pass.cpp
  lighting_binding.cpp
  user_program.cpp
  shade_probe.cpp)
gooch_target_defaults(gooch_render)
gooch_embed_shaders(gooch_render)
target_link_libraries(gooch_render PUBLIC gooch_gl gooch_scene gooch_image gooch_models gooch_lighting glm::glm)
