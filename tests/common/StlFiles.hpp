#pragma once
// Triangulated test surfaces and the STL files of them: a box and an
// icosphere, outward wound, written as ASCII or binary STL.
#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>

namespace Spume::test {

using Facet = std::array<Eigen::Vector3d, 3>;

// The 12 triangles of the box [lo, hi], counter-clockwise seen from outside.
inline std::vector<Facet> boxFacets(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const auto corner = [&](int i) {
    return Eigen::Vector3d(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  };
  // Each face as 4 corners counter-clockwise from outside.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<Facet> f;
  for (const auto& q : faces) {
    f.push_back({corner(q[0]), corner(q[1]), corner(q[2])});
    f.push_back({corner(q[0]), corner(q[2]), corner(q[3])});
  }
  return f;
}

// An icosahedron about centre, subdivided `levels` times, vertices on the sphere of radius r.
inline std::vector<Facet> sphereFacets(const Eigen::Vector3d& centre, double r, int levels) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) p.normalize();
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    const auto middle = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> g;
    for (const auto& tri : f) {
      const int a = middle(tri[0], tri[1]), b = middle(tri[1], tri[2]), c = middle(tri[2], tri[0]);
      g.push_back({tri[0], a, c});
      g.push_back({tri[1], b, a});
      g.push_back({tri[2], c, b});
      g.push_back({a, b, c});
    }
    f = std::move(g);
  }
  std::vector<Facet> out;
  for (const auto& tri : f) out.push_back({centre + r * v[tri[0]], centre + r * v[tri[1]], centre + r * v[tri[2]]});
  return out;
}

inline void writeAsciiStl(const std::filesystem::path& file, const std::vector<Facet>& facets) {
  std::ofstream out(file);
  out.precision(17);
  out << "solid test\n";
  for (const auto& f : facets) {
    const Eigen::Vector3d n = (f[1] - f[0]).cross(f[2] - f[0]).normalized();
    out << "  facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n    outer loop\n";
    for (const auto& p : f) out << "      vertex " << p.x() << ' ' << p.y() << ' ' << p.z() << "\n";
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid test\n";
}

inline void writeBinaryStl(const std::filesystem::path& file, const std::vector<Facet>& facets) {
  std::ofstream out(file, std::ios::binary);
  char header[80] = "binary test surface";
  out.write(header, 80);
  const auto n = static_cast<std::uint32_t>(facets.size());
  out.write(reinterpret_cast<const char*>(&n), 4);  // little-endian on the machines this runs on
  for (const auto& f : facets) {
    const Eigen::Vector3d nrm = (f[1] - f[0]).cross(f[2] - f[0]).normalized();
    float rec[12];
    for (int k = 0; k < 3; ++k) rec[k] = static_cast<float>(nrm[k]);
    for (int p = 0; p < 3; ++p)
      for (int k = 0; k < 3; ++k) rec[3 + 3 * p + k] = static_cast<float>(f[p][k]);
    out.write(reinterpret_cast<const char*>(rec), sizeof rec);
    const std::uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
}

}  // namespace Spume::test
