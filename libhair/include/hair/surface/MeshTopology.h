#pragma once
/**
 * @file MeshTopology.h
 * @brief Counts that say whether a triangle mesh is a closed manifold surface, and of what kind.
 */
#include "hair/surface/TriangleMesh.h"

#include <cstddef>

namespace hair
{
/// Combinatorial topology of a triangle mesh (vertices that no face uses are not counted).
struct MeshTopology
{
  std::size_t vertices = 0;
  std::size_t edges = 0;
  std::size_t faces = 0;
  std::size_t boundaryEdges = 0;     ///< edges with one face
  std::size_t nonManifoldEdges = 0;  ///< edges with three or more faces
  std::size_t misorientedEdges = 0;  ///< two-face edges both faces traverse the same way
  std::size_t degenerateFaces = 0;   ///< faces that repeat a vertex index
  std::size_t components = 0;        ///< edge-connected components of faces
  long long eulerCharacteristic = 0; ///< V − E + F
};

/// Counts edges by their faces, components and V − E + F of @p mesh.faces.
MeshTopology computeMeshTopology(const TriangleMesh& mesh);
} // namespace hair
