#include "models/mesh_import.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cstdio>
#include <charconv>
#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "harness/core/error.h"
#include "harness/core/files.h"
#include "models/ply_reader.h"
#include "models/stl_reader.h"

namespace gooch::models {

namespace {

// A file's bytes, as assimp reads them.
class BytesStream : public Assimp::IOStream {
 public:
  explicit BytesStream(std::shared_ptr<const std::string> bytes) : bytes_(std::move(bytes)) {}
  size_t Read(void* buffer, size_t size, size_t count) override {
    if (size == 0 || pos_ >= bytes_->size()) return 0;
    const size_t n = std::min(count, (bytes_->size() - pos_) / size);
    std::memcpy(buffer, bytes_->data() + pos_, n * size);
    pos_ += n * size;
    return n;
  }
  size_t Write(const void*, size_t, size_t) override { return 0; }
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    const size_t base = origin == aiOrigin_SET ? 0 : origin == aiOrigin_CUR ? pos_ : bytes_->size();
    if (origin == aiOrigin_END ? offset > bytes_->size() : base + offset > bytes_->size()) return AI_FAILURE;
    pos_ = origin == aiOrigin_END ? bytes_->size() - offset : base + offset;
    return AI_SUCCESS;
  }
  size_t Tell() const override { return pos_; }
  size_t FileSize() const override { return bytes_->size(); }
  void Flush() override {}

 private:
  std::shared_ptr<const std::string> bytes_;
  size_t pos_ = 0;
};

// Every file assimp opens during an import (the mesh, and what it names:
// an OBJ's .mtl, a glTF's buffers and images) is read whole through
// read_input_file, so none of them can block (a FIFO), stream forever (a
// device) or be larger than kMaxMeshFileBytes, in total as well as each;
// assimp's own file I/O is never used. A file refused here is, for assimp,
// a file that could not be opened: it reports the main file as unreadable
// and goes on without a missing material (why() keeps the reason).
class CheckedIOSystem : public Assimp::IOSystem {
 public:
  CheckedIOSystem(std::string main_path, std::shared_ptr<const std::string> main_bytes) {
    files_[main_path] = std::move(main_bytes);
    total_ = files_.begin()->second->size();
  }
  bool Exists(const char* file) const override {
    try {
      return files_.count(file) || input_exists(file);
    } catch (const Error&) {
      return false;
    }
  }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (!file || !mode || std::strchr(mode, 'w') || std::strchr(mode, 'a') || std::strchr(mode, '+')) return nullptr;
    auto it = files_.find(file);
    if (it == files_.end()) {
      try {
        auto bytes = std::make_shared<const std::string>(
            read_input_file(file, kMaxMeshFileBytes - std::min(total_, kMaxMeshFileBytes), "file a mesh refers to"));
        total_ += bytes->size();
        it = files_.emplace(file, std::move(bytes)).first;
      } catch (const Error& e) {
        if (why_.empty()) why_ = e.what();
        return nullptr;
      }
    }
    return new BytesStream(it->second);
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }
  const std::string& why() const { return why_; }

 private:
  std::map<std::string, std::shared_ptr<const std::string>> files_;
  std::uint64_t total_ = 0;
  std::string why_;
};


// Bytes of a PLY scalar type, 0 for an unknown one.
std::uint64_t ply_type_size(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" || type == "float32") {
    return 4;
  }
  if (type == "double" || type == "float64") return 8;
  return 0;
}

struct PlyProperty {
  bool list = false;
  std::uint64_t count_bytes = 0, value_bytes = 0;  // list: the length's type and each item's; else value_bytes
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

// "4 vertex and 2 face elements"
std::string element_counts(const std::vector<PlyElement>& elements) {
  std::string s;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    if (i > 0) s += i + 1 == elements.size() ? " and " : ", ";
    s += std::to_string(elements[i].count) + " " + elements[i].name;
  }
  return s + (elements.size() == 1 && elements[0].count == 1 ? " element" : " elements");
}

// Whitespace-separated values of an ASCII body, with their line numbers.
class Tokens {
 public:
  Tokens(std::string_view text, std::size_t first_line) : text_(text), line_(first_line) {}
  bool next(std::string_view& token) {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) {
      if (text_[at_] == '\n') ++line_;
      ++at_;
    }
    if (at_ == text_.size()) return false;
    const std::size_t begin = at_;
    while (at_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
    token = text_.substr(begin, at_ - begin);
    return true;
  }
  std::size_t line() const { return line_; }

 private:
  std::string_view text_;
  std::size_t at_ = 0, line_;
};

}  // namespace

std::string ply_body_mismatch(std::string_view bytes) { return ply_body_mismatch(bytes, nullptr); }

std::string ply_body_mismatch(std::string_view bytes, std::string* canonical) {
  return ply_body_mismatch(bytes, canonical, nullptr);
}

std::string ply_body_mismatch(std::string_view bytes, std::string* canonical, std::uint64_t* declared_faces) {
  if (declared_faces) *declared_faces = 0;
  // assimp 5.2 takes the magic in any case ("Ply", "PLY": each letter either
  // way), so every such file is checked here; a fuzzed "Ply" header with a
  // broken property line crashed it (SIGSEGV) past the exact-case test.
  const auto lower = [](char c) { return char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c); };
  if (bytes.size() < 3 || lower(bytes[0]) != 'p' || lower(bytes[1]) != 'l' || lower(bytes[2]) != 'y') return "";
  // end_header at the start of a line. Debian's assimp 5.2 reads past the
  // buffer (SIGSEGV) on a binary PLY whose header never ends (found by
  // fuzz_mesh_import): refused here.
  const std::size_t newline_end = bytes.find("\nend_header");
  if (newline_end == std::string_view::npos) {
    return "the PLY header has no end_header line (a file cut inside its header, or not a PLY)";
  }
  const std::size_t end = newline_end + 1;
  std::size_t body = bytes.find('\n', end);
  body = body == std::string_view::npos ? bytes.size() : body + 1;
  std::istringstream header{std::string(bytes.substr(0, end))};
  std::string format;
  std::vector<PlyElement> elements;
  // The header as assimp will get it: only the lines checked here, one
  // space between words, comments dropped. assimp 5.2's own header parser
  // finds keywords inside other lines (a comment holding "element vertex
  // 3999999999" made it read past the buffer: fuzz_mesh_import), so it must
  // see nothing this parser did not.
  std::string clean;
  std::size_t header_lines = 1;
  for (std::string line; std::getline(header, line); ++header_lines) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::string normalized;
    {
      std::istringstream all(line);
      for (std::string word; all >> word;) normalized += (normalized.empty() ? "" : " ") + word;
    }
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    const auto not_header = [&] {
      return "the PLY header's line " + std::to_string(header_lines) + " '" + line.substr(0, 60) +
             "' is not a PLY header line (ply, format, comment, obj_info, element, property, end_header)";
    };
    if (header_lines == 1) {
      std::string magic = normalized;
      for (char& c : magic) c = lower(c);
      if (magic != "ply") return not_header();
      clean += "ply\n";
      continue;
    }
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
    if (line.find('\0') != std::string::npos) return not_header();
    if (keyword == "format") {
      std::string version;
      words >> format >> version;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian") return not_header();
      clean += normalized + "\n";
    } else if (keyword == "element") {
      PlyElement e;
      std::string count;
      words >> e.name >> count;
      const auto [p, ec] = std::from_chars(count.data(), count.data() + count.size(), e.count);
      if (ec != std::errc() || p != count.data() + count.size()) {
        return "the PLY header's line " + std::to_string(header_lines) + " declares element '" + e.name +
               "' with the count '" + count + "', not a whole number";
      }
      elements.push_back(e);
      clean += normalized + "\n";
    } else if (keyword == "property" && !elements.empty()) {
      PlyProperty prop;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type;
        prop.list = true;
        prop.count_bytes = ply_type_size(count_type);
        prop.value_bytes = ply_type_size(item_type);
      } else {
        prop.value_bytes = ply_type_size(type);
      }
      // An unknown type: assimp 5.2 then took the element's declared count
      // for granted and allocated it (48 GB for 4e9 vertices; fuzz_mesh_import).
      if (prop.value_bytes == 0 || (prop.list && prop.count_bytes == 0)) {
        return "the PLY header's line " + std::to_string(header_lines) + " '" + line +
               "' has no known property type (char, uchar, short, ushort, int, uint, float, double, or int8 .. "
               "float64)";
      }
      elements.back().properties.push_back(prop);
      clean += normalized + "\n";
    } else {
      return not_header();
    }
  }
  // Left empty when the header is already as checked (no copy of a large body).
  if (canonical && bytes.substr(0, body) != clean + "end_header\n") {
    *canonical = clean + "end_header\n" + std::string(bytes.substr(body));
  }
  if (declared_faces) {
    for (const PlyElement& e : elements) {
      if (e.name == "face") *declared_faces += e.count;
    }
  }
  if (elements.empty()) return "";
  const std::string declared = "the PLY header declares " + element_counts(elements);
  if (format == "ascii") {
    Tokens tokens(bytes.substr(body), header_lines + 1);
    std::string_view token;
    for (const PlyElement& e : elements) {
      if (e.properties.empty()) continue;  // holds no values, however many it counts
      for (std::uint64_t i = 0; i < e.count; ++i) {
        for (const PlyProperty& prop : e.properties) {
          std::uint64_t values = 1;
          if (prop.list) {
            if (!tokens.next(token)) values = ~std::uint64_t(0);
            else {
              const auto [p, ec] = std::from_chars(token.data(), token.data() + token.size(), values);
              if (ec != std::errc() || p != token.data() + token.size()) {
                return declared + ", but line " + std::to_string(tokens.line()) + " gives '" + std::string(token) +
                       "' where " + e.name + " " + std::to_string(i + 1) + " needs a list length";
              }
            }
          }
          for (std::uint64_t v = 0; v < values; ++v) {
            if (!tokens.next(token)) {
              return declared + ", but the body ends inside " + e.name + " " + std::to_string(i + 1) + " of " +
                     std::to_string(e.count) + " (line " + std::to_string(tokens.line()) +
                     "): the file is truncated, or its header's counts are wrong";
            }
          }
        }
      }
    }
    if (tokens.next(token)) {
      const std::size_t line = tokens.line();
      std::size_t more = 1;
      while (tokens.next(token)) ++more;
      return declared + ", but " + std::to_string(more) + " more value" + (more == 1 ? "" : "s") +
             " follow the last of them (from line " + std::to_string(line) + "): its header's counts are wrong";
    }
    return "";
  }
  // Binary: at least the bytes the elements need (every list empty).
  const std::uint64_t have = bytes.size() - body;
  std::uint64_t need = 0;
  for (const PlyElement& e : elements) {
    std::uint64_t each = 0;
    for (const PlyProperty& prop : e.properties) each += prop.list ? prop.count_bytes : prop.value_bytes;
    if (each > 0 && e.count > (~std::uint64_t(0) - need) / each) {
      need = ~std::uint64_t(0);
      break;
    }
    need += e.count * each;
  }
  if (need > have) {
    return declared + ", which need at least " + describe_size(need) + " of binary data, but the file holds " +
           describe_size(have) + " after its header: the file is truncated, or its header's counts are wrong";
  }
  return "";
}

namespace {

constexpr const char* kCapWhy = " (models/mesh.h: about 11 GB to render and compare at the cap)";

// The file through assimp: every format, flattened to one mesh with the
// file's normals where every part has them.
Mesh import_with_assimp(const std::string& name, const std::string& extension,
                        const std::shared_ptr<const std::string>& bytes, const ImportOptions& options,
                        bool& all_have_normals, std::size_t& source_meshes) {
  Assimp::Importer importer;
  auto* io = new CheckedIOSystem(name, bytes);
  importer.SetIOHandler(io);  // the importer owns it
  if (extension.empty() || !importer.IsExtensionSupported(extension)) {
    std::string known;
    importer.GetExtensionList(known);
    throw Error(ExitCode::input, name + ": unsupported mesh format '" + extension +
                                     "'; expected .obj, .ply, .stl, .gltf or .glb (assimp reads: " + known + ")");
  }
  // Points and lines are removed; normals are left as the file has them
  // (assimp's own generator gives one normal per shared vertex, so indexed
  // files such as PLY could not get split normals at creases: we do that).
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(name, aiProcess_ValidateDataStructure);
  const auto unreadable = [&]() {
    std::string reason = importer.GetErrorString();
    if (reason.empty()) reason = "no scene";
    if (!io->why().empty()) reason += " (" + io->why() + ")";
    return Error(ExitCode::input, name + ": assimp could not read the file: " + reason);
  };
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode) throw unreadable();
  // The resource caps (kMaxMeshTriangles, kMaxMeshVertices): ExitCode::unsupported.
  const auto refuse_over_caps = [&](const aiScene& in, bool triangles_only) {
    std::size_t faces = 0, vertices = 0;
    for (unsigned m = 0; m < in.mNumMeshes; ++m) {
      const aiMesh* part = in.mMeshes[m];
      const unsigned surface = triangles_only ? aiPrimitiveType_TRIANGLE
                                              : (aiPrimitiveType_TRIANGLE | aiPrimitiveType_POLYGON);
      if (!(part->mPrimitiveTypes & surface)) continue;  // points and lines make no triangle
      faces += part->mNumFaces;
      vertices += part->mNumVertices;
    }
    const std::string why = kCapWhy;
    if (!triangles_only && faces > options.max_triangles) {
      // As read, before triangulation (parts holding surfaces: a polygon
      // makes one triangle or more).
      throw Error(ExitCode::unsupported, name + ": " + std::to_string(faces) + " faces as read, above the cap of " +
                                             std::to_string(options.max_triangles) + " triangles" + why);
    }
    if (triangles_only && (faces > options.max_triangles || vertices > options.max_vertices)) {
      throw Error(ExitCode::unsupported, name + ": " + std::to_string(faces) + " triangles and " +
                                             std::to_string(vertices) + " vertices after import, above the caps of " +
                                             std::to_string(options.max_triangles) + " triangles and " +
                                             std::to_string(options.max_vertices) + " vertices" + why);
    }
  };
  // Debian's assimp is built with assertions, and its triangulation aborts
  // the process when a mesh's declared primitive types disagree with its
  // faces (a truncated PLY does this; found by fuzz_mesh_import). So the
  // post-processing runs in a second step, after the types are recomputed
  // from the faces themselves and empty faces are rejected.
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    aiMesh* in = scene->mMeshes[m];
    unsigned types = 0;
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const unsigned n = in->mFaces[f].mNumIndices;
      if (n == 0 || !in->mFaces[f].mIndices) {
        throw Error(ExitCode::input, name + ": mesh " + std::to_string(m) + ", face " + std::to_string(f) +
                                         ": the face has no vertex indices (truncated or malformed file)");
      }
      types |= n == 1 ? aiPrimitiveType_POINT : n == 2 ? aiPrimitiveType_LINE
                                                       : n == 3 ? aiPrimitiveType_TRIANGLE : aiPrimitiveType_POLYGON;
    }
    in->mPrimitiveTypes = types;
  }
  refuse_over_caps(*scene, false);  // faces as read: each is at least one triangle
  scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_PreTransformVertices |
                                       aiProcess_SortByPType | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mRootNode) throw unreadable();

  // The resource cap again after triangulation and joining, before anything is copied.
  refuse_over_caps(*scene, true);
  Mesh mesh;
  mesh.name = name;
  all_have_normals = true;
  source_meshes = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    if (!(in->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    ++source_meshes;
    all_have_normals = all_have_normals && in->HasNormals();
    const std::uint32_t base = std::uint32_t(mesh.positions.size());
    for (unsigned v = 0; v < in->mNumVertices; ++v) {
      const aiVector3D& p = in->mVertices[v];
      mesh.positions.emplace_back(p.x, p.y, p.z);
      const aiVector3D n = in->HasNormals() ? in->mNormals[v] : aiVector3D(0, 0, 0);
      mesh.normals.emplace_back(n.x, n.y, n.z);
    }
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      if (face.mNumIndices != 3) continue;  // SortByPType leaves only triangles; be safe
      for (unsigned k = 0; k < 3; ++k) mesh.indices.push_back(base + face.mIndices[k]);
    }
  }
  return mesh;
}

// Every triangle's three corners carry one normal, bit for bit: normals
// written once per face (an OBJ's `f a//n b//n c//n`, a PLY converted from
// an STL), which carry no smoothing (NormalsPolicy). Smooth per-vertex
// normals are bit-identical across a whole triangle only where the surface
// is planar, where generated normals agree with them.
bool per_face_normals(const Mesh& mesh) {
  for (std::size_t c = 0; c + 2 < mesh.indices.size(); c += 3) {
    const glm::vec3& n = mesh.normals[mesh.indices[c]];
    if (!(mesh.normals[mesh.indices[c + 1]] == n && mesh.normals[mesh.indices[c + 2]] == n)) return false;
  }
  return true;
}

}  // namespace

std::string describe(NormalsSource source, double crease_angle_degrees) {
  char angle[32];
  std::snprintf(angle, sizeof angle, "%g", crease_angle_degrees);
  const std::string generated = std::string("generated (split at dihedral angles above ") + angle + " degrees): ";
  switch (source) {
    case NormalsSource::file: return "the file's, per vertex";
    case NormalsSource::file_asked: return "the file's, one per face (normals = \"file\"): every edge shades flat";
    case NormalsSource::none_in_file: return generated + "the file has none";
    case NormalsSource::stl_facets: return generated + "an STL stores one normal per facet, which carries no smoothing";
    case NormalsSource::per_face:
      return generated + "the file's normals are one per face (every triangle's corners share one), no smoothing";
    case NormalsSource::asked: return generated + "asked for (normals = \"generate\")";
  }
  return "";
}

Mesh import_mesh(const std::filesystem::path& file, const ImportOptions& options, ImportReport* report) {
  const std::string name = file.string();
  // The whole file first, through the one checked reader (a regular file of
  // at most kMaxMeshFileBytes: a 2 GB sparse OBJ is refused before a byte of
  // it is parsed); assimp then reads these bytes, never the path.
  auto bytes = std::make_shared<const std::string>(read_input_file(file, kMaxMeshFileBytes, "mesh file"));
  const std::string extension = file.extension().string();
  const bool ply_file = extension == ".ply" || extension == ".PLY";
  if (ply_file) {
    // The counts of the header against the body, before anything trusts them.
    std::uint64_t declared_faces = 0;
    const std::string why = ply_body_mismatch(*bytes, nullptr, &declared_faces);
    // The triangle cap from the header's face count (a face is at least one
    // triangle), before the body is looked at: a file over the cap is exit 9
    // whether or not its body holds the faces, and neither reader parses (or
    // allocates for) the 16 million faces or more it declares.
    if (declared_faces > options.max_triangles) {
      throw Error(ExitCode::unsupported, name + ": " + std::to_string(declared_faces) +
                                             " faces declared by its PLY header, above the cap of " +
                                             std::to_string(options.max_triangles) + " triangles" + kCapWhy);
    }
    if (!why.empty()) throw Error(ExitCode::input, name + ": " + why);
  }
  ImportReport r;
  bool all_have_normals = true;
  Mesh mesh;
  std::string lower_extension = extension;
  for (char& c : lower_extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  const bool stl_file = lower_extension == ".stl";
  std::optional<PlyTriangles> ply;
  if (!options.assimp_only && ply_file) ply = read_ply_triangles(*bytes, name, options.max_triangles, options.max_vertices);
  // A binary STL by gooch's reader unless its facet normals are asked for
  // (the reader drops them).
  std::optional<Mesh> stl;
  if (!options.assimp_only && stl_file && options.normals != NormalsPolicy::file) {
    stl = read_binary_stl(*bytes, name, options.max_triangles, options.max_vertices);
  }
  if (ply) {
    // The cap on vertices, counted as assimp's would be (used, duplicates joined).
    if (ply->mesh.positions.size() > options.max_vertices) {
      throw Error(ExitCode::unsupported, name + ": " + std::to_string(ply->faces) + " triangles and " +
                                             std::to_string(ply->mesh.positions.size()) +
                                             " vertices after import, above the caps of " +
                                             std::to_string(options.max_triangles) + " triangles and " +
                                             std::to_string(options.max_vertices) + " vertices" + kCapWhy);
    }
    mesh = std::move(ply->mesh);
    all_have_normals = ply->has_normals;
    if (!all_have_normals) mesh.normals.assign(mesh.positions.size(), glm::vec3(0.0f));
    r.read_by_assimp = false;
    r.reader = "gooch's binary PLY reader";
    r.source_meshes = 1;
  } else if (stl) {
    mesh = std::move(*stl);
    stl.reset();
    all_have_normals = false;
    mesh.normals.assign(mesh.positions.size(), glm::vec3(0.0f));
    r.read_by_assimp = false;
    r.reader = "gooch's binary STL reader";
    r.source_meshes = 1;
  } else {
    if (ply_file) {
      // assimp reads the header as checked, and nothing else of it.
      std::string canonical;
      (void)ply_body_mismatch(*bytes, &canonical);
      if (!canonical.empty()) bytes = std::make_shared<const std::string>(std::move(canonical));
    }
    mesh = import_with_assimp(name, extension, bytes, options, all_have_normals, r.source_meshes);
  }
  r.triangles_read = mesh.triangle_count();
  r.vertices_read = mesh.positions.size();
  validate_mesh(mesh);

  r.degenerate_triangles_dropped = drop_degenerate_triangles(mesh);
  if (mesh.indices.empty()) {
    throw Error(ExitCode::input, name + ": every one of the file's triangles has zero area");
  }
  if (options.normals == NormalsPolicy::generate) r.normals = NormalsSource::asked;
  else if (stl_file && options.normals != NormalsPolicy::file) r.normals = NormalsSource::stl_facets;
  else if (!all_have_normals) r.normals = NormalsSource::none_in_file;
  else if (options.normals == NormalsPolicy::file) r.normals = per_face_normals(mesh) ? NormalsSource::file_asked : NormalsSource::file;
  else if (per_face_normals(mesh)) r.normals = NormalsSource::per_face;
  else r.normals = NormalsSource::file;
  const bool generate = r.normals != NormalsSource::file && r.normals != NormalsSource::file_asked;
  // Winding and topology, before normals are made from the winding.
  r.sanity = check_mesh_sanity(mesh);
  if (generate) r.sanity.corners = r.sanity.normals_against_winding = 0;  // the file's normals are not used
  if (options.fix_winding) r.fix = fix_winding(mesh, r.sanity);
  mesh.warnings = sanity_warnings(r.sanity, r.fix);
  mesh.closed_outward = r.sanity.orientation_known() && (r.sanity.wound_inward() == r.fix.faces_reversed);
  if (generate) {
    compute_crease_normals(mesh, options.crease_angle_degrees, options.weld_tolerance);
    r.normals_generated = true;
  } else {
    for (glm::vec3& n : mesh.normals) {
      const float len = glm::length(n);
      n = len > 0.0f ? n / len : glm::vec3(0, 0, 1);
    }
  }
  r.vertices_welded = weld_vertices(mesh, {options.weld_tolerance, true, 1.0f});
  if (options.normalize) normalize_to_unit_box(mesh);
  if (report) *report = r;
  return mesh;
}

}  // namespace gooch::models
