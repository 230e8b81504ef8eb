#pragma once
/**
 * @file AutoUv.h
 * @brief Automatic texture coordinates (CGAL Surface_mesh_parameterization: LSCM, ARAP), the
 * "automatically defined" per-vertex coordinates the paper suggests against the distortion of
 * cylindrical and spherical mapping (Baker & King, Section 4.1).
 *
 * Parameterization needs a topological disk. A mesh that is not one (closed, or of higher
 * genus) is first cut along a seam: the edges of a spanning tree of the vertices that no
 * spanning tree of the faces crosses (tree–cotree), pruned of branches that end in a leaf, which
 * opens any closed orientable mesh into a disk with the shortest seams the trees allow. A mesh
 * of genus 0 with several borders is cut along shortest paths joining them. Vertices at the same
 * position are welded first, so a tessellation's duplicated seam column and pole rows count as
 * the closed surface they are.
 */
#include "hair/surface/TriangleMesh.h"

#include <glm/vec2.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace hair
{
enum class AutoUvMethod
{
  Lscm, ///< least-squares conformal maps (Lévy et al. 2002): angles kept, free border
  Arap  ///< as-rigid-as-possible (Liu et al. 2008), started from LSCM: areas kept better
};

/// "lscm" or "arap"; nothing for anything else.
std::optional<AutoUvMethod> parseAutoUvMethod(const std::string& name);
/// "lscm" or "arap".
const char* autoUvMethodName(AutoUvMethod method);

/// What computeAutoUvs did.
struct AutoUvReport
{
  std::size_t seamEdges = 0;     ///< edges cut open (0 for a mesh that is already a disk)
  std::size_t splitVertices = 0; ///< vertices added along the seam
  double milliseconds = 0.0;     ///< time spent in CGAL's parameterizer
};

/**
 * Texture coordinates for @p mesh by @p method.
 *
 * Output: a mesh with the same faces (same order), positions and normals, whose coincident
 * vertices are welded and whose vertices along the seam are split (one copy per side) so that every
 * vertex has one uv; uvs fill [0, 1]² along their longer side, keeping the aspect ratio. Grow on it
 * with the explicit-UV mapping, or save it with writeObj. Throws hair::Error for a mesh that is not
 * manifold and orientable, has several components, has borders and a genus above 0, or when the
 * solver fails.
 */
TriangleMesh computeAutoUvs(const TriangleMesh& mesh,
  AutoUvMethod method,
  AutoUvReport* report = nullptr);

/**
 * Texture coordinates of @p disk, a topological disk (one component, one border, Euler
 * characteristic 1), with a free border and no seam: one uv per vertex, at the solver's own scale
 * (ARAP's is about the surface's, LSCM's arbitrary), not normalised. What an atlas flattens each
 * chart with. @p arapIterations: local/global iterations of ARAP (ignored for LSCM).
 * Throws hair::Error when the mesh is not such a disk or the solver fails.
 */
std::vector<glm::dvec2> flattenDisk(const TriangleMesh& disk,
  AutoUvMethod method,
  int arapIterations = 10);
} // namespace hair
