#include "model/mesh_assets.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/check.h"
#include "common/data_dir.h"
#include "common/hash.h"
#include "model/catalog.h"
#include "model/mujoco_load.h"
#include "model/spec_tools.h"

namespace jist {
namespace fs = std::filesystem;
namespace {

bool MujocoReads(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".stl" || ext == ".obj" || ext == ".msh";
}

fs::path CacheRoot(const MeshAssetOptions& options) {
  return options.cache_dir.empty() ? CacheDir() / "meshes" : options.cache_dir;
}

std::string Hex(uint64_t h) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

// A cache entry: part_<i>.obj files and index.txt, one line per part ("part_0.obj r g b a", or
// "part_0.obj -" without a colour), written last, so an entry with an index is complete.
struct CachedPart {
  fs::path file;
  std::optional<std::array<double, 4>> rgba;
};

std::optional<std::vector<CachedPart>> ReadEntry(const fs::path& dir) {
  std::ifstream index(dir / "index.txt");
  if (!index) return std::nullopt;
  std::vector<CachedPart> parts;
  for (std::string line; std::getline(index, line);) {
    std::istringstream in(line);
    std::string name, first;
    if (!(in >> name >> first)) return std::nullopt;
    CachedPart part{dir / name, std::nullopt};
    if (first != "-") {
      std::array<double, 4> c{};
      std::istringstream colour(line.substr(line.find(first)));
      for (double& v : c) colour >> v;
      if (!colour) return std::nullopt;
      part.rgba = c;
    }
    std::error_code ec;
    if (!fs::is_regular_file(part.file, ec)) return std::nullopt;
    parts.push_back(std::move(part));
  }
  if (parts.empty()) return std::nullopt;
  return parts;
}

// Writes the entry beside its place and renames it in, so concurrent runs and interrupted
// writes never leave a partial entry where one is read.
std::vector<CachedPart> WriteEntry(const fs::path& dir, const std::vector<TriangleMesh>& meshes) {
  std::error_code ec;
  fs::create_directories(dir.parent_path(), ec);
  const fs::path partial = dir.string() + ".partial-" + std::to_string(getpid());
  fs::remove_all(partial, ec);
  fs::create_directories(partial, ec);
  auto fail = [&](const std::string& what) {
    fs::remove_all(partial, ec);
    throw InputError(StrCat("cannot write the mesh cache ", dir.string(), " (", what,
                            "); set JIST_CACHE_DIR to a writable folder"));
  };
  if (ec) fail(ec.message());
  std::string index;
  for (size_t i = 0; i < meshes.size(); ++i) {
    const std::string name = StrCat("part_", i, ".obj");
    std::ofstream out(partial / name, std::ios::binary);
    out << ObjText(meshes[i]);
    if (!out.flush()) fail(StrCat("writing ", name));
    index += name;
    if (meshes[i].rgba) {
      char colour[96];
      const auto& c = *meshes[i].rgba;
      std::snprintf(colour, sizeof colour, " %.6g %.6g %.6g %.6g", c[0], c[1], c[2], c[3]);
      index += colour;
    } else {
      index += " -";
    }
    index += "\n";
  }
  {
    std::ofstream out(partial / "index.txt", std::ios::binary);
    out << index;
    if (!out.flush()) fail("writing index.txt");
  }
  fs::rename(partial, dir, ec);
  if (ec) {
    fs::remove_all(partial, ec);  // another run wrote the same entry first
  }
  auto entry = ReadEntry(dir);
  if (!entry) fail("the entry does not read back");
  return *entry;
}

}  // namespace

double HullVolume(const TriangleMesh& mesh) {
  SpecPtr spec = MakeRadianSpec("hull_volume", 0);
  mjsMesh* asset = mjs_addMesh(spec.get(), nullptr);
  mjs_setName(asset->element, "m");
  std::vector<float> vertices;
  vertices.reserve(3 * mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) {
    vertices.insert(vertices.end(), {float(v.x()), float(v.y()), float(v.z())});
  }
  mjs_setFloat(asset->uservert, vertices.data(), static_cast<int>(vertices.size()));
  asset->inertia = mjMESH_INERTIA_CONVEX;
  mjsBody* body = mjs_addBody(mjs_findBody(spec.get(), "world"), nullptr);
  mjsGeom* geom = mjs_addGeom(body, nullptr);
  geom->type = mjGEOM_MESH;
  geom->density = 1;
  mjs_setString(geom->meshname, "m");
  try {
    MujocoWarningCapture quiet;
    MjModelPtr m = CompileSpec(spec.get(), "hull volume");
    return m->body_mass[1];
  } catch (const InputError&) {
    return 0;  // flat or degenerate: MuJoCo builds no volume
  }
}

std::vector<VisualMeshFile> VisualMeshFiles(const fs::path& file, const MeshAssetOptions& options,
                                            std::vector<std::string>* notes) {
  if (MujocoReads(file)) return {{file, std::nullopt}};
  const std::string bytes = ReadTextFile(file);
  const fs::path dir = CacheRoot(options) / Hex(Fnv1a(bytes, Fnv1a("visual/1|")));
  auto entry = ReadEntry(dir);
  if (!entry) entry = WriteEntry(dir, ReadMeshFile(file, MeshGrouping::kByMaterial));
  if (notes != nullptr) {
    notes->push_back(StrCat("visual mesh ", file.string(), ": converted to ", entry->size(),
                            " OBJ file(s), one per material, in ", dir.string()));
  }
  std::vector<VisualMeshFile> out;
  for (const CachedPart& p : *entry) out.push_back({p.file, p.rgba});
  return out;
}

std::vector<fs::path> CollisionMeshFiles(const fs::path& file, const MeshAssetOptions& options,
                                         std::vector<std::string>* notes) {
  const std::string bytes = ReadTextFile(file);
  const DecompositionSettings& d = options.decomposition;
  const std::string settings =
      StrCat("coacd-1.0.14|", d.threshold, "|", d.max_parts, "|", d.seed, "|",
             options.convex_volume_fraction, "|");
  const fs::path dir = CacheRoot(options) / Hex(Fnv1a(bytes, Fnv1a("collision/1|" + settings)));
  auto note = [&](const std::string& text) {
    if (notes != nullptr) notes->push_back(StrCat("collision mesh ", file.string(), ": ", text));
  };
  if (auto entry = ReadEntry(dir)) {
    note(StrCat(entry->size(), " convex part(s) from the cache ", dir.string()));
    std::vector<fs::path> out;
    for (const CachedPart& p : *entry) out.push_back(p.file);
    return out;
  }
  TriangleMesh mesh = std::move(ReadMeshFile(file, MeshGrouping::kMerged).front());
  const double hull = HullVolume(mesh);
  const bool closed = IsClosed(mesh);
  const double volume = closed ? EnclosedVolume(mesh) : 0;
  const bool convex = closed && hull > 0 && volume >= options.convex_volume_fraction * hull;
  std::vector<TriangleMesh> parts;
  if (convex) {
    if (MujocoReads(file)) return {file};
    parts.push_back(std::move(mesh));
    note(StrCat("convex, converted to OBJ in ", dir.string()));
  } else {
    const std::string why =
        !closed ? "not a closed surface"
                : StrCat("not convex (it encloses ", Fixed(hull > 0 ? 100 * volume / hull : 0, 0),
                         "% of its convex hull)");
    parts = DecomposeConvex(mesh, d, StrCat("collision mesh '", file.string(), "'"));
    note(StrCat(why, ": CoACD made ", parts.size(), " convex part(s) (threshold ", d.threshold,
                "), kept in ", dir.string()));
  }
  std::vector<fs::path> out;
  for (const CachedPart& p : WriteEntry(dir, parts)) out.push_back(p.file);
  return out;
}

}  // namespace jist
