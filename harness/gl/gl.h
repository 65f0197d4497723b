#pragma once
// GL entry points as a table of function pointers, filled from the current
// context's GetProcAddress. The pointers live in gooch::gl (mangled names), so
// they never interpose on the gl* symbols that libOSMesa exports. Code that
// draws says `using namespace gooch::gl;` and then reads like plain GL.

#include <GL/glcorearb.h>

#include <string>

namespace gooch::gl {

#define GOOCH_GL_FUNCTION(type, name) extern type name;
#include "harness/gl/gl_functions.inc"
#undef GOOCH_GL_FUNCTION

using ProcAddress = void* (*)(const char* name);

// A snapshot of every entry point of one context.
struct FunctionTable {
#define GOOCH_GL_FUNCTION(type, name) type name = nullptr;
#include "harness/gl/gl_functions.inc"
#undef GOOCH_GL_FUNCTION
};

FunctionTable load_function_table(ProcAddress resolve);
// Makes `table` the one the global pointers use (done by Context::make_current).
void install_function_table(const FunctionTable& table);

// "GL_INVALID_ENUM" for GL_INVALID_ENUM; "0x...." for an unknown value.
std::string error_name(GLenum error);
// "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT" for that glCheckFramebufferStatus
// value; "0x...." for an unknown one.
std::string framebuffer_status_name(GLenum status);
// Drains glGetError. If any error was pending, throws gooch::Error naming
// `call` and every error seen, e.g. "glTexImage2D: GL_INVALID_VALUE".
void check_errors(const char* call);

}  // namespace gooch::gl
