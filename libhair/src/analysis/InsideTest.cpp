/**
 * @file InsideTest.cpp
 * @brief The exact inside test: vertical rays counted with CGAL's exact predicates.
 *
 * A CGAL translation unit (see libhair/CMakeLists.txt): CGAL compiles slowly.
 */
#include "hair/analysis/InsideTest.h"

#include "hair/surface/ParametricSurface.h"
#include "hair/surface/SignedDistance.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

// The warning guards must stay around the CGAL headers (clang-format 14 would sort them in).
// clang-format off
#include "core/CgalHeadersBegin.h"
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include "core/CgalHeadersEnd.h"
// clang-format on

#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>

namespace hair
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;
using Point3 = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point3>;

/// Solid angle of triangle (a, b, c) seen from the origin, signed by its winding (Van Oosterom
/// and Strackee 1983): 2π for an infinite plane wound counter-clockwise around the origin.
double solidAngle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c)
{
  const double la = glm::length(a);
  const double lb = glm::length(b);
  const double lc = glm::length(c);
  const double determinant = glm::dot(a, glm::cross(b, c));
  const double denominator =
    la * lb * lc + glm::dot(a, b) * lc + glm::dot(a, c) * lb + glm::dot(b, c) * la;
  return 2.0 * std::atan2(determinant, denominator);
}

/// What a vertical ray from a point found: its winding count, or that it grazed an edge (the
/// predicates cannot say; CGAL's own test decides) or that the point is on the surface.
struct Ray
{
  int winding = 0;
  bool degenerate = false;
  bool onSurface = false;
};
} // namespace

struct InsideTest::Exact
{
  Mesh mesh;
  std::unique_ptr<CGAL::Side_of_triangle_mesh<Mesh, Kernel>> side;
  std::once_flag built;
};

InsideTest::InsideTest(const TriangleMesh& mesh)
  : exact_(std::make_unique<Exact>())
{
  CappedMesh capped = capOpenBorders(mesh);
  ownFaces_ = capped.ownFaces;
  closed_ = std::move(capped.mesh);
  grid_ = FaceGrid(closed_);
  lo_ = glm::vec3(std::numeric_limits<float>::max());
  hi_ = glm::vec3(std::numeric_limits<float>::lowest());
  triangles_.reserve(closed_.faces.size());
  for (const auto& f : closed_.faces)
  {
    triangles_.push_back({ glm::dvec3(closed_.positions[f[0]]),
      glm::dvec3(closed_.positions[f[1]]),
      glm::dvec3(closed_.positions[f[2]]) });
    Box box{ glm::vec3(std::numeric_limits<float>::max()),
      glm::vec3(std::numeric_limits<float>::lowest()) };
    for (const std::uint32_t v : f)
    {
      box.lo = glm::min(box.lo, closed_.positions[v]);
      box.hi = glm::max(box.hi, closed_.positions[v]);
    }
    boxes_.push_back(box);
    lo_ = glm::min(lo_, box.lo);
    hi_ = glm::max(hi_, box.hi);
  }
  // The caps, loop by loop: each loop's fan shares its centre vertex, the first of its faces.
  for (std::size_t f = ownFaces_; f < closed_.faces.size(); ++f)
  {
    if (caps_.empty() || closed_.faces[f][0] != closed_.faces[caps_.back().first][0])
    {
      caps_.push_back({ f, f, glm::dvec3(0.0), glm::dvec3(0.0), 0.0, 0.0 });
    }
    Cap& cap = caps_.back();
    cap.end = f + 1;
    const auto& t = triangles_[f];
    const glm::dvec3 n = glm::cross(t[1] - t[0], t[2] - t[0]);
    cap.normal += n; // Newell's normal of the loop
    cap.area += 0.5 * glm::length(n);
    cap.centre = t[0];
  }
  for (Cap& cap : caps_)
  {
    const double length = glm::length(cap.normal);
    cap.normal = length > 0.0 ? cap.normal / length : glm::dvec3(0.0, 0.0, 1.0);
    for (std::size_t f = cap.first; f < cap.end; ++f)
    {
      for (const glm::dvec3& v : triangles_[f])
      {
        cap.halfThickness =
          std::max(cap.halfThickness, std::abs(glm::dot(v - cap.centre, cap.normal)));
      }
    }
  }
}

InsideTest::InsideTest(const ParametricSurface& surface)
  : parametric_(&surface)
  , exact_(std::make_unique<Exact>())
{
}

InsideTest::~InsideTest() = default;

int InsideTest::closedWinding(const glm::vec3& p) const
{
  if (glm::any(glm::lessThan(p, lo_)) || glm::any(glm::greaterThan(p, hi_)))
  {
    return 0;
  }
  Ray ray;
  const Point2 q(p.x, p.y);
  const Point3 p3(p.x, p.y, p.z);
  for (const std::uint32_t f : grid_.column(p.x, p.y))
  {
    const Box& box = boxes_[f];
    if (box.hi.z < p.z)
    {
      break; // highest first: this face and all after it lie below the point
    }
    if (box.lo.x > p.x || box.hi.x < p.x || box.lo.y > p.y || box.hi.y < p.y)
    {
      continue;
    }
    const auto& t = triangles_[f];
    const Point2 a(t[0].x, t[0].y);
    const Point2 b(t[1].x, t[1].y);
    const Point2 c(t[2].x, t[2].y);
    const CGAL::Orientation facing = CGAL::orientation(a, b, c);
    if (facing == CGAL::COLLINEAR)
    {
      continue; // vertical: its neighbours take the ray, or the ray grazes an edge of theirs
    }
    const CGAL::Orientation s0 = CGAL::orientation(a, b, q);
    const CGAL::Orientation s1 = CGAL::orientation(b, c, q);
    const CGAL::Orientation s2 = CGAL::orientation(c, a, q);
    if (s0 == -facing || s1 == -facing || s2 == -facing)
    {
      continue; // the ray misses the face
    }
    const CGAL::Orientation side = CGAL::orientation(Point3(t[0].x, t[0].y, t[0].z),
      Point3(t[1].x, t[1].y, t[1].z),
      Point3(t[2].x, t[2].y, t[2].z),
      p3);
    if (side == CGAL::COPLANAR)
    {
      ray.onSurface = true;
      break;
    }
    if (side != -facing)
    {
      continue; // the face is below the point
    }
    if (s0 == CGAL::COLLINEAR || s1 == CGAL::COLLINEAR || s2 == CGAL::COLLINEAR)
    {
      ray.degenerate = true; // through an edge or a vertex: counting would be ambiguous
      break;
    }
    // Facing up (counter-clockwise seen from above), the face is where the ray leaves.
    ray.winding += facing == CGAL::POSITIVE ? 1 : -1;
  }
  if (ray.onSurface)
  {
    return 0;
  }
  if (!ray.degenerate)
  {
    return ray.winding;
  }
  std::call_once(exact_->built,
    [this]
    {
      std::vector<Point3> points;
      points.reserve(closed_.positions.size());
      for (const glm::vec3& v : closed_.positions)
      {
        points.emplace_back(v.x, v.y, v.z);
      }
      std::vector<std::vector<std::size_t>> polygons;
      polygons.reserve(closed_.faces.size());
      for (const auto& f : closed_.faces)
      {
        polygons.push_back({ f[0], f[1], f[2] });
      }
      CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, exact_->mesh);
      exact_->side = std::make_unique<CGAL::Side_of_triangle_mesh<Mesh, Kernel>>(exact_->mesh);
    });
  return (*exact_->side)(p3) == CGAL::ON_BOUNDED_SIDE ? 1 : 0;
}

double InsideTest::capWinding(const glm::vec3& p) const
{
  double sum = 0.0;
  const glm::dvec3 q(p);
  for (std::size_t f = ownFaces_; f < triangles_.size(); ++f)
  {
    const auto& t = triangles_[f];
    sum += solidAngle(t[0] - q, t[1] - q, t[2] - q);
  }
  return sum / (4.0 * std::numbers::pi);
}

double InsideTest::windingNumber(const glm::vec3& p) const
{
  if (parametric_)
  {
    return parametric_->contains(p) ? 1.0 : 0.0;
  }
  return closedWinding(p) - (triangles_.size() > ownFaces_ ? capWinding(p) : 0.0);
}

bool InsideTest::inside(const glm::vec3& p) const
{
  if (parametric_)
  {
    return parametric_->contains(p);
  }
  const int closed = closedWinding(p);
  if (!caps_.empty())
  {
    // Seen from outside its slab, a cap lies in one half of the sphere of directions: its winding
    // number is below ½ and cannot move a whole count across ½. With several caps, only as long
    // as their sum stays below ½ (area / (4π d²) bounds each from afar).
    bool far = true;
    double bound = 0.0;
    for (const Cap& cap : caps_)
    {
      const double d = std::abs(glm::dot(glm::dvec3(p) - cap.centre, cap.normal));
      far = far && d > cap.halfThickness * (1.0 + 1e-9) + 1e-12;
      const double gap = d - cap.halfThickness;
      bound += gap > 0.0 ? std::min(0.5, cap.area / (4.0 * std::numbers::pi * gap * gap)) : 0.5;
    }
    if (!far || (caps_.size() > 1 && bound >= 0.5))
    {
      return static_cast<double>(closed) - capWinding(p) > 0.5;
    }
  }
  return closed > 0;
}
} // namespace hair
