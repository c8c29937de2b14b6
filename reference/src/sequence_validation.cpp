/// \file sequence_validation.cpp
/// Replay of a peel sequence and comparison of the result with a mesh.

#include <algorithm>
#include <map>
#include <set>

#include <isopeel/reference/peel.hpp>
#include <isopeel/reference/sequence_validation.hpp>
#include <isopeel/verify/tetrahedron.hpp>

namespace isopeel::reference {
namespace {

template <typename Ids>
std::string ids_text(const Ids& ids) {
  std::string s = "[";
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (i > 0) s += ",";
    s += std::to_string(ids[i]);
  }
  return s + "]";
}

InvalidStep invalid(std::size_t index, const PeelStep& step, StepProblem problem,
                    std::uint32_t edge_triangles = 0) {
  InvalidStep w{index, step, problem, edge_triangles, {}};
  const std::string prefix = "step " + std::to_string(index) + ": tet " + ids_text(step.tet);
  switch (problem) {
    case StepProblem::TetNotInComplex:
      w.reason = prefix + " is not in the complex";
      break;
    case StepProblem::TetAlreadyPeeled:
      w.reason = prefix + " was already peeled by an earlier step";
      break;
    case StepProblem::EdgeNotInTet:
      w.reason = prefix + ": edge " + ids_text(step.edge) + " is not an edge of the tet";
      break;
    case StepProblem::NotPeelable:
      w.reason = prefix + " is not peelable by edge " + ids_text(step.edge) + ": the edge has " +
                 std::to_string(edge_triangles) +
                 " alive triangles, peelable needs exactly the tet's 2";
      break;
  }
  return w;
}

}  // namespace

SequenceValidation replay_sequence(PeelableComplex k, const PeelSequence& sequence) {
  SequenceValidation v;
  v.before = k.counts();
  for (std::size_t i = 0; i < sequence.steps.size(); ++i) {
    const PeelStep& step = sequence.steps[i];
    const auto tet = k.find_tetrahedron(step.tet);
    if (!tet) {
      v.first_invalid = invalid(i, step, StepProblem::TetNotInComplex);
      break;
    }
    if (!k.tetrahedron_alive(*tet)) {
      v.first_invalid = invalid(i, step, StepProblem::TetAlreadyPeeled);
      break;
    }
    const auto edge = verify::is_edge_of(step.tet, step.edge)
                          ? k.find_edge(step.edge[0], step.edge[1])
                          : std::optional<SimplexId>{};
    if (!edge) {  // an edge of an alive tet is in K (closure), so only a non-edge gets here
      v.first_invalid = invalid(i, step, StepProblem::EdgeNotInTet);
      break;
    }
    if (!is_peelable(k, *tet, *edge)) {
      v.first_invalid = invalid(i, step, StepProblem::NotPeelable, k.alive_triangle_count(*edge));
      break;
    }
    peel_step(k, *tet, *edge);
    ++v.applied_steps;
  }
  v.after = k.counts();
  v.removes_all_tetrahedra = v.valid() && v.after.tetrahedra == 0;
  v.result = std::move(k);
  return v;
}

std::string_view to_string(StepProblem problem) {
  switch (problem) {
    case StepProblem::TetNotInComplex:
      return "tet not in the complex";
    case StepProblem::TetAlreadyPeeled:
      return "tet already peeled";
    case StepProblem::EdgeNotInTet:
      return "edge not in tet";
    case StepProblem::NotPeelable:
      return "not peelable";
  }
  return "not peelable";
}

MeshComparison compare_with_mesh(const verify::TriangleComplex& result,
                                 const std::vector<Point3>& points,
                                 const std::vector<Point3>& mesh_positions,
                                 const verify::TriangleComplex& mesh) {
  // Coordinates → smallest point id (std::map's < on arrays: −0.0 and 0.0 are one key, as ==).
  std::map<Point3, VertexId> id_at;
  for (std::size_t i = 0; i < points.size(); ++i)
    id_at.emplace(points[i], static_cast<VertexId>(i));
  auto canonical = [&](VertexId v) { return id_at.at(points[v]); };
  auto sorted = [](Triangle t) {
    std::sort(t.begin(), t.end());
    return t;
  };

  MeshComparison c;
  std::set<Triangle> from_result;
  for (const auto& t : result.triangles) {
    from_result.insert(sorted({canonical(t[0]), canonical(t[1]), canonical(t[2])}));
  }
  std::vector<std::optional<VertexId>> matched(mesh_positions.size());
  for (std::size_t i = 0; i < mesh_positions.size(); ++i) {
    const auto it = id_at.find(mesh_positions[i]);
    if (it != id_at.end()) {
      matched[i] = it->second;
    } else {
      ++c.unmatched_mesh_vertices;
    }
  }
  std::set<Triangle> from_mesh;
  for (const auto& t : mesh.triangles) {
    if (!matched[t[0]] || !matched[t[1]] || !matched[t[2]]) {
      ++c.unmatched_mesh_triangles;
      continue;
    }
    if (!from_mesh.insert(sorted({*matched[t[0]], *matched[t[1]], *matched[t[2]]})).second) {
      ++c.duplicate_mesh_triangles;
    }
  }
  c.result_triangles = from_result.size();
  c.mesh_triangles = from_mesh.size() + c.unmatched_mesh_triangles;
  std::set_difference(from_result.begin(), from_result.end(), from_mesh.begin(), from_mesh.end(),
                      std::back_inserter(c.only_in_result));
  std::set_difference(from_mesh.begin(), from_mesh.end(), from_result.begin(), from_result.end(),
                      std::back_inserter(c.only_in_mesh));
  c.equal = c.unmatched_mesh_vertices == 0 && c.unmatched_mesh_triangles == 0 &&
            c.only_in_result.empty() && c.only_in_mesh.empty();
  return c;
}

}  // namespace isopeel::reference
