#include "model/spec_tools.h"

#include <algorithm>
#include <cmath>

#include <tinyxml2.h>

#include "common/check.h"

namespace jist {

namespace fs = std::filesystem;

std::string SpecString(const mjString* s) { return s ? mjs_getString(s) : ""; }
std::string SpecName(mjsElement* e) { return SpecString(mjs_getName(e)); }

std::string ModelName(const mjModel* m, mjtObj type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n ? n : "";
}

SpecPtr MakeRadianSpec(const std::string& model_name, int nuser_jnt) {
  SpecPtr spec(mj_makeSpec());
  mjs_setString(spec->modelname, model_name.c_str());
  spec->compiler.degree = 0;
  spec->compiler.autolimits = 1;
  spec->nuser_jnt = nuser_jnt;
  return spec;
}

SpecPtr ParseSpecFile(const fs::path& file, const std::string& origin) {
  char error[2048] = "";
  SpecPtr spec(mj_parseXML(file.string().c_str(), nullptr, error, sizeof(error)));
  if (!spec) throw InputError(StrCat("MuJoCo cannot read ", origin, ": ", error));
  return spec;
}

MjModelPtr CompileSpec(mjSpec* spec, const std::string& origin) {
  MjModelPtr m(mj_compile(spec, nullptr));
  if (!m) {
    // MuJoCo puts the element it failed on in a second line; one line reads better in a log.
    std::string error = mjs_getError(spec);
    std::replace(error.begin(), error.end(), '\n', ' ');
    while (!error.empty() && error.back() == ' ') error.pop_back();
    throw InputError(StrCat("MuJoCo cannot compile ", origin, ": ", error));
  }
  return m;
}

void MakeAssetPathsAbsolute(mjSpec* spec, const fs::path& file) {
  const fs::path model_dir = SpecString(spec->modelfiledir).empty()
                                 ? fs::absolute(file).parent_path()
                                 : fs::path(SpecString(spec->modelfiledir));
  const fs::path meshdir = SpecString(spec->compiler.meshdir);
  const fs::path texturedir = SpecString(spec->compiler.texturedir);
  auto absolute = [&](mjString* s, const fs::path& dir) {
    std::string f = SpecString(s);
    if (f.empty()) return;
    if (spec->strippath) f = fs::path(f).filename().string();
    fs::path p(f);
    if (p.is_relative()) p = (dir.is_absolute() ? dir : model_dir / dir) / p;
    mjs_setString(s, p.lexically_normal().string().c_str());
  };
  for (mjsElement* e = mjs_firstElement(spec, mjOBJ_MESH); e; e = mjs_nextElement(spec, e)) {
    absolute(mjs_asMesh(e)->file, meshdir);
  }
  for (mjsElement* e = mjs_firstElement(spec, mjOBJ_HFIELD); e; e = mjs_nextElement(spec, e)) {
    absolute(mjs_asHField(e)->file, meshdir);
  }
  for (mjsElement* e = mjs_firstElement(spec, mjOBJ_SKIN); e; e = mjs_nextElement(spec, e)) {
    absolute(mjs_asSkin(e)->file, meshdir);
  }
  for (mjsElement* e = mjs_firstElement(spec, mjOBJ_TEXTURE); e; e = mjs_nextElement(spec, e)) {
    absolute(mjs_asTexture(e)->file, texturedir);
  }
  mjs_setString(spec->compiler.meshdir, "");
  mjs_setString(spec->compiler.texturedir, "");
  spec->strippath = 0;
}

void DeleteAll(mjSpec* spec, mjtObj type) {
  std::vector<mjsElement*> doomed;
  for (mjsElement* e = mjs_firstElement(spec, type); e; e = mjs_nextElement(spec, e)) {
    doomed.push_back(e);
  }
  for (mjsElement* e : doomed) mjs_delete(spec, e);
}

std::string SpecToXml(const mjSpec* spec, const std::string& origin) {
  char error[1024] = "";
  std::string xml(1 << 16, '\0');
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int n = mj_saveXMLString(spec, xml.data(), static_cast<int>(xml.size()), error,
                                   sizeof(error));
    if (n < 0) throw InputError(StrCat("MuJoCo cannot write ", origin, " as MJCF: ", error));
    if (n == 0) return std::string(xml.c_str());
    xml.assign(static_cast<size_t>(n) + 1, '\0');
  }
  throw InputError(StrCat("MuJoCo cannot write ", origin, " as MJCF: the text keeps growing"));
}

void CheckRoundTrip(const mjModel* a, const std::string& xml, const std::string& origin) {
  const MjModelPtr b = LoadModelFromXml(xml, StrCat("the import of ", origin));
  const bool same_sizes = a->nbody == b->nbody && a->njnt == b->njnt && a->ngeom == b->ngeom &&
                          a->nq == b->nq && a->nu == b->nu && a->nsite == b->nsite;
  double worst = 0;
  auto compare = [&](const mjtNum* x, const mjtNum* y, int n) {
    for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs(x[i] - y[i]));
  };
  if (same_sizes) {
    compare(a->body_pos, b->body_pos, 3 * a->nbody);
    compare(a->body_quat, b->body_quat, 4 * a->nbody);
    compare(a->jnt_range, b->jnt_range, 2 * a->njnt);
    compare(a->geom_size, b->geom_size, 3 * a->ngeom);
    compare(a->geom_pos, b->geom_pos, 3 * a->ngeom);
    compare(a->site_pos, b->site_pos, 3 * a->nsite);
    compare(a->body_mass, b->body_mass, a->nbody);
  }
  if (!same_sizes || worst > 1e-4) {
    throw InputError(StrCat("the MJCF text written for ", origin, " does not reproduce the model ",
                            same_sizes ? StrCat("(values differ by ", worst, ")")
                                       : std::string("(element counts differ)"),
                            "; please report this file"));
  }
}

std::vector<std::pair<std::string, std::string>> NamedElements(const std::string& xml) {
  std::vector<std::pair<std::string, std::string>> out;
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) return out;
  const tinyxml2::XMLElement* root = doc.FirstChildElement("mujoco");
  std::vector<const tinyxml2::XMLElement*> stack;
  if (root != nullptr) stack.push_back(root);
  while (!stack.empty()) {
    const tinyxml2::XMLElement* e = stack.back();
    stack.pop_back();
    if (const char* name = e->Attribute("name")) out.emplace_back(e->Name(), name);
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      stack.push_back(c);
    }
  }
  return out;
}

std::vector<std::string> ImportWarnings::Relevant() const {
  std::vector<std::string> out;
  for (const std::string& w : capture_.warnings()) {
    if (w.find("empty prefix") != std::string::npos) continue;
    if (w.find("Attach conflict") != std::string::npos) continue;
    out.push_back(w);
  }
  return out;
}

}  // namespace jist
