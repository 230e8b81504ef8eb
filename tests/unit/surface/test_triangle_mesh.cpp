// TriangleMesh: per-face geometry, vertex normals, area and validation.
#include "hair/core/Error.h"
#include "hair/surface/TriangleMesh.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace
{
/// Unit cube [0,1]³ wound outward.
hair::TriangleMesh unitCube()
{
  hair::TriangleMesh m;
  m.positions = { { 0, 0, 0 },
    { 1, 0, 0 },
    { 1, 1, 0 },
    { 0, 1, 0 },
    { 0, 0, 1 },
    { 1, 0, 1 },
    { 1, 1, 1 },
    { 0, 1, 1 } };
  m.faces = { { 0, 2, 1 },
    { 0, 3, 2 },
    { 4, 5, 6 },
    { 4, 6, 7 },
    { 0, 1, 5 },
    { 0, 5, 4 },
    { 2, 3, 7 },
    { 2, 7, 6 },
    { 1, 2, 6 },
    { 1, 6, 5 },
    { 0, 4, 7 },
    { 0, 7, 3 } };
  return m;
}

std::string validationError(const hair::TriangleMesh& mesh)
{
  try
  {
    hair::validateMesh(mesh, "cube.obj");
  }
  catch (const hair::Error& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(MeshGeometry, FaceNormalAndArea)
{
  hair::TriangleMesh m;
  m.positions = { { 0, 0, 0 }, { 2, 0, 0 }, { 0, 3, 0 }, { 1, 1, 1 } };
  m.faces = { { 0, 1, 2 }, { 0, 2, 1 }, { 0, 1, 1 } };
  const auto g = hair::computeFaceGeometry(m);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_FLOAT_EQ(g[0].area, 3.0f);
  EXPECT_EQ(g[0].normal, glm::vec3(0, 0, 1)); // counter-clockwise: +Z
  EXPECT_EQ(g[1].normal, glm::vec3(0, 0, -1));
  EXPECT_FLOAT_EQ(g[2].area, 0.0f);
  EXPECT_EQ(g[2].normal, glm::vec3(0.0f)); // degenerate: zero, not NaN
}

TEST(MeshGeometry, CubeAreaAndAreaWeightedVertexNormals)
{
  const hair::TriangleMesh cube = unitCube();
  const auto normals = hair::computeVertexNormals(cube);
  ASSERT_EQ(normals.size(), 8u);
  EXPECT_NEAR(hair::surfaceArea(cube), 6.0, 1e-12);
  // The corner where three full faces meet has the exactly radial normal.
  EXPECT_LT(glm::length(normals[0] - glm::vec3(-1.0f) / std::sqrt(3.0f)), 1e-6f);
  const glm::vec3 centre(0.5f);
  for (std::size_t i = 0; i < 8; ++i)
  {
    EXPECT_NEAR(glm::length(normals[i]), 1.0f, 1e-6f);
    // The split of each square into two triangles differs per corner, so the normals are not
    // exactly radial; they must point away from the centre, within the corner's octant.
    EXPECT_GT(glm::dot(normals[i], glm::normalize(cube.positions[i] - centre)), 0.9f);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_GT(normals[i][k] * (cube.positions[i][k] - 0.5f), 0.0f) << i << " " << k;
    }
  }
}

TEST(MeshGeometry, ValidateNamesSourceAndFirstProblem)
{
  hair::TriangleMesh m = unitCube();
  EXPECT_EQ(validationError(m), "");
  m.positions[5].y = std::nanf("");
  EXPECT_EQ(validationError(m), "cube.obj: vertex 5 has a non-finite coordinate");
  m = unitCube();
  m.faces[7][1] = 2000;
  EXPECT_EQ(
    validationError(m), "cube.obj: face 7 refers to vertex 2000 but the mesh has 8 vertices");
  m = unitCube();
  m.faces.clear();
  EXPECT_EQ(validationError(m), "cube.obj: no faces");
  m = unitCube();
  m.uvs.resize(3);
  EXPECT_NE(validationError(m).find("uvs"), std::string::npos);
  m = unitCube();
  m.normals.assign(8, glm::vec3(0, 0, INFINITY));
  EXPECT_NE(validationError(m).find("normal 0 is not finite"), std::string::npos);
}
