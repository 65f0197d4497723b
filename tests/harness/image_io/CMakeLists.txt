# Image files: the PNG path (libspng) and the OpenImageIO module. No GL; the
# module is opened at run time (the cross-checks against OpenImageIO use it).
find_package(ZLIB REQUIRED)  # png_builder.h writes test PNGs by hand
gooch_add_test_binary(image_io NO_GL
  SOURCES image_io_test.cpp png_codec_test.cpp
  LIBS gooch_image_io ZLIB::ZLIB)
