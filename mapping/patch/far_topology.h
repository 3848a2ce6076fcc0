// Internal (OpenSubdiv types): the Far::TopologyRefiner of a cage, shared by the Bfr patches and the Far reference.
#pragma once

#include "mapping/patch/subdiv_patches.h"

#include <opensubdiv/far/topologyRefiner.h>

#include <memory>

namespace texmap {

// Corners in OpenMesh's face order (the to-vertex of each halfedge from the face's first one). Face-varying channel 0
// holds the corner UVs (one value per distinct UV at a vertex), or each face corner's own domain coordinates
// (linearly interpolated: refined values are then the domain coordinates of the refined points), or nothing.
struct CageTopology {
  std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> refiner;
  PatchScheme scheme = PatchScheme::Catmark;
  std::vector<Vec2d> fvar_values;  // channel 0
};

enum class FVarContent { None, UV, DomainCorners };
CageTopology build_cage_topology(const Mesh& cage, const SubdivOptions& opt, FVarContent fvar);

}  // namespace texmap
