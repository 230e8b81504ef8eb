#pragma once
/**
 * @file ScalarField.h
 * @brief Scalar fields that isosurfaces are extracted from: a regular grid, trilinear
 * hexahedral elements (nodes + connectivity), which also holds curvilinear structured grids, or
 * unstructured finite elements of several kinds and orders (ElementMesh.h).
 */
#include "hair/iso/ElementMesh.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hair
{
/**
 * @class RegularGrid
 * @brief Samples on an axis-aligned lattice: point (i, j, k) is origin + (i, j, k) * spacing.
 *
 * Shapes: dims (nx, ny, nz), each ≥ 2; values nx·ny·nz, x fastest (index i + nx·(j + ny·k)),
 * as in VTK image data.
 */
struct RegularGrid
{
  std::array<int, 3> dims{ 0, 0, 0 };
  glm::dvec3 origin{ 0.0 };
  glm::dvec3 spacing{ 1.0 };
  std::vector<float> values;

  std::size_t index(int i, int j, int k) const
  {
    return static_cast<std::size_t>(i) +
      static_cast<std::size_t>(dims[0]) *
      (static_cast<std::size_t>(j) +
        static_cast<std::size_t>(dims[1]) * static_cast<std::size_t>(k));
  }
  glm::dvec3 point(int i, int j, int k) const { return origin + glm::dvec3(i, j, k) * spacing; }
};

/// Corner c of a hexahedron (VTK's order) at parameter (r, s, t) = kHexCorners[c]: the
/// bottom face counter-clockwise, then the top face.
inline constexpr int kHexCorners[8][3] = { { 0, 0, 0 },
  { 1, 0, 0 },
  { 1, 1, 0 },
  { 0, 1, 0 },
  { 0, 0, 1 },
  { 1, 0, 1 },
  { 1, 1, 1 },
  { 0, 1, 1 } };

/**
 * @class HexMesh
 * @brief Trilinear hexahedral elements: nodes, 8 node indices per element in VTK hexahedron
 * order, one value per node.
 *
 * Shapes: nodes #N, values #N, elements #E. Element corner c sits at parameter (r, s, t) with
 * r = 1 on corners 1, 2, 5, 6; s = 1 on corners 2, 3, 6, 7; t = 1 on corners 4..7 (VTK's
 * vtkHexahedron). The element maps its parameter cube to world space trilinearly, so its faces
 * may be curved (bilinear).
 */
struct HexMesh
{
  std::vector<glm::dvec3> nodes;
  std::vector<float> values;
  std::vector<std::array<std::uint32_t, 8>> elements;
};

/**
 * @brief A curvilinear structured grid (VTK structured grid) as hexahedral elements.
 *
 * Inputs: dims (nx, ny, nz), each ≥ 2; points and values nx·ny·nz, x fastest. Output: a HexMesh
 * with those nodes and (nx−1)(ny−1)(nz−1) elements, cell (i, j, k) before (i+1, j, k).
 * @throws hair::Error when the sizes do not match the dims.
 */
HexMesh structuredGridToHexMesh(const std::array<int, 3>& dims,
  std::vector<glm::dvec3> points,
  std::vector<float> values);

/**
 * @brief Merges nodes closer than @p tolerance (the duplicated seam of a periodic structured
 * grid, such as θ = 0 and 2π), so that elements across the seam share their edges. Elements are
 * renumbered to the first node of each cluster and unused nodes dropped; values of merged nodes
 * keep the first. Returns the number of nodes removed.
 */
std::size_t mergeCoincidentNodes(HexMesh& mesh, double tolerance);

/**
 * @class Volume
 * @brief A scalar field read from a file: exactly one of grid, hexes and elements is set.
 */
struct Volume
{
  std::string source; ///< file name, used in error messages
  std::optional<RegularGrid> grid;
  std::optional<HexMesh> hexes;
  std::optional<ElementMesh> elements;

  /// The field's values (one per grid point or node), or nullptr when none is set.
  const std::vector<float>* values() const
  {
    return grid ? &grid->values : hexes ? &hexes->values : elements ? &elements->values : nullptr;
  }
};

/// The smallest and largest finite value of the field (NaNs are skipped).
std::pair<float, float> valueRange(const std::vector<float>& values);

/**
 * @brief Checks a field's shapes and values.
 * @throws hair::Error naming @p source: dims below 2 or sizes that do not match, an index out of
 * range, a non-finite value or coordinate.
 */
void validateField(const RegularGrid& grid, const std::string& source);
void validateField(const HexMesh& mesh, const std::string& source);
} // namespace hair
