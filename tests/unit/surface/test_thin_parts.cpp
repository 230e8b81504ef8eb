// The distance field's thin parts (surface/DistanceField): the blocks growth walks long segments
// near. A slab thinner than a block is thin, for roots too; a thick box's own skin is not thin for
// its roots, though the block test of any segment may flag blocks beside it; roots' thin parts are
// always a subset of the thin parts.
#include "hair/surface/DistanceField.h"
#include "hair/surface/TriangleMesh.h"

#include <gtest/gtest.h>

#include <random>

namespace
{
/// A closed box from @p lo to @p hi, wound outward.
hair::TriangleMesh box(const glm::vec3& lo, const glm::vec3& hi)
{
  hair::TriangleMesh m;
  for (int i = 0; i < 8; ++i)
  {
    m.positions.emplace_back(
      (i & 1) != 0 ? hi.x : lo.x, (i & 2) != 0 ? hi.y : lo.y, (i & 4) != 0 ? hi.z : lo.z);
  }
  // Each face's corners counter-clockwise seen from outside.
  const std::uint32_t quads[6][4] = {
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 2, 3, 1 }, { 4, 5, 7, 6 }
  };
  for (const auto& q : quads)
  {
    m.faces.push_back({ q[0], q[1], q[2] });
    m.faces.push_back({ q[0], q[2], q[3] });
  }
  return m;
}

hair::DistanceField fieldOf(const hair::TriangleMesh& mesh)
{
  hair::DistanceFieldOptions options;
  options.maxVoxels = 300000;
  options.threads = 1;
  return hair::DistanceField::fromClosedMesh(mesh, options);
}

/// The bounds at random points of the field's box: a root's is never below a segment's.
void expectRootBoundsAtLeastThinBounds(const hair::DistanceField& field,
  const glm::vec3& lo,
  const glm::vec3& hi)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int trial = 0; trial < 2000; ++trial)
  {
    const glm::vec3 p = lo + glm::vec3(unit(rng), unit(rng), unit(rng)) * (hi - lo);
    ASSERT_GE(field.rootThinBound(p), field.thinBound(p)) << trial;
  }
}
} // namespace

TEST(ThinParts, ASlabThinnerThanABlockIsThinForItsRootsToo)
{
  const hair::DistanceField field = fieldOf(box({ -5.0f, -5.0f, -0.1f }, { 5.0f, 5.0f, 0.1f }));
  ASSERT_FALSE(field.empty());
  ASSERT_LT(0.2f, 2.0f * static_cast<float>(hair::kFarBlock) * field.voxelSize());
  EXPECT_GT(field.rootThinBlocks(), 0u);
  EXPECT_LE(field.rootThinBlocks(), field.thinBlocks());
  // A root on the slab's face is on a thin part: its first segment is walked.
  EXPECT_EQ(field.rootThinBound({ 1.0f, 2.0f, 0.1f }), 0.0f);
  EXPECT_EQ(field.thinBound({ 1.0f, 2.0f, 0.1f }), 0.0f);
  expectRootBoundsAtLeastThinBounds(field, { -6.0f, -6.0f, -1.0f }, { 6.0f, 6.0f, 1.0f });
}

TEST(ThinParts, AThickBoxsSkinIsNotThinForItsRoots)
{
  const hair::DistanceField field = fieldOf(box({ -5.0f, -5.0f, -5.0f }, { 5.0f, 5.0f, 5.0f }));
  ASSERT_FALSE(field.empty());
  // Ten units are many blocks: the box holds blocks wholly inside beside every face.
  ASSERT_GT(10.0f, 8.0f * static_cast<float>(hair::kFarBlock) * field.voxelSize());
  EXPECT_EQ(field.rootThinBlocks(), 0u);
  // A root in the middle of a face is far from any thin part for its first segment.
  EXPECT_GT(field.rootThinBound({ 0.0f, 0.0f, 5.0f }), 1.0f);
  expectRootBoundsAtLeastThinBounds(field, { -6.0f, -6.0f, -6.0f }, { 6.0f, 6.0f, 6.0f });
}
