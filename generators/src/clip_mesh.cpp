/// \file clip_mesh.cpp
#include <algorithm>
#include <cstdint>
#include <unordered_map>

#include <isopeel/core/vector3.hpp>

#include "clip_mesh.hpp"

namespace isopeel::generators::detail {

using namespace isopeel::vector3;

namespace {

/// Drops the vertices no triangle uses, renumbering the rest in order of first use.
void drop_unused_vertices(verify::TriangleMesh& mesh) {
  std::vector<std::int64_t> remap(mesh.positions.size(), -1);
  std::vector<Point3> positions;
  for (auto& t : mesh.complex.triangles) {
    for (auto& v : t) {
      if (remap[v] < 0) {
        remap[v] = static_cast<std::int64_t>(positions.size());
        positions.push_back(mesh.positions[v]);
      }
      v = static_cast<verify::VertexId>(remap[v]);
    }
  }
  mesh.positions = std::move(positions);
  mesh.complex.vertex_count = mesh.positions.size();
}

}  // namespace

void clip_mesh(verify::TriangleMesh& mesh, const std::vector<double>& level, const CutPoint& cut) {
  std::unordered_map<std::uint64_t, verify::VertexId> cuts;
  std::unordered_map<verify::VertexId, verify::VertexId> on_cut;  ///< removed vertex → its cut
  const auto cut_vertex = [&](verify::VertexId a, verify::VertexId b) {
    const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
    const auto it = cuts.find(key);
    if (it != cuts.end()) return it->second;
    const auto inside = level[a] < 0.0 ? a : b, outside = level[a] < 0.0 ? b : a;
    const Point3 x = cut(inside, outside);
    // A vertex on the cut (level 0 up to rounding, e.g. grid lines through the rim's extreme
    // points) is the cut vertex of all its cut edges, not several vertices at one place: the
    // kept end itself, or one new vertex for a removed end.
    const double tolerance = 1e-9 * distance(mesh.positions[inside], mesh.positions[outside]);
    verify::VertexId id = outside;
    if (distance(x, mesh.positions[inside]) <= tolerance) {
      auto [slot, added] = on_cut.try_emplace(inside, 0);
      if (added) {
        mesh.positions.push_back(x);
        slot->second = static_cast<verify::VertexId>(mesh.positions.size() - 1);
      }
      id = slot->second;
    } else if (distance(x, mesh.positions[outside]) > tolerance) {
      mesh.positions.push_back(x);
      id = static_cast<verify::VertexId>(mesh.positions.size() - 1);
    }
    cuts.emplace(key, id);
    return id;
  };
  std::vector<verify::Triangle> kept;
  kept.reserve(mesh.complex.triangles.size());
  for (const auto& t : mesh.complex.triangles) {
    int removed = 0;
    for (const auto v : t) removed += level[v] < 0.0 ? 1 : 0;
    if (removed == 0) {
      kept.push_back(t);
    } else if (removed == 1 || removed == 2) {
      // Rotate so that t[0] is the lone vertex (removed when removed == 1, kept otherwise).
      int lone = 0;
      for (int k = 0; k < 3; ++k) {
        if ((level[t[k]] < 0.0) == (removed == 1)) lone = k;
      }
      const auto a = t[lone], b = t[(lone + 1) % 3], c = t[(lone + 2) % 3];
      const auto ab = cut_vertex(a, b), ac = cut_vertex(a, c);
      const auto keep = [&](const verify::Triangle& piece) {
        if (piece[0] != piece[1] && piece[1] != piece[2] && piece[0] != piece[2]) {
          kept.push_back(piece);
        }
      };
      if (removed == 1) {
        keep({ab, b, c});
        keep({ab, c, ac});
      } else {
        keep({a, ab, ac});
      }
    }
  }
  mesh.complex.triangles = std::move(kept);
  drop_unused_vertices(mesh);
}

}  // namespace isopeel::generators::detail
