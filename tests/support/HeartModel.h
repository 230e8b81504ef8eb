#pragma once
/**
 * @file HeartModel.h
 * @brief The project's left ventricle, as the second paper demonstrates its polygonisation on:
 * a thick ellipsoidal wall in prolate spheroidal coordinates (λ through the wall, μ from the
 * apex to the base, θ around), meshed with cubic Lagrange hexahedra whose nodes lie on the
 * exact wall, carrying end-systolic myocardial strains of a healthy heart and of one with an
 * infarct (a localised loss of contraction).
 *
 * Coordinates (focal distance d = 1): x = sinh λ sin μ cos θ, y = sinh λ sin μ sin θ,
 * z = cosh λ cos μ, then turned so the long axis points down: world (x, −z, y), apex at the
 * bottom, the open base at the top. Units are the focal distance (about 4 cm in a human LV).
 *
 * The strains are smooth models, not measurements: circumferential strain E_cc shortens most
 * at the endocardium (−0.26) and least at the epicardium (−0.13), a little more towards the
 * apex; radial strain E_rr (wall thickening) is +0.35 at the endocardium and +0.15 at the
 * epicardium. An infarct centred on the anterior wall towards the apex (μ = 0.28π, θ = π/3,
 * angular radius about 0.5 rad) loses its contraction: there E_cc rises to about +0.05 (the
 * dead wall is stretched) and E_rr falls to about −0.05 (it thins), with a smooth border zone,
 * stronger at the endocardium (a subendocardial infarct reaching through the wall at its core).
 */
#include "ElementBlocks.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace follicle::test
{
constexpr double kHeartLambdaEndo = 0.65;
constexpr double kHeartLambdaEpi = 1.0;
constexpr double kHeartMuApex = 0.18;                    ///< a small hole at the apex
constexpr double kHeartMuBase = 0.62 * std::numbers::pi; ///< the open base
constexpr int kHeartWall = 2;                            ///< elements through the wall
constexpr int kHeartLong = 6;                            ///< elements from apex to base
constexpr int kHeartAround = 12;                         ///< elements around
constexpr int kHeartOrder = 3;                           ///< cubic Lagrange hexahedra

/// Where a point of the wall is: transmural depth (0 endocardium, 1 epicardium), μ and θ.
struct HeartPoint
{
  double depth;
  double mu;
  double theta;
};

inline glm::dvec3 heartPosition(const HeartPoint& h)
{
  const double lambda = kHeartLambdaEndo + (kHeartLambdaEpi - kHeartLambdaEndo) * h.depth;
  const double x = std::sinh(lambda) * std::sin(h.mu) * std::cos(h.theta);
  const double y = std::sinh(lambda) * std::sin(h.mu) * std::sin(h.theta);
  const double z = std::cosh(lambda) * std::cos(h.mu);
  return { x, -z, y };
}

/// Wall coordinates of a world point, inverting heartPosition from the foci (model (x, y, z)
/// = world (x, z, −y); foci at model z = ±1): cosh λ = (r₁ + r₂)/2, cos μ = (r₂ − r₁)/2.
inline HeartPoint heartWallPoint(const glm::dvec3& world)
{
  const glm::dvec3 m(world.x, world.z, -world.y);
  const double r1 = glm::length(m - glm::dvec3(0.0, 0.0, 1.0));
  const double r2 = glm::length(m - glm::dvec3(0.0, 0.0, -1.0));
  const double lambda = std::acosh(std::max(1.0, 0.5 * (r1 + r2)));
  const double mu = std::acos(std::clamp(0.5 * (r2 - r1), -1.0, 1.0));
  double theta = std::atan2(m.y, m.x);
  theta += theta < 0.0 ? 2.0 * std::numbers::pi : 0.0;
  return { (lambda - kHeartLambdaEndo) / (kHeartLambdaEpi - kHeartLambdaEndo), mu, theta };
}

/// How far a wall point is from the wall's boundary (in depth and in μ over its range).
inline double heartBoundaryDistance(const HeartPoint& h)
{
  const double muRange = kHeartMuBase - kHeartMuApex;
  return std::min({ std::abs(h.depth),
    std::abs(1.0 - h.depth),
    std::abs(h.mu - kHeartMuApex) / muRange,
    std::abs(kHeartMuBase - h.mu) / muRange });
}

/// The infarct's weight at a point: 1 at its core, 0 outside its border zone.
inline double infarctWeight(const HeartPoint& h)
{
  const double mu0 = 0.28 * std::numbers::pi;
  const double theta0 = std::numbers::pi / 3.0;
  // The angle between the directions (μ, θ) and (μ0, θ0) on the unit sphere.
  const double c =
    std::cos(h.mu) * std::cos(mu0) + std::sin(h.mu) * std::sin(mu0) * std::cos(h.theta - theta0);
  const double angle = std::acos(std::clamp(c, -1.0, 1.0));
  const double radius = 0.5;
  const double core = std::exp(-std::pow(angle / radius, 4.0));
  // Subendocardial: full at the endocardium, 60 % at the epicardium.
  return core * (1.0 - 0.4 * h.depth);
}

inline double circumferentialStrain(const HeartPoint& h, bool infarct)
{
  const double along = (h.mu - kHeartMuApex) / (kHeartMuBase - kHeartMuApex); // 0 apex, 1 base
  const double healthy = -0.26 + 0.131 * h.depth + 0.029 * along + 0.024 * std::cos(h.theta - 0.4);
  return infarct ? healthy + (0.05 - healthy) * infarctWeight(h) : healthy;
}

inline double radialStrain(const HeartPoint& h, bool infarct)
{
  const double healthy = 0.35 - 0.2 * h.depth;
  return infarct ? healthy + (-0.05 - healthy) * infarctWeight(h) : healthy;
}

/// The ventricle's element mesh, its values the circumferential strain; @p radial and
/// @p depth receive the radial strain and the transmural depth at every node.
inline hair::ElementMesh heartMesh(bool infarct,
  std::vector<float>* radial = nullptr,
  std::vector<float>* depth = nullptr)
{
  const auto where = [](const glm::dvec3& q)
  {
    return HeartPoint{ q.x / kHeartWall,
      kHeartMuApex + (kHeartMuBase - kHeartMuApex) * q.y / kHeartLong,
      2.0 * std::numbers::pi * q.z / kHeartAround };
  };
  hair::ElementMesh mesh = elementBlock(
    hair::CellType::LagrangeHexahedron,
    kHeartOrder,
    kHeartWall,
    kHeartLong,
    kHeartAround,
    [&](const glm::dvec3& q) { return heartPosition(where(q)); },
    [&](const glm::dvec3& q, std::size_t) { return circumferentialStrain(where(q), infarct); },
    true);
  // The nodes again, in elementBlock's order (the θ = 2π layer is θ = 0's), for the other fields.
  if (radial != nullptr || depth != nullptr)
  {
    const int p = kHeartOrder;
    const int lx = kHeartWall * p + 1;
    const int ly = kHeartLong * p + 1;
    const int lz = kHeartAround * p;
    for (int k = 0; k < lz; ++k)
      for (int j = 0; j < ly; ++j)
        for (int i = 0; i < lx; ++i)
        {
          const HeartPoint h = where(glm::dvec3(i, j, k) / static_cast<double>(p));
          if (radial != nullptr)
          {
            radial->push_back(static_cast<float>(radialStrain(h, infarct)));
          }
          if (depth != nullptr)
          {
            depth->push_back(static_cast<float>(h.depth));
          }
        }
  }
  return mesh;
}
} // namespace follicle::test
