// Parametric surfaces: analytic normals and derivatives, tessellation, the factory.
#include "hair/core/Error.h"
#include "hair/surface/ParametricSurface.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace
{
std::vector<std::unique_ptr<hair::ParametricSurface>> allSurfaces()
{
  std::vector<std::unique_ptr<hair::ParametricSurface>> s;
  s.push_back(std::make_unique<hair::SphereSurface>(8.0f));
  s.push_back(std::make_unique<hair::EllipsoidSurface>(glm::vec3(7.0f, 9.0f, 5.0f)));
  s.push_back(std::make_unique<hair::CylinderSurface>(7.0f, 16.0f));
  s.push_back(std::make_unique<hair::TorusSurface>(8.0f, 3.0f));
  return s;
}

// Interior samples: the poles (v = 0, 1) have dPdu = 0 by construction.
const float samples[] = { 0.03f, 0.21f, 0.37f, 0.5f, 0.66f, 0.8f, 0.97f };
} // namespace

TEST(ParametricSurface, NormalIsUnitAndPerpendicularToDerivatives)
{
  for (const auto& s : allSurfaces())
  {
    for (const float u : samples)
    {
      for (const float v : samples)
      {
        const hair::SurfacePoint p = s->evaluate(u, v);
        SCOPED_TRACE(s->name() + " u=" + std::to_string(u) + " v=" + std::to_string(v));
        EXPECT_NEAR(glm::length(p.normal), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(p.normal, glm::normalize(p.dPdu)), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(p.normal, glm::normalize(p.dPdv)), 0.0f, 1e-5f);
        // Outward and consistent with the tessellation's winding: dPdu × dPdv along the normal.
        EXPECT_GT(glm::dot(glm::cross(p.dPdu, p.dPdv), p.normal), 0.0f);
      }
    }
  }
}

TEST(ParametricSurface, DerivativesMatchFiniteDifferences)
{
  const float h = 1e-3f;
  for (const auto& s : allSurfaces())
  {
    for (const float u : samples)
    {
      for (const float v : samples)
      {
        SCOPED_TRACE(s->name() + " u=" + std::to_string(u) + " v=" + std::to_string(v));
        const hair::SurfacePoint p = s->evaluate(u, v);
        const glm::vec3 du =
          (s->evaluate(u + h, v).position - s->evaluate(u - h, v).position) / (2.0f * h);
        const glm::vec3 dv =
          (s->evaluate(u, v + h).position - s->evaluate(u, v - h).position) / (2.0f * h);
        // Central differences in float: error ~ h² |P'''| + eps |P| / h, well under 1e-2 |P'|.
        EXPECT_LT(glm::length(du - p.dPdu), 2e-3f * glm::length(p.dPdu));
        EXPECT_LT(glm::length(dv - p.dPdv), 2e-3f * glm::length(p.dPdv));
      }
    }
  }
}

TEST(ParametricSurface, PositionsLieOnTheAnalyticSurface)
{
  const hair::SphereSurface sphere(8.0f);
  const glm::vec3 radii(7.0f, 9.0f, 5.0f);
  const hair::EllipsoidSurface ellipsoid(radii);
  const hair::CylinderSurface cylinder(7.0f, 16.0f);
  const hair::TorusSurface torus(8.0f, 3.0f);
  for (const float u : samples)
  {
    for (const float v : samples)
    {
      EXPECT_NEAR(glm::length(sphere.evaluate(u, v).position), 8.0f, 1e-5f);
      const glm::vec3 e = ellipsoid.evaluate(u, v).position / radii;
      EXPECT_NEAR(glm::dot(e, e), 1.0f, 1e-5f);
      const glm::vec3 c = cylinder.evaluate(u, v).position;
      EXPECT_NEAR(std::hypot(c.x, c.z), 7.0f, 1e-5f);
      EXPECT_NEAR(c.y, 16.0f * (v - 0.5f), 1e-5f);
      const glm::vec3 t = torus.evaluate(u, v).position;
      EXPECT_NEAR(std::hypot(std::hypot(t.x, t.z) - 8.0f, t.y), 3.0f, 1e-5f);
      // The sphere's normal is its radial direction, outward.
      const hair::SurfacePoint sp = sphere.evaluate(u, v);
      EXPECT_NEAR(glm::dot(sp.normal, glm::normalize(sp.position)), 1.0f, 1e-6f);
    }
  }
  // v runs from the south pole to the north pole along +Y; v = 0 on the cylinder is the bottom.
  EXPECT_NEAR(sphere.evaluate(0.3f, 0.0f).position.y, -8.0f, 1e-6f);
  EXPECT_NEAR(sphere.evaluate(0.3f, 1.0f).position.y, 8.0f, 1e-6f);
  EXPECT_NEAR(sphere.evaluate(0.3f, 1.0f).normal.y, 1.0f, 1e-6f);
  EXPECT_NEAR(cylinder.evaluate(0.3f, 0.0f).position.y, -8.0f, 1e-6f);
}

TEST(ParametricSurface, TessellatedAreasMatchClosedForms)
{
  const float pi = std::numbers::pi_v<float>;
  const hair::TorusSurface torus(8.0f, 3.0f);
  const double torusArea = hair::surfaceArea(torus.tessellate(96, 48));
  EXPECT_NEAR(torusArea, 4.0 * pi * pi * 8.0 * 3.0, 0.01 * 4.0 * pi * pi * 8.0 * 3.0);
  const hair::SphereSurface sphere(8.0f);
  const double sphereArea = hair::surfaceArea(sphere.tessellate(96, 48));
  EXPECT_NEAR(sphereArea, 4.0 * pi * 64.0, 0.01 * 4.0 * pi * 64.0);
  const hair::CylinderSurface cylinder(7.0f, 16.0f);
  EXPECT_NEAR(hair::surfaceArea(cylinder.tessellate(96, 4)),
    2.0 * pi * 7.0 * 16.0,
    0.01 * 2.0 * pi * 7.0 * 16.0);
}

TEST(ParametricSurface, TessellationHasParameterUVsAnalyticNormalsAndOutwardFaces)
{
  for (const auto& s : allSurfaces())
  {
    SCOPED_TRACE(s->name());
    const int nu = 24;
    const int nv = 12;
    const hair::TriangleMesh mesh = s->tessellate(nu, nv);
    ASSERT_EQ(mesh.positions.size(), std::size_t(nu + 1) * (nv + 1));
    ASSERT_TRUE(mesh.hasUVs());
    ASSERT_TRUE(mesh.hasNormals());
    EXPECT_NO_THROW(hair::validateMesh(mesh, s->name()));
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    {
      const hair::SurfacePoint p = s->evaluate(mesh.uvs[i].x, mesh.uvs[i].y);
      EXPECT_LT(glm::length(p.position - mesh.positions[i]), 1e-5f);
      EXPECT_LT(glm::length(p.normal - mesh.normals[i]), 1e-5f);
    }
    // u = 1 duplicates u = 0 in position but not in uv, so the uvs do not wrap.
    EXPECT_LT(glm::length(mesh.positions[nu] - mesh.positions[0]), 1e-5f);
    EXPECT_EQ(mesh.uvs[nu].x, 1.0f);
    EXPECT_EQ(mesh.uvs[0].x, 0.0f);
    // Every face winds outward: its geometric normal agrees with the analytic vertex normals.
    const auto faces = hair::computeFaceGeometry(mesh);
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    {
      EXPECT_GT(faces[f].area, 0.0f);
      const glm::vec3 n = mesh.normals[mesh.faces[f][0]] + mesh.normals[mesh.faces[f][1]] +
        mesh.normals[mesh.faces[f][2]];
      EXPECT_GT(glm::dot(faces[f].normal, n), 0.0f);
    }
  }
}

TEST(ParametricSurface, ExactVolumeFitsSphereAndEllipsoid)
{
  const glm::vec3 radii(7.0f, 9.0f, 5.0f);
  const hair::EllipsoidSurface ellipsoid(radii);
  const hair::SphereSurface sphere(8.0f);
  ASSERT_TRUE(ellipsoid.exactVolume().has_value());
  ASSERT_TRUE(sphere.exactVolume().has_value());
  EXPECT_FALSE(hair::TorusSurface().exactVolume().has_value());
  EXPECT_FALSE(hair::CylinderSurface().exactVolume().has_value());
  for (const float u : samples)
  {
    for (const float v : samples)
    {
      EXPECT_NEAR(ellipsoid.exactVolume()->level(ellipsoid.evaluate(u, v).position), 1.0f, 1e-5f);
      EXPECT_NEAR(sphere.exactVolume()->level(sphere.evaluate(u, v).position), 1.0f, 1e-5f);
      // The volume's normal is the surface's normal on the surface.
      const hair::SurfacePoint p = ellipsoid.evaluate(u, v);
      EXPECT_NEAR(glm::dot(ellipsoid.exactVolume()->normal(p.position), p.normal), 1.0f, 1e-5f);
    }
  }
}

TEST(ParametricSurface, FactoryKnowsTheFourNamesAndListsThemOnError)
{
  for (const std::string name : { "sphere", "ellipsoid", "cylinder", "torus" })
  {
    const auto s = hair::makeParametricSurface(name);
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(s->name(), name);
  }
  EXPECT_TRUE(hair::makeParametricSurface("torus")->wrapsV());
  EXPECT_FALSE(hair::makeParametricSurface("sphere")->wrapsV());
  try
  {
    hair::makeParametricSurface("klein bottle");
    FAIL() << "no error for an unknown name";
  }
  catch (const hair::Error& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("klein bottle"), std::string::npos) << what;
    for (const char* name : { "sphere", "ellipsoid", "cylinder", "torus" })
    {
      EXPECT_NE(what.find(name), std::string::npos) << what;
    }
  }
}

TEST(ParametricSurface, DimensionsShapeTheSurface)
{
  // Each shape by name with its dimensions: its bounds are those dimensions.
  glm::vec3 lo(0.0f);
  glm::vec3 hi(0.0f);
  hair::ParametricParameters sphere;
  sphere.radius = 2.5f;
  hair::makeParametricSurface("sphere", sphere)->bounds(lo, hi);
  EXPECT_EQ(hi, glm::vec3(2.5f));
  hair::ParametricParameters ellipsoid;
  ellipsoid.radii = glm::vec3(1.0f, 2.0f, 3.0f);
  hair::makeParametricSurface("ellipsoid", ellipsoid)->bounds(lo, hi);
  EXPECT_EQ(hi, glm::vec3(1.0f, 2.0f, 3.0f));
  hair::ParametricParameters cylinder;
  cylinder.radius = 4.0f;
  cylinder.height = 10.0f;
  hair::makeParametricSurface("cylinder", cylinder)->bounds(lo, hi);
  EXPECT_EQ(hi, glm::vec3(4.0f, 5.0f, 4.0f));
  hair::ParametricParameters torus;
  torus.majorRadius = 4.0f;
  torus.minorRadius = 3.0f;
  const auto t = hair::makeParametricSurface("torus", torus);
  t->bounds(lo, hi);
  EXPECT_EQ(hi, glm::vec3(7.0f, 3.0f, 7.0f));
  // Only the dimension given changes; the other keeps its default (R = 8).
  hair::ParametricParameters thin;
  thin.minorRadius = 1.0f;
  EXPECT_EQ(hair::makeParametricSurface("torus", thin)->parameters().majorRadius, 8.0f);
  EXPECT_EQ(hair::describeParametricSurface(*t), "torus (major_radius 4, minor_radius 3)");
  EXPECT_EQ(
    hair::parametricSurfaceJson(*t), R"({"kind": "torus", "major_radius": 4, "minor_radius": 3})");
  EXPECT_EQ(hair::parametricSurfaceJson(*hair::makeParametricSurface("ellipsoid", ellipsoid)),
    R"({"kind": "ellipsoid", "radii": [1, 2, 3]})");
  // The command line's dimensions over a style's.
  hair::ParametricParameters over;
  over.majorRadius = 12.0f;
  const hair::ParametricParameters merged = torus.overriddenBy(over);
  EXPECT_EQ(merged.majorRadius, 12.0f);
  EXPECT_EQ(merged.minorRadius, 3.0f);
}

TEST(ParametricSurface, BadDimensionsAreRefusedByName)
{
  const auto refused =
    [](const std::string& name, const hair::ParametricParameters& p, const std::string& expected)
  {
    try
    {
      hair::makeParametricSurface(name, p);
      ADD_FAILURE() << name << ": no error, expected one naming " << expected;
    }
    catch (const hair::Error& e)
    {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  hair::ParametricParameters crossing;
  crossing.majorRadius = 3.0f;
  crossing.minorRadius = 4.0f;
  refused("torus", crossing, "minor_radius 4 must be below major_radius 3");
  crossing.minorRadius = 3.0f; // R = r: the tube touches the axis
  refused("torus", crossing, "must be below major_radius");
  hair::ParametricParameters negative;
  negative.radius = -1.0f;
  refused("sphere", negative, "radius -1");
  hair::ParametricParameters flat;
  flat.radii = glm::vec3(1.0f, 0.0f, 1.0f);
  refused("ellipsoid", flat, "radii[1]");
  hair::ParametricParameters infinite;
  infinite.height = std::numeric_limits<float>::infinity();
  refused("cylinder", infinite, "height");
  hair::ParametricParameters alien;
  alien.height = 2.0f;
  refused("torus", alien, "torus has no height");
  hair::ParametricParameters torusLike;
  torusLike.majorRadius = 8.0f;
  refused("sphere", torusLike, "sphere has no major_radius");
}
