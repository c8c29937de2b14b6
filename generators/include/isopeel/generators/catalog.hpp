#pragma once
/// \file catalog.hpp
/// The named surfaces of the catalogue (docs/surfaces.md gives each one's construction,
/// parameters, truth and reach bound). A spec is a name, optionally followed by
/// ":key=value,key=value", e.g. "band:twists=3", "sphere-holes:holes=4,radius=2".

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <isopeel/generators/surface.hpp>

namespace isopeel::generators {

/// Builds the surface described by `spec`. Parameters not given take their defaults;
/// Surface::name() is the canonical spec with every parameter. "mesh:PATH" is the triangle
/// mesh in the file PATH (MeshDefinedSurface: the user's ground truth).
/// \throws InputError (one line) for an unknown name — the message lists the valid names —,
/// an unknown parameter, a malformed value or a value out of range; for "mesh:PATH", an
/// unreadable or non-manifold mesh.
[[nodiscard]] std::unique_ptr<Surface> make_surface(std::string_view spec);

struct CatalogEntry {
  std::string name;         ///< e.g. "band"
  std::string parameters;   ///< e.g. "twists=1,radius=1,width=0.3" (the defaults)
  std::string description;  ///< one line
};

/// Every catalogue name with its parameters and a one-line description.
[[nodiscard]] const std::vector<CatalogEntry>& list_surfaces();

}  // namespace isopeel::generators
