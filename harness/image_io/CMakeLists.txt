# Image files (image_io.h): PNG through libspng (png_codec.h), linked
# directly; every other format through OpenImageIO, linked only into the
# module libgooch_oiio.so, which image_io.cpp opens on first use: see
# image_backend.h for why (0.35 s of start-up otherwise).
add_library(gooch_image_io STATIC image_io.cpp png_codec.cpp)
gooch_target_defaults(gooch_image_io)
target_link_libraries(gooch_image_io PUBLIC gooch_image gooch_core PRIVATE PkgConfig::spng ${CMAKE_DL_LIBS} Threads::Threads)
include(GNUInstallDirs)
# Where the module is looked for besides the executable's folder: the build
# tree and, for an installed copy linked into another program (find_package(gooch)),
# the configured install folder (cmake/GoochInstall.cmake).
target_compile_definitions(gooch_image_io PRIVATE GOOCH_MODULE_DIR="${PROJECT_BINARY_DIR}"
                                                  GOOCH_INSTALL_MODULE_DIR="${CMAKE_INSTALL_FULL_LIBDIR}")

add_library(gooch_oiio MODULE oiio_module.cpp ../image/image.cpp ../core/error.cpp)
target_link_libraries(gooch_oiio PRIVATE gooch_flags PkgConfig::OpenImageIO)
set_target_properties(gooch_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden POSITION_INDEPENDENT_CODE ON)
# Whatever links gooch_image_io needs the module at run time: build it first.
add_dependencies(gooch_image_io gooch_oiio)
