#pragma once
// printf formatting into a std::string of exactly the length the text needs:
// a first vsnprintf measures it, a second writes it, so nothing is cut short
// (the copies this replaced wrote into 96- and 256-byte buffers and silently
// truncated longer text, e.g. a summary line quoting a long path).
//
// Why not std::format: C++20's <format> is not in Debian 12's GCC 12
// libstdc++ (it arrived in GCC 13), and fmtlib would be a dependency for a
// dozen call sites that printf's notation already serves.

#include <cstdarg>
#include <string>

namespace gooch {

__attribute__((format(printf, 1, 2))) std::string printf_text(const char* format, ...);
// The same with the arguments as a va_list (which it does not consume: it works on copies).
std::string vprintf_text(const char* format, va_list args);

}  // namespace gooch
