gooch_add_test_binary(lighting GL
  SOURCES
    phong_test.cpp
    lambert_test.cpp
    solid_highlights_test.cpp
    restricted_phong_test.cpp
    tone_test.cpp
    scaled_color_test.cpp
    gooch_test.cpp
    two_light_test.cpp
    metal_test.cpp
    phong_metal_test.cpp
    models_test.cpp
    glsl_twins_test.cpp
  LIBS gooch_render)
