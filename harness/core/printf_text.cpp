#include "harness/core/printf_text.h"

#include <cstdio>

#include "harness/core/error.h"

namespace gooch {

std::string vprintf_text(const char* format, va_list args) {
  va_list measure;
  va_copy(measure, args);
  const int length = std::vsnprintf(nullptr, 0, format, measure);
  va_end(measure);
  // Negative only for an encoding error (a %ls with an unrepresentable
  // character): a bug in the caller's format, never a user's input.
  if (length < 0) throw Error(ExitCode::internal, std::string("printf_text: cannot format \"") + format + "\"");
  std::string text(std::size_t(length), '\0');
  va_list write;
  va_copy(write, args);
  // C++17 lets data() be written, and the terminating NUL is the string's own.
  std::vsnprintf(text.data(), text.size() + 1, format, write);
  va_end(write);
  return text;
}

std::string printf_text(const char* format, ...) {
  va_list args;
  va_start(args, format);
  std::string text;
  try {
    text = vprintf_text(format, args);
  } catch (...) {
    va_end(args);
    throw;
  }
  va_end(args);
  return text;
}

}  // namespace gooch
