#include "vtkHairStrandSource.h"
#include "TestScenes.h"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <sstream>
#include <vector>

namespace
{
constexpr int kNodes = 5;

/// Two map tiles holding 2 and 3 strands, and one single strand; all straight but one bent.
hair::Groom makeHandcraftedGroom()
{
  hair::Groom groom(kNodes, 2, 1, 4);
  using follicle::test::addStraightStrand;
  addStraightStrand(groom.tile(0), kNodes, { 0, 0, 0 }, { 0, 1, 0 }, 2.0f, { 1, 0, 0 }, 0);
  addStraightStrand(groom.tile(0), kNodes, { 1, 0, 0 }, { 1, 1, 0 }, 1.0f, { 0, 1, 0 }, 1);
  addStraightStrand(groom.tile(1), kNodes, { 0, 0, 1 }, { 0, 0, 1 }, 3.0f, { 0, 0, 1 }, 4);
  addStraightStrand(
    groom.tile(1), kNodes, { 2, 0, 0 }, { -1, 0, 0 }, 0.5f, { 0.5f, 0.5f, 0.5f }, 5);
  // A bent strand with unequal segments: tangents differ from node to node.
  hair::StrandTile& bent = groom.tile(1);
  for (const glm::vec3 p : { glm::vec3(0, 0, 0),
         glm::vec3(1, 0, 0),
         glm::vec3(1, 2, 0),
         glm::vec3(1, 2, 1),
         glm::vec3(3, 2, 1) })
  {
    bent.nodes.push_back(p + glm::vec3(5, 5, 5));
  }
  bent.colours.emplace_back(0.0f, 0.0f, 0.0f);
  bent.texels.push_back(6);
  bent.lengths.push_back(6.0f);
  addStraightStrand(groom.tile(groom.singleStrandTileIndex()),
    kNodes,
    { -1, -1, -1 },
    { 0, -1, 0 },
    1.0f,
    { 0.2f, 0.8f, 1.0f },
    hair::Groom::kSingleStrandTexel);
  return groom;
}

vtkPolyData* run(vtkHairStrandSource* source)
{
  source->Update();
  return source->GetOutput();
}
} // namespace

TEST(VtkHairStrandSource, CountsCellsAndPoints)
{
  const hair::Groom groom = makeHandcraftedGroom();
  ASSERT_EQ(groom.strandCount(), 6u);
  vtkNew<vtkHairStrandSource> source;
  source->SetGroom(&groom);
  vtkPolyData* output = run(source);
  EXPECT_EQ(output->GetNumberOfLines(), 6);
  EXPECT_EQ(output->GetNumberOfCells(), 6);
  EXPECT_EQ(output->GetNumberOfPoints(), 6 * kNodes);

  // Cell s holds the nodes of strand s, in tile order, root first.
  vtkNew<vtkIdList> ids;
  vtkIdType strand = 0;
  for (const hair::StrandTile& tile : groom.tiles())
  {
    for (std::size_t s = 0; s < tile.strandCount(); ++s, ++strand)
    {
      output->GetCellPoints(strand, ids);
      ASSERT_EQ(ids->GetNumberOfIds(), kNodes);
      for (int j = 0; j < kNodes; ++j)
      {
        double p[3];
        output->GetPoint(ids->GetId(j), p);
        const glm::vec3& expected = tile.nodes[s * kNodes + static_cast<std::size_t>(j)];
        EXPECT_FLOAT_EQ(static_cast<float>(p[0]), expected.x);
        EXPECT_FLOAT_EQ(static_cast<float>(p[1]), expected.y);
        EXPECT_FLOAT_EQ(static_cast<float>(p[2]), expected.z);
      }
    }
  }
  vtkDataArray* strandIds = output->GetCellData()->GetArray(follicle::strand_arrays::kStrandId);
  ASSERT_NE(strandIds, nullptr);
  for (vtkIdType s = 0; s < 6; ++s)
  {
    EXPECT_EQ(strandIds->GetTuple1(s), static_cast<double>(s));
  }
}

TEST(VtkHairStrandSource, TangentsAreUnitAndFollowTheStrand)
{
  const hair::Groom groom = makeHandcraftedGroom();
  vtkNew<vtkHairStrandSource> source;
  source->SetGroom(&groom);
  vtkPolyData* output = run(source);
  vtkDataArray* tangents = output->GetPointData()->GetArray(follicle::strand_arrays::kTangent);
  ASSERT_NE(tangents, nullptr);
  ASSERT_EQ(tangents->GetNumberOfComponents(), 3);
  const auto point = [&](vtkIdType i)
  {
    double p[3];
    output->GetPoint(i, p);
    return glm::dvec3(p[0], p[1], p[2]);
  };
  for (vtkIdType s = 0; s < 6; ++s)
  {
    for (vtkIdType j = 0; j < kNodes; ++j)
    {
      const vtkIdType i = s * kNodes + j;
      double t[3];
      tangents->GetTuple(i, t);
      const glm::dvec3 tangent(t[0], t[1], t[2]);
      EXPECT_NEAR(glm::length(tangent), 1.0, 1e-6) << "strand " << s << " node " << j;
      // Central differences inside, one-sided at the ends.
      const glm::dvec3 along = point(std::min<vtkIdType>(i + 1, s * kNodes + kNodes - 1)) -
        point(std::max(i - 1, s * kNodes));
      EXPECT_NEAR(glm::dot(tangent, glm::normalize(along)), 1.0, 1e-6)
        << "strand " << s << " node " << j;
    }
  }
  // The bent strand's last segment runs along +X.
  double last[3];
  tangents->GetTuple(4 * kNodes + kNodes - 1, last);
  EXPECT_NEAR(last[0], 1.0, 1e-6);
}

TEST(VtkHairStrandSource, StrandParameterRunsFromRootToTip)
{
  const hair::Groom groom = makeHandcraftedGroom();
  vtkNew<vtkHairStrandSource> source;
  source->SetGroom(&groom);
  vtkPolyData* output = run(source);
  vtkDataArray* parameter =
    output->GetPointData()->GetArray(follicle::strand_arrays::kStrandParameter);
  ASSERT_NE(parameter, nullptr);
  ASSERT_EQ(parameter->GetNumberOfComponents(), 1);
  for (vtkIdType s = 0; s < 6; ++s)
  {
    EXPECT_EQ(parameter->GetTuple1(s * kNodes), 0.0);
    EXPECT_EQ(parameter->GetTuple1(s * kNodes + kNodes - 1), 1.0);
    for (vtkIdType j = 1; j < kNodes; ++j)
    {
      EXPECT_GT(parameter->GetTuple1(s * kNodes + j), parameter->GetTuple1(s * kNodes + j - 1));
    }
  }
  // Straight strands with even spacing: j / (n − 1).
  EXPECT_NEAR(parameter->GetTuple1(2), 0.5, 1e-6);
  // The bent strand (segments 1, 2, 1, 2 of 6): arc length, not node index.
  EXPECT_NEAR(parameter->GetTuple1(4 * kNodes + 2), 0.5, 1e-6);
  EXPECT_NEAR(parameter->GetTuple1(4 * kNodes + 1), 1.0 / 6.0, 1e-6);
}

TEST(VtkHairStrandSource, ColoursAreTheStrandDisplayColoursInBytes)
{
  const hair::Groom groom = makeHandcraftedGroom();
  vtkNew<vtkHairStrandSource> source;
  source->SetGroom(&groom);
  vtkPolyData* output = run(source);
  auto* colours = vtkUnsignedCharArray::SafeDownCast(
    output->GetPointData()->GetArray(follicle::strand_arrays::kColour));
  ASSERT_NE(colours, nullptr);
  ASSERT_EQ(colours->GetNumberOfComponents(), 3);
  // Raw bytes rather than GetValue(): GCC's -Wnull-dereference fires inside VTK's inlined
  // GetValue even though its header is a system header.
  const unsigned char* bytes = colours->GetPointer(0);
  const auto rgb = [&](vtkIdType i)
  { return glm::ivec3(bytes[3 * i], bytes[3 * i + 1], bytes[3 * i + 2]); };
  for (vtkIdType j = 0; j < kNodes; ++j)
  {
    EXPECT_EQ(rgb(0 * kNodes + j), glm::ivec3(255, 0, 0));
    EXPECT_EQ(rgb(1 * kNodes + j), glm::ivec3(0, 255, 0));
    EXPECT_EQ(rgb(2 * kNodes + j), glm::ivec3(0, 0, 255));
    // Display colours go to bytes unchanged: 0.5 is 128 (lround(127.5)).
    EXPECT_EQ(rgb(3 * kNodes + j), glm::ivec3(128, 128, 128));
    EXPECT_EQ(rgb(4 * kNodes + j), glm::ivec3(0, 0, 0));
  }
}

TEST(VtkHairStrandSource, FollowsTheGroomWhenToldItChanged)
{
  hair::Groom groom = makeHandcraftedGroom();
  vtkNew<vtkHairStrandSource> source;
  EXPECT_EQ(run(source)->GetNumberOfPoints(), 0) << "no groom: empty output";
  source->SetGroom(&groom);
  EXPECT_EQ(run(source)->GetNumberOfCells(), 6);

  follicle::test::addStraightStrand(
    groom.tile(0), kNodes, { 3, 3, 3 }, { 0, 1, 0 }, 1.0f, { 1, 1, 1 }, 2);
  source->GroomChanged();
  EXPECT_EQ(run(source)->GetNumberOfCells(), 7);
  EXPECT_EQ(run(source)->GetNumberOfPoints(), 7 * kNodes);

  hair::Groom empty(kNodes, 1, 1, 4);
  source->SetGroom(&empty);
  EXPECT_EQ(run(source)->GetNumberOfCells(), 0);

  std::ostringstream printed;
  source->Print(printed);
  EXPECT_NE(printed.str().find("Strands: 0"), std::string::npos);
}

TEST(VtkHairStrandSource, DegenerateStrandsGetNoNaNs)
{
  hair::Groom groom(3, 1, 1, 4);
  hair::StrandTile& tile = groom.tile(0);
  // Root and second node coincide: the root borrows the next direction.
  for (const glm::vec3 p : { glm::vec3(0, 0, 0), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0) })
  {
    tile.nodes.push_back(p);
  }
  tile.colours.emplace_back(2.0f, -1.0f, std::nanf(""));
  tile.texels.push_back(0);
  tile.lengths.push_back(1.0f);
  vtkNew<vtkHairStrandSource> source;
  source->SetGroom(&groom);
  vtkPolyData* output = run(source);
  vtkDataArray* tangents = output->GetPointData()->GetArray(follicle::strand_arrays::kTangent);
  for (vtkIdType i = 0; i < 3; ++i)
  {
    double t[3];
    tangents->GetTuple(i, t);
    EXPECT_NEAR(t[1], 1.0, 1e-6) << i;
  }
  auto* colours = vtkUnsignedCharArray::SafeDownCast(
    output->GetPointData()->GetArray(follicle::strand_arrays::kColour));
  ASSERT_NE(colours, nullptr);
  const unsigned char* bytes = colours->GetPointer(0);
  EXPECT_EQ(bytes[0], 255);
  EXPECT_EQ(bytes[1], 0);
  EXPECT_EQ(bytes[2], 0);
}

TEST(VtkHairStrandSource, BuildsALargeGroom)
{
  // 100k strands × 16 nodes: every node and strand arrives, on the first build and on a rebuild
  // into the reused buffers. How fast is measured by bench_render (BM_PolyDataFirstBuild,
  // BM_PolyDataRebuild, the same size), never here.
  constexpr int nodes = 16;
  constexpr int strands = 100000;
  hair::Groom groom(nodes, 4, 4, 16);
  for (int s = 0; s < strands; ++s)
  {
    hair::StrandTile& tile = groom.tile(static_cast<std::size_t>(s % 16));
    const glm::vec3 root(static_cast<float>(s % 317), static_cast<float>(s / 317), 0.0f);
    follicle::test::addStraightStrand(tile,
      nodes,
      root,
      { 0.1f, 0.2f, 1.0f },
      1.0f,
      { 0.3f, 0.2f, 0.1f },
      static_cast<std::uint32_t>(s));
  }
  vtkNew<vtkHairStrandSource> source;
  source->SetGroom(&groom);
  for (int build = 0; build < 2; ++build)
  {
    source->GroomChanged();
    source->Update();
    vtkPolyData* out = source->GetOutput();
    EXPECT_EQ(out->GetNumberOfPoints(), vtkIdType{ strands } * nodes) << "build " << build;
    EXPECT_EQ(out->GetNumberOfLines(), vtkIdType{ strands }) << "build " << build;
  }
}

TEST(VtkHairStrandSource, RebuildReusesBuffersButNeverChangesKeptCopies)
{
  hair::Groom groom = makeHandcraftedGroom();
  vtkNew<vtkHairStrandSource> source;
  source->SetGroom(&groom);
  vtkPolyData* output = run(source);
  const void* tangentsBefore =
    output->GetPointData()->GetArray(follicle::strand_arrays::kTangent)->GetVoidPointer(0);
  const vtkCellArray* linesBefore = output->GetLines();

  // Same shape: buffers rewritten in place, and the new positions show.
  groom.tile(0).nodes[0] = glm::vec3(0.0f, -1.0f, 0.0f);
  source->GroomChanged();
  output = run(source);
  EXPECT_EQ(output->GetPointData()->GetArray(follicle::strand_arrays::kTangent)->GetVoidPointer(0),
    tangentsBefore);
  EXPECT_EQ(output->GetLines(), linesBefore);
  EXPECT_EQ(output->GetPoint(0)[1], -1.0);
  EXPECT_EQ(output->GetNumberOfCells(), 6);

  // Someone keeps a shallow copy: the next build must not touch it.
  vtkNew<vtkPolyData> kept;
  kept->ShallowCopy(output);
  groom.tile(0).nodes[0] = glm::vec3(0.0f, -2.0f, 0.0f);
  source->GroomChanged();
  output = run(source);
  EXPECT_EQ(output->GetPoint(0)[1], -2.0);
  EXPECT_EQ(kept->GetPoint(0)[1], -1.0);
  EXPECT_NE(output->GetPointData()->GetArray(follicle::strand_arrays::kTangent)->GetVoidPointer(0),
    kept->GetPointData()->GetArray(follicle::strand_arrays::kTangent)->GetVoidPointer(0));
  EXPECT_EQ(kept->GetNumberOfCells(), 6);

  // Another shape after reuse: cells rebuilt.
  follicle::test::addStraightStrand(
    groom.tile(1), kNodes, { 3, 3, 3 }, { 0, 1, 0 }, 1.0f, { 1, 1, 1 }, 7);
  source->GroomChanged();
  output = run(source);
  EXPECT_EQ(output->GetNumberOfCells(), 7);
  vtkNew<vtkIdList> ids;
  output->GetCellPoints(6, ids);
  EXPECT_EQ(ids->GetId(0), 6 * kNodes);
}

// The array names are also those of every .vtp strand file written so far: changing one would
// make old files read without it.
TEST(VtkHairStrandSource, ArrayNamesAreThoseOfTheFileFormat)
{
  namespace names = follicle::strand_arrays;
  EXPECT_STREQ(names::kColour, "Colour");
  EXPECT_STREQ(names::kTangent, "Tangent");
  EXPECT_STREQ(names::kStrandParameter, "StrandParameter");
  EXPECT_STREQ(names::kStrandId, "StrandId");
  EXPECT_STREQ(names::kLength, "Length");
  EXPECT_STREQ(names::kTexel, "Texel");
  EXPECT_STREQ(names::kStrandColour, "StrandColour");
}

TEST(VtkHairStrandSource, NoWidthArrayWithoutAThicknessMap)
{
  const hair::Groom groom = makeHandcraftedGroom();
  vtkNew<vtkHairStrandSource> source;
  source->SetGroom(&groom);
  EXPECT_EQ(run(source)->GetPointData()->GetArray(follicle::strand_arrays::kWidth), nullptr);
}

// A thickness map's widths (issue 15): each node as wide as its strand's taper asks, the root
// width at the root, root × tip share at the tip, linear in between; strands of a tile without
// widths (here the single strand) get 0. Also through a stride and a tile selection.
TEST(VtkHairStrandSource, WidthArrayFollowsTheTilesWidths)
{
  hair::Groom groom = makeHandcraftedGroom();
  const std::vector<glm::vec2> tile0 = { { 0.2f, 0.5f }, { 0.1f, 1.0f } };
  const std::vector<glm::vec2> tile1 = { { 0.4f, 0.25f }, { 0.3f, 0.1f }, { 0.05f, 0.0f } };
  groom.tile(0).widths = tile0;
  groom.tile(1).widths = tile1;
  std::vector<glm::vec2> expected = tile0;
  expected.insert(expected.end(), tile1.begin(), tile1.end());
  expected.emplace_back(0.0f, 0.0f); // the single strand: no width of its own

  vtkNew<vtkHairStrandSource> source;
  source->SetGroom(&groom);
  vtkPolyData* output = run(source);
  vtkDataArray* widths = output->GetPointData()->GetArray(follicle::strand_arrays::kWidth);
  ASSERT_NE(widths, nullptr);
  ASSERT_EQ(widths->GetNumberOfTuples(), output->GetNumberOfPoints());
  ASSERT_EQ(widths->GetNumberOfComponents(), 1);
  for (std::size_t s = 0; s < expected.size(); ++s)
  {
    const double root = expected[s].x;
    const double tip = expected[s].x * expected[s].y;
    for (int j = 0; j < kNodes; ++j)
    {
      const double t = static_cast<double>(j) / (kNodes - 1);
      EXPECT_NEAR(
        widths->GetTuple1(static_cast<vtkIdType>(s) * kNodes + j), root + (tip - root) * t, 1e-6)
        << "strand " << s << " node " << j;
    }
    EXPECT_FLOAT_EQ(static_cast<float>(widths->GetTuple1(static_cast<vtkIdType>(s) * kNodes)),
      static_cast<float>(root));
    EXPECT_FLOAT_EQ(
      static_cast<float>(widths->GetTuple1(static_cast<vtkIdType>(s) * kNodes + kNodes - 1)),
      static_cast<float>(tip));
  }

  // Tile 1 alone, every other strand: strands 0 and 2 of tile 1.
  source->SetTiles({ 1 });
  source->SetStrandStride(2);
  output = run(source);
  widths = output->GetPointData()->GetArray(follicle::strand_arrays::kWidth);
  ASSERT_NE(widths, nullptr);
  ASSERT_EQ(output->GetNumberOfPoints(), 2 * kNodes);
  EXPECT_FLOAT_EQ(static_cast<float>(widths->GetTuple1(0)), 0.4f);
  EXPECT_FLOAT_EQ(static_cast<float>(widths->GetTuple1(kNodes - 1)), 0.1f);
  EXPECT_FLOAT_EQ(static_cast<float>(widths->GetTuple1(kNodes)), 0.05f);
  EXPECT_FLOAT_EQ(static_cast<float>(widths->GetTuple1(2 * kNodes - 1)), 0.0f);

  // The single-strand tile alone carries no widths: no array.
  source->SetTiles({ groom.singleStrandTileIndex() });
  source->SetStrandStride(1);
  EXPECT_EQ(run(source)->GetPointData()->GetArray(follicle::strand_arrays::kWidth), nullptr);
}
