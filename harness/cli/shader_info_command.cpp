// gooch shader-info: compiles a user's vertex and fragment shaders as a
// suite case would (their includes resolved against --include folders) and
// prints what the linked program declares, so that a suite's bindings can
// be written without guessing: the active attributes, every active uniform
// by the full name GL gives it (struct members and array elements), with
// types and array sizes, and the fragment outputs. `-D NAME[=VALUE]` picks a
// variant as a compiler's -D does: the defines are written after #version as
// a case's `defines` are, and the interface listed is that variant's.

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "harness/cli/commands.h"
#include "harness/core/error.h"
#include "harness/gl/context.h"
#include "harness/render/user_program.h"
#include "harness/scene/user_shader.h"

namespace gooch::cli {

namespace fs = std::filesystem;

namespace {

struct ShaderInfoOptions {
  gl::ContextOptions context;
  std::vector<std::string> files;
  std::string vertex, fragment;
  std::vector<std::string> include_dirs;
  std::vector<std::string> defines;
  bool json = false;
};

// `-D NAME` (NAME is 1, as a C compiler has it), `-D NAME=` (empty) and
// `-D NAME=VALUE`, checked as a suite's defines are; a later -D of a name wins.
scene::ShaderDefines parse_defines(const std::vector<std::string>& args) {
  scene::ShaderDefines out;
  for (const std::string& a : args) {
    const auto eq = a.find('=');
    const std::string name = a.substr(0, eq), value = eq == std::string::npos ? "1" : a.substr(eq + 1);
    std::string problem = scene::define_name_problem(name);
    if (problem.empty()) problem = scene::define_value_problem(value);
    if (!problem.empty()) throw Error(ExitCode::usage, "-D " + a + ": " + problem);
    out[name] = value;
  }
  return out;
}

// The defines as a suite's `defines = { ... }` writes them.
std::string toml_defines(const scene::ShaderDefines& defines) {
  std::string s;
  for (const auto& [name, value] : defines) {
    std::string quoted;
    for (char c : value) quoted += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
    s += (s.empty() ? "" : ", ") + name + " = \"" + quoted + "\"";
  }
  return "{ " + s + " }";
}

// The stage a file's name says: .vert/.vs/.vsh/.vertex, .frag/.fs/.fsh/.fragment.
std::string stage_of(const fs::path& file) {
  std::string ext = file.extension().string();
  if (ext == ".glsl" || ext == ".txt") ext = file.stem().extension().string();  // name.vert.glsl
  if (ext == ".vert" || ext == ".vs" || ext == ".vsh" || ext == ".vertex") return "vertex";
  if (ext == ".frag" || ext == ".fs" || ext == ".fsh" || ext == ".fragment") return "fragment";
  return "";
}

nlohmann::json to_json(const render::ShaderVariable& v) {
  nlohmann::json j = {{"name", v.name}, {"type", render::glsl_type_name(v.type)}, {"array_size", v.size}};
  if (v.location >= 0) j["location"] = v.location;
  return j;
}

// The names a suite binds for an active uniform: each element of an array.
std::vector<std::string> element_names(const render::ShaderVariable& u) {
  if (u.name.size() > 3 && u.name.compare(u.name.size() - 3, 3, "[0]") == 0) {
    std::vector<std::string> out;
    const std::string base = u.name.substr(0, u.name.size() - 3);
    for (int i = 0; i < u.size; ++i) out.push_back(base + "[" + std::to_string(i) + "]");
    return out;
  }
  return {u.name};
}

}  // namespace

Run add_shader_info_command(CLI::App& app) {
  auto o = std::make_shared<ShaderInfoOptions>();
  add_context_options(app, o->context);
  app.add_option("files", o->files,
                 "the vertex and fragment shader files, told apart by their extension (.vert .vs .vsh .vertex, "
                 ".frag .fs .fsh .fragment, also before .glsl)");
  app.add_option("--vertex", o->vertex, "the vertex shader file (whatever its extension)");
  app.add_option("--fragment", o->fragment, "the fragment shader file (whatever its extension)");
  app.add_option("--include,-I", o->include_dirs,
                 "a folder #include <file> and #pragma include search (in order; \"file\" looks beside the "
                 "including file first)");
  app.add_option("-D,--define", o->defines,
                 "NAME[=VALUE]: a #define written after each stage's #version, as a case's shader.defines is "
                 "(NAME alone is 1, NAME= is empty); the interface listed is that variant's");
  app.add_flag("--json", o->json, "print JSON instead of text");
  return [o]() {
    std::string vertex = o->vertex, fragment = o->fragment;
    for (const std::string& f : o->files) {
      const std::string stage = stage_of(f);
      std::string& slot = stage == "vertex" ? vertex : fragment;
      if (stage.empty()) {
        throw Error(ExitCode::usage, f + ": cannot tell its stage from the name; give it as --vertex or --fragment");
      }
      if (!slot.empty()) throw Error(ExitCode::usage, f + ": a second " + stage + " shader (" + slot + ")");
      slot = f;
    }
    if (vertex.empty() || fragment.empty()) {
      throw Error(ExitCode::usage, "shader-info links a program: give a vertex and a fragment shader");
    }
    scene::IncludeOptions include;
    for (const std::string& d : o->include_dirs) include.include_dirs.push_back(fs::absolute(d).lexically_normal());
    include.display_root = fs::current_path();
    const scene::ShaderDefines defines = parse_defines(o->defines);
    const scene::UserShaderSource vs = scene::compose_user_shader(vertex, include, defines);
    const scene::UserShaderSource fs_ = scene::compose_user_shader(fragment, include, defines);
    auto ctx = gl::create_context(o->context);
    const render::Program program = render::link_user_program(vs, fs_, "", "", "");
    const render::ProgramInterface in = render::program_interface(program.id());
    if (o->json) {
      nlohmann::json j;
      j["vertex"] = {{"files", vs.files}, {"version", vs.version}};
      j["fragment"] = {{"files", fs_.files}, {"version", fs_.version}};
      j["defines"] = defines;
      for (const char* key : {"attributes", "uniforms", "outputs"}) j[key] = nlohmann::json::array();
      for (const auto& v : in.attributes) j["attributes"].push_back(to_json(v));
      for (const auto& v : in.uniforms) {
        nlohmann::json u = to_json(v);
        u["bind_as"] = element_names(v);
        if (v.block >= 0) u["block"] = in.uniform_blocks.at(std::size_t(v.block));
        j["uniforms"].push_back(u);
      }
      for (const auto& v : in.outputs) j["outputs"].push_back(to_json(v));
      j["uniform_blocks"] = in.uniform_blocks;
      std::printf("%s\n", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
      return 0;
    }
    const auto files = [](const scene::UserShaderSource& s) {
      std::string out;
      for (const std::string& f : s.files) out += (out.empty() ? "" : ", ") + f;
      return out;
    };
    std::printf("vertex    #version %d: %s\n", vs.version, files(vs).c_str());
    std::printf("fragment  #version %d: %s\n", fs_.version, files(fs_).c_str());
    for (const auto& [name, value] : defines) {
      std::printf("defines   #define %s%s%s\n", name.c_str(), value.empty() ? "" : " ", value.c_str());
    }
    std::printf("\nactive attributes (%zu):\n", in.attributes.size());
    for (const auto& v : in.attributes) std::printf("  location %-3d %s\n", v.location, v.describe().c_str());
    std::printf("\nactive uniforms (%zu):\n", in.uniforms.size());
    for (const auto& v : in.uniforms) {
      std::printf("  %s%s\n", v.describe().c_str(),
                  v.block >= 0 ? ("  (uniform block " + in.uniform_blocks.at(std::size_t(v.block)) + ")").c_str()
                               : "");
    }
    if (!in.uniform_blocks.empty()) {
      std::printf("\nuniform blocks (%zu, not supported by suite cases):\n", in.uniform_blocks.size());
      for (const auto& b : in.uniform_blocks) std::printf("  %s\n", b.c_str());
    }
    std::printf("\nfragment outputs (%zu):\n", in.outputs.size());
    for (const auto& v : in.outputs) std::printf("  location %-3d %s\n", v.location, v.describe().c_str());
    // A starting point for the case's table: attributes guessed by name,
    // every uniform element listed with its type, to be bound.
    const auto guess = [&](const char* part) -> std::string {
      for (const auto& v : in.attributes) {
        std::string lower = v.name;
        for (char& ch : lower) ch = char(std::tolower(static_cast<unsigned char>(ch)));
        if (lower.find(part) != std::string::npos) return v.name;
      }
      return "?";
    };
    std::printf("\n# the case's shader table to fill in (docs/suite-format.md, \"User shaders\"):\n");
    std::printf("[case.shader]\nvertex = \"%s\"\nfragment = \"%s\"\n", vertex.c_str(), fragment.c_str());
    if (!o->include_dirs.empty()) {
      std::string dirs;
      for (const std::string& d : o->include_dirs) dirs += (dirs.empty() ? "\"" : ", \"") + d + "\"";
      std::printf("include = [%s]\n", dirs.c_str());
    }
    if (!defines.empty()) std::printf("defines = %s\n", toml_defines(defines).c_str());
    std::printf("attributes = { position = \"%s\", normal = \"%s\" }\n", (guess("pos") != "?" ? guess("pos") : guess("vert")).c_str(), guess("norm").c_str());
    if (!in.outputs.empty()) std::printf("output = \"%s\"\n", in.outputs[0].name.c_str());
    std::printf("[case.shader.uniforms]  # each: a constant, \"lighting.<field>\" or a built-in quantity\n");
    for (const auto& v : in.uniforms) {
      if (v.block >= 0) continue;
      for (const std::string& e : element_names(v)) {
        std::printf("\"%s\" = \"?\"  # %s\n", e.c_str(), render::glsl_type_name(v.type).c_str());
      }
    }
    return 0;
  };
}

}  // namespace gooch::cli
