/**
 * @file MeshPreparation.cpp
 * @brief From a polygon soup to an outward, hole-filled TriangleMesh, with CGAL PMP.
 *
 * One of the two CGAL translation units (with BoundingVolume.cpp): CGAL compiles slowly.
 */
#include "hair/surface/MeshPreparation.h"

#include "hair/core/Error.h"

#include <glm/geometric.hpp>

// The warning guards must stay around the CGAL headers (clang-format 14 would sort them in).
// clang-format off
#include "core/CgalHeadersBegin.h"
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include "core/CgalHeadersEnd.h"
// clang-format on

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace hair
{
namespace
{
namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using VertexIndex = Mesh::Vertex_index;
using FaceIndex = Mesh::Face_index;
using HalfedgeIndex = Mesh::Halfedge_index;
using Triangle = std::array<std::uint32_t, 3>;

bool isFinite(const glm::vec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string plural(std::size_t n, const char* word)
{
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

void validateSoup(const PolygonSoup& soup, const std::string& source)
{
  const std::size_t nv = soup.positions.size();
  for (std::size_t i = 0; i < nv; ++i)
  {
    if (!isFinite(soup.positions[i]))
    {
      throw Error(source + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
    }
  }
  if (!soup.uvs.empty())
  {
    if (soup.uvs.size() != nv)
    {
      throw Error(source + ": " + std::to_string(soup.uvs.size()) + " uvs but " +
        std::to_string(nv) + " vertices");
    }
    for (std::size_t i = 0; i < nv; ++i)
    {
      if (!std::isfinite(soup.uvs[i].x) || !std::isfinite(soup.uvs[i].y))
      {
        throw Error(source + ": uv " + std::to_string(i) + " is not finite");
      }
    }
  }
  for (std::size_t f = 0; f < soup.polygons.size(); ++f)
  {
    const auto& polygon = soup.polygons[f];
    if (polygon.size() < 3)
    {
      throw Error(source + ": face " + std::to_string(f) + " has " +
        std::to_string(polygon.size()) + " vertices, at least 3 needed");
    }
    for (const std::uint32_t v : polygon)
    {
      if (v >= nv)
      {
        throw Error(source + ": face " + std::to_string(f) + " refers to vertex " +
          std::to_string(v) + " but the mesh has " + std::to_string(nv) + " vertices");
      }
    }
  }
  if (soup.polygons.empty())
  {
    throw Error(source + ": no faces");
  }
}

/// Zero area up to rounding, or a repeated index: such a face has no normal to grow hair along.
bool isDegenerate(const PolygonSoup& soup, const Triangle& t)
{
  if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
  {
    return true;
  }
  const glm::dvec3 a(soup.positions[t[0]]);
  const glm::dvec3 b(soup.positions[t[1]]);
  const glm::dvec3 c(soup.positions[t[2]]);
  const double longest =
    std::max({ glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c) });
  // Twice the area against the longest edge squared: the sine of the widest angle, unit-free.
  return glm::length(glm::cross(b - a, c - a)) <= 1e-12 * longest;
}

void tell(const MeshPreparationOptions& options, const std::string& step)
{
  if (options.progress)
  {
    options.progress(step);
  }
}

glm::dvec3 toGlm(const Point& p)
{
  return { p.x(), p.y(), p.z() };
}

/// Twice the area vector of a triangle face.
glm::dvec3 doubledAreaVector(const Mesh& mesh, FaceIndex f, glm::dvec3* centroid)
{
  std::array<glm::dvec3, 3> p;
  int k = 0;
  for (const VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
  {
    if (k < 3)
    {
      p[static_cast<std::size_t>(k)] = toGlm(mesh.point(v));
    }
    ++k;
  }
  if (centroid)
  {
    *centroid = (p[0] + p[1] + p[2]) / 3.0;
  }
  return glm::cross(p[1] - p[0], p[2] - p[0]);
}

/**
 * Builds the halfedge mesh. Without UVs: CGAL repairs the soup (merges duplicate points,
 * removes duplicate faces and isolated points), orients it consistently (duplicating
 * non-manifold vertices) and converts it. With UVs the vertices are kept one to one, so the
 * UVs stay attached: faces are only flipped for consistency, and a non-manifold soup is refused.
 */
void buildMesh(const PolygonSoup& soup,
  const std::string& source,
  const std::vector<Triangle>& triangles,
  const MeshPreparationOptions& options,
  Mesh& mesh,
  MeshPreparationReport& report)
{
  const bool hasUVs = !soup.uvs.empty();
  const bool hasNormals = soup.normals.size() == soup.positions.size() && !soup.normals.empty();
  std::vector<Point> points;
  points.reserve(soup.positions.size());
  for (const glm::vec3& p : soup.positions)
  {
    points.emplace_back(p.x, p.y, p.z);
  }
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(triangles.size());
  for (const Triangle& t : triangles)
  {
    polygons.push_back({ t[0], t[1], t[2] });
  }

  auto uvMap = mesh.add_property_map<VertexIndex, glm::vec2>("v:uv", glm::vec2(0.0f)).first;
  auto normalMap =
    mesh.add_property_map<VertexIndex, glm::vec3>("v:soup_normal", glm::vec3(0.0f)).first;

  if (hasUVs)
  {
    const std::size_t nv = points.size();
    PMP::orient_polygon_soup(points, polygons);
    if (points.size() != nv || !PMP::is_polygon_soup_a_polygon_mesh(polygons))
    {
      throw Error(source +
        ": the mesh is not manifold; meshes with UVs are not repaired, as "
        "that would detach the UVs (fix it in the modelling tool)");
    }
    for (std::size_t i = 0; i < nv; ++i)
    {
      const VertexIndex v = mesh.add_vertex(points[i]);
      uvMap[v] = soup.uvs[i];
      normalMap[v] = hasNormals ? soup.normals[i] : glm::vec3(0.0f);
    }
    for (const auto& polygon : polygons)
    {
      const FaceIndex f = mesh.add_face(VertexIndex(static_cast<std::uint32_t>(polygon[0])),
        VertexIndex(static_cast<std::uint32_t>(polygon[1])),
        VertexIndex(static_cast<std::uint32_t>(polygon[2])));
      if (f == Mesh::null_face())
      {
        throw Error(source +
          ": a face could not be added (non-manifold edge); meshes with UVs "
          "are not repaired");
      }
    }
    return;
  }

  const std::size_t facesBefore = polygons.size();
  tell(options, "repairing " + plural(facesBefore, "triangle"));
  PMP::repair_polygon_soup(points, polygons);
  if (polygons.size() != facesBefore)
  {
    report.warnings.push_back(
      "removed " + plural(facesBefore - polygons.size(), "duplicate or invalid face"));
  }
  tell(options, "orienting " + plural(polygons.size(), "triangle"));
  if (!PMP::orient_polygon_soup(points, polygons))
  {
    report.warnings.emplace_back(
      "the mesh is not manifold: some vertices were duplicated to orient it consistently");
  }
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if (hasNormals)
  {
    // CGAL renumbered the points; find each one's normal by its (exact) position.
    std::map<std::array<float, 3>, std::uint32_t> byPosition;
    for (std::size_t i = 0; i < soup.positions.size(); ++i)
    {
      const glm::vec3& p = soup.positions[i];
      byPosition.emplace(std::array<float, 3>{ p.x, p.y, p.z }, static_cast<std::uint32_t>(i));
    }
    for (const VertexIndex v : mesh.vertices())
    {
      const Point& p = mesh.point(v);
      const auto it = byPosition.find(
        { static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()) });
      normalMap[v] = it != byPosition.end() ? soup.normals[it->second] : glm::vec3(0.0f);
    }
  }
}

/// A boundary loop of a UV mesh along which the vertices come in coincident pairs is a UV seam
/// (or a pole of a lat-long grid), not a hole: filling it would add zero-area faces.
bool isSeam(const Mesh& mesh, HalfedgeIndex h, const std::map<std::array<double, 3>, int>& border)
{
  std::size_t coincident = 0;
  std::size_t total = 0;
  for (const HalfedgeIndex e : CGAL::halfedges_around_face(h, mesh))
  {
    const Point& p = mesh.point(mesh.target(e));
    const auto it = border.find({ p.x(), p.y(), p.z() });
    coincident += (it != border.end() && it->second > 1) ? 1 : 0;
    ++total;
  }
  return 2 * coincident >= total;
}

void fillSmallHoles(Mesh& mesh,
  const MeshPreparationOptions& options,
  bool hasUVs,
  MeshPreparationReport& report)
{
  std::vector<HalfedgeIndex> cycles;
  PMP::extract_boundary_cycles(mesh, std::back_inserter(cycles));
  std::map<std::array<double, 3>, int> borderPositions;
  for (const HalfedgeIndex h : mesh.halfedges())
  {
    if (mesh.is_border(h))
    {
      const Point& p = mesh.point(mesh.target(h));
      ++borderPositions[{ p.x(), p.y(), p.z() }];
    }
  }
  // A component with a single border may be a sheet (a mask, a patch, an open square) whose
  // border is its outline: filling it would close the sheet on itself, two layers of faces. It
  // is a hole only when the surface it cuts is large against it (a closed bunny with a hole at
  // its base): more faces than the square of the border's edge count, which a disc bounded by n
  // edges of comparable length does not reach. Extra borders of a component (the eyes of a
  // head open at the neck) are holes whatever their size against it.
  auto componentMap = mesh.add_property_map<FaceIndex, std::size_t>("f:hole_component", 0).first;
  PMP::connected_components(mesh, componentMap);
  const auto componentOf = [&](HalfedgeIndex border)
  { return componentMap[mesh.face(mesh.opposite(border))]; };
  std::map<std::size_t, std::size_t> bordersPerComponent;
  std::map<std::size_t, std::size_t> facesPerComponent;
  for (const HalfedgeIndex h : cycles)
  {
    ++bordersPerComponent[componentOf(h)];
  }
  for (const FaceIndex f : mesh.faces())
  {
    ++facesPerComponent[componentMap[f]];
  }
  std::size_t seams = 0;
  for (const HalfedgeIndex h : cycles)
  {
    const std::size_t edges = CGAL::halfedges_around_face(h, mesh).size();
    // Without UVs, coincident border vertices come only from orienting a non-manifold soup.
    if (hasUVs && isSeam(mesh, h, borderPositions))
    {
      ++seams;
      continue;
    }
    const std::size_t component = componentOf(h);
    if (bordersPerComponent[component] == 1 && facesPerComponent[component] <= edges * edges)
    {
      ++report.holesLeftOpen;
      continue;
    }
    if (edges > options.maxHoleEdges)
    {
      ++report.holesLeftOpen;
      continue;
    }
    // triangulate_hole adds faces only, never vertices, so per-vertex UVs stay valid.
    std::vector<FaceIndex> added;
    PMP::triangulate_hole(mesh, h, std::back_inserter(added));
    if (added.empty())
    {
      ++report.holesLeftOpen;
      report.warnings.push_back(
        "could not fill a hole of " + plural(edges, "edge") + "; it is left open");
    }
    else
    {
      ++report.holesFilled;
    }
  }
  mesh.remove_property_map(componentMap);
  if (seams > 0)
  {
    report.warnings.push_back(
      "left " + plural(seams, "UV seam") + " open (borders along coincident vertices)");
  }
}

/**
 * Makes every connected component wind outward. A single closed component asks CGAL; an open
 * one (a head open at the neck) has no inside, so the sign of Σ (centroid_f − c) · n_f area_f
 * about the component's centroid c decides — for a closed surface that is three times its
 * signed volume, and for a head minus its neck it is still dominated by the skull.
 */
void orientOutward(Mesh& mesh, MeshPreparationReport& report)
{
  auto componentMap = mesh.add_property_map<FaceIndex, std::size_t>("f:component", 0).first;
  const std::size_t count = PMP::connected_components(mesh, componentMap);
  report.components = count;
  if (count == 1 && CGAL::is_closed(mesh))
  {
    if (!PMP::is_outward_oriented(mesh))
    {
      PMP::reverse_face_orientations(mesh);
      report.flipped = true;
    }
    mesh.remove_property_map(componentMap);
    return;
  }
  std::vector<glm::dvec3> weightedCentroids(count, glm::dvec3(0.0));
  std::vector<double> areas(count, 0.0);
  for (const FaceIndex f : mesh.faces())
  {
    glm::dvec3 centroid;
    const double area = 0.5 * glm::length(doubledAreaVector(mesh, f, &centroid));
    weightedCentroids[componentMap[f]] += area * centroid;
    areas[componentMap[f]] += area;
  }
  std::vector<double> volume(count, 0.0);
  for (const FaceIndex f : mesh.faces())
  {
    const std::size_t c = componentMap[f];
    glm::dvec3 centroid;
    const glm::dvec3 n2 = doubledAreaVector(mesh, f, &centroid);
    const glm::dvec3 centre = areas[c] > 0.0 ? weightedCentroids[c] / areas[c] : glm::dvec3(0.0);
    volume[c] += 0.5 * glm::dot(centroid - centre, n2);
  }
  for (std::size_t c = 0; c < count; ++c)
  {
    if (volume[c] < 0.0)
    {
      std::vector<FaceIndex> faces;
      for (const FaceIndex f : mesh.faces())
      {
        if (componentMap[f] == c)
        {
          faces.push_back(f);
        }
      }
      PMP::reverse_face_orientations(faces, mesh);
      report.flipped = true;
    }
  }
  mesh.remove_property_map(componentMap);
}
/**
 * The fast path, for the common clean file (a scanned bunny): no duplicate points, every edge
 * shared by exactly two faces in opposite directions (closed, consistently oriented), every
 * vertex's faces one fan. Then there is nothing to repair, orient consistently or fill, and
 * CGAL's halfedge mesh is not needed: each component is turned outward by the sign of its
 * volume (exact for a closed surface) and the faces are kept as they are. False, with @p out
 * untouched, when any condition fails (CGAL's path then handles the file).
 */
bool prepareClosedMesh(const PolygonSoup& soup,
  const std::vector<Triangle>& triangles,
  const MeshPreparationOptions& options,
  TriangleMesh& out,
  MeshPreparationReport& report)
{
  if (!soup.uvs.empty() || options.remeshEdgeLength > 0.0)
  {
    return false;
  }
  const std::size_t nv = soup.positions.size();
  // No two vertices at one position (CGAL's repair would merge them).
  std::vector<std::uint32_t> order(nv);
  for (std::uint32_t i = 0; i < nv; ++i)
  {
    order[i] = i;
  }
  const auto byPosition = [&](std::uint32_t a, std::uint32_t b)
  {
    const glm::vec3& p = soup.positions[a];
    const glm::vec3& q = soup.positions[b];
    return p.x < q.x || (p.x == q.x && (p.y < q.y || (p.y == q.y && p.z < q.z)));
  };
  std::sort(order.begin(), order.end(), byPosition);
  for (std::size_t k = 1; k < nv; ++k)
  {
    if (soup.positions[order[k]] == soup.positions[order[k - 1]])
    {
      return false;
    }
  }
  // Directed edges e = 3 f + k, from corner k of face f to the next: each used once, each with
  // its twin (the same edge the other way). Found through each vertex's outgoing edges (a
  // counting sort by first vertex, linear; a vertex has a handful), not by sorting all edges.
  const std::size_t ne = triangles.size() * 3;
  const auto from = [&](std::size_t e) { return triangles[e / 3][e % 3]; };
  const auto to = [&](std::size_t e) { return triangles[e / 3][(e % 3 + 1) % 3]; };
  std::vector<std::uint32_t> firstOut(nv + 1, 0);
  for (std::size_t e = 0; e < ne; ++e)
  {
    ++firstOut[from(e) + 1];
  }
  for (std::size_t v = 0; v < nv; ++v)
  {
    firstOut[v + 1] += firstOut[v];
  }
  std::vector<std::uint32_t> outgoing(ne);
  {
    std::vector<std::uint32_t> next(firstOut.begin(), firstOut.end() - 1);
    for (std::size_t e = 0; e < ne; ++e)
    {
      outgoing[next[from(e)]++] = static_cast<std::uint32_t>(e);
    }
  }
  std::vector<std::uint32_t> twin(ne);
  for (std::size_t e = 0; e < ne; ++e)
  {
    const std::uint32_t a = from(e);
    const std::uint32_t b = to(e);
    // An edge used twice the same way (inconsistent or non-manifold) ...
    std::uint32_t same = 0;
    for (std::uint32_t k = firstOut[a]; k < firstOut[a + 1]; ++k)
    {
      same += to(outgoing[k]) == b ? 1 : 0;
    }
    if (same != 1)
    {
      return false;
    }
    // ... or one without its twin (a border, a face turned the other way).
    bool found = false;
    for (std::uint32_t k = firstOut[b]; k < firstOut[b + 1] && !found; ++k)
    {
      if (to(outgoing[k]) == a)
      {
        twin[e] = outgoing[k];
        found = true;
      }
    }
    if (!found)
    {
      return false;
    }
  }
  // Each vertex's faces form one fan: turning around it across twin edges meets them all.
  std::vector<std::uint32_t> incident(nv, 0);
  for (const Triangle& t : triangles)
  {
    for (const std::uint32_t v : t)
    {
      ++incident[v];
    }
  }
  std::vector<char> walked(nv, 0);
  for (std::size_t e0 = 0; e0 < ne; ++e0)
  {
    const std::uint32_t v = from(e0);
    if (walked[v])
    {
      continue;
    }
    walked[v] = 1;
    std::uint32_t count = 0;
    std::size_t e = e0;
    do
    {
      // e leaves v; its twin arrives at v, and the edge after the twin leaves v again.
      const std::size_t t = twin[e];
      e = 3 * (t / 3) + (t % 3 + 1) % 3;
      ++count;
    } while (e != e0 && count <= incident[v]);
    if (count != incident[v])
    {
      return false; // several fans meet at v (CGAL's orientation would split it)
    }
  }
  // Components by union-find across edges; each turned outward by the sign of its volume.
  std::vector<std::uint32_t> parent(triangles.size());
  for (std::uint32_t f = 0; f < parent.size(); ++f)
  {
    parent[f] = f;
  }
  const auto root = [&](std::uint32_t f)
  {
    while (parent[f] != f)
    {
      parent[f] = parent[parent[f]];
      f = parent[f];
    }
    return f;
  };
  for (std::size_t e = 0; e < ne; ++e)
  {
    parent[root(static_cast<std::uint32_t>(e / 3))] = root(twin[e] / 3);
  }
  std::vector<double> volume(triangles.size(), 0.0);
  for (std::uint32_t f = 0; f < triangles.size(); ++f)
  {
    const glm::dvec3 a(soup.positions[triangles[f][0]]);
    const glm::dvec3 b(soup.positions[triangles[f][1]]);
    const glm::dvec3 c(soup.positions[triangles[f][2]]);
    volume[root(f)] += glm::dot(a, glm::cross(b, c)); // six times the signed volume
  }
  std::size_t components = 0;
  for (std::uint32_t f = 0; f < triangles.size(); ++f)
  {
    components += root(f) == f ? 1 : 0;
  }
  report.components = components;
  // Export: the vertices faces use, in their order, and the faces, turned where needed.
  std::vector<std::uint32_t> index(nv, std::numeric_limits<std::uint32_t>::max());
  std::vector<char> usedVertex(nv, 0);
  for (const Triangle& t : triangles)
  {
    for (const std::uint32_t v : t)
    {
      usedVertex[v] = 1;
    }
  }
  out = TriangleMesh{};
  for (std::uint32_t v = 0; v < nv; ++v)
  {
    if (usedVertex[v])
    {
      index[v] = static_cast<std::uint32_t>(out.positions.size());
      out.positions.push_back(soup.positions[v]);
    }
  }
  out.faces.reserve(triangles.size());
  for (std::uint32_t f = 0; f < triangles.size(); ++f)
  {
    const Triangle& t = triangles[f];
    const bool flip = options.orientOutward && volume[root(f)] < 0.0;
    report.flipped = report.flipped || flip;
    out.faces.push_back(flip ? Triangle{ index[t[0]], index[t[2]], index[t[1]] }
                             : Triangle{ index[t[0]], index[t[1]], index[t[2]] });
  }
  out.normals = computeVertexNormals(out);
  if (soup.normals.size() == nv)
  {
    // The file's normals, where they agree with the outward faces (as the CGAL path keeps them).
    std::vector<glm::vec3> normals;
    std::size_t agreeing = 0;
    bool usable = true;
    for (std::uint32_t v = 0; v < nv && usable; ++v)
    {
      if (!usedVertex[v])
      {
        continue;
      }
      const float length = glm::length(soup.normals[v]);
      usable = std::isfinite(length) && length > 0.0f;
      if (usable)
      {
        normals.push_back(soup.normals[v] / length);
        agreeing += glm::dot(normals.back(), out.normals[normals.size() - 1]) > 0.0f ? 1 : 0;
      }
    }
    if (usable && 10 * agreeing >= 9 * normals.size())
    {
      out.normals = std::move(normals);
    }
    else
    {
      report.warnings.emplace_back("the file's normals are unusable (zero, non-finite or against "
                                   "the outward faces): computed from the faces instead");
    }
  }
  return true;
}
} // namespace

TriangleMesh prepareMesh(const PolygonSoup& soup,
  const MeshPreparationOptions& options,
  MeshPreparationReport* reportOut)
{
  const std::string source = soup.source.empty() ? std::string("mesh") : soup.source;
  tell(options,
    "checking " + std::to_string(soup.positions.size()) + " vertices" + " and " +
      plural(soup.polygons.size(), "polygon"));
  validateSoup(soup, source);
  MeshPreparationReport report;
  const bool hasUVs = !soup.uvs.empty();
  if (!soup.normals.empty() && soup.normals.size() != soup.positions.size())
  {
    report.warnings.push_back("ignored the file's " + plural(soup.normals.size(), "normal") +
      " for " + std::to_string(soup.positions.size()) + " vertices" +
      "; computed them from the faces");
  }

  // Fan-triangulate (our polygons are convex quads in practice) and drop degenerate faces.
  std::vector<Triangle> triangles;
  triangles.reserve(soup.polygons.size());
  for (const auto& polygon : soup.polygons)
  {
    if (polygon.size() > 3)
    {
      ++report.triangulatedPolygons;
    }
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
    {
      const Triangle t{ polygon[0], polygon[k], polygon[k + 1] };
      if (isDegenerate(soup, t))
      {
        ++report.degenerateFacesDropped;
      }
      else
      {
        triangles.push_back(t);
      }
    }
  }
  if (report.degenerateFacesDropped > 0)
  {
    report.warnings.push_back("dropped " +
      plural(report.degenerateFacesDropped, "degenerate face") +
      " (zero area or a repeated vertex)");
  }
  if (triangles.empty())
  {
    throw Error(
      source + ": no faces (all " + std::to_string(soup.polygons.size()) + " are degenerate)");
  }

  {
    TriangleMesh closed;
    tell(options, "checking " + plural(triangles.size(), "triangle") + " for a closed surface");
    if (prepareClosedMesh(soup, triangles, options, closed, report))
    {
      validateMesh(closed, source);
      if (reportOut)
      {
        *reportOut = std::move(report);
      }
      return closed;
    }
  }

  Mesh mesh;
  buildMesh(soup, source, triangles, options, mesh, report);
  tell(options, "filling holes");
  fillSmallHoles(mesh, options, hasUVs, report);
  if (options.orientOutward)
  {
    tell(options, "orienting faces outward");
    orientOutward(mesh, report);
  }
  else
  {
    auto componentMap = mesh.add_property_map<FaceIndex, std::size_t>("f:component", 0).first;
    report.components = PMP::connected_components(mesh, componentMap);
    mesh.remove_property_map(componentMap);
  }

  bool soupNormalsUsable = soup.normals.size() == soup.positions.size() && !soup.normals.empty();
  if (options.remeshEdgeLength > 0.0)
  {
    if (hasUVs)
    {
      report.warnings.emplace_back("remeshing skipped: it would lose the mesh's UVs");
    }
    else
    {
      tell(options, "remeshing to edge length " + std::to_string(options.remeshEdgeLength));
      PMP::isotropic_remeshing(
        faces(mesh), options.remeshEdgeLength, mesh, PMP::parameters::number_of_iterations(3));
      mesh.collect_garbage();
      report.remeshed = true;
      soupNormalsUsable = false; // the vertices are new
    }
  }

  // Export, leaving out vertices no face uses (CGAL keeps them in the UV path).
  auto uvMap = mesh.property_map<VertexIndex, glm::vec2>("v:uv").first;
  auto normalMap = mesh.property_map<VertexIndex, glm::vec3>("v:soup_normal").first;
  TriangleMesh out;
  std::vector<std::uint32_t> newIndex(mesh.number_of_vertices() + mesh.number_of_removed_vertices(),
    std::numeric_limits<std::uint32_t>::max());
  std::vector<glm::vec3> soupNormals;
  for (const VertexIndex v : mesh.vertices())
  {
    if (mesh.is_isolated(v))
    {
      continue;
    }
    newIndex[v.idx()] = static_cast<std::uint32_t>(out.positions.size());
    const Point& p = mesh.point(v);
    out.positions.emplace_back(
      static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
    if (hasUVs)
    {
      out.uvs.push_back(uvMap[v]);
    }
    soupNormals.push_back(normalMap[v]);
  }
  out.faces.reserve(mesh.number_of_faces());
  for (const FaceIndex f : mesh.faces())
  {
    Triangle t{};
    std::size_t k = 0;
    for (const VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      t[k++] = newIndex[v.idx()];
    }
    out.faces.push_back(t);
  }

  // Keep the file's normals only if they are unit-izable and agree with the outward faces.
  tell(options, "computing normals of " + plural(out.faces.size(), "face"));
  out.normals = computeVertexNormals(out);
  if (soupNormalsUsable)
  {
    std::size_t agreeing = 0;
    for (std::size_t i = 0; i < soupNormals.size() && soupNormalsUsable; ++i)
    {
      const float length = glm::length(soupNormals[i]);
      if (!std::isfinite(length) || length <= 0.0f)
      {
        soupNormalsUsable = false;
        break;
      }
      soupNormals[i] /= length;
      agreeing += glm::dot(soupNormals[i], out.normals[i]) > 0.0f ? 1 : 0;
    }
    if (soupNormalsUsable && 10 * agreeing >= 9 * soupNormals.size())
    {
      out.normals = std::move(soupNormals);
    }
    else
    {
      report.warnings.emplace_back("the file's normals are unusable (zero, non-finite or against "
                                   "the outward faces): computed from the faces instead");
    }
  }

  validateMesh(out, source);
  if (reportOut)
  {
    *reportOut = std::move(report);
  }
  return out;
}
} // namespace hair
