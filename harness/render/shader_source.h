#pragma once
// Shader sources embedded at build time (cmake/GoochEmbed.cmake) and the
// small preprocessor that composes them. GLSL has no #include in core
// profiles, so compose() resolves `#include "path"` lines itself, from the
// embedded table, once per file (like #pragma once), and inserts `#define`s
// right after the stage file's #version line, which is how variants are made.
//
// Composed text carries `#line` directives, so a driver's error names the
// file and line it came from. GLSL's #line takes a source-string NUMBER, not
// a name (names need GL_ARB_shading_language_include, which core profiles do
// not have), so each embedded file is numbered by its place in the table
// (shader_file_number, from 1; 0 is the composed text's own #version and
// #define lines). The number goes into the line too, as its block of
// kShaderLineBlock lines (line 7 of file 12 is line 120007), because some
// drivers drop the source-string number from errors past parsing (Mesa
// 22.3 reports "0:120007(3)"). name_shader_files() turns either back into
// a path: "12:120007(3): error" becomes "lighting/gooch.glsl:7(3): error".

#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "harness/core/embedded_file.h"
#include "harness/scene/user_shader.h"

namespace gooch::render {

using EmbeddedShader = EmbeddedFile;

std::span<const EmbeddedShader> embedded_shader_table();  // generated (cmake/GoochEmbed.cmake)

// The text of an embedded file; throws gooch::Error(ExitCode::internal) if absent.
std::string_view embedded_shader(std::string_view path);

// The same numbering as users' composed shaders (harness/scene/user_shader.h),
// so that one function reads both back from a driver's log.
inline constexpr long kShaderLineBlock = scene::kUserLineBlock;

// The source-string number of an embedded file in composed text (1-based);
// throws gooch::Error(ExitCode::internal) if it is not embedded.
int shader_file_number(std::string_view path);
// The embedded file of a source-string number; empty when there is none.
std::string_view shader_file_path(int number);
// A driver's compile log with each leading source-string reference ("N:L",
// "N(L)", "ERROR: N:L") naming the embedded file N instead.
std::string name_shader_files(std::string_view log);

// `defines` are "NAME" or "NAME VALUE". `aliases` map an include name to an
// embedded path, so a stage file can say `#include "MODEL"` and the caller
// picks the lighting model. Throws for a missing include, naming the file and
// line that asked for it.
std::string compose_shader(std::string_view path, const std::vector<std::string>& defines = {},
                           const std::map<std::string, std::string>& aliases = {});

}  // namespace gooch::render
