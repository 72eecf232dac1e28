#include "model/mesh_io.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <chrono>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <utility>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include "common/check.h"

namespace jist {
namespace {

// Reading a robot's mesh takes well under a second; a reader still busy after this is stuck.
constexpr std::chrono::seconds kMeshReadDeadline{30};

void Collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
             MeshGrouping grouping, std::map<unsigned, TriangleMesh>* groups) {
  const aiMatrix4x4 X = parent * node.mTransformation;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    const unsigned key = grouping == MeshGrouping::kMerged ? 0 : mesh.mMaterialIndex;
    TriangleMesh& out = (*groups)[key];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = X * mesh.mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      out.triangles.push_back({base + int(face.mIndices[0]), base + int(face.mIndices[1]),
                               base + int(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    Collect(scene, *node.mChildren[c], X, grouping, groups);
  }
}

std::optional<std::array<double, 4>> MaterialColour(const aiScene& scene, unsigned index) {
  if (index >= scene.mNumMaterials) return std::nullopt;
  const aiMaterial& m = *scene.mMaterials[index];
  aiColor4D diffuse;
  if (m.Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) != AI_SUCCESS) return std::nullopt;
  float opacity = 1;
  if (m.Get(AI_MATKEY_OPACITY, opacity) != AI_SUCCESS) opacity = 1;
  // An opacity of 0 is how several exporters say "not set".
  const double alpha = opacity > 0 && opacity <= 1 ? opacity : 1.0;
  return std::array<double, 4>{diffuse.r, diffuse.g, diffuse.b, alpha};
}

// Reads the file with assimp in this process.
std::vector<TriangleMesh> ReadWithAssimp(const std::filesystem::path& file, MeshGrouping grouping,
                                         const std::string& where) {
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_SortByPType | aiProcess_FindDegenerates |
                         aiProcess_FindInvalidData);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError(StrCat(where, " cannot be read: ", importer.GetErrorString()));
  }
  std::map<unsigned, TriangleMesh> groups;
  Collect(*scene, *scene->mRootNode, aiMatrix4x4(), grouping, &groups);
  std::vector<TriangleMesh> meshes;
  for (auto& [material, mesh] : groups) {
    if (mesh.triangles.empty()) continue;
    if (grouping == MeshGrouping::kByMaterial) mesh.rgba = MaterialColour(*scene, material);
    meshes.push_back(std::move(mesh));
  }
  if (meshes.empty()) throw InputError(StrCat(where, " holds no triangle"));
  for (const TriangleMesh& m : meshes) {
    for (const Vec3& v : m.vertices) {
      if (!v.allFinite()) throw InputError(StrCat(where, " has a vertex that is not finite"));
    }
  }
  return meshes;
}

// The meshes (or an error message) as bytes through a pipe: a status byte ('M' meshes, 'E'
// error), then for meshes their count and, per mesh, the vertex and triangle counts, a colour
// flag and colour, the coordinates and the indices.
template <typename T>
void Put(std::string* out, const T& v) {
  out->append(reinterpret_cast<const char*>(&v), sizeof v);
}
std::string Serialise(const std::vector<TriangleMesh>& meshes) {
  std::string out = "M";
  Put(&out, uint64_t(meshes.size()));
  for (const TriangleMesh& m : meshes) {
    Put(&out, uint64_t(m.vertices.size()));
    Put(&out, uint64_t(m.triangles.size()));
    Put(&out, uint8_t(m.rgba.has_value()));
    Put(&out, m.rgba.value_or(std::array<double, 4>{}));
    for (const Vec3& v : m.vertices) Put(&out, std::array<double, 3>{v.x(), v.y(), v.z()});
    for (const auto& t : m.triangles) Put(&out, t);
  }
  return out;
}
struct Cursor {
  const std::string& bytes;
  size_t at = 0;
  template <typename T>
  bool Get(T* v) {
    if (bytes.size() - at < sizeof(T)) return false;
    std::memcpy(v, bytes.data() + at, sizeof(T));
    at += sizeof(T);
    return true;
  }
};
std::optional<std::vector<TriangleMesh>> Deserialise(const std::string& bytes) {
  Cursor c{bytes, 1};
  uint64_t count = 0;
  if (!c.Get(&count) || count > bytes.size()) return std::nullopt;
  std::vector<TriangleMesh> meshes(count);
  for (TriangleMesh& m : meshes) {
    uint64_t nv = 0, nt = 0;
    uint8_t has_rgba = 0;
    std::array<double, 4> rgba{};
    if (!c.Get(&nv) || !c.Get(&nt) || !c.Get(&has_rgba) || !c.Get(&rgba)) return std::nullopt;
    if (nv > bytes.size() || nt > bytes.size()) return std::nullopt;
    if (has_rgba) m.rgba = rgba;
    m.vertices.resize(nv);
    for (Vec3& v : m.vertices) {
      std::array<double, 3> p{};
      if (!c.Get(&p)) return std::nullopt;
      v = Vec3(p[0], p[1], p[2]);
    }
    m.triangles.resize(nt);
    for (auto& t : m.triangles) {
      if (!c.Get(&t)) return std::nullopt;
    }
  }
  return meshes;
}

bool WriteAll(int fd, const std::string& bytes) {
  for (size_t at = 0; at < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + at, bytes.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    at += static_cast<size_t>(n);
  }
  return true;
}

}  // namespace

std::vector<TriangleMesh> ReadMeshFile(const std::filesystem::path& file, MeshGrouping grouping) {
  const std::string where = StrCat("mesh file '", file.string(), "'");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw InputError(StrCat(where, " does not exist"));
  }
  // assimp reads files of a dozen formats that a user hands us, and some of its readers loop
  // forever or crash on damaged files: it runs in a child process with a deadline, so such a
  // file is an error naming it rather than a hang or a crash of jist.
  int fds[2];
  if (::pipe(fds) != 0) {
    throw InputError(StrCat(where, ": cannot make a pipe: ", std::strerror(errno)));
  }
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw InputError(StrCat(where, ": cannot start a process to read it: ", std::strerror(errno)));
  }
  if (child == 0) {
    ::close(fds[0]);
    std::string bytes;
    try {
      bytes = Serialise(ReadWithAssimp(file, grouping, where));
    } catch (const std::exception& e) {
      bytes = std::string("E") + e.what();
    }
    ::_exit(WriteAll(fds[1], bytes) ? 0 : 1);
  }
  ::close(fds[1]);
  std::string bytes;
  const auto deadline = std::chrono::steady_clock::now() + kMeshReadDeadline;
  bool timed_out = false;
  char buffer[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) {
      timed_out = ready == 0;
      break;
    }
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    bytes.append(buffer, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  if (timed_out) ::kill(child, SIGKILL);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out) {
    throw InputError(StrCat(where, " cannot be read: the reader (assimp) did not finish within ",
                            kMeshReadDeadline.count(), " s; is the file damaged?"));
  }
  if (WIFSIGNALED(status)) {
    throw InputError(StrCat(where, " cannot be read: the reader (assimp) crashed on it (signal ",
                            WTERMSIG(status), "); is the file damaged?"));
  }
  if (!bytes.empty() && bytes[0] == 'E') throw InputError(bytes.substr(1));
  std::optional<std::vector<TriangleMesh>> meshes;
  if (!bytes.empty() && bytes[0] == 'M') meshes = Deserialise(bytes);
  if (!meshes) {
    throw InputError(StrCat(where, " cannot be read: its reader process ended without a result"));
  }
  return *std::move(meshes);
}

double EnclosedVolume(const TriangleMesh& mesh) {
  double six_v = 0;
  for (const auto& t : mesh.triangles) {
    six_v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  }
  return six_v / 6;
}

bool IsClosed(const TriangleMesh& mesh) {
  // Vertices at the same position are one (a file's meshes, merged, repeat their seams).
  std::map<std::array<double, 3>, int> by_position;
  std::vector<int> welded(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& v = mesh.vertices[i];
    welded[i] = by_position.emplace(std::array<double, 3>{v.x(), v.y(), v.z()}, int(i))
                    .first->second;
  }
  // Each directed edge once, and its reverse once.
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = welded[t[k]], b = welded[t[(k + 1) % 3]];
      if (a == b) continue;
      if (++directed[{a, b}] > 1) return false;
    }
  }
  for (const auto& [edge, count] : directed) {
    if (directed.find({edge.second, edge.first}) == directed.end()) return false;
  }
  return !mesh.triangles.empty();
}

std::string ObjText(const TriangleMesh& mesh) {
  std::string text;
  text.reserve(mesh.vertices.size() * 40 + mesh.triangles.size() * 24);
  char line[128];
  for (const Vec3& v : mesh.vertices) {
    std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", v.x(), v.y(), v.z());
    text += line;
  }
  for (const auto& t : mesh.triangles) {
    std::snprintf(line, sizeof line, "f %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1);
    text += line;
  }
  return text;
}

}  // namespace jist
