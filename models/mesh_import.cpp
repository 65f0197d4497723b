#include "models/mesh_import.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <cstring>
#include <map>
#include <memory>

#include "harness/core/error.h"
#include "harness/core/files.h"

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

}  // namespace

Mesh import_mesh(const std::filesystem::path& file, const ImportOptions& options, ImportReport* report) {
  const std::string name = file.string();
  // The whole file first, through the one checked reader (a regular file of
  // at most kMaxMeshFileBytes: a 2 GB sparse OBJ is refused before a byte of
  // it is parsed); assimp then reads these bytes, never the path.
  auto bytes = std::make_shared<const std::string>(read_input_file(file, kMaxMeshFileBytes, "mesh file"));
  Assimp::Importer importer;
  auto* io = new CheckedIOSystem(name, bytes);
  importer.SetIOHandler(io);  // the importer owns it
  const std::string extension = file.extension().string();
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
  scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_PreTransformVertices |
                                       aiProcess_SortByPType | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mRootNode) throw unreadable();

  Mesh mesh;
  mesh.name = name;
  bool all_have_normals = true;
  std::size_t source_meshes = 0;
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
  validate_mesh(mesh);

  ImportReport r;
  r.source_meshes = source_meshes;
  r.degenerate_triangles_dropped = drop_degenerate_triangles(mesh);
  if (mesh.indices.empty()) {
    throw Error(ExitCode::input, name + ": every one of the file's triangles has zero area");
  }
  const bool generate = options.regenerate_normals || !all_have_normals;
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
