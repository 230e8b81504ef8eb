#pragma once
/**
 * @file ParametricSurface.h
 * @brief Surfaces with their own (u, v) in [0, 1]²: sphere, ellipsoid, cylinder, torus.
 *
 * Hair grows on them analytically (position and normal straight from (u, v)); the tessellation
 * is for display and for mappings other than their own parameters.
 */
#include "hair/surface/BoundingVolume.h"
#include "hair/surface/SignedDistance.h"
#include "hair/surface/TriangleMesh.h"

#include <glm/vec3.hpp>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hair
{
/// A point of a parametric surface with its unit outward normal and partial derivatives.
struct SurfacePoint
{
  glm::vec3 position{ 0.0f };
  glm::vec3 normal{ 0.0f };
  glm::vec3 dPdu{ 0.0f }; ///< ∂P/∂u for u in [0, 1]
  glm::vec3 dPdv{ 0.0f }; ///< ∂P/∂v for v in [0, 1]
};

/**
 * The dimensions of a parametric surface, each optional: an unset one takes the shape's default
 * (sphere radius 8; ellipsoid radii 7, 9, 8; cylinder radius 7 and height 16; torus R = 8,
 * r = 3, head-sized). The names are those of a style file's "surface" object.
 */
struct ParametricParameters
{
  std::optional<float> radius;      ///< radius: sphere, cylinder
  std::optional<glm::vec3> radii;   ///< radii: the ellipsoid's semi-axes along X, Y, Z
  std::optional<float> height;      ///< height: cylinder
  std::optional<float> majorRadius; ///< major_radius: torus, the tube's centre line to the axis
  std::optional<float> minorRadius; ///< minor_radius: torus, the tube's radius (below R)

  /// These, with each dimension that @p over sets replaced by its.
  ParametricParameters overriddenBy(const ParametricParameters& over) const;
  /// The names (as a style file spells them) of the dimensions set.
  std::vector<std::string> setNames() const;

  bool operator==(const ParametricParameters&) const = default;
};

/// The torus's default dimensions (R, r), which a style's "surface" is checked against.
inline constexpr float kDefaultTorusMajorRadius = 8.0f;
inline constexpr float kDefaultTorusMinorRadius = 3.0f;

/// The dimensions @p name takes, as a style file spells them ("radius", "radii", "height",
/// "major_radius", "minor_radius"); empty for an unknown name.
std::vector<std::string> parametricDimensionNames(const std::string& name);

/**
 * @class ParametricSurface
 * @brief P(u, v) for (u, v) in [0, 1]²; u wraps around for all four shapes.
 */
class ParametricSurface
{
public:
  virtual ~ParametricSurface() = default;

  virtual std::string name() const = 0;
  /// Every dimension of this shape, set (those of its kind only).
  virtual ParametricParameters parameters() const = 0;
  /**
   * max / min over the surface of the parametric area element |∂P/∂u × ∂P/∂v|: what the
   * `parametric` mapping's area distortion is at most. None when the element vanishes somewhere
   * (the poles of the sphere and the ellipsoid).
   */
  virtual std::optional<double> analyticAreaRatio() const { return std::nullopt; }
  virtual SurfacePoint evaluate(float u, float v) const = 0;
  /// The collision volume that fits this surface exactly, if it is an ellipsoid.
  virtual std::optional<BoundingVolume> exactVolume() const { return std::nullopt; }
  /// Exact signed distance to the surface, negative inside (an open cylinder is closed by its
  /// end discs, as an open mesh is by caps), with the closest point and the outward normal.
  virtual SignedDistanceSample signedDistance(const glm::vec3& p) const = 0;
  /// A lower bound of |signedDistance(p)| that costs less (the exact value where that is cheap).
  virtual float distanceLowerBound(const glm::vec3& p) const
  {
    return std::abs(signedDistance(p).distance);
  }
  /// Whether @p p lies inside (exactly, as signedDistance's sign).
  virtual bool contains(const glm::vec3& p) const { return signedDistance(p).distance < 0.0f; }
  /// Corners of an axis-aligned box holding the surface.
  virtual void bounds(glm::vec3& lo, glm::vec3& hi) const = 0;
  /// The named view (hair/render/Camera.h) that shows this shape best, for renders given no
  /// view: "front" for the sphere and the ellipsoid, "oblique" for the cylinder and the torus
  /// (seen from the front, a torus is edge-on and a cylinder a flat rectangle).
  virtual std::string defaultView() const { return "front"; }
  virtual bool wrapsU() const { return true; }
  virtual bool wrapsV() const { return false; }

  /**
   * A triangle mesh of @p segmentsU × @p segmentsV quads split in two, with uvs = parameters and
   * analytic normals. The u = 1 column duplicates u = 0 so the uvs do not wrap.
   */
  TriangleMesh tessellate(int segmentsU = 96, int segmentsV = 48) const;
};

/// Sphere of radius r: u longitude, v from south (v = 0) to north pole along +Y.
class SphereSurface : public ParametricSurface
{
public:
  explicit SphereSurface(float radius = 8.0f)
    : radius_(radius)
  {
  }
  std::string name() const override { return "sphere"; }
  ParametricParameters parameters() const override;
  SurfacePoint evaluate(float u, float v) const override;
  SignedDistanceSample signedDistance(const glm::vec3& p) const override;
  void bounds(glm::vec3& lo, glm::vec3& hi) const override;
  std::optional<BoundingVolume> exactVolume() const override;

private:
  float radius_;
};

/// Axis-aligned ellipsoid with radii (a, b, c) along X, Y, Z; parametrised like the sphere.
class EllipsoidSurface : public ParametricSurface
{
public:
  explicit EllipsoidSurface(const glm::vec3& radii = { 7.0f, 9.0f, 8.0f })
    : radii_(radii)
  {
  }
  std::string name() const override { return "ellipsoid"; }
  ParametricParameters parameters() const override;
  SurfacePoint evaluate(float u, float v) const override;
  SignedDistanceSample signedDistance(const glm::vec3& p) const override;
  float distanceLowerBound(const glm::vec3& p) const override;
  bool contains(const glm::vec3& p) const override;
  void bounds(glm::vec3& lo, glm::vec3& hi) const override;
  std::optional<BoundingVolume> exactVolume() const override;

private:
  glm::vec3 radii_;
};

/// Open cylinder of radius r around +Y, from y = -h/2 (v = 0) to y = h/2 (v = 1).
class CylinderSurface : public ParametricSurface
{
public:
  CylinderSurface(float radius = 7.0f, float height = 16.0f)
    : radius_(radius)
    , height_(height)
  {
  }
  std::string name() const override { return "cylinder"; }
  ParametricParameters parameters() const override;
  std::string defaultView() const override { return "oblique"; }
  std::optional<double> analyticAreaRatio() const override { return 1.0; }
  SurfacePoint evaluate(float u, float v) const override;
  SignedDistanceSample signedDistance(const glm::vec3& p) const override;
  void bounds(glm::vec3& lo, glm::vec3& hi) const override;

private:
  float radius_;
  float height_;
};

/// Torus around +Y: major radius R, minor radius r; u around the axis, v around the tube.
class TorusSurface : public ParametricSurface
{
public:
  TorusSurface(float majorRadius = kDefaultTorusMajorRadius,
    float minorRadius = kDefaultTorusMinorRadius)
    : majorRadius_(majorRadius)
    , minorRadius_(minorRadius)
  {
  }
  std::string name() const override { return "torus"; }
  ParametricParameters parameters() const override;
  std::string defaultView() const override { return "oblique"; }
  /// (R + r) / (R − r): the outer equator's area element over the inner one's.
  std::optional<double> analyticAreaRatio() const override;
  SurfacePoint evaluate(float u, float v) const override;
  SignedDistanceSample signedDistance(const glm::vec3& p) const override;
  void bounds(glm::vec3& lo, glm::vec3& hi) const override;
  bool wrapsV() const override { return true; }
  float majorRadius() const { return majorRadius_; }
  float minorRadius() const { return minorRadius_; }

private:
  float majorRadius_;
  float minorRadius_;
};

/**
 * "sphere", "ellipsoid", "cylinder" or "torus" with @p parameters' dimensions (the unset ones
 * head-sized defaults). Throws hair::Error naming the name or the dimension for an unknown name,
 * a dimension the shape does not have, a size that is not finite and positive, or a torus whose
 * minor radius is not below its major radius.
 */
std::unique_ptr<ParametricSurface> makeParametricSurface(const std::string& name,
  const ParametricParameters& parameters = {});

/// "torus (major_radius 8, minor_radius 3)": the name and every dimension.
std::string describeParametricSurface(const ParametricSurface& surface);

/// {"kind": "torus", "major_radius": 8, "minor_radius": 3} (one line, shortest float text): the
/// name and every dimension, as a style file's "surface" object spells them.
std::string parametricSurfaceJson(const ParametricSurface& surface);
} // namespace hair
