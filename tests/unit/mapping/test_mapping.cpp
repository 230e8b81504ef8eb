#include "hair/core/Error.h"
#include "hair/mapping/Mapping.h"
#include "hair/surface/ParametricSurface.h"

#include <gtest/gtest.h>

namespace
{
hair::TriangleMesh box()
{
  hair::TriangleMesh m;
  m.positions = { { -1, -2, -1 }, { 1, -2, -1 }, { 1, 2, 1 }, { -1, 2, 1 } };
  m.faces = { { 0, 1, 2 }, { 0, 2, 3 } };
  return m;
}

TEST(Mapping, CylindricalFrontIsTheMiddleOfTheMapAndHeightSpansV)
{
  hair::MappingParameters p; // axis +Y, front -X, fit to surface
  const hair::ResolvedMapping m = hair::resolveMapping(p, box());
  EXPECT_NEAR(m.heightMin, -2.0f, 1e-6f);
  EXPECT_NEAR(m.heightMax, 2.0f, 1e-6f);
  const glm::vec2 front = m.map(glm::vec3(-1, 0, 0));
  EXPECT_NEAR(front.x, 0.5f, 1e-6f);
  EXPECT_NEAR(front.y, 0.5f, 1e-6f);
  EXPECT_NEAR(m.map(glm::vec3(0, 2, -1)).y, 1.0f, 1e-6f);
  // A quarter turn around +Y from the front moves u by a quarter.
  EXPECT_NEAR(std::abs(m.map(glm::vec3(0, 0, 1)).x - 0.5f), 0.25f, 1e-6f);
}

TEST(Mapping, SphericalLatitude)
{
  hair::MappingParameters p;
  p.kind = hair::MappingKind::Spherical;
  p.fitToSurface = false;
  const hair::ResolvedMapping m = hair::resolveMapping(p, box());
  EXPECT_NEAR(m.map(glm::vec3(0, 5, 0)).y, 1.0f, 1e-6f);
  EXPECT_NEAR(m.map(glm::vec3(0, -5, 0)).y, 0.0f, 1e-6f);
  EXPECT_NEAR(m.map(glm::vec3(3, 0, 0)).y, 0.5f, 1e-6f);
  EXPECT_TRUE(m.isSingular(glm::vec3(0, 5, 0)));
  EXPECT_FALSE(m.isSingular(glm::vec3(0.1f, 5, 0)));
}

TEST(Mapping, FacesAcrossTheSeamAreUnwrapped)
{
  hair::TriangleMesh mesh = hair::CylinderSurface(2.0f, 4.0f).tessellate(31, 4);
  mesh.uvs.clear();
  const hair::ResolvedMapping m = hair::resolveMapping({}, mesh);
  const auto tex = hair::computeFaceTexCoords(mesh, m);
  int unwrapped = 0;
  for (const hair::FaceTexCoords& t : tex)
  {
    const float lo = std::min({ t.uv[0].x, t.uv[1].x, t.uv[2].x });
    const float hi = std::max({ t.uv[0].x, t.uv[1].x, t.uv[2].x });
    EXPECT_LT(hi - lo, 0.1f);
    unwrapped += hi > 1.0f ? 1 : 0;
  }
  EXPECT_GT(unwrapped, 0);
}

TEST(Mapping, SphericalPoleCornerTakesTheMeanU)
{
  hair::TriangleMesh mesh;
  mesh.positions = { { 0, 1, 0 }, { -1, 0, 0.1f }, { -1, 0, -0.1f } };
  mesh.faces = { { 0, 1, 2 } };
  hair::MappingParameters p;
  p.kind = hair::MappingKind::Spherical;
  p.fitToSurface = false;
  const auto tex = hair::computeFaceTexCoords(mesh, hair::resolveMapping(p, mesh));
  EXPECT_NEAR(tex[0].uv[0].x, 0.5f * (tex[0].uv[1].x + tex[0].uv[2].x), 1e-6f);
}

TEST(Mapping, BadParametersAreRefused)
{
  hair::MappingParameters p;
  p.axis = glm::vec3(0);
  EXPECT_THROW(hair::resolveMapping(p, box()), hair::Error);
  p.axis = glm::vec3(1, 0, 0);
  p.front = glm::vec3(2, 0, 0);
  EXPECT_THROW(hair::resolveMapping(p, box()), hair::Error);
  p = {};
  p.kind = hair::MappingKind::ExplicitUV;
  EXPECT_THROW(hair::resolveMapping(p, box()), hair::Error);
}
} // namespace
