// Hair on a posed surface (issue 20, HairGrower::setPose): the rest pose gives the static grow
// bit for bit; a turned head carries its roots and combs with it while gravity stays down; with
// the jaw open every root is its face's barycentric point in that pose, no node is inside the
// posed head (exact inside test), and thread counts agree; another topology is refused.
#include "AtlasSupport.h"
#include "PenetrationCount.h"

#include "hair/analysis/InsideTest.h"
#include "hair/core/Error.h"
#include "hair/growth/HairGrower.h"
#include "hair/io/StyleIO.h"
#include "hair/surface/FaceGrid.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace
{
std::string stylePath(const std::string& name)
{
  return std::string(FOLLICLE_DATA_DIR) + "/styles/" + name + "/style.json";
}

/// The head turned by @p degrees about +Y through @p pivot, then moved by @p shift.
std::vector<glm::vec3> turned(const std::vector<glm::vec3>& rest,
  float degrees,
  const glm::vec3& shift,
  glm::mat3& rotation)
{
  rotation = glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(0, 1, 0)));
  std::vector<glm::vec3> out;
  for (const glm::vec3& p : rest)
  {
    out.push_back(rotation * p + shift);
  }
  return out;
}

/// libcgal-demo's head (face towards -X, chin at y ≈ 6) with its jaw opened by @p degrees: the
/// vertices below the mouth turned about a left-right axis under the ears, blended in over a
/// unit band so the skin stretches instead of tearing.
std::vector<glm::vec3> jawOpen(const std::vector<glm::vec3>& rest, float degrees)
{
  const glm::vec2 pivot(-1.0f, 9.5f);
  std::vector<glm::vec3> out;
  for (const glm::vec3& p : rest)
  {
    const float below = std::clamp((9.6f - p.y) / 1.0f, 0.0f, 1.0f);
    const float front = std::clamp((1.0f - p.x) / 2.0f, 0.0f, 1.0f);
    const float angle = glm::radians(degrees) * below * front;
    const glm::vec2 d(p.x - pivot.x, p.y - pivot.y);
    const float c = std::cos(angle);
    const float s = std::sin(angle);
    out.emplace_back(pivot.x + c * d.x - s * d.y, pivot.y + s * d.x + c * d.y, p.z);
  }
  return out;
}

std::vector<glm::vec3> roots(const hair::Groom& groom)
{
  std::vector<glm::vec3> out;
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  for (const hair::StrandTile& tile : groom.tiles())
  {
    for (std::size_t s = 0; s < tile.strandCount(); ++s)
    {
      out.push_back(tile.nodes[s * n]);
    }
  }
  return out;
}

TEST(Pose, TheRestPoseGivesTheStaticGrowBitForBit)
{
  const auto mesh = follicle::test::loadTestMesh("head.off");
  if (!mesh)
  {
    GTEST_SKIP() << "no test meshes (install libcgal-demo)";
  }
  const hair::Style style = hair::loadStyle(stylePath("swept-beard"));
  hair::HairGrower grower(*mesh, style);
  const hair::Groom reference = grower.grow(2);
  ASSERT_GT(reference.strandCount(), 10000u);
  glm::mat3 rotation;
  grower.setPose(turned(mesh->positions, 25.0f, glm::vec3(1, 2, 3), rotation));
  EXPECT_TRUE(grower.posed());
  EXPECT_FALSE(grower.grow(2).identical(reference));
  grower.setPose(mesh->positions);
  EXPECT_FALSE(grower.posed());
  EXPECT_TRUE(grower.grow(2).identical(reference));
  EXPECT_TRUE(grower.grow(1).identical(reference));
}

TEST(Pose, ATurnedHeadCarriesRootsAndCombWhileGravityStaysDown)
{
  const auto mesh = follicle::test::loadTestMesh("head.off");
  if (!mesh)
  {
    GTEST_SKIP() << "no test meshes (install libcgal-demo)";
  }
  // Without gravity and collision a strand is its root and initial direction: both turn.
  hair::Style straight = hair::loadStyle(stylePath("swept-beard"));
  straight.growth.gravity = 0.0f;
  straight.collision.enabled = false;
  straight.volume.kind = hair::VolumeKind::None;
  hair::HairGrower grower(*mesh, straight);
  const hair::Groom rest = grower.grow(2);
  glm::mat3 rotation;
  const glm::vec3 shift(0.5f, -1.0f, 2.0f);
  grower.setPose(turned(mesh->positions, 40.0f, shift, rotation));
  const hair::Groom posed = grower.grow(2);
  ASSERT_EQ(posed.strandCount(), rest.strandCount());
  const auto n = static_cast<std::size_t>(rest.nodesPerStrand());
  float worstRoot = 0.0f;
  float worstDirection = 0.0f;
  for (std::size_t t = 0; t < rest.tileCount(); ++t)
  {
    const hair::StrandTile& a = rest.tile(t);
    const hair::StrandTile& b = posed.tile(t);
    ASSERT_EQ(a.strandCount(), b.strandCount());
    for (std::size_t s = 0; s < a.strandCount(); ++s)
    {
      EXPECT_EQ(a.lengths[s], b.lengths[s]);
      worstRoot =
        std::max(worstRoot, glm::length(b.nodes[s * n] - (rotation * a.nodes[s * n] + shift)));
      const glm::vec3 da = glm::normalize(a.nodes[s * n + 1] - a.nodes[s * n]);
      const glm::vec3 db = glm::normalize(b.nodes[s * n + 1] - b.nodes[s * n]);
      worstDirection = std::max(worstDirection, glm::length(db - rotation * da));
    }
  }
  EXPECT_LT(worstRoot, 1e-4f);
  EXPECT_LT(worstDirection, 1e-3f) << "the comb turns with the skin";

  // With gravity on and collision, the turned beard still hangs down in world space: it is not
  // the rest beard turned.
  const hair::Style beard = hair::loadStyle(stylePath("swept-beard"));
  hair::HairGrower hanging(*mesh, beard);
  const hair::Groom restBeard = hanging.grow(2);
  hanging.setPose(turned(mesh->positions, 40.0f, shift, rotation));
  const hair::Groom posedBeard = hanging.grow(2);
  double drop = 0.0;
  double apart = 0.0;
  std::size_t strands = 0;
  for (std::size_t t = 0; t < restBeard.tileCount(); ++t)
  {
    const hair::StrandTile& a = restBeard.tile(t);
    const hair::StrandTile& b = posedBeard.tile(t);
    for (std::size_t s = 0; s < b.strandCount(); ++s)
    {
      drop += b.nodes[s * n + n - 1].y - b.nodes[s * n].y;
      apart += glm::length(b.nodes[s * n + n - 1] - (rotation * a.nodes[s * n + n - 1] + shift));
      ++strands;
    }
  }
  ASSERT_GT(strands, 10000u);
  EXPECT_LT(drop / static_cast<double>(strands), -0.2) << "tips hang below their roots";
  EXPECT_GT(apart / static_cast<double>(strands), 1e-3) << "gravity did not turn with the head";
  const hair::InsideTest inside(hanging.displayMesh());
  EXPECT_EQ(follicle::test::nodesInside(posedBeard, inside), 0u);
}

TEST(Pose, WithTheJawOpenRootsRideTheirFacesAndNoNodeIsInside)
{
  const auto mesh = follicle::test::loadTestMesh("head.off");
  if (!mesh)
  {
    GTEST_SKIP() << "no test meshes (install libcgal-demo)";
  }
  const hair::Style style = hair::loadStyle(stylePath("full-beard"));
  hair::HairGrower grower(*mesh, style);
  const hair::Groom rest = grower.grow(2);
  // Each rest root's face and barycentric coordinates, from the rest surface alone.
  const hair::FaceGrid grid(*mesh);
  std::vector<std::pair<std::uint32_t, glm::vec3>> binding;
  for (const glm::vec3& root : roots(rest))
  {
    const hair::ClosestFace c = grid.closest(root);
    ASSERT_TRUE(c.found());
    const auto& f = mesh->faces[c.face];
    const glm::vec3 a = mesh->positions[f[0]];
    const glm::vec3 e1 = mesh->positions[f[1]] - a;
    const glm::vec3 e2 = mesh->positions[f[2]] - a;
    const glm::vec3 d = c.point - a;
    const float d11 = glm::dot(e1, e1);
    const float d12 = glm::dot(e1, e2);
    const float d22 = glm::dot(e2, e2);
    const float denominator = d11 * d22 - d12 * d12;
    const float v = (d22 * glm::dot(d, e1) - d12 * glm::dot(d, e2)) / denominator;
    const float w = (d11 * glm::dot(d, e2) - d12 * glm::dot(d, e1)) / denominator;
    binding.emplace_back(c.face, glm::vec3(1.0f - v - w, v, w));
  }
  const std::vector<glm::vec3> pose = jawOpen(mesh->positions, 14.0f);
  grower.setPose(pose);
  const hair::Groom open = grower.grow(2);
  EXPECT_TRUE(open.identical(grower.grow(1)));
  const std::vector<glm::vec3> posedRoots = roots(open);
  ASSERT_EQ(posedRoots.size(), binding.size());
  float worst = 0.0f;
  float moved = 0.0f;
  const std::vector<glm::vec3> restRoots = roots(rest);
  for (std::size_t i = 0; i < binding.size(); ++i)
  {
    const auto& f = mesh->faces[binding[i].first];
    const glm::vec3 b = binding[i].second;
    const glm::vec3 expected = b.x * pose[f[0]] + b.y * pose[f[1]] + b.z * pose[f[2]];
    worst = std::max(worst, glm::length(posedRoots[i] - expected));
    moved = std::max(moved, glm::length(posedRoots[i] - restRoots[i]));
  }
  EXPECT_LT(worst, 1e-4f);
  EXPECT_GT(moved, 1.0f) << "the jaw opened";
  const hair::InsideTest inside(grower.displayMesh());
  EXPECT_EQ(follicle::test::nodesInside(open, inside), 0u);
}

TEST(Pose, AnotherTopologyOrANonFinitePositionIsRefused)
{
  const auto mesh = follicle::test::loadTestMesh("head.off");
  if (!mesh)
  {
    GTEST_SKIP() << "no test meshes (install libcgal-demo)";
  }
  const hair::Style style = hair::loadStyle(stylePath("full-beard"));
  hair::HairGrower grower(*mesh, style);
  std::vector<glm::vec3> fewer(mesh->positions.begin(), mesh->positions.end() - 1);
  try
  {
    grower.setPose(fewer);
    FAIL() << "a pose with a vertex missing was accepted";
  }
  catch (const hair::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("not the same topology"), std::string::npos) << e.what();
  }
  std::vector<glm::vec3> bad = mesh->positions;
  bad[7].y = std::nanf("");
  EXPECT_THROW(grower.setPose(bad), hair::Error);
  EXPECT_FALSE(grower.posed());
}
} // namespace
