/**
 * @file AutoUv.cpp
 * @brief LSCM and ARAP texture coordinates with CGAL, closed meshes cut along a seam first.
 *
 * A CGAL translation unit (listed in hair_cgal): parameterization compiles slowly.
 */
#include "hair/mapping/AutoUv.h"

// GCC reports -Wnull-dereference in CGAL's triangulation and container code after inlining,
// at the end of the translation unit, where CgalHeadersBegin.h's guard no longer applies:
// silence it for this file alone (it holds nothing but the CGAL calls).
#pragma GCC diagnostic ignored "-Wnull-dereference"

#include "hair/core/Error.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

// The warning guards must stay around the CGAL headers (clang-format 14 would sort them in).
// clang-format off
#include "core/CgalHeadersBegin.h"
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Eigen_matrix.h>
#include <CGAL/Surface_mesh_parameterization/ARAP_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Two_vertices_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/boost/graph/Seam_mesh.h>
#include "core/CgalHeadersEnd.h"
// clang-format on

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <unordered_map>
#include <vector>

namespace hair
{
namespace
{
using Kernel = CGAL::Simple_cartesian<double>;
using Point3 = Kernel::Point_3;
using Point2 = Kernel::Point_2;
using SurfaceMesh = CGAL::Surface_mesh<Point3>;
using SmVertex = SurfaceMesh::Vertex_index;
using SmEdge = SurfaceMesh::Edge_index;
using SmHalfedge = SurfaceMesh::Halfedge_index;
using SmFace = SurfaceMesh::Face_index;
using SeamEdgeMap = SurfaceMesh::Property_map<SmEdge, bool>;
using SeamVertexMap = SurfaceMesh::Property_map<SmVertex, bool>;
using SeamMesh = CGAL::Seam_mesh<SurfaceMesh, SeamEdgeMap, SeamVertexMap>;
using UvMap = SurfaceMesh::Property_map<SmHalfedge, Point2>;
namespace SMP = CGAL::Surface_mesh_parameterization;

/**
 * CGAL's Eigen SparseLU traits (ARAP's default), factoring each matrix once: ARAP's system matrix
 * is the same in every local/global iteration, yet CGAL 5.5 solves it anew twice an iteration
 * (u and v), and the factorisation is nearly all of ARAP's time. The matrix is recognised by its
 * address, which holds within one parameterize call (a parameterizer is made per call).
 */
class FactorOnceSparseLu
  : public CGAL::Eigen_solver_traits<Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType>>
{
  using Base =
    CGAL::Eigen_solver_traits<Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType>>;

public:
  using Base::linear_solver;

  bool linear_solver(const Matrix& a, const Vector& b, Vector& x, NT& d)
  {
    d = 1.0;
    if (factored_ != &a.eigen_object())
    {
      factored_ = nullptr;
      if (!Base::factor(a, d))
      {
        return false;
      }
      factored_ = &a.eigen_object();
    }
    return Base::linear_solver(b, x);
  }

private:
  const void* factored_ = nullptr;
};

SurfaceMesh toSurfaceMesh(const TriangleMesh& mesh)
{
  SurfaceMesh sm;
  sm.reserve(static_cast<SurfaceMesh::size_type>(mesh.positions.size()),
    static_cast<SurfaceMesh::size_type>(3 * mesh.faces.size() / 2),
    static_cast<SurfaceMesh::size_type>(mesh.faces.size()));
  for (const glm::vec3& p : mesh.positions)
  {
    sm.add_vertex(Point3(p.x, p.y, p.z));
  }
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
  {
    const auto& face = mesh.faces[f];
    if (sm.add_face(SmVertex(face[0]), SmVertex(face[1]), SmVertex(face[2])) ==
      SurfaceMesh::null_face())
    {
      throw Error("automatic UVs: face " + std::to_string(f) +
        " makes the mesh non-manifold or inconsistently oriented; prepare the mesh first");
    }
  }
  return sm;
}

/// Number of connected components (over faces) and of border loops.
std::pair<std::size_t, std::size_t> componentsAndBorders(const SurfaceMesh& sm)
{
  std::vector<char> seen(sm.number_of_faces(), 0);
  std::size_t components = 0;
  for (const SmFace f : sm.faces())
  {
    if (seen[f.idx()])
    {
      continue;
    }
    ++components;
    std::vector<SmFace> stack{ f };
    seen[f.idx()] = 1;
    while (!stack.empty())
    {
      const SmFace g = stack.back();
      stack.pop_back();
      for (const SmHalfedge h : CGAL::halfedges_around_face(sm.halfedge(g), sm))
      {
        const SmFace n = sm.face(sm.opposite(h));
        if (n != SurfaceMesh::null_face() && !seen[n.idx()])
        {
          seen[n.idx()] = 1;
          stack.push_back(n);
        }
      }
    }
  }
  std::vector<char> visited(sm.number_of_halfedges(), 0);
  std::size_t borders = 0;
  for (const SmHalfedge h : sm.halfedges())
  {
    if (!sm.is_border(h) || visited[h.idx()])
    {
      continue;
    }
    ++borders;
    SmHalfedge g = h;
    do
    {
      visited[g.idx()] = 1;
      g = sm.next(g);
    } while (g != h);
  }
  return { components, borders };
}

/// Shortest paths over the edges, by length, from a set of source vertices.
struct ShortestPaths
{
  std::vector<double> distance;   ///< per vertex; infinity where no path reaches
  std::vector<SmHalfedge> parent; ///< per vertex, the halfedge into it on its path (null at the
                                  ///< sources and where no path reaches)
};

/// Dijkstra from @p sources (each at distance 0); ties go to the lower vertex index.
ShortestPaths shortestPaths(const SurfaceMesh& sm, const std::vector<SmVertex>& sources)
{
  const std::size_t nv = sm.number_of_vertices();
  ShortestPaths paths{ std::vector<double>(nv, std::numeric_limits<double>::infinity()),
    std::vector<SmHalfedge>(nv, SurfaceMesh::null_halfedge()) };
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (const SmVertex s : sources)
  {
    paths.distance[s.idx()] = 0.0;
    queue.emplace(0.0, s.idx());
  }
  while (!queue.empty())
  {
    const auto [d, vi] = queue.top();
    queue.pop();
    if (d > paths.distance[vi])
    {
      continue;
    }
    for (const SmHalfedge h : CGAL::halfedges_around_source(SmVertex(vi), sm))
    {
      const SmVertex t = sm.target(h);
      const double nd = d + std::sqrt(CGAL::squared_distance(sm.point(sm.source(h)), sm.point(t)));
      if (nd < paths.distance[t.idx()])
      {
        paths.distance[t.idx()] = nd;
        paths.parent[t.idx()] = h;
        queue.emplace(nd, t.idx());
      }
    }
  }
  return paths;
}

/**
 * The seam of a closed mesh (tree–cotree): a shortest-path tree of the vertices from the lowest
 * one, a spanning tree of the faces across the other edges, and the edges in neither, with the
 * tree pruned to the paths between them. A sphere has no such edges: its seam is the tree path
 * from the lowest vertex to the one farthest from it.
 */
std::vector<SmEdge> closedMeshSeam(const SurfaceMesh& sm)
{
  const std::size_t nv = sm.number_of_vertices();
  SmVertex root = *sm.vertices().begin();
  for (const SmVertex v : sm.vertices())
  {
    if (!sm.is_isolated(v) && (sm.is_isolated(root) || sm.point(v).y() < sm.point(root).y()))
    {
      root = v;
    }
  }
  const ShortestPaths tree = shortestPaths(sm, { root });
  const std::vector<double>& distance = tree.distance;
  const std::vector<SmHalfedge>& parent = tree.parent;
  std::vector<char> inTree(sm.number_of_edges(), 0);
  for (std::size_t v = 0; v < nv; ++v)
  {
    if (parent[v] != SurfaceMesh::null_halfedge())
    {
      inTree[sm.edge(parent[v]).idx()] = 1;
    }
  }
  // Cotree: faces joined across edges not in the tree.
  std::vector<char> inCotree(sm.number_of_edges(), 0);
  std::vector<char> faceSeen(sm.number_of_faces(), 0);
  std::vector<SmFace> stack{ *sm.faces().begin() };
  faceSeen[stack.back().idx()] = 1;
  while (!stack.empty())
  {
    const SmFace f = stack.back();
    stack.pop_back();
    for (const SmHalfedge h : CGAL::halfedges_around_face(sm.halfedge(f), sm))
    {
      const SmFace n = sm.face(sm.opposite(h));
      if (!inTree[sm.edge(h).idx()] && !faceSeen[n.idx()])
      {
        faceSeen[n.idx()] = 1;
        inCotree[sm.edge(h).idx()] = 1;
        stack.push_back(n);
      }
    }
  }
  std::vector<char> cut(sm.number_of_edges(), 0);
  std::size_t loops = 0;
  for (const SmEdge e : sm.edges())
  {
    if (!inTree[e.idx()] && !inCotree[e.idx()])
    {
      ++loops;
      cut[e.idx()] = 1;
      // Close the loop through the tree: both ends back to the root.
      for (const SmVertex end : { sm.vertex(e, 0), sm.vertex(e, 1) })
      {
        SmVertex v = end;
        while (
          parent[v.idx()] != SurfaceMesh::null_halfedge() && !cut[sm.edge(parent[v.idx()]).idx()])
        {
          cut[sm.edge(parent[v.idx()]).idx()] = 1;
          v = sm.source(parent[v.idx()]);
        }
      }
    }
  }
  if (loops == 0)
  {
    SmVertex far = root;
    for (const SmVertex v : sm.vertices())
    {
      if (std::isfinite(distance[v.idx()]) && distance[v.idx()] > distance[far.idx()])
      {
        far = v;
      }
    }
    for (SmVertex v = far; parent[v.idx()] != SurfaceMesh::null_halfedge();
         v = sm.source(parent[v.idx()]))
    {
      cut[sm.edge(parent[v.idx()]).idx()] = 1;
    }
  }
  // Tree paths shared by two loops were marked once; prune dangling tree branches (a vertex of
  // cut degree 1 that is not the path's end on a sphere).
  if (loops > 0)
  {
    std::vector<int> degree(nv, 0);
    for (const SmEdge e : sm.edges())
    {
      if (cut[e.idx()])
      {
        ++degree[sm.vertex(e, 0).idx()];
        ++degree[sm.vertex(e, 1).idx()];
      }
    }
    std::vector<SmVertex> leaves;
    for (const SmVertex v : sm.vertices())
    {
      if (degree[v.idx()] == 1)
      {
        leaves.push_back(v);
      }
    }
    while (!leaves.empty())
    {
      const SmVertex v = leaves.back();
      leaves.pop_back();
      for (const SmHalfedge h : CGAL::halfedges_around_source(v, sm))
      {
        if (cut[sm.edge(h).idx()])
        {
          cut[sm.edge(h).idx()] = 0;
          --degree[v.idx()];
          if (--degree[sm.target(h).idx()] == 1)
          {
            leaves.push_back(sm.target(h));
          }
          break;
        }
      }
    }
  }
  std::vector<SmEdge> seam;
  for (const SmEdge e : sm.edges())
  {
    if (cut[e.idx()])
    {
      seam.push_back(e);
    }
  }
  return seam;
}

/**
 * The seam of a genus-0 mesh with several borders: shortest paths (over edges, by length) from
 * the first border to each other one, so that cutting along them leaves one border.
 */
std::vector<SmEdge> borderConnectingSeam(const SurfaceMesh& sm)
{
  const std::size_t nv = sm.number_of_vertices();
  // Border loops, as a loop index per border vertex.
  std::vector<int> loopOf(nv, -1);
  int loops = 0;
  for (const SmHalfedge h : sm.halfedges())
  {
    if (!sm.is_border(h) || loopOf[sm.target(h).idx()] >= 0)
    {
      continue;
    }
    SmHalfedge g = h;
    do
    {
      loopOf[sm.target(g).idx()] = loops;
      g = sm.next(g);
    } while (g != h);
    ++loops;
  }
  std::vector<SmVertex> firstBorder;
  for (std::size_t v = 0; v < nv; ++v)
  {
    if (loopOf[v] == 0)
    {
      firstBorder.emplace_back(static_cast<SurfaceMesh::size_type>(v));
    }
  }
  const ShortestPaths paths = shortestPaths(sm, firstBorder);
  const std::vector<double>& distance = paths.distance;
  const std::vector<SmHalfedge>& parent = paths.parent;
  std::vector<char> cut(sm.number_of_edges(), 0);
  for (int loop = 1; loop < loops; ++loop)
  {
    std::size_t nearest = nv;
    for (std::size_t v = 0; v < nv; ++v)
    {
      if (loopOf[v] == loop && (nearest == nv || distance[v] < distance[nearest]))
      {
        nearest = v;
      }
    }
    for (SmVertex v(static_cast<SurfaceMesh::size_type>(nearest));
         nearest < nv && parent[v.idx()] != SurfaceMesh::null_halfedge();
         v = sm.source(parent[v.idx()]))
    {
      cut[sm.edge(parent[v.idx()]).idx()] = 1;
    }
  }
  std::vector<SmEdge> seam;
  for (const SmEdge e : sm.edges())
  {
    if (cut[e.idx()])
    {
      seam.push_back(e);
    }
  }
  return seam;
}
} // namespace

std::optional<AutoUvMethod> parseAutoUvMethod(const std::string& name)
{
  if (name == "lscm")
  {
    return AutoUvMethod::Lscm;
  }
  if (name == "arap")
  {
    return AutoUvMethod::Arap;
  }
  return std::nullopt;
}

const char* autoUvMethodName(AutoUvMethod method)
{
  return method == AutoUvMethod::Lscm ? "lscm" : "arap";
}

TriangleMesh computeAutoUvs(const TriangleMesh& mesh, AutoUvMethod method, AutoUvReport* report)
{
  validateMesh(mesh, "automatic UVs");
  if (mesh.faces.empty())
  {
    throw Error("automatic UVs: the mesh has no faces");
  }
  // Vertices at the same position are one (a tessellation's seam column and pole rows): the
  // mesh is parameterized as the surface it is, cut along a seam of its own.
  TriangleMesh welded;
  std::vector<std::uint32_t> weldedIndex(mesh.positions.size());
  {
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> buckets;
    buckets.reserve(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    {
      const glm::vec3 p = mesh.positions[v];
      std::uint32_t bits[3];
      std::memcpy(bits, &p, sizeof(bits));
      const std::uint64_t key = (std::uint64_t{ bits[0] } * 0x9e3779b97f4a7c15ull) ^
        (std::uint64_t{ bits[1] } * 0xc2b2ae3d27d4eb4full) ^ std::uint64_t{ bits[2] };
      std::vector<std::uint32_t>& bucket = buckets[key];
      std::uint32_t found = std::numeric_limits<std::uint32_t>::max();
      for (const std::uint32_t w : bucket)
      {
        if (welded.positions[w] == p)
        {
          found = w;
          break;
        }
      }
      if (found == std::numeric_limits<std::uint32_t>::max())
      {
        found = static_cast<std::uint32_t>(welded.positions.size());
        welded.positions.push_back(p);
        if (mesh.hasNormals())
        {
          welded.normals.push_back(mesh.normals[v]);
        }
        bucket.push_back(found);
      }
      weldedIndex[v] = found;
    }
    welded.faces.reserve(mesh.faces.size());
    for (const auto& f : mesh.faces)
    {
      welded.faces.push_back({ weldedIndex[f[0]], weldedIndex[f[1]], weldedIndex[f[2]] });
    }
  }
  SurfaceMesh sm = toSurfaceMesh(welded);
  const auto [components, borders] = componentsAndBorders(sm);
  if (components != 1)
  {
    throw Error("automatic UVs: the mesh has " + std::to_string(components) +
      " connected components; parameterize one at a time");
  }
  // Euler characteristic over the vertices in use (a tessellation's pole rows leave some unused).
  long used = 0;
  for (const SmVertex v : sm.vertices())
  {
    used += sm.is_isolated(v) ? 0 : 1;
  }
  const long euler =
    used - static_cast<long>(sm.number_of_edges()) + static_cast<long>(sm.number_of_faces());
  std::vector<SmEdge> seam;
  if (borders == 0)
  {
    seam = closedMeshSeam(sm);
  }
  else if (borders > 1 && euler == 2 - static_cast<long>(borders))
  {
    seam = borderConnectingSeam(sm); // genus 0: paths between the borders open it into a disk
  }
  else if (borders > 1 || euler != 1)
  {
    throw Error("automatic UVs: the mesh has " + std::to_string(borders) +
      " borders and Euler characteristic " + std::to_string(euler) +
      "; only closed meshes and topological disks are supported (fill holes first)");
  }

  SeamEdgeMap seamEdges = sm.add_property_map<SmEdge, bool>("e:on_seam", false).first;
  SeamVertexMap seamVertices = sm.add_property_map<SmVertex, bool>("v:on_seam", false).first;
  SeamMesh seamMesh(sm, seamEdges, seamVertices);
  for (const SmEdge e : seam)
  {
    seamMesh.add_seam(sm.vertex(e, 0), sm.vertex(e, 1));
  }
  UvMap uvMap = sm.add_property_map<SmHalfedge, Point2>("h:uv").first;
  const auto border = CGAL::Polygon_mesh_processing::longest_border(seamMesh).first;
  if (border == boost::graph_traits<SeamMesh>::null_halfedge())
  {
    throw Error("automatic UVs: cutting the mesh along its seam left no border");
  }
  const auto start = std::chrono::steady_clock::now();
  SMP::Error_code status = SMP::OK;
  if (method == AutoUvMethod::Lscm)
  {
    SMP::LSCM_parameterizer_3<SeamMesh> parameterizer;
    status = SMP::parameterize(seamMesh, parameterizer, border, uvMap);
  }
  else
  {
    using Arap = SMP::ARAP_parameterizer_3<SeamMesh>;
    // Pure ARAP (lambda 0: no cubic solve per face) and 10 local/global iterations instead of
    // CGAL's 50: each iteration refactors the system (seconds on the bunny); LSCM starts it.
    Arap parameterizer(Arap::Border_parameterizer(), Arap::Solver_traits(), 0.0, 10, 1e-4);
    status = SMP::parameterize(seamMesh, parameterizer, border, uvMap);
  }
  if (status != SMP::OK)
  {
    throw Error(std::string("automatic UVs (") + autoUvMethodName(method) +
      "): " + SMP::get_error_message(status));
  }

  // One output vertex per seam-mesh vertex (a vertex on the seam has one per side).
  TriangleMesh out;
  out.faces.resize(mesh.faces.size());
  std::unordered_map<std::uint32_t, std::uint32_t> index; // canonical halfedge → new vertex
  index.reserve(welded.positions.size() + 2 * seam.size());
  for (const SmFace f : sm.faces())
  {
    const auto& face = welded.faces[f.idx()];
    for (const SmHalfedge h : CGAL::halfedges_around_face(sm.halfedge(f), sm))
    {
      const SmVertex v = sm.target(h);
      const auto corner =
        static_cast<std::size_t>(std::find(face.begin(), face.end(), v.idx()) - face.begin());
      const auto sv = target(boost::graph_traits<SeamMesh>::halfedge_descriptor(h), seamMesh);
      const SmHalfedge canonical = sv;
      const auto [it, inserted] =
        index.try_emplace(canonical.idx(), static_cast<std::uint32_t>(out.positions.size()));
      if (inserted)
      {
        const Point2 uv = get(uvMap, sv);
        out.positions.push_back(welded.positions[v.idx()]);
        if (welded.hasNormals())
        {
          out.normals.push_back(welded.normals[v.idx()]);
        }
        out.uvs.emplace_back(static_cast<float>(uv.x()), static_cast<float>(uv.y()));
      }
      out.faces[f.idx()][corner] = it->second;
    }
  }
  // Fill [0, 1]² along the longer side, keeping the aspect ratio.
  glm::vec2 lo(std::numeric_limits<float>::max());
  glm::vec2 hi(-std::numeric_limits<float>::max());
  for (const glm::vec2& uv : out.uvs)
  {
    lo = glm::min(lo, uv);
    hi = glm::max(hi, uv);
  }
  const float extent = std::max(hi.x - lo.x, hi.y - lo.y);
  if (!(extent > 0.0f) || !std::isfinite(extent))
  {
    throw Error(std::string("automatic UVs (") + autoUvMethodName(method) +
      "): the solver gave degenerate coordinates");
  }
  for (glm::vec2& uv : out.uvs)
  {
    uv = (uv - lo) / extent;
  }
  if (report)
  {
    report->seamEdges = seam.size();
    report->splitVertices = out.positions.size() - welded.positions.size();
    report->milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  return out;
}

std::vector<glm::dvec2> flattenDisk(const TriangleMesh& disk,
  AutoUvMethod method,
  int arapIterations)
{
  if (disk.faces.empty())
  {
    throw Error("flattening: the chart has no faces");
  }
  SurfaceMesh sm = toSurfaceMesh(disk);
  std::size_t used = 0;
  for (const SmVertex v : sm.vertices())
  {
    used += sm.is_isolated(v) ? 0 : 1;
  }
  const auto [components, borders] = componentsAndBorders(sm);
  const long euler = static_cast<long>(used) - static_cast<long>(sm.number_of_edges()) +
    static_cast<long>(sm.number_of_faces());
  if (components != 1 || borders != 1 || euler != 1)
  {
    throw Error("flattening: the chart is not a topological disk (" + std::to_string(components) +
      " components, " + std::to_string(borders) + " borders, Euler characteristic " +
      std::to_string(euler) + ")");
  }
  using VertexUvMap = SurfaceMesh::Property_map<SmVertex, Point2>;
  VertexUvMap uvMap = sm.add_property_map<SmVertex, Point2>("v:uv", Point2(0.0, 0.0)).first;
  const SmHalfedge border = CGAL::Polygon_mesh_processing::longest_border(sm).first;
  // Two vertices pinned at (0, 0.5) and (1, 0.5): the extremes along the longest side of the
  // bounding box (what CGAL's Two_vertices_parameterizer_3 picks by itself).
  CGAL::Bbox_3 box;
  for (const SmVertex v : sm.vertices())
  {
    box += sm.point(v).bbox();
  }
  int axis = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (box.max(a) - box.min(a) > box.max(axis) - box.min(axis))
    {
      axis = a;
    }
  }
  SmVertex low = *sm.vertices().begin();
  SmVertex high = low;
  for (const SmVertex v : sm.vertices())
  {
    if (sm.point(v)[axis] < sm.point(low)[axis])
    {
      low = v;
    }
    if (sm.point(v)[axis] > sm.point(high)[axis])
    {
      high = v;
    }
  }
  using Pins = SMP::Two_vertices_parameterizer_3<SurfaceMesh>;
  SMP::Error_code status = SMP::OK;
  if (method == AutoUvMethod::Lscm)
  {
    using Lscm = SMP::LSCM_parameterizer_3<SurfaceMesh, Pins>;
    status = SMP::parameterize(sm, Lscm(Pins(low, high)), border, uvMap);
  }
  else
  {
    // Started from LSCM with the same pins. CGAL's λ weighs rigidity against similarity: 0 is
    // ASAP (LSCM again), large is ARAP, which then keeps the surface's own scale.
    using Arap = SMP::ARAP_parameterizer_3<SurfaceMesh, Pins, FactorOnceSparseLu>;
    Arap parameterizer(Pins(low, high),
      FactorOnceSparseLu(),
      1000.0,
      static_cast<unsigned int>(std::max(1, arapIterations)),
      1e-4);
    status = SMP::parameterize(sm, parameterizer, border, uvMap);
  }
  if (status != SMP::OK)
  {
    throw Error(std::string("flattening (") + autoUvMethodName(method) +
      "): " + SMP::get_error_message(status));
  }
  std::vector<glm::dvec2> uvs(disk.positions.size(), glm::dvec2(0.0));
  for (const SmVertex v : sm.vertices())
  {
    const Point2 uv = get(uvMap, v);
    if (!std::isfinite(uv.x()) || !std::isfinite(uv.y()))
    {
      throw Error(std::string("flattening (") + autoUvMethodName(method) +
        "): the solver gave non-finite coordinates");
    }
    uvs[v.idx()] = glm::dvec2(uv.x(), uv.y());
  }
  return uvs;
}
} // namespace hair
