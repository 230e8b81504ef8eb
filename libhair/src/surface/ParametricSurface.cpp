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

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <utility>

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

/// The radial unit vector of p about the +Y axis, and the distance from the axis.
glm::dvec3 radial(const glm::dvec3& p, double& rho)
{
  rho = std::sqrt(p.x * p.x + p.z * p.z);
  return rho > 0.0 ? glm::dvec3(p.x / rho, 0.0, p.z / rho) : glm::dvec3(1.0, 0.0, 0.0);
}

SignedDistanceSample makeSample(double distance, const glm::dvec3& closest, const glm::dvec3& n)
{
  SignedDistanceSample s;
  s.distance = static_cast<float>(distance);
  s.closest = glm::vec3(closest);
  s.normal = glm::vec3(n);
  return s;
}

/// Bisection for the root s of sum (n_i / (s + r_i))^2 = 1 (Eberly, "Distance from a point to an
/// ellipse, an ellipsoid, or a hyperellipsoid"), on [s0, s1]; a few dozen halvings reach double
/// precision.
double ellipsoidRoot(const std::array<double, 3>& r,
  const std::array<double, 3>& n,
  double g,
  int k)
{
  double length = 0.0;
  for (int i = 0; i < k; ++i)
  {
    length = std::hypot(length, n[static_cast<std::size_t>(i)]);
  }
  double s0 = n[static_cast<std::size_t>(k - 1)] - 1.0; // r_{k-1} = 1
  double s1 = g < 0.0 ? 0.0 : length - 1.0;
  double s = 0.0;
  for (int iteration = 0; iteration < 200; ++iteration)
  {
    s = 0.5 * (s0 + s1);
    if (s == s0 || s == s1)
    {
      break;
    }
    double sum = -1.0;
    for (int i = 0; i < k; ++i)
    {
      const double ratio = n[static_cast<std::size_t>(i)] / (s + r[static_cast<std::size_t>(i)]);
      sum += ratio * ratio;
    }
    if (sum > 0.0)
    {
      s0 = s;
    }
    else if (sum < 0.0)
    {
      s1 = s;
    }
    else
    {
      break;
    }
  }
  return s;
}

/**
 * The closest point x of the ellipse or ellipsoid with semi-axes e (descending, k = 2 or 3) to
 * y (all coordinates ≥ 0), by Eberly's robust method; lower-dimensional cases by recursion.
 */
void closestOnEllipsoid(const double* e, const double* y, double* x, int k)
{
  // A zero coordinate below the last: the closest point has it zero too, unless the point is
  // near the centre of the remaining axes (handled below for the last axis).
  if (y[k - 1] > 0.0)
  {
    for (int i = 0; i < k - 1; ++i)
    {
      if (!(y[i] > 0.0))
      {
        // Drop axis i: solve in the others. (Zeroed: GCC's sanitizer builds cannot see that the
        // loop below fills the first k - 1 entries and warn.)
        double e2[3] = { 0.0, 0.0, 0.0 };
        double y2[3] = { 0.0, 0.0, 0.0 };
        double x2[3] = { 0.0, 0.0, 0.0 };
        int m = 0;
        for (int j = 0; j < k; ++j)
        {
          if (j != i)
          {
            e2[m] = e[j];
            y2[m] = y[j];
            ++m;
          }
        }
        if (m == 1)
        {
          x2[0] = e2[0];
        }
        else
        {
          closestOnEllipsoid(e2, y2, x2, m);
        }
        m = 0;
        for (int j = 0; j < k; ++j)
        {
          x[j] = j == i ? 0.0 : x2[m++];
        }
        return;
      }
    }
    std::array<double, 3> z{};
    std::array<double, 3> r{};
    std::array<double, 3> n{};
    double g = -1.0;
    for (int i = 0; i < k; ++i)
    {
      const auto u = static_cast<std::size_t>(i);
      z[u] = y[i] / e[i];
      g += z[u] * z[u];
      r[u] = (e[i] / e[k - 1]) * (e[i] / e[k - 1]);
      n[u] = r[u] * z[u];
    }
    if (g == 0.0)
    {
      for (int i = 0; i < k; ++i)
      {
        x[i] = y[i];
      }
      return;
    }
    const double s = ellipsoidRoot(r, n, g, k);
    for (int i = 0; i < k; ++i)
    {
      const auto u = static_cast<std::size_t>(i);
      x[i] = r[u] * y[i] / (s + r[u]);
    }
    return;
  }
  // y on the plane of the smallest axis: the closest point is in that plane, or above the
  // region of the plane that the ellipsoid's normal lines reach.
  const double last = e[k - 1];
  double discriminant = 1.0;
  bool inside = true;
  double xde[3] = { 0.0, 0.0, 0.0 };
  for (int i = 0; i < k - 1; ++i)
  {
    const double numerator = e[i] * y[i];
    const double denominator = e[i] * e[i] - last * last;
    if (!(numerator < denominator))
    {
      inside = false;
      break;
    }
    xde[i] = numerator / denominator;
    discriminant -= xde[i] * xde[i];
  }
  if (inside && discriminant > 0.0)
  {
    for (int i = 0; i < k - 1; ++i)
    {
      x[i] = e[i] * xde[i];
    }
    x[k - 1] = last * std::sqrt(discriminant);
    return;
  }
  if (k == 2)
  {
    x[0] = e[0];
    x[1] = 0.0;
    return;
  }
  closestOnEllipsoid(e, y, x, k - 1);
  x[k - 1] = 0.0;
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

SignedDistanceSample SphereSurface::signedDistance(const glm::vec3& p) const
{
  const glm::dvec3 q(p);
  const double length = glm::length(q);
  const glm::dvec3 n = length > 0.0 ? q / length : glm::dvec3(0.0, 1.0, 0.0);
  return makeSample(length - radius_, n * static_cast<double>(radius_), n);
}

void SphereSurface::bounds(glm::vec3& lo, glm::vec3& hi) const
{
  lo = glm::vec3(-radius_);
  hi = glm::vec3(radius_);
}

SignedDistanceSample EllipsoidSurface::signedDistance(const glm::vec3& p) const
{
  // Sort the axes descending, solve in the positive octant, map back.
  std::array<int, 3> order{ 0, 1, 2 };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return radii_[a] > radii_[b]; });
  double e[3];
  double y[3];
  double x[3];
  for (int i = 0; i < 3; ++i)
  {
    e[i] = radii_[order[static_cast<std::size_t>(i)]];
    y[i] = std::abs(static_cast<double>(p[order[static_cast<std::size_t>(i)]]));
  }
  closestOnEllipsoid(e, y, x, 3);
  glm::dvec3 closest(0.0);
  glm::dvec3 gradient(0.0);
  for (int i = 0; i < 3; ++i)
  {
    const int axis = order[static_cast<std::size_t>(i)];
    const double sign = p[axis] < 0.0f ? -1.0 : 1.0;
    closest[axis] = sign * x[i];
    gradient[axis] = sign * x[i] / (e[i] * e[i]);
  }
  const glm::dvec3 q = glm::dvec3(p) / glm::dvec3(radii_);
  const double distance = glm::length(glm::dvec3(p) - closest);
  const double length = glm::length(gradient);
  return makeSample(glm::dot(q, q) < 1.0 ? -distance : distance,
    closest,
    length > 0.0 ? gradient / length : glm::dvec3(0.0, 1.0, 0.0));
}

float EllipsoidSurface::distanceLowerBound(const glm::vec3& p) const
{
  // x -> x / radii shrinks distances by at most 1 / min radius, and maps the surface to the unit
  // sphere: |d| >= min radius × | |p / radii| - 1 |.
  const float k = glm::length(p / radii_);
  return std::min({ radii_.x, radii_.y, radii_.z }) * std::abs(k - 1.0f) * (1.0f - 1e-5f);
}

bool EllipsoidSurface::contains(const glm::vec3& p) const
{
  const glm::dvec3 q = glm::dvec3(p) / glm::dvec3(radii_);
  return glm::dot(q, q) < 1.0;
}

void EllipsoidSurface::bounds(glm::vec3& lo, glm::vec3& hi) const
{
  lo = -radii_;
  hi = radii_;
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

SignedDistanceSample CylinderSurface::signedDistance(const glm::vec3& p) const
{
  // The cylinder closed by its end discs: q = (distance from the axis - r, |y| - h / 2).
  const glm::dvec3 point(p);
  double rho = 0.0;
  const glm::dvec3 e = radial(point, rho);
  const double r = radius_;
  const double half = 0.5 * static_cast<double>(height_);
  const double side = p.y < 0.0f ? -1.0 : 1.0;
  const double qx = rho - r;
  const double qy = std::abs(point.y) - half;
  const glm::dvec3 onSide = r * e + glm::dvec3(0.0, point.y, 0.0);
  const glm::dvec3 onDisc(point.x, side * half, point.z);
  const glm::dvec3 up(0.0, side, 0.0);
  if (qx > 0.0 && qy > 0.0)
  {
    const glm::dvec3 rim = r * e + glm::dvec3(0.0, side * half, 0.0);
    const double distance = glm::length(point - rim);
    return makeSample(distance, rim, (point - rim) / distance);
  }
  if (qx > qy)
  {
    return makeSample(qx, onSide, e); // nearer the side (outside or in)
  }
  return makeSample(qy, onDisc, up);
}

void CylinderSurface::bounds(glm::vec3& lo, glm::vec3& hi) const
{
  lo = glm::vec3(-radius_, -0.5f * height_, -radius_);
  hi = glm::vec3(radius_, 0.5f * height_, radius_);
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

SignedDistanceSample TorusSurface::signedDistance(const glm::vec3& p) const
{
  const glm::dvec3 point(p);
  double rho = 0.0;
  const glm::dvec3 e = radial(point, rho);
  const glm::dvec3 centre = static_cast<double>(majorRadius_) * e; // the tube's centre line
  const glm::dvec3 w = point - centre;
  const double length = glm::length(w);
  const glm::dvec3 n = length > 0.0 ? w / length : e;
  return makeSample(length - minorRadius_, centre + static_cast<double>(minorRadius_) * n, n);
}

void TorusSurface::bounds(glm::vec3& lo, glm::vec3& hi) const
{
  const float outer = majorRadius_ + minorRadius_;
  lo = glm::vec3(-outer, -minorRadius_, -outer);
  hi = glm::vec3(outer, minorRadius_, outer);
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

namespace
{
/// The shortest text that reads back as the same float.
std::string floatText(float value)
{
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return { buffer.data(), result.ptr };
}

/// A dimension checked finite and positive.
float positive(const std::string& surface, const char* field, float value)
{
  if (!(std::isfinite(value) && value > 0.0f))
  {
    throw Error(
      surface + ": " + field + " " + floatText(value) + " must be a finite positive number");
  }
  return value;
}

/// Every set dimension of @p p and its text, in the order of ParametricParameters.
std::vector<std::pair<std::string, std::string>> dimensionTexts(const ParametricParameters& p,
  bool json)
{
  std::vector<std::pair<std::string, std::string>> out;
  if (p.radius)
  {
    out.emplace_back("radius", floatText(*p.radius));
  }
  if (p.radii)
  {
    const std::string text =
      floatText(p.radii->x) + ", " + floatText(p.radii->y) + ", " + floatText(p.radii->z);
    out.emplace_back("radii", json ? "[" + text + "]" : text);
  }
  if (p.height)
  {
    out.emplace_back("height", floatText(*p.height));
  }
  if (p.majorRadius)
  {
    out.emplace_back("major_radius", floatText(*p.majorRadius));
  }
  if (p.minorRadius)
  {
    out.emplace_back("minor_radius", floatText(*p.minorRadius));
  }
  return out;
}
} // namespace

ParametricParameters ParametricParameters::overriddenBy(const ParametricParameters& over) const
{
  ParametricParameters p = *this;
  p.radius = over.radius ? over.radius : radius;
  p.radii = over.radii ? over.radii : radii;
  p.height = over.height ? over.height : height;
  p.majorRadius = over.majorRadius ? over.majorRadius : majorRadius;
  p.minorRadius = over.minorRadius ? over.minorRadius : minorRadius;
  return p;
}

std::vector<std::string> ParametricParameters::setNames() const
{
  std::vector<std::string> names;
  for (const auto& [name, text] : dimensionTexts(*this, false))
  {
    names.push_back(name);
  }
  return names;
}

std::vector<std::string> parametricDimensionNames(const std::string& name)
{
  if (name == "sphere")
  {
    return { "radius" };
  }
  if (name == "ellipsoid")
  {
    return { "radii" };
  }
  if (name == "cylinder")
  {
    return { "radius", "height" };
  }
  if (name == "torus")
  {
    return { "major_radius", "minor_radius" };
  }
  return {};
}

ParametricParameters SphereSurface::parameters() const
{
  ParametricParameters p;
  p.radius = radius_;
  return p;
}

ParametricParameters EllipsoidSurface::parameters() const
{
  ParametricParameters p;
  p.radii = radii_;
  return p;
}

ParametricParameters CylinderSurface::parameters() const
{
  ParametricParameters p;
  p.radius = radius_;
  p.height = height_;
  return p;
}

ParametricParameters TorusSurface::parameters() const
{
  ParametricParameters p;
  p.majorRadius = majorRadius_;
  p.minorRadius = minorRadius_;
  return p;
}

std::optional<double> TorusSurface::analyticAreaRatio() const
{
  // |∂P/∂u × ∂P/∂v| = 4π² r (R + r cos ψ): largest on the outer equator, smallest on the inner.
  const auto big = static_cast<double>(majorRadius_);
  const auto small = static_cast<double>(minorRadius_);
  return (big + small) / (big - small);
}

std::unique_ptr<ParametricSurface> makeParametricSurface(const std::string& name,
  const ParametricParameters& parameters)
{
  const std::vector<std::string> allowed = parametricDimensionNames(name);
  if (allowed.empty())
  {
    throw Error("unknown parametric surface '" + name +
      "': valid names are sphere, ellipsoid, cylinder, torus");
  }
  for (const std::string& field : parameters.setNames())
  {
    if (std::find(allowed.begin(), allowed.end(), field) == allowed.end())
    {
      std::string list;
      for (const std::string& a : allowed)
      {
        list += (list.empty() ? "" : " and ") + a;
      }
      throw Error(name + " has no " + field + "; its dimensions: " + list);
    }
  }
  if (name == "sphere")
  {
    return std::make_unique<SphereSurface>(
      positive(name, "radius", parameters.radius.value_or(8.0f)));
  }
  if (name == "ellipsoid")
  {
    const glm::vec3 radii = parameters.radii.value_or(glm::vec3(7.0f, 9.0f, 8.0f));
    for (int i = 0; i < 3; ++i)
    {
      positive(name, ("radii[" + std::to_string(i) + "]").c_str(), radii[i]);
    }
    return std::make_unique<EllipsoidSurface>(radii);
  }
  if (name == "cylinder")
  {
    return std::make_unique<CylinderSurface>(
      positive(name, "radius", parameters.radius.value_or(7.0f)),
      positive(name, "height", parameters.height.value_or(16.0f)));
  }
  const float big =
    positive(name, "major_radius", parameters.majorRadius.value_or(kDefaultTorusMajorRadius));
  const float small =
    positive(name, "minor_radius", parameters.minorRadius.value_or(kDefaultTorusMinorRadius));
  if (!(small < big))
  {
    throw Error(name + ": minor_radius " + floatText(small) + " must be below major_radius " +
      floatText(big) + " (the tube would cross the axis)");
  }
  return std::make_unique<TorusSurface>(big, small);
}

std::string describeParametricSurface(const ParametricSurface& surface)
{
  std::string text = surface.name() + " (";
  bool first = true;
  for (const auto& [name, value] : dimensionTexts(surface.parameters(), false))
  {
    text += (first ? "" : ", ") + name + " " + value;
    first = false;
  }
  return text + ")";
}

std::string parametricSurfaceJson(const ParametricSurface& surface)
{
  std::string text = R"({"kind": ")" + surface.name() + "\"";
  for (const auto& [name, value] : dimensionTexts(surface.parameters(), true))
  {
    text += ", \"" + name + "\": " + value;
  }
  return text + "}";
}
} // namespace hair
