# Image files (image_io.h): PNG through libspng (png_codec.h), linked
# directly; every other format through OpenImageIO, linked only into the
# module libgooch_oiio.so, which image_io.cpp opens on first use: see
# image_backend.h for why (0.35 s of start-up otherwise).
add_library(gooch_image_io STATIC image_io.cpp png_codec.cpp)
gooch_target_defaults(gooch_image_io)
target_link_libraries(gooch_image_io PUBLIC gooch_image gooch_core PRIVATE PkgConfig::spng ${CMAKE_DL_LIBS} Threads::Threads)
include(GNUInstallDirs)
# Where the module is looked for besides the executable's folder: the
# installed libdir relative to the installed bin/ (a relative path, so that
# the prefix can move; no absolute path is compiled in). Programs elsewhere
# name the folder themselves (gooch_oiio_module_dir, image_io.cpp).
file(RELATIVE_PATH gooch_bin_to_libdir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
target_compile_definitions(gooch_image_io PRIVATE GOOCH_BIN_TO_LIBDIR="${gooch_bin_to_libdir}")

add_library(gooch_oiio MODULE oiio_module.cpp ../image/image.cpp ../core/error.cpp)
target_link_libraries(gooch_oiio PRIVATE gooch_flags PkgConfig::OpenImageIO)
set_target_properties(gooch_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden POSITION_INDEPENDENT_CODE ON)
# Whatever links gooch_image_io needs the module at run time: build it first.
add_dependencies(gooch_image_io gooch_oiio)
