# Image comparison: per-pixel metrics with thresholds and a shift radius, the
# pass rule, and the FLIP perceptual error map. Knows images in memory and,
# privately, core's parallel loop; nothing else of gooch: no GL, no image
# files, no runner status or exit codes
# (its own Verdict; misuse throws std::invalid_argument), so that it can be
# built, tested and used without GL or OpenImageIO (the CTest test
# layering.compare-alone builds it so).
add_library(gooch_compare STATIC image_compare.cpp flip.cpp line_coverage.cpp tolerance_fields.cpp summary.cpp)
gooch_target_defaults(gooch_compare)
target_link_libraries(gooch_compare PUBLIC gooch_image PRIVATE gooch_core glm::glm Threads::Threads)
# `#pragma omp simd` reductions let the comparison loops vectorise without
# -ffast-math; -fopenmp-simd needs no OpenMP runtime.
target_compile_options(gooch_compare PRIVATE -fopenmp-simd)
