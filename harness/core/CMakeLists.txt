add_library(gooch_core STATIC error.cpp files.cpp paths.cpp printf_text.cpp process_memory.cpp renderer_key.cpp crash_guard.cpp profile.cpp)
gooch_target_defaults(gooch_core)
target_link_libraries(gooch_core PUBLIC Threads::Threads)  # parallel_for.h
