# Images in memory (image.h): no files, no GL, no dependencies. Image files
# are the image_io layer's (harness/image_io).
add_library(gooch_image STATIC image.cpp)
gooch_target_defaults(gooch_image)
