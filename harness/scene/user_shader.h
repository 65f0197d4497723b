#pragma once
// A user's own GLSL, run unmodified: the files as written, their
// include directives resolved here, and what a suite case says about them
// (attribute names, the colour output, uniform bindings). GL-free: the suite
// reader composes the sources when it reads the suite, so a missing file or
// include is an error with the suite's file:line before anything renders,
// and the composed text (every included file's bytes) is part of the case's
// incremental hash. Compiling, checking the bindings against the active
// uniforms and drawing are the render layer's (harness/render/user_program.h).
//
// Composition: the stage file is kept as written up to and including its
// `#version` line; after it, and before and after every included file, a
// `#line` directive numbers lines as the house scheme of composed shaders
// does (harness/render/shader_source.h): file n of the composition (the
// stage file is 1, included files follow in the order they are first met)
// is GLSL source string n, and its line L is written as line
// n * kUserLineBlock + L, because drivers drop the source-string number from
// some errors (Mesa 22.3 reports "0:..." past parsing). name_user_lines()
// turns a driver's log back into the user's file:line.
//
// Include directives, each on a line of its own (leading blanks allowed,
// none inside a /* */ comment):
//   #include "file"          the including file's folder first, then the include folders in order
//   #include <file>          the include folders only
//   #pragma include file     like "file" (the unquoted form some engines use)
//   #pragma include "file"   like "file";  #pragma include <file>: like <file>
// A file holding `#pragma once`, or guarded by `#ifndef X` / `#define X` as
// its first directives, is included once; other files are included every
// time they are named, like the C preprocessor. Directives are resolved
// textually, before GLSL's own preprocessor: an #include inside a false #if
// is resolved too. Limits: depth 32, 10000 - 1 lines a file, 4 MiB composed
// text; a cycle of unguarded files is an error naming the chain.
//
// Versions: #version 150 (core) and later desktop versions. Older versions
// (none given means 110) and OpenGL ES versions ("300 es") are an error naming
// the file:line of the #version: a core context does not take them as the
// engine's driver would (ES precision qualifiers are ignored on desktop GL),
// so a pass here would not say the shader works where it runs; translating
// them would not run the file unmodified.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gooch::scene {

inline constexpr long kUserLineBlock = 10000;
inline constexpr int kMaxIncludeDepth = 32;
inline constexpr std::uint64_t kMaxShaderFileBytes = std::uint64_t(1) << 20;      // 1 MiB a file
inline constexpr std::size_t kMaxComposedShaderBytes = std::size_t(4) << 20;      // 4 MiB composed

struct IncludeOptions {
  std::vector<std::filesystem::path> include_dirs;  // absolute
  // Every file read must resolve inside this folder (the suite's), unless
  // empty (gooch shader-info reads what its command line names).
  std::filesystem::path confine_to;
  // How files are named in messages: relative to this folder when inside it.
  std::filesystem::path display_root;
};

// One stage file with its includes expanded.
struct UserShaderSource {
  std::string text;                          // what GL compiles
  std::vector<std::string> files;            // source string n (from 1) is files[n - 1], as messages name it
  std::vector<std::filesystem::path> paths;  // the same files, absolute
  int version = 0;                           // 150, 330, 450, ...
  int version_line = 0;                      // line of the #version in the stage file
  template <typename F>
  void visit(F&& f) const {
    f("text", text);
    f("files", files);
    f("paths", paths);
    f("version", version);
    f("version_line", version_line);
  }
};

// ---- Variants: preprocessor defines ----------------------------------------
//
// An engine compiles one file several times with `#define`s prepended (Magnum's
// Phong.frag, QGIS's gooch.frag with DATA_DEFINED); a case names them
// (`defines = { NAME = "value", OTHER = "" }`) and the composer writes them
// right after the stage file's `#version` line, one `#define NAME value` a
// line, in name order (the map's), in both stages. The `#line` that follows
// the #version line numbers the user's lines as ever, so messages keep
// naming the user's file and line.
using ShaderDefines = std::map<std::string, std::string>;

// What is wrong with a define's name, or "" when nothing is: it must be a C
// identifier and not one GLSL reserves (a GL_ prefix, "__" anywhere: GLSL
// 4.60 section 3.3) or "defined".
std::string define_name_problem(std::string_view name);
// What is wrong with a define's value, or "": the value is the rest of one
// line, so no line break or other control character but tab, no trailing
// backslash (it would splice the next line, gooch's #line, into the macro)
// and no /* comment left open (it would swallow the user's first lines).
std::string define_value_problem(std::string_view value);
// The lines written after #version: "#define NAME value\n" each, in name order
// ("#define NAME\n" for an empty value).
std::string define_lines(const ShaderDefines& defines);

// Reads `stage` and what it includes through read_input_file (regular
// files of at most kMaxShaderFileBytes each), with `defines` written after
// its #version line. Throws
// gooch::Error(ExitCode::input) with "file:line: what" for a missing or
// unreadable file, an include not found (naming where it looked), a file
// outside confine_to, a cycle, the depth or size limits, or a #version this
// does not take; "define NAME: what" for a define the checks above refuse.
UserShaderSource compose_user_shader(const std::filesystem::path& stage, const IncludeOptions& options,
                                     const ShaderDefines& defines = {});

// A driver's info log with every leading source reference (Mesa
// "2:20012(3): error", NVIDIA "2(20012) : error", AMD "ERROR: 2:20012:")
// naming the user's file and line instead: "include/light.glsl:12(3): error".
// Lines that name no file of `files` are kept as they are.
std::string name_user_lines(std::string_view log, const std::vector<std::string>& files);

// ---- What a case says about the shader ------------------------------------

// Quantities gooch computes from the case's camera, model and light
// (harness/runner case_view): the same matrices and light the built-in
// path draws with.
enum class BuiltinQuantity {
  model,                  // mat4: object to world (the case's transform)
  view,                   // mat4: world to eye
  projection,             // mat4: eye to clip
  model_view,             // mat4
  model_view_projection,  // mat4
  normal_matrix_world,    // mat3: inverse transpose of model's 3x3
  normal_matrix_eye,      // mat3: inverse transpose of model_view's 3x3
  eye_position_world,     // vec3 (vec4 with w = 1)
  eye_position_eye,       // vec3: (0, 0, 0)
  light_direction_world,  // vec3 (vec4 with w = 0): unit, towards the light
  light_direction_eye,    // vec3 (vec4 with w = 0)
  light_position_world,   // vec3 (vec4 with w = 1): kLightDistance model radii out along the direction
  light_position_eye,     // vec3 (vec4 with w = 1)
  viewport_size,          // vec2 (or ivec2): width, height in pixels
  time,                   // float: 0
};

// The light of a case as a position: the camera's target plus
// kLightDistance times the framed model's radius along the direction
// towards the light. A point x of the model then sees the light within
// r/D = 1e-5 radians of the case's direction, which moves n.l by at most
// 1e-5 and a Phong term of exponent p by about 2p*1e-5 (6e-4 at p = 30):
// under 1/255 in every model. Float holds the position to about 6e-8 of
// its length, 6e-3 radii, which changes the direction by under 1e-7.
inline constexpr double kLightDistance = 1e5;

struct BuiltinInfo {
  BuiltinQuantity quantity;
  std::string_view name;  // as a suite writes it
  std::string_view type;  // GLSL type(s) it binds to
  std::string_view what;
};
const std::vector<BuiltinInfo>& builtin_quantities();
const BuiltinInfo* find_builtin(std::string_view name);

// The value a uniform is bound to.
struct UniformValue {
  enum class Kind { number, integer, boolean, vector, matrix, builtin, lighting_field };
  Kind kind = Kind::number;
  std::vector<double> numbers;  // number, integer: one; vector: 2-4; matrix: 9 or 16, column by column
  bool boolean = false;
  BuiltinQuantity builtin = BuiltinQuantity::time;
  std::string field;  // lighting_field: the name of a field of the case's lighting parameters
  std::string describe() const;  // as the suite wrote it: "[0.1, 0.2, 0.3]", "light_direction_eye", "lighting.kd"
  template <typename F>
  void visit(F&& f) const {
    f("kind", kind);
    f("numbers", numbers);
    f("boolean", boolean);
    f("builtin", builtin);
    f("field", field);
  }
};

struct UniformBinding {
  std::string uniform;  // the full name GL reports: "lights[0].position", "u_weights[2]"
  UniformValue value;
  std::string where;    // the suite's file:line:column of the binding, for GL-time errors
  template <typename F>
  void visit(F&& f) const {
    f("uniform", uniform);
    f("value", value);
    f("where", where);
  }
};

struct UserShaderSpec {
  std::filesystem::path vertex, fragment;           // absolute
  std::vector<std::filesystem::path> include_dirs;  // absolute
  std::string position_attribute = "position";      // the user's names of the mesh's attributes
  std::string normal_attribute = "normal";
  std::string output;                               // the colour output; empty: the only one there is
  std::vector<UniformBinding> uniforms;
  ShaderDefines defines;                            // written after #version in both stages
  std::string where;                                // the suite's file:line:column of the `shader` table
  UserShaderSource vertex_source, fragment_source;  // composed when the suite is read, with the defines
  // A name for the program cache and messages: the stage files' names.
  std::string describe() const;
  template <typename F>
  void visit(F&& f) const {
    f("vertex", vertex);
    f("fragment", fragment);
    f("include_dirs", include_dirs);
    f("position_attribute", position_attribute);
    f("normal_attribute", normal_attribute);
    f("output", output);
    f("uniforms", uniforms);
    f("defines", defines);
    f("where", where);
    f("vertex_source", vertex_source);
    f("fragment_source", fragment_source);
  }
};

}  // namespace gooch::scene
