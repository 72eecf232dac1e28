#include "scene/families.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/check.h"
#include "common/rng.h"

namespace jist {
namespace {

constexpr double kBoard = 0.02;  // m: boards and panels

// A dimension for a title, in centimetres' precision.
double R2(double metres) { return std::round(metres * 100) / 100; }

struct Box {
  std::string name;
  Vec3 centre;
  Vec3 half;
  const char* material = "family_board";
};

// Furniture: boxes, the surfaces objects stand on, where the target, the clutter and the
// place go. The front faces -x at x = 0; the robot is placed on that side.
struct Furniture {
  std::string title;
  std::vector<Box> boxes;
  SceneSpec spec;
};

Surface MakeSurface(const std::string& name, double z, const Eigen::Vector2d& centre,
                    const Eigen::Vector2d& half, double max_height) {
  Surface s;
  s.name = name;
  s.z = z;
  s.extent = {name, centre, half};
  s.max_height = max_height;
  return s;
}

SurfaceRegion Region(const std::string& surface, double x, double y, double hx, double hy) {
  return {surface, Eigen::Vector2d(x, y), Eigen::Vector2d(hx, hy)};
}

// A case of `columns` x `rows` bays, each `width` wide, `height` high (inside) and `depth`
// deep, its lowest board's top at `bottom`, open at the front (x = 0), with side panels and
// a back. Bays are named bay_<row>_<column>, rows from the bottom, columns from -y.
void AddCase(Furniture& f, int columns, int rows, double width, double height, double depth,
             double bottom) {
  const double total_w = columns * width + (columns + 1) * kBoard;
  const double top = bottom + rows * (height + kBoard);
  // A plinth from the floor to the lowest board.
  f.boxes.push_back({"case_plinth", Vec3(depth / 2, 0, (bottom - kBoard) / 2),
                     Vec3(depth / 2, total_w / 2, (bottom - kBoard) / 2), "family_cabinet"});
  for (int r = 0; r <= rows; ++r) {
    const double z = bottom + r * (height + kBoard) - kBoard / 2;
    f.boxes.push_back({StrCat("case_board_", r), Vec3(depth / 2, 0, z),
                       Vec3(depth / 2, total_w / 2, kBoard / 2)});
  }
  const double mid_z = (bottom - kBoard + top) / 2, half_z = (top - bottom + kBoard) / 2;
  for (int c = 0; c <= columns; ++c) {
    const double y = -total_w / 2 + kBoard / 2 + c * (width + kBoard);
    f.boxes.push_back({StrCat("case_panel_", c), Vec3(depth / 2, y, mid_z),
                       Vec3(depth / 2, kBoard / 2, half_z), "family_panel"});
  }
  f.boxes.push_back({"case_back", Vec3(depth + kBoard / 2, 0, mid_z),
                     Vec3(kBoard / 2, total_w / 2, half_z)});
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      const double y = -total_w / 2 + kBoard + width / 2 + c * (width + kBoard);
      const std::string name = StrCat("bay_", r, "_", c);
      f.spec.surfaces[name] =
          MakeSurface(name, bottom + r * (height + kBoard), Eigen::Vector2d(depth / 2, y),
                      Eigen::Vector2d(depth / 2 - 0.005, width / 2 - 0.005), height);
    }
  }
}

// A table `height` high, its top `depth` x `width`, its front edge at x = 0.
void AddTable(Furniture& f, double height, double depth, double width) {
  f.boxes.push_back({"table_top", Vec3(depth / 2, 0, height - 0.02),
                     Vec3(depth / 2, width / 2, 0.02), "family_table"});
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      f.boxes.push_back({StrCat("table_leg_", sx > 0 ? "back" : "front", sy > 0 ? "_left" : "_right"),
                         Vec3(depth / 2 + sx * (depth / 2 - 0.04), sy * (width / 2 - 0.04),
                              (height - 0.04) / 2),
                         Vec3(0.025, 0.025, (height - 0.04) / 2), "family_cabinet"});
    }
  }
  f.spec.surfaces["table_top"] = MakeSurface("table_top", height, Eigen::Vector2d(depth / 2, 0),
                                             Eigen::Vector2d(depth / 2 - 0.01, width / 2 - 0.01),
                                             1.0);
}

// The row whose floor is nearest a working height of 0.85 m.
int WorkingRow(double bottom, double height, int rows) {
  int best = 0;
  for (int r = 1; r < rows; ++r) {
    if (std::abs(bottom + r * (height + kBoard) - 0.85) <
        std::abs(bottom + best * (height + kBoard) - 0.85)) {
      best = r;
    }
  }
  return best;
}

// Clutter settings shared by the shelf-like families.
void ShelfClutter(SceneSpec& s, const std::string& surface, double depth, double half_width,
                  double y, int count) {
  s.clutter = Region(surface, depth / 2, y, depth / 2 - 0.01, half_width - 0.01);
  s.clutter_count = count;
  s.clearance = 0.022;
  s.corridor_half_width = 0.07;
  s.clutter_yaw = 0.1;
}

Furniture Bookshelf(Rng& rng) {
  Furniture f;
  const double width = rng.Uniform(0.60, 0.90), height = rng.Uniform(0.28, 0.38);
  const double depth = rng.Uniform(0.25, 0.35), bottom = rng.Uniform(0.30, 0.50);
  const int rows = 4;
  AddCase(f, 1, rows, width, height, depth, bottom);
  const std::string bay = StrCat("bay_", WorkingRow(bottom, height, rows), "_0");
  f.spec.target = Region(bay, depth * 0.6, -width / 4, 0.03, 0.04);
  ShelfClutter(f.spec, bay, depth, width / 2, 0, 4);
  f.spec.place = Region(bay, depth / 2, width / 4, 0.05, 0.05);
  f.title = StrCat("Bookshelf: one bay ", R2(width), " m wide, 4 boards ", R2(height),
                   " m apart, ", R2(depth), " m deep");
  return f;
}

Furniture Cubbies(Rng& rng) {
  Furniture f;
  const int columns = 3 + static_cast<int>(rng.UniformIndex(3));  // 3 to 5
  const double width = rng.Uniform(0.22, 0.30), height = rng.Uniform(0.25, 0.32);
  const double depth = rng.Uniform(0.30, 0.40), bottom = rng.Uniform(0.55, 0.80);
  const int rows = 2;
  AddCase(f, columns, rows, width, height, depth, bottom);
  const int row = WorkingRow(bottom, height, rows), middle = columns / 2;
  const std::string bay = StrCat("bay_", row, "_", middle);
  const std::string next = StrCat("bay_", row, "_", middle - 1);
  const double y = f.spec.surfaces[bay].extent.centre.y();
  f.spec.target = Region(bay, depth * 0.65, y, 0.03, 0.03);
  ShelfClutter(f.spec, bay, depth, width / 2, y, 2);
  f.spec.place = Region(next, depth / 2, f.spec.surfaces[next].extent.centre.y(), 0.04, 0.03);
  f.title = StrCat("Cubbies: a row of ", columns, " cubbies ", R2(width), " x ", R2(height), " x ",
                   R2(depth), " m");
  return f;
}

Furniture DeepShelf(Rng& rng) {
  Furniture f;
  const double width = rng.Uniform(0.45, 0.60), height = rng.Uniform(0.35, 0.45);
  const double depth = rng.Uniform(0.50, 0.60), bottom = rng.Uniform(0.60, 0.80);
  AddCase(f, 1, 2, width, height, depth, bottom);
  const std::string bay = "bay_0_0";
  f.spec.target = Region(bay, depth * 0.7, 0, 0.04, 0.06);
  ShelfClutter(f.spec, bay, depth, width / 2, 0, 5);
  f.spec.place = Region(bay, depth * 0.25, width / 4, 0.04, 0.04);
  f.title = StrCat("Deep shelf: a bay ", R2(width), " m wide, ", R2(height), " m high and ",
                   R2(depth), " m deep; the target at the back");
  return f;
}

Furniture Cage(Rng& rng) {
  Furniture f;
  const double table = rng.Uniform(0.70, 0.80), depth = rng.Uniform(0.45, 0.60);
  const double width = rng.Uniform(0.60, 0.80), height = rng.Uniform(0.35, 0.45);
  AddTable(f, table, depth, width + 0.1);
  // Posts at the corners, a roof, a back and sides of bars, and a lintel across the front.
  const double roof = table + height;
  for (const double sy : {-1.0, 1.0}) {
    for (const double x : {0.02, depth - 0.02}) {
      f.boxes.push_back({StrCat("cage_post_", x < depth / 2 ? "front" : "back", sy > 0 ? "_left" : "_right"),
                         Vec3(x, sy * width / 2, table + height / 2),
                         Vec3(0.015, 0.015, height / 2), "family_cabinet"});
    }
    f.boxes.push_back({StrCat("cage_side_bar_", sy > 0 ? "left" : "right"),
                       Vec3(depth / 2, sy * width / 2, table + height / 2),
                       Vec3(depth / 2, 0.01, 0.01), "family_cabinet"});
  }
  f.boxes.push_back({"cage_roof", Vec3(depth / 2, 0, roof + 0.01), Vec3(depth / 2, width / 2, 0.01),
                     "family_panel"});
  f.boxes.push_back({"cage_back", Vec3(depth - 0.01, 0, table + height / 2),
                     Vec3(0.01, width / 2, height / 2), "family_panel"});
  const double lintel = rng.Uniform(0.04, 0.08);
  f.boxes.push_back({"cage_lintel", Vec3(0.02, 0, roof - lintel / 2),
                     Vec3(0.015, width / 2, lintel / 2), "family_cabinet"});
  // Objects stand inside the cage, clear of its posts and bars.
  Surface& top = f.spec.surfaces["table_top"];
  top.max_height = height - lintel - 0.02;
  top.extent.centre = Eigen::Vector2d(depth / 2, 0);
  top.extent.half_size = Eigen::Vector2d(depth / 2 - 0.05, width / 2 - 0.04);
  f.spec.target = Region("table_top", depth * 0.6, 0, 0.04, 0.06);
  f.spec.clutter = Region("table_top", depth / 2, 0, depth / 2 - 0.04, width / 2 - 0.04);
  f.spec.clutter_count = 5;
  f.spec.clearance = 0.03;
  f.spec.corridor_half_width = 0.07;
  f.spec.place = Region("table_top", depth * 0.35, width / 4, 0.04, 0.04);
  f.title = StrCat("Cage: a ", R2(width), " x ", R2(depth), " m cage ", R2(height),
                   " m high on a table ", R2(table), " m high, a ", R2(lintel),
                   " m lintel across its front");
  return f;
}

Furniture TableOverhead(Rng& rng) {
  Furniture f;
  const double table = rng.Uniform(0.70, 0.80), depth = rng.Uniform(0.60, 0.80);
  const double width = rng.Uniform(0.90, 1.20), clear = rng.Uniform(0.30, 0.45);
  const double board = rng.Uniform(0.20, 0.30);
  AddTable(f, table, depth, width);
  // A board over the table's middle, on two posts at its sides.
  const double x = depth * 0.55;
  f.boxes.push_back({"overhead_board", Vec3(x, 0, table + clear + 0.01),
                     Vec3(board / 2, width / 2, 0.01), "family_panel"});
  for (const double sy : {-1.0, 1.0}) {
    f.boxes.push_back({StrCat("overhead_post_", sy > 0 ? "left" : "right"),
                       Vec3(x, sy * (width / 2 - 0.02), table + clear / 2),
                       Vec3(0.02, 0.02, clear / 2), "family_cabinet"});
  }
  // Objects stand clear of the posts.
  Surface& top = f.spec.surfaces["table_top"];
  top.max_height = clear - 0.02;
  top.extent.half_size.y() = width / 2 - 0.07;
  f.spec.target = Region("table_top", x, 0, 0.05, 0.08);
  f.spec.clutter = Region("table_top", depth / 2, 0, depth / 2 - 0.04, width / 2 - 0.08);
  f.spec.clutter_count = 8;
  f.spec.clearance = 0.05;
  f.spec.corridor_half_width = 0.075;
  f.spec.place = Region("table_top", depth * 0.3, -width / 4, 0.06, 0.06);
  f.title = StrCat("Table under a board: a ", R2(board), " m board ", R2(clear), " m over a ",
                   R2(width), " x ", R2(depth), " m table ", R2(table), " m high");
  return f;
}

std::string FurnitureMjcf(const std::string& name, const std::vector<Box>& boxes) {
  std::ostringstream out;
  out.precision(6);
  out << "<mujoco model=\"" << name << "\">\n"
      << "  <compiler angle=\"radian\" eulerseq=\"XYZ\" autolimits=\"true\"/>\n"
      << "  <default>\n    <default class=\"family\">\n      <geom type=\"box\" group=\"2\" "
         "contype=\"1\" conaffinity=\"1\" friction=\"0.8 0.005 0.0001\" "
         "material=\"family_board\"/>\n    </default>\n  </default>\n"
      << "  <asset>\n"
      << "    <texture name=\"scene_floor\" type=\"2d\" builtin=\"checker\" rgb1=\"0.32 0.34 0.36\" "
         "rgb2=\"0.27 0.29 0.31\" width=\"512\" height=\"512\"/>\n"
      << "    <material name=\"scene_floor\" texture=\"scene_floor\" texrepeat=\"10 10\" "
         "reflectance=\"0.05\"/>\n"
      << "    <texture name=\"scene_sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"0.6 0.68 0.78\" "
         "rgb2=\"0.12 0.12 0.14\" width=\"256\" height=\"256\"/>\n"
      << "    <material name=\"family_board\" rgba=\"0.78 0.72 0.62 1\" specular=\"0.15\"/>\n"
      // Panels are see-through in renders so a camera beside the furniture sees in.
      << "    <material name=\"family_panel\" rgba=\"0.78 0.72 0.62 0.3\" specular=\"0.15\"/>\n"
      << "    <material name=\"family_cabinet\" rgba=\"0.45 0.42 0.38 1\" specular=\"0.15\"/>\n"
      << "    <material name=\"family_table\" rgba=\"0.85 0.62 0.42 1\" specular=\"0.1\"/>\n"
      << "  </asset>\n  <worldbody>\n"
      << "    <light name=\"scene_light\" pos=\"-1.5 -1.0 3.0\" dir=\"0.5 0.3 -1\" "
         "directional=\"true\" diffuse=\"0.55 0.55 0.55\" castshadow=\"true\"/>\n"
      << "    <geom name=\"floor\" type=\"plane\" size=\"0 0 0.05\" material=\"scene_floor\" "
         "contype=\"1\" conaffinity=\"1\"/>\n"
      << "    <body name=\"furniture\" childclass=\"family\">\n";
  for (const Box& b : boxes) {
    out << "      <geom name=\"" << b.name << "\" pos=\"" << b.centre.x() << " " << b.centre.y()
        << " " << b.centre.z() << "\" size=\"" << b.half.x() << " " << b.half.y() << " "
        << b.half.z() << "\" material=\"" << b.material << "\"/>\n";
  }
  out << "    </body>\n  </worldbody>\n</mujoco>\n";
  return out.str();
}

}  // namespace

std::vector<std::string> SceneFamilyNames() {
  return {"bookshelf", "cubbies", "deep_shelf", "cage", "table_overhead"};
}

bool IsFamilyScene(const std::string& id) { return id.rfind(kFamilyPrefix, 0) == 0; }

SceneSpec FamilySceneSpec(const std::string& id, uint64_t seed) {
  const std::string name = id.substr(std::string(kFamilyPrefix).size());
  // Its own stream of the seed: the clutter draws from the seed itself.
  Rng rng = Rng(seed).Stream(0x5ce9e);
  Furniture f;
  if (name == "bookshelf") {
    f = Bookshelf(rng);
  } else if (name == "cubbies") {
    f = Cubbies(rng);
  } else if (name == "deep_shelf") {
    f = DeepShelf(rng);
  } else if (name == "cage") {
    f = Cage(rng);
  } else if (name == "table_overhead") {
    f = TableOverhead(rng);
  } else {
    throw InputError(StrCat("scene '", id, "': unknown scene family '", name,
                            "'; valid families: ", JoinNames(SceneFamilyNames())));
  }
  SceneSpec spec = std::move(f.spec);
  spec.id = name;
  // Named per seed: the placement rule keeps its answer per scene file and robot.
  spec.file = StrCat(id, "/seed_", seed);
  spec.mjcf = StrCat("the ", name, " family's geometry for seed ", seed);
  spec.mjcf_text = FurnitureMjcf(name, f.boxes);
  spec.title = StrCat(f.title, " (family ", name, ", seed ", seed, ")");
  spec.front = Eigen::Vector2d(-1, 0);
  spec.target_yaw = 0.25;
  const Vec3 at(spec.target.centre.x(), spec.target.centre.y(),
                spec.surfaces.at(spec.target.surface).z + 0.1);
  spec.camera.lookat = at;
  spec.camera.distance = 1.5;
  spec.camera.azimuth = -60;
  spec.camera.elevation = -15;
  return spec;
}

}  // namespace jist
