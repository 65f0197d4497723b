add_library(gooch_core STATIC error.cpp files.cpp paths.cpp printf_text.cpp process_memory.cpp renderer_key.cpp crash_guard.cpp profile.cpp
            data_files.cpp)
gooch_target_defaults(gooch_core)
target_link_libraries(gooch_core PUBLIC Threads::Threads)  # parallel_for.h
# data_files.cpp: relative paths only (an installed prefix can move): the
# installed datadir from the installed bindir, and the source tree from the
# build folder, where the build tree's gooch lies.
include(GNUInstallDirs)
file(RELATIVE_PATH gooch_bin_to_datadir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR})
file(RELATIVE_PATH gooch_build_to_source ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_source_files_properties(data_files.cpp PROPERTIES COMPILE_DEFINITIONS
  "GOOCH_BIN_TO_DATADIR=\"${gooch_bin_to_datadir}\";GOOCH_BUILD_TO_SOURCE=\"${gooch_build_to_source}\"")
