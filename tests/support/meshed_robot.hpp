// The shipped robot as a meshed robot: each collision primitive replaced by a binary STL of the
// same shape, tessellated into some thousands of triangles as a manufacturer's collision meshes
// are, so that loading and sampling can be measured on meshes without shipping any.
#pragma once

#include "support/file_text.hpp"
#include "support/temp_dir.hpp"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

namespace saycan::test {

using Triangles = std::vector<Eigen::Vector3f>;  // three corners a triangle

inline std::string binary_stl(const Triangles& corners) {
  std::string out(80, '\0');
  auto put = [&out](const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); };
  const std::uint32_t count = static_cast<std::uint32_t>(corners.size() / 3);
  put(&count, 4);
  for (std::size_t t = 0; t + 2 < corners.size(); t += 3) {
    const Eigen::Vector3f normal = (corners[t + 1] - corners[t]).cross(corners[t + 2] - corners[t]).normalized();
    put(normal.data(), 12);
    for (int k = 0; k < 3; ++k) put(corners[t + k].data(), 12);
    const std::uint16_t attributes = 0;
    put(&attributes, 2);
  }
  return out;
}

// A quad as two triangles, its corners in order around it.
inline void add_quad(Triangles& t, const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                     const Eigen::Vector3f& d) {
  t.insert(t.end(), {a, b, c, a, c, d});
}

// A surface given by a point of each (u, v) in [0, 1]^2, on an n by m grid.
template <class Point> void add_grid(Triangles& t, int n, int m, Point point) {
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const float u0 = float(i) / n, u1 = float(i + 1) / n, v0 = float(j) / m, v1 = float(j + 1) / m;
      add_quad(t, point(u0, v0), point(u1, v0), point(u1, v1), point(u0, v1));
    }
}

inline Triangles box_mesh(const Eigen::Vector3f& size, int n = 14) {
  Triangles t;
  const Eigen::Vector3f h = size / 2;
  for (int axis = 0; axis < 3; ++axis)
    for (float side : {-1.0f, 1.0f}) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      add_grid(t, n, n, [&](float u, float v) {
        Eigen::Vector3f p;
        p[axis] = side * h[axis];
        p[a] = (2 * u - 1) * h[a];
        p[b] = side * (2 * v - 1) * h[b];
        return p;
      });
    }
  return t;
}

inline Triangles cylinder_mesh(float radius, float length, int slices = 120, int rings = 8) {
  Triangles t;
  const float pi2 = 2 * float(M_PI);
  auto rim = [&](float u, float z) {
    return Eigen::Vector3f(radius * std::cos(pi2 * u), radius * std::sin(pi2 * u), z);
  };
  add_grid(t, slices, rings, [&](float u, float v) { return rim(u, (v - 0.5f) * length); });
  for (int i = 0; i < slices; ++i) {
    const float u0 = float(i) / slices, u1 = float(i + 1) / slices;
    t.insert(t.end(), {Eigen::Vector3f(0, 0, length / 2), rim(u0, length / 2), rim(u1, length / 2)});
    t.insert(t.end(), {Eigen::Vector3f(0, 0, -length / 2), rim(u1, -length / 2), rim(u0, -length / 2)});
  }
  return t;
}

inline Triangles sphere_mesh(float radius, int slices = 60, int stacks = 40) {
  Triangles t;
  add_grid(t, slices, stacks, [&](float u, float v) {
    const float phi = 2 * float(M_PI) * u, theta = float(M_PI) * v;
    return Eigen::Vector3f(radius * std::sin(theta) * std::cos(phi), radius * std::sin(theta) * std::sin(phi),
                           radius * std::cos(theta));
  });
  return t;
}

// Writes the meshed robot into `folder` of `dir` (meshed_robot.urdf, its meshes in meshes/ and
// a profile naming no SRDF) and returns the profile.
inline std::filesystem::path write_meshed_shipped_robot(const TempDir& dir, const std::string& folder = "robot") {
  const std::filesystem::path shipped = SAYCAN_MODELS_DIR "/robot";
  std::string urdf = file_text(shipped / "saycan_robot.urdf");
  const std::regex primitive(R"(<(box|cylinder|sphere)\s([^>]*?)/>)");
  auto number = [](const std::string& attributes, const std::string& name) {
    std::smatch m;
    std::regex_search(attributes, m, std::regex(name + R"(="([^"]*)\")"));
    return m[1].str();
  };
  std::string out;
  int part = 0;
  auto begin = urdf.cbegin();
  for (std::smatch m; std::regex_search(begin, urdf.cend(), m, primitive); begin = m[0].second) {
    const std::string kind = m[1], attributes = m[2];
    Triangles mesh;
    if (kind == "box") {
      Eigen::Vector3f size;
      std::sscanf(number(attributes, "size").c_str(), "%f %f %f", &size[0], &size[1], &size[2]);
      mesh = box_mesh(size);
    } else if (kind == "cylinder") {
      mesh = cylinder_mesh(std::stof(number(attributes, "radius")), std::stof(number(attributes, "length")));
    } else {
      mesh = sphere_mesh(std::stof(number(attributes, "radius")));
    }
    const std::string file = "meshes/part_" + std::to_string(part++) + ".stl";
    dir.write(folder + "/" + file, binary_stl(mesh));
    out.append(begin, m[0].first);
    out += "<mesh filename=\"" + file + "\"/>";
  }
  out.append(begin, urdf.cend());
  dir.write(folder + "/meshed_robot.urdf", out);
  auto profile = nlohmann::json::parse(file_text(shipped / "saycan_robot.json"));
  profile.erase("srdf");
  profile["urdf"] = "meshed_robot.urdf";
  return dir.write(folder + "/meshed_robot.json", profile.dump(2));
}

}  // namespace saycan::test
