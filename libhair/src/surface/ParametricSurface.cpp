/**
 * @file ParametricSurface.cpp
 * @brief Sphere, ellipsoid, cylinder and torus with analytic normals and derivatives.
 *
 * All four use the same frame: u turns positively (counter-clockwise seen from +Y) about +Y
 * starting at +X, so that ∂P/∂u × ∂P/∂v points outward and (u, v) quads wind outward.
 */
#include "hair/surface/ParametricSurface.h"

#include "hair/core/Error.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>

namespace hair
{
namespace
{
constexpr double twoPi = 2.0 * std::numbers::pi;

/// 2π t for a wrapping parameter, with t = 1 mapped to exactly the angle of t = 0: sin(2π) is
/// -2.4e-16, not 0, and the tessellation's u = 1 column must coincide with u = 0 bit for bit
/// (CGAL merges exact duplicates only).
double wrappedAngle(float t)
{
  const auto f = static_cast<double>(t);
  return twoPi * (f - std::floor(f));
}

/// Angles of a sphere-like surface: longitude phi = 2πu, latitude lambda = π(v - 1/2).
struct LatLong
{
  double cosPhi, sinPhi, cosLambda, sinLambda;
};

LatLong latLong(float u, float v)
{
  const double phi = wrappedAngle(u);
  const double lambda = std::numbers::pi * (static_cast<double>(v) - 0.5);
  LatLong a{ std::cos(phi), std::sin(phi), std::cos(lambda), std::sin(lambda) };
  // Exact poles, so that the tessellation's pole vertices coincide and their zero-area
  // triangles can be recognised and skipped (cos(±π/2) is 6e-17, not 0).
  if (v <= 0.0f || v >= 1.0f)
  {
    a.cosLambda = 0.0;
    a.sinLambda = v <= 0.0f ? -1.0 : 1.0;
  }
  return a;
}

/// P, ∂P/∂u and ∂P/∂v of the ellipsoid with radii r (a sphere when they are equal).
SurfacePoint evaluateEllipsoid(const glm::dvec3& r, float u, float v)
{
  const LatLong a = latLong(u, v);
  const glm::dvec3 unit(a.cosLambda * a.cosPhi, a.sinLambda, -a.cosLambda * a.sinPhi);
  const glm::dvec3 dUnitDu =
    twoPi * glm::dvec3(-a.cosLambda * a.sinPhi, 0.0, -a.cosLambda * a.cosPhi);
  const glm::dvec3 dUnitDv =
    std::numbers::pi * glm::dvec3(-a.sinLambda * a.cosPhi, a.cosLambda, a.sinLambda * a.sinPhi);
  SurfacePoint s;
  s.position = glm::vec3(r * unit);
  // The gradient of |p / r|² is p / r², i.e. unit / r.
  s.normal = glm::vec3(glm::normalize(unit / r));
  s.dPdu = glm::vec3(r * dUnitDu);
  s.dPdv = glm::vec3(r * dUnitDv);
  return s;
}
} // namespace

SurfacePoint SphereSurface::evaluate(float u, float v) const
{
  return evaluateEllipsoid(glm::dvec3(radius_), u, v);
}

std::optional<BoundingVolume> SphereSurface::exactVolume() const
{
  return BoundingVolume::sphere(glm::vec3(0.0f), radius_);
}

SurfacePoint EllipsoidSurface::evaluate(float u, float v) const
{
  return evaluateEllipsoid(glm::dvec3(radii_), u, v);
}

std::optional<BoundingVolume> EllipsoidSurface::exactVolume() const
{
  BoundingVolume volume;
  volume.centre = glm::vec3(0.0f);
  volume.axes = glm::mat3(1.0f);
  volume.radii = radii_;
  return volume;
}

SurfacePoint CylinderSurface::evaluate(float u, float v) const
{
  const double phi = wrappedAngle(u);
  const double c = std::cos(phi);
  const double s = std::sin(phi);
  const double r = radius_;
  const double h = height_;
  SurfacePoint p;
  p.position = glm::vec3(glm::dvec3(r * c, h * (static_cast<double>(v) - 0.5), -r * s));
  p.normal = glm::vec3(glm::dvec3(c, 0.0, -s));
  p.dPdu = glm::vec3(twoPi * r * glm::dvec3(-s, 0.0, -c));
  p.dPdv = glm::vec3(0.0f, height_, 0.0f);
  return p;
}

SurfacePoint TorusSurface::evaluate(float u, float v) const
{
  const double phi = wrappedAngle(u);
  const double psi = wrappedAngle(v); // v = 0 on the outer equator, 1/4 on top
  const double cPhi = std::cos(phi);
  const double sPhi = std::sin(phi);
  const double cPsi = std::cos(psi);
  const double sPsi = std::sin(psi);
  const double big = majorRadius_;
  const double small = minorRadius_;
  const double ring = big + small * cPsi;
  SurfacePoint p;
  p.position = glm::vec3(glm::dvec3(ring * cPhi, small * sPsi, -ring * sPhi));
  p.normal = glm::vec3(glm::dvec3(cPsi * cPhi, sPsi, -cPsi * sPhi));
  p.dPdu = glm::vec3(twoPi * ring * glm::dvec3(-sPhi, 0.0, -cPhi));
  p.dPdv = glm::vec3(twoPi * small * glm::dvec3(-sPsi * cPhi, cPsi, sPsi * sPhi));
  return p;
}

TriangleMesh ParametricSurface::tessellate(int segmentsU, int segmentsV) const
{
  if (segmentsU < 3 || segmentsV < 2)
  {
    throw Error(name() + ": tessellation needs at least 3 × 2 segments, got " +
      std::to_string(segmentsU) + " × " + std::to_string(segmentsV));
  }
  const auto columns = static_cast<std::uint32_t>(segmentsU) + 1;
  const auto rows = static_cast<std::uint32_t>(segmentsV) + 1;
  TriangleMesh mesh;
  mesh.positions.reserve(std::size_t(columns) * rows);
  mesh.normals.reserve(std::size_t(columns) * rows);
  mesh.uvs.reserve(std::size_t(columns) * rows);
  for (std::uint32_t j = 0; j < rows; ++j)
  {
    for (std::uint32_t i = 0; i < columns; ++i)
    {
      // Divide last so that u and v hit 0 and 1 exactly.
      const float u = static_cast<float>(i) / static_cast<float>(segmentsU);
      const float v = static_cast<float>(j) / static_cast<float>(segmentsV);
      const SurfacePoint p = evaluate(u, v);
      mesh.positions.push_back(p.position);
      mesh.normals.push_back(p.normal);
      mesh.uvs.emplace_back(u, v);
    }
  }
  const auto index = [columns](std::uint32_t i, std::uint32_t j) { return j * columns + i; };
  const auto addTriangle = [&mesh](std::uint32_t a, std::uint32_t b, std::uint32_t c)
  {
    // At a pole a whole row is one point: those triangles have no area, and are left out.
    const auto& p = mesh.positions;
    if (p[a] == p[b] || p[b] == p[c] || p[c] == p[a])
    {
      return;
    }
    mesh.faces.push_back({ a, b, c });
  };
  for (std::uint32_t j = 0; j + 1 < rows; ++j)
  {
    for (std::uint32_t i = 0; i + 1 < columns; ++i)
    {
      // Counter-clockwise in (u, v), hence outward since ∂P/∂u × ∂P/∂v points out.
      addTriangle(index(i, j), index(i + 1, j), index(i + 1, j + 1));
      addTriangle(index(i, j), index(i + 1, j + 1), index(i, j + 1));
    }
  }
  return mesh;
}

std::unique_ptr<ParametricSurface> makeParametricSurface(const std::string& name)
{
  if (name == "sphere")
  {
    return std::make_unique<SphereSurface>();
  }
  if (name == "ellipsoid")
  {
    return std::make_unique<EllipsoidSurface>();
  }
  if (name == "cylinder")
  {
    return std::make_unique<CylinderSurface>();
  }
  if (name == "torus")
  {
    return std::make_unique<TorusSurface>();
  }
  throw Error("unknown parametric surface '" + name +
    "': valid names are sphere, ellipsoid, cylinder, torus");
}
} // namespace hair
