// The vectorised surface probe (growth/SurfaceProbe): the AVX2 path gives the same bits as the
// lane-by-lane reference on nodes everywhere around a torus (inside, on the skin, beyond the band,
// outside the field's box), and its decisions are right where the answer is known.
#include "hair/core/Error.h"
#include "hair/growth/SurfaceProbe.h"
#include "hair/surface/DistanceField.h"
#include "hair/surface/ParametricSurface.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

namespace
{
struct Group
{
  std::array<float, hair::kSurfaceLanes> x{}, y{}, z{}, target{}, step{}, clearBefore{};
};

struct Result
{
  std::array<float, hair::kSurfaceLanes> clear{}, rare{}, cross{}, near{}, lower{}, phi{};
  bool anyRare = false;
};

Result probe(const hair::DistanceFieldView& view, const Group& g, bool mayCross, bool reference)
{
  Result r;
  hair::SurfaceProbeLanes lanes;
  lanes.x = g.x.data();
  lanes.y = g.y.data();
  lanes.z = g.z.data();
  lanes.target = g.target.data();
  lanes.step = g.step.data();
  lanes.clearBefore = g.clearBefore.data();
  lanes.fieldError = hair::fieldErrorBound(view.voxel);
  lanes.crossingMinimum = 1.5f * view.voxel;
  lanes.mayCrossAny = mayCross;
  lanes.clear = r.clear.data();
  lanes.rare = r.rare.data();
  lanes.cross = r.cross.data();
  lanes.near = r.near.data();
  lanes.lower = r.lower.data();
  lanes.phi = r.phi.data();
  r.anyRare = reference ? hair::probeSurfaceLanesReference(view, lanes)
                        : hair::probeSurfaceLanes(view, lanes);
  return r;
}

class SurfaceProbeTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    hair::ParametricParameters parameters;
    parameters.majorRadius = 8.0f;
    parameters.minorRadius = 3.0f;
    torus_ = hair::makeParametricSurface("torus", parameters);
    hair::DistanceFieldOptions options;
    options.maxVoxels = 400000;
    field_ = hair::DistanceField::fromSurface(*torus_, options);
    view_ = field_.view();
  }
  /// A point at signed distance @p d from the torus (major 8, minor 3 about Y), at angles a, b.
  static glm::vec3 atDistance(float d, float a, float b)
  {
    const float r = 3.0f + d;
    return { (8.0f + r * std::cos(b)) * std::cos(a),
      r * std::sin(b),
      (8.0f + r * std::cos(b)) * std::sin(a) };
  }
  std::unique_ptr<hair::ParametricSurface> torus_;
  hair::DistanceField field_;
  hair::DistanceFieldView view_;
};

TEST_F(SurfaceProbeTest, FastPathEqualsReferenceBitForBit)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> angle(0.0f, 6.2831853f);
  std::uniform_real_distribution<float> depth(-4.0f, 12.0f); // inside, skin, band, far, off-grid
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  int rareLanes = 0;
  int crossLanes = 0;
  int boundedLanes = 0;
  int certifiedLanes = 0;
  for (int trial = 0; trial < 4000; ++trial)
  {
    Group g;
    std::array<float, hair::kSurfaceLanes> distance{};
    for (int l = 0; l < hair::kSurfaceLanes; ++l)
    {
      // Half the groups near the skin, where the fine field is read (or its cell mask says it
      // need not be: beyond the band, nearer than the block bound reaches).
      const float d = trial % 2 == 0 ? depth(rng) : (unit(rng) * 10.0f - 1.5f) * view_.voxel;
      const glm::vec3 p = atDistance(d, angle(rng), angle(rng));
      distance[static_cast<std::size_t>(l)] = d;
      g.x[static_cast<std::size_t>(l)] = p.x;
      g.y[static_cast<std::size_t>(l)] = p.y;
      g.z[static_cast<std::size_t>(l)] = p.z;
      g.target[static_cast<std::size_t>(l)] = unit(rng) * 2.0f * view_.voxel;
      g.step[static_cast<std::size_t>(l)] = unit(rng) * 6.0f * view_.voxel;
      g.clearBefore[static_cast<std::size_t>(l)] = unit(rng) * 3.0f * view_.voxel;
    }
    for (const bool mayCross : { false, true })
    {
      const Result fast = probe(view_, g, mayCross, false);
      const Result reference = probe(view_, g, mayCross, true);
      ASSERT_EQ(fast.anyRare, reference.anyRare) << "trial " << trial;
      ASSERT_EQ(0, std::memcmp(fast.rare.data(), reference.rare.data(), sizeof(fast.rare)));
      ASSERT_EQ(0, std::memcmp(fast.cross.data(), reference.cross.data(), sizeof(fast.cross)));
      ASSERT_EQ(0, std::memcmp(fast.near.data(), reference.near.data(), sizeof(fast.near)));
      ASSERT_EQ(0, std::memcmp(fast.lower.data(), reference.lower.data(), sizeof(fast.lower)));
      ASSERT_EQ(0, std::memcmp(fast.phi.data(), reference.phi.data(), sizeof(fast.phi)));
      if (mayCross)
      {
        // clear is only meaningful (and only compared) where segments may cross.
        ASSERT_EQ(0, std::memcmp(fast.clear.data(), reference.clear.data(), sizeof(fast.clear)))
          << "trial " << trial;
      }
      for (int l = 0; l < hair::kSurfaceLanes; ++l)
      {
        // lower bounds the distance outside (0 inside: what growth skips nodes by), and is not
        // always 0.
        const auto i = static_cast<std::size_t>(l);
        ASSERT_LE(reference.lower[i], std::max(distance[i], 0.0f) + 1e-4f)
          << "trial " << trial << " lane " << l;
        boundedLanes += reference.lower[i] > 0.5f * distance[i] ? 1 : 0;
        // Nearer than the field's error bound but beyond the target: grid points along the way
        // out settled it, without the rare path.
        const float error = hair::fieldErrorBound(view_.voxel);
        certifiedLanes +=
          reference.phi[i] >= g.target[i] && reference.phi[i] < error && reference.near[i] == 0.0f
          ? 1
          : 0;
        rareLanes += reference.rare[static_cast<std::size_t>(l)] > 0.0f ? 1 : 0;
        crossLanes += reference.cross[static_cast<std::size_t>(l)] > 0.0f ? 1 : 0;
      }
    }
  }
  // Both outcomes were exercised, so the comparison covered the paths that matter.
  EXPECT_GT(rareLanes, 1000);
  EXPECT_GT(boundedLanes, 1000);
  EXPECT_GT(certifiedLanes, 100);
  EXPECT_GT(crossLanes, 100);
  EXPECT_LT(rareLanes, 2 * 4000 * hair::kSurfaceLanes - 1000);
}

TEST_F(SurfaceProbeTest, PairEqualsItsTwoGroupsBitForBit)
{
  // A strand group's two halves in one pass (AVX-512 where the CPU has it) against each half
  // alone, with either half allowed to cross: the same outputs, bit for bit.
  constexpr int kPair = 2 * hair::kSurfaceLanes;
  std::mt19937 rng(13);
  std::uniform_real_distribution<float> angle(0.0f, 6.2831853f);
  std::uniform_real_distribution<float> depth(-4.0f, 12.0f);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  int rare = 0;
  for (int trial = 0; trial < 4000; ++trial)
  {
    std::array<float, kPair> x{}, y{}, z{}, target{}, step{}, clearBefore{};
    for (int l = 0; l < kPair; ++l)
    {
      const float d = trial % 2 == 0 ? depth(rng) : (unit(rng) * 10.0f - 1.5f) * view_.voxel;
      const glm::vec3 p = atDistance(d, angle(rng), angle(rng));
      const auto i = static_cast<std::size_t>(l);
      x[i] = p.x;
      y[i] = p.y;
      z[i] = p.z;
      target[i] = unit(rng) * 2.0f * view_.voxel;
      step[i] = unit(rng) * 6.0f * view_.voxel;
      clearBefore[i] = unit(rng) * 3.0f * view_.voxel;
    }
    const int crossing = trial % 4; // bit h: half h may cross
    std::array<std::array<float, kPair>, 6> pair{};
    std::array<std::array<float, kPair>, 6> halves{};
    const auto lanes = [&](std::array<std::array<float, kPair>, 6>& out, int h)
    {
      const auto o = static_cast<std::size_t>(h * hair::kSurfaceLanes);
      hair::SurfaceProbeLanes in;
      in.x = x.data() + o;
      in.y = y.data() + o;
      in.z = z.data() + o;
      in.target = target.data() + o;
      in.step = step.data() + o;
      in.clearBefore = clearBefore.data() + o;
      in.fieldError = hair::fieldErrorBound(view_.voxel);
      in.crossingMinimum = 1.5f * view_.voxel;
      in.mayCrossAny = (crossing >> h & 1) != 0;
      in.clear = out[0].data() + o;
      in.rare = out[1].data() + o;
      in.cross = out[2].data() + o;
      in.near = out[3].data() + o;
      in.lower = out[4].data() + o;
      in.phi = out[5].data() + o;
      return in;
    };
    const bool both = hair::probeSurfaceLanePair(view_, lanes(pair, 0), lanes(pair, 1));
    const bool first = hair::probeSurfaceLanesReference(view_, lanes(halves, 0));
    const bool second = hair::probeSurfaceLanesReference(view_, lanes(halves, 1));
    ASSERT_EQ(both, first || second) << "trial " << trial;
    for (std::size_t k = 1; k < pair.size(); ++k)
    {
      ASSERT_EQ(0, std::memcmp(pair[k].data(), halves[k].data(), sizeof(pair[k])))
        << "trial " << trial << " output " << k;
    }
    for (int h = 0; h < 2; ++h)
    {
      // clear is only meaningful (and only compared) where segments may cross.
      const auto o = static_cast<std::size_t>(h * hair::kSurfaceLanes);
      ASSERT_TRUE((crossing >> h & 1) == 0 ||
        std::memcmp(
          pair[0].data() + o, halves[0].data() + o, sizeof(float) * hair::kSurfaceLanes) == 0)
        << "trial " << trial << " half " << h;
    }
    for (const float r : halves[1])
    {
      rare += r > 0.0f ? 1 : 0;
    }
  }
  EXPECT_GT(rare, 1000);
}

TEST_F(SurfaceProbeTest, CellMasksHoldEveryCellWhoseSampleTheySkip)
{
  // Where a mask leaves a cell out, the sample there is what the fast paths assume without
  // reading it: exactly the outer band's value, or not negative. Both masks hold some cells and
  // leave others out, on both sides of the surface.
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> angle(0.0f, 6.2831853f);
  std::uniform_real_distribution<float> depth(-3.0f, 6.0f);
  const auto cellOf = [this](const glm::vec3& p, int axis)
  {
    const std::array<float, 3> o{ view_.origin.x, view_.origin.y, view_.origin.z };
    const std::array<int, 3> n{ view_.nx, view_.ny, view_.nz };
    const auto a = static_cast<std::size_t>(axis);
    const float g = std::clamp((p[axis] - o[a]) * view_.inverseVoxel, 0.0f, float(n[a] - 1));
    return std::min(static_cast<int>(g), n[a] - 2);
  };
  std::array<int, 4> seen{};
  for (int trial = 0; trial < 200000; ++trial)
  {
    const glm::vec3 p = atDistance(depth(rng) * view_.voxel, angle(rng), angle(rng));
    const int i = cellOf(p, 0);
    const int j = cellOf(p, 1);
    const int k = cellOf(p, 2);
    const float phi = hair::sampleDistanceField(view_, p.x, p.y, p.z);
    const bool band = hair::cellMasked(view_, view_.bandCells, i, j, k);
    const bool inside = hair::cellMasked(view_, view_.insideCells, i, j, k);
    if (!band)
    {
      ASSERT_EQ(phi, view_.bandOutside) << "trial " << trial;
    }
    if (!inside)
    {
      ASSERT_GE(phi, 0.0f) << "trial " << trial;
    }
    ++seen[static_cast<std::size_t>((band ? 1 : 0) + (inside ? 2 : 0))];
  }
  EXPECT_GT(seen[0], 1000); // beyond the band
  EXPECT_GT(seen[1], 1000); // in the band, outside
  EXPECT_GT(seen[3], 1000); // at or inside the skin
  EXPECT_EQ(seen[2], 0);    // a negative corner is in the band
}

TEST_F(SurfaceProbeTest, RingsBoundTheDistanceAndFloorsBoundTheSample)
{
  // The ring of a point's group bounds its exact distance to the torus from below, off the grid
  // too; a few voxels out it already says more than the block bound, which is 0 there.
  ASSERT_NE(view_.rings, nullptr);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> angle(0.0f, 6.2831853f);
  std::uniform_real_distribution<float> depth(0.0f, 80.0f);
  int tighter = 0;
  int looser = 0;
  int aboveInside = 0;
  for (int trial = 0; trial < 200000; ++trial)
  {
    const float d = depth(rng) * view_.voxel;
    const glm::vec3 p = atDistance(d, angle(rng), angle(rng));
    const float exact =
      std::hypot(std::hypot(p.x, p.z) - 8.0f, p.y) - 3.0f; // the torus's own distance
    const int code = view_.rings[hair::ringIndexDistanceField(view_, p.x, p.y, p.z)];
    const int ring = hair::ringOfCode(code);
    const float bound = hair::offGridBoundDistanceField(
      view_, hair::ringBoundDistanceField(view_, ring), p.x, p.y, p.z);
    ASSERT_LE(bound, std::max(exact, 0.0f) + 1e-5f) << "trial " << trial << " ring " << ring;
    const float far = hair::farBoundDistanceField(view_, p.x, p.y, p.z);
    tighter += ring < hair::kRingCap && bound > far + view_.voxel ? 1 : 0;
    looser += ring < hair::kRingCap && bound < far ? 1 : 0;
    if (exact < hair::fieldErrorBound(view_.voxel))
    {
      ASSERT_EQ(ring, 0) << "trial " << trial; // at the skin: a group of the band
    }
    if (ring == 0)
    {
      // No sample in a group of the band goes below its floor, and floors say something.
      const float floor = hair::groupFloorDistanceField(view_, code);
      ASSERT_GE(hair::sampleDistanceField(view_, p.x, p.y, p.z), floor) << "trial " << trial;
      aboveInside += floor > 0.0f ? 1 : 0;
    }
  }
  EXPECT_GT(tighter, 10000);
  EXPECT_EQ(looser, 0);
  EXPECT_GT(aboveInside, 1000);
}

TEST_F(SurfaceProbeTest, CellMasksAreTheCellsCornersExactly)
{
  // Every cell of the grid against its eight corners: a band bit where a corner is not at the
  // outer band, an inside bit where one is negative (the far outside and the deep inside, which
  // the masks fill block by block, included).
  int band = 0;
  int inside = 0;
  for (int k = 0; k + 1 < view_.nz; ++k)
  {
    for (int j = 0; j + 1 < view_.ny; ++j)
    {
      for (int i = 0; i + 1 < view_.nx; ++i)
      {
        bool anyBand = false;
        bool anyInside = false;
        for (int c = 0; c < 8; ++c)
        {
          const float v =
            view_.values[((k + (c >> 2)) * view_.ny + j + ((c >> 1) & 1)) * view_.nx + i + (c & 1)];
          anyBand = anyBand || v != view_.bandOutside;
          anyInside = anyInside || v < 0.0f;
        }
        ASSERT_EQ(hair::cellMasked(view_, view_.bandCells, i, j, k), anyBand)
          << i << " " << j << " " << k;
        ASSERT_EQ(hair::cellMasked(view_, view_.insideCells, i, j, k), anyInside)
          << i << " " << j << " " << k;
        band += anyBand ? 1 : 0;
        inside += anyInside ? 1 : 0;
      }
    }
  }
  EXPECT_GT(inside, 10000); // the deep inside too
  EXPECT_GT(band, inside);
}

TEST_F(SurfaceProbeTest, RingsAreTheChessboardDistanceToTheBandsGroups)
{
  // The two-pass chamfer against a brute-force search over every group of the band.
  const int rx = view_.rx;
  const int ry = view_.ry;
  const int rz = view_.rz;
  std::vector<std::array<int, 3>> band;
  for (int z = 0; z < rz; ++z)
  {
    for (int y = 0; y < ry; ++y)
    {
      for (int x = 0; x < rx; ++x)
      {
        bool hasBandCell = false;
        for (int c = 0; c < 8; ++c)
        {
          const int i = 2 * x + (c & 1);
          const int j = 2 * y + ((c >> 1) & 1);
          const int k = 2 * z + (c >> 2);
          hasBandCell = hasBandCell ||
            (i + 1 < view_.nx && j + 1 < view_.ny && k + 1 < view_.nz &&
              hair::cellMasked(view_, view_.bandCells, i, j, k));
        }
        const bool seed = hair::ringOfCode(view_.rings[(z * ry + y) * rx + x]) == 0;
        ASSERT_EQ(seed, hasBandCell) << x << " " << y << " " << z; // the band's groups
        if (seed)
        {
          band.push_back({ x, y, z });
        }
      }
    }
  }
  ASSERT_GT(band.size(), 100u);
  std::mt19937 rng(9);
  int seen = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    const std::array<int, 3> g{ std::uniform_int_distribution<int>(0, rx - 1)(rng),
      std::uniform_int_distribution<int>(0, ry - 1)(rng),
      std::uniform_int_distribution<int>(0, rz - 1)(rng) };
    int nearest = hair::kRingCap;
    for (const auto& b : band)
    {
      nearest = std::min(
        nearest, std::max({ std::abs(b[0] - g[0]), std::abs(b[1] - g[1]), std::abs(b[2] - g[2]) }));
    }
    ASSERT_EQ(hair::ringOfCode(view_.rings[(g[2] * ry + g[1]) * rx + g[0]]), nearest)
      << "trial " << trial;
    seen += nearest > 0 && nearest < hair::kRingCap ? 1 : 0;
  }
  EXPECT_GT(seen, 50);
}

TEST_F(SurfaceProbeTest, SegmentCrossingEqualsTheSampleBySampleWalk)
{
  // Segments of every length up to 16 pieces through, along and far from the tube, including the
  // hole of the torus (both ends outside, the middle inside: the thin-part case).
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> angle(0.0f, 6.2831853f);
  std::uniform_real_distribution<float> depth(-2.0f, 8.0f);
  std::uniform_int_distribution<int> pieces(2, 16);
  int hits = 0;
  int misses = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    const glm::vec3 a = atDistance(depth(rng), angle(rng), angle(rng));
    const glm::vec3 b = trial % 3 == 0
      ? atDistance(depth(rng), angle(rng), angle(rng))
      : a + glm::vec3(angle(rng) - 3.1f, angle(rng) - 3.1f, angle(rng) - 3.1f);
    const int n = pieces(rng);
    const int fast = hair::firstInsideOnSegment(view_, a, b, n);
    const int reference = hair::firstInsideOnSegmentReference(view_, a, b, n);
    ASSERT_EQ(fast, reference) << "trial " << trial;
    (reference > 0 ? hits : misses) += 1;
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(misses, 1000);
}

TEST_F(SurfaceProbeTest, SegmentsWalkedTogetherEqualEachWalkedAlone)
{
  // Batches of every size from 0 to 40 (more than one pass of the batched walk), the segments as
  // in the test above: each entry equals the reference walk of its own segment.
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> angle(0.0f, 6.2831853f);
  std::uniform_real_distribution<float> depth(-2.0f, 8.0f);
  std::uniform_int_distribution<int> pieces(2, 16);
  int hits = 0;
  int misses = 0;
  for (int trial = 0; trial < 400; ++trial)
  {
    std::vector<hair::SegmentWalk> walks(static_cast<std::size_t>(trial % 41));
    for (hair::SegmentWalk& walk : walks)
    {
      walk.previous = atDistance(depth(rng), angle(rng), angle(rng));
      walk.q = walk.previous + glm::vec3(angle(rng) - 3.1f, angle(rng) - 3.1f, angle(rng) - 3.1f);
      walk.pieces = pieces(rng);
    }
    std::vector<int> entries(walks.size(), -7);
    hair::firstInsideOnSegments(view_, walks, entries);
    for (std::size_t w = 0; w < walks.size(); ++w)
    {
      const int reference =
        hair::firstInsideOnSegmentReference(view_, walks[w].previous, walks[w].q, walks[w].pieces);
      ASSERT_EQ(entries[w], reference) << "trial " << trial << ", walk " << w;
      (reference > 0 ? hits : misses) += 1;
    }
  }
  EXPECT_GT(hits, 500);
  EXPECT_GT(misses, 500);
  // Fewer entries than walks is refused, not written past.
  std::vector<hair::SegmentWalk> two(2);
  std::vector<int> one(1);
  EXPECT_THROW(hair::firstInsideOnSegments(view_, two, one), hair::Error);
}

TEST_F(SurfaceProbeTest, NodesInsideAreRareAndDistantOnesAreNot)
{
  Group inside;
  Group distant;
  for (int l = 0; l < hair::kSurfaceLanes; ++l)
  {
    const auto i = static_cast<std::size_t>(l);
    const glm::vec3 p =
      atDistance(-1.0f, 0.7f * static_cast<float>(l), 0.4f * static_cast<float>(l));
    const glm::vec3 q =
      atDistance(6.0f, 0.7f * static_cast<float>(l), 0.4f * static_cast<float>(l));
    inside.x[i] = p.x;
    inside.y[i] = p.y;
    inside.z[i] = p.z;
    distant.x[i] = q.x;
    distant.y[i] = q.y;
    distant.z[i] = q.z;
    inside.target[i] = distant.target[i] = 0.1f;
    inside.step[i] = distant.step[i] = 0.5f * view_.voxel; // too short to cross anything
  }
  const Result in = probe(view_, inside, false, false);
  const Result out = probe(view_, distant, false, false);
  EXPECT_TRUE(in.anyRare);
  EXPECT_FALSE(out.anyRare);
  for (int l = 0; l < hair::kSurfaceLanes; ++l)
  {
    EXPECT_EQ(in.rare[static_cast<std::size_t>(l)], 1.0f) << "lane " << l;
    EXPECT_EQ(out.rare[static_cast<std::size_t>(l)], 0.0f) << "lane " << l;
  }
}
} // namespace

TEST_F(SurfaceProbeTest, BlockBoundsOfAGroupEqualEachPointsBound)
{
  // Points around the tube, in the hole and beyond the field's box: every table, bit for bit.
  std::mt19937 rng(13);
  std::uniform_real_distribution<float> angle(0.0f, 6.2831853f);
  std::uniform_real_distribution<float> depth(-2.0f, 12.0f);
  const float* tables[3] = { view_.far, view_.thin, view_.rootThin };
  int positive = 0;
  for (int trial = 0; trial < 500; ++trial)
  {
    std::array<float, hair::kBlockBoundLanes> x{}, y{}, z{}, bounds{};
    for (int l = 0; l < hair::kBlockBoundLanes; ++l)
    {
      const glm::vec3 q = atDistance(depth(rng), angle(rng), angle(rng));
      x[l] = q.x;
      y[l] = q.y;
      z[l] = q.z;
    }
    for (const float* table : tables)
    {
      ASSERT_NE(table, nullptr);
      hair::blockBounds(view_, table, x.data(), y.data(), z.data(), bounds.data());
      for (int l = 0; l < hair::kBlockBoundLanes; ++l)
      {
        const float reference = hair::blockBoundDistanceField(view_, table, x[l], y[l], z[l]);
        ASSERT_EQ(0, std::memcmp(&bounds[l], &reference, sizeof(float))) << trial << " " << l;
        positive += reference > 0.0f && reference < 1e30f ? 1 : 0;
      }
    }
  }
  EXPECT_GT(positive, 1000); // far from the skin and beyond the box, not only zeros
}
