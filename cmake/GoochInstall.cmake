# cmake --install: what a user or another project gets.
#   bin/gooch                                   the command
#   share/gooch/{references/paper,tools/*.gp}   the paper suite and the bench plot scripts
#   <libdir>/libgooch_oiio.so                   the OpenImageIO module (found beside bin/../lib, at this
#                                               configured <libdir>, or at $GOOCH_OIIO_MODULE)
#   <libdir>/libgooch_{core,image,compare,image_io,testing}.a
#   include/gooch/harness/{core,image,compare,image_io,testing}/*.h
#   <libdir>/cmake/gooch/goochConfig.cmake      find_package(gooch): gooch::compare (images in memory, the
#                                               pass rule, FLIP), gooch::image_io (image files),
#                                               gooch::testing (EXPECT_IMAGE_MATCHES, GoogleTest)
# The package's targets are written by hand (goochConfig.cmake.in) rather
# than exported: the build's targets carry gooch's own warning flags
# (gooch_flags), which are no business of a consumer's. Its sanitizer flags
# are (GOOCH_SANITIZE): a consumer of an instrumented build gets them as
# the targets' INTERFACE compile and link options.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS gooch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# What the command reads at run time (harness/core/data_files.h): the paper
# suite, `gooch figures`' default, and the bench plot scripts.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/references/paper DESTINATION ${CMAKE_INSTALL_DATADIR}/gooch/references)
install(FILES ${PROJECT_SOURCE_DIR}/tools/plot_bench.gp ${PROJECT_SOURCE_DIR}/tools/plot_scale.gp
        DESTINATION ${CMAKE_INSTALL_DATADIR}/gooch/tools)
install(TARGETS gooch_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS gooch_core gooch_image gooch_compare gooch_image_io gooch_testing
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(folder core image compare image_io testing)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/harness/${folder} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gooch/harness
          FILES_MATCHING PATTERN "*.h")
endforeach()

set(GOOCH_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/gooch)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/goochConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/goochConfig.cmake
  INSTALL_DESTINATION ${GOOCH_PACKAGE_DIR}
  PATH_VARS CMAKE_INSTALL_LIBDIR CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/goochConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/goochConfig.cmake ${PROJECT_BINARY_DIR}/package/goochConfigVersion.cmake
        DESTINATION ${GOOCH_PACKAGE_DIR})
