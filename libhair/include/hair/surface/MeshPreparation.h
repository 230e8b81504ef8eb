#pragma once
/**
 * @file MeshPreparation.h
 * @brief Turns a polygon soup from a file into a TriangleMesh hair can grow on (CGAL PMP).
 */
#include "hair/surface/PolygonSoup.h"
#include "hair/surface/TriangleMesh.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace hair
{
struct MeshPreparationOptions
{
  /// Holes with at most this many border edges are filled (eyes); larger ones (a neck) stay.
  /// libcgal-demo's head.off has eye holes of 10 edges and a neck of 38.
  std::size_t maxHoleEdges = 24;
  /// Isotropic remeshing to this edge length when > 0 (meshes without UVs only).
  double remeshEdgeLength = 0.0;
  /// Make faces wind outward (the head in libcgal-demo is wound inward).
  bool orientOutward = true;
  /// Told what preparation is doing before each step ("repairing 2000000 triangles", ...), so a
  /// caller can show progress on meshes of millions of faces. Optional.
  std::function<void(const std::string&)> progress;
};

/// What preparation did, for the user to read.
struct MeshPreparationReport
{
  std::size_t triangulatedPolygons = 0;
  std::size_t degenerateFacesDropped = 0;
  std::size_t holesFilled = 0;
  std::size_t holesLeftOpen = 0;
  std::size_t components = 0;
  bool flipped = false;
  bool remeshed = false;
  std::vector<std::string> warnings;
};

/**
 * Validates, triangulates, drops degenerate faces (with a warning), orients outward, fills
 * small holes, optionally remeshes, and computes vertex normals where the soup has none.
 * Throws hair::Error naming soup.source for what cannot be used: no faces, NaN/Inf
 * coordinates, indices out of range.
 * Per-vertex UVs survive every step (hole filling adds no vertices; remeshing is skipped, with
 * a warning, when the soup has UVs).
 */
TriangleMesh prepareMesh(const PolygonSoup& soup,
  const MeshPreparationOptions& options = {},
  MeshPreparationReport* report = nullptr);
} // namespace hair
