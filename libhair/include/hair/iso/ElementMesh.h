#pragma once
/**
 * @file ElementMesh.h
 * @brief Unstructured finite elements, as a VTK unstructured grid holds them: linear
 * tetrahedra, pyramids, wedges and hexahedra, and higher-order tetrahedra and hexahedra
 * (quadratic, triquadratic, Lagrange of order up to 3), with one scalar value per node.
 */
#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace hair
{
/// The cell types Follicle extracts isosurfaces from, numbered as VTK numbers them
/// (vtkCellType.h), so that a reader passes VTK's types through.
enum class CellType : std::uint8_t
{
  Tetra = 10,
  Hexahedron = 12,
  Wedge = 13,
  Pyramid = 14,
  QuadraticTetra = 24,
  QuadraticHexahedron = 25, ///< 20 nodes (serendipity)
  TriquadraticHexahedron = 29,
  LagrangeTetrahedron = 71,
  LagrangeHexahedron = 72,
};

/// The largest order of a Lagrange cell Follicle reads.
inline constexpr int kMaxLagrangeOrder = 3;

/// "tetrahedron", "triquadratic hexahedron", ... for messages; "cell type N" for others.
std::string cellTypeName(int vtkType);

/// Whether @p vtkType is one of CellType's values.
bool isSupportedCellType(int vtkType);

/**
 * @brief The order (1, 2 or 3) of a cell of @p type with @p nodeCount nodes, or 0 when that
 * many nodes do not make such a cell (a Lagrange cell's order follows from its node count:
 * (p+1)³ for a hexahedron, (p+1)(p+2)(p+3)/6 for a tetrahedron, p ≤ kMaxLagrangeOrder).
 */
int cellOrder(CellType type, std::size_t nodeCount);

/**
 * @brief The parametric coordinates of the nodes of a cell, in VTK's node order (as
 * vtkCell::GetParametricCoords gives them): hexahedra in [0, 1]³ with corner 0 at the origin,
 * tetrahedra in the unit simplex, wedges (r, s) in the triangle × t ∈ [0, 1], pyramids the base
 * in [0, 1]² at t = 0 and the apex at (0, 0, 1).
 */
std::vector<glm::dvec3> cellNodeParameters(CellType type, int order);

/**
 * @class ElementMesh
 * @brief Cells of the types above over shared nodes, one value per node.
 *
 * Shapes: nodes #N, values #N; cells #C as types #C and offsets #C + 1 into connectivity
 * (cell c has nodes connectivity[offsets[c] .. offsets[c + 1])), each cell's nodes in VTK's
 * order for its type. Neighbouring cells share node indices (a conforming mesh); a face is
 * shared when both cells name the same corner nodes.
 */
struct ElementMesh
{
  std::vector<glm::dvec3> nodes;
  std::vector<float> values;
  std::vector<CellType> types;
  std::vector<std::uint64_t> offsets{ 0 };
  std::vector<std::uint32_t> connectivity;

  std::size_t cellCount() const { return types.size(); }
  std::span<const std::uint32_t> cell(std::size_t c) const
  {
    return { connectivity.data() + offsets[c], connectivity.data() + offsets[c + 1] };
  }
  void addCell(CellType type, std::span<const std::uint32_t> cellNodes)
  {
    types.push_back(type);
    connectivity.insert(connectivity.end(), cellNodes.begin(), cellNodes.end());
    offsets.push_back(connectivity.size());
  }
};

/**
 * @brief Checks an element mesh before extraction.
 * @throws hair::Error naming @p source: sizes that do not match, a node index out of range, a
 * cell whose node count does not fit its type, a non-finite value or coordinate, or a
 * degenerate element (its geometry map's Jacobian vanishes or changes sign inside it, as in a
 * flat, inverted-in-part or collapsed cell).
 */
void validateField(const ElementMesh& mesh, const std::string& source);
} // namespace hair
