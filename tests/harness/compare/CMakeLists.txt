# Nothing of GL or OpenImageIO: the comparison is a library of its own
# (layering.compare-alone builds and runs these tests without either).
gooch_add_test_binary(compare NO_GL NO_OIIO
  SOURCES
    image_compare_test.cpp
    flip_test.cpp
    line_coverage_test.cpp
  LIBS gooch_compare)
