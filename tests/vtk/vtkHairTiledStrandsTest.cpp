// vtkHairTiledStrands: chunks cover every tile once, a regrown tile rebuilds only its chunk, the
// preview keeps every n-th strand; vtkHairStrandSource's tile selection and stride.
#include "vtkHairTiledStrands.h"
#include "TestScenes.h"
#include "vtkHairStrandSource.h"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <set>

namespace
{
constexpr int kNodes = 4;

/// 8 × 8 tiles; tile t holds t % 5 strands (some empty), plus 2 single strands.
hair::Groom makeGroom()
{
  hair::Groom groom(kNodes, 8, 8, 16);
  for (std::size_t t = 0; t + 1 < groom.tileCount(); ++t)
  {
    for (std::size_t s = 0; s < t % 5; ++s)
    {
      const float x = static_cast<float>(t);
      const float y = static_cast<float>(s);
      follicle::test::addStraightStrand(
        groom.tile(t), kNodes, { x, y, 0 }, { 0, 0, 1 }, 1.0f, { 0.5f, 0.2f, 0.1f }, 0);
    }
  }
  for (int i = 0; i < 2; ++i)
  {
    follicle::test::addStraightStrand(groom.tile(groom.singleStrandTileIndex()),
      kNodes,
      { -1.0f, static_cast<float>(i), 0 },
      { 0, 1, 0 },
      1.0f,
      { 1, 1, 1 },
      0);
  }
  return groom;
}
} // namespace

TEST(VtkHairStrandSource, SelectedTilesAndStride)
{
  const hair::Groom groom = makeGroom();
  vtkNew<vtkHairStrandSource> source;
  source->SetGroom(&groom);
  source->SetTiles({ 4, 9, 64 });
  source->Update();
  // Tiles 4 and 9 hold 4 strands each; 64 is the single-strand tile (2).
  EXPECT_EQ(source->GetOutput()->GetNumberOfCells(), 10);
  EXPECT_EQ(source->GetOutput()->GetNumberOfPoints(), 10 * kNodes);
  source->SetStrandStride(3);
  source->Update();
  // Strands 0 and 3 of each 4-strand tile, strand 0 of the single strands.
  EXPECT_EQ(source->GetOutput()->GetNumberOfCells(), 2 + 2 + 1);
  double p[3];
  source->GetOutput()->GetPoint(kNodes, p); // the second kept strand: tile 4's strand 3
  EXPECT_EQ(p[0], 4.0);
  EXPECT_EQ(p[1], 3.0);
  source->SetAllTiles();
  source->SetStrandStride(1);
  source->Update();
  EXPECT_EQ(source->GetOutput()->GetNumberOfCells(), static_cast<vtkIdType>(groom.strandCount()));
}

TEST(VtkHairTiledStrands, ChunksCoverEveryTileOnceAndAllStrands)
{
  const hair::Groom groom = makeGroom();
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkHairTiledStrands> strands;
  strands->SetChunkCount(6);
  strands->SetGroom(&groom, renderer);
  ASSERT_GE(strands->GetNumberOfChunks(), 4);
  EXPECT_LE(strands->GetNumberOfChunks(), 8);
  // Every chunk is a part of the renderer (full and preview actors).
  EXPECT_EQ(renderer->GetActors()->GetNumberOfItems(), 2 * strands->GetNumberOfChunks());
  strands->UpdateChunks();
  EXPECT_EQ(strands->GetShownPoints(), static_cast<long long>(groom.nodeCount()));
  std::set<std::size_t> chunks;
  for (std::size_t t = 0; t < groom.tileCount(); ++t)
  {
    chunks.insert(strands->ChunkOfTile(t));
  }
  EXPECT_EQ(chunks.size(), static_cast<std::size_t>(strands->GetNumberOfChunks()));
  // The single strands are a chunk of their own.
  const std::size_t single = strands->ChunkOfTile(groom.singleStrandTileIndex());
  for (std::size_t t = 0; t + 1 < groom.tileCount(); ++t)
  {
    EXPECT_NE(strands->ChunkOfTile(t), single);
  }
}

TEST(VtkHairTiledStrands, ARegrownTileRebuildsOnlyItsChunk)
{
  hair::Groom groom = makeGroom();
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkHairTiledStrands> strands;
  strands->SetChunkCount(8);
  strands->SetGroom(&groom, renderer);
  const long long all = strands->UpdateChunks();
  EXPECT_EQ(all, static_cast<long long>(groom.nodeCount()));
  EXPECT_EQ(strands->UpdateChunks(), 0); // nothing changed: nothing rebuilt
  // Tile 13 gains a strand.
  follicle::test::addStraightStrand(
    groom.tile(13), kNodes, { 99, 0, 0 }, { 0, 0, 1 }, 1.0f, { 1, 0, 0 }, 0);
  strands->TilesChanged({ 13 });
  const std::size_t chunk = strands->ChunkOfTile(13);
  const long long rebuilt = strands->UpdateChunks();
  EXPECT_EQ(rebuilt, // evaluated after the update above
    strands->GetChunkSource(chunk, false)->GetOutput()->GetNumberOfPoints());
  EXPECT_LT(rebuilt, all / 2);
  EXPECT_EQ(strands->GetShownPoints(), static_cast<long long>(groom.nodeCount()));
}

TEST(VtkHairTiledStrands, PreviewShowsEveryNthStrandAndDefersTheFullRebuild)
{
  hair::Groom groom = makeGroom();
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkHairTiledStrands> strands;
  strands->SetPreviewStride(2);
  strands->SetGroom(&groom, renderer);
  strands->UpdateChunks();
  strands->SetPreview(true);
  strands->UpdateChunks();
  long long expected = 0;
  for (const hair::StrandTile& tile : groom.tiles())
  {
    expected += static_cast<long long>((tile.strandCount() + 1) / 2) * kNodes;
  }
  EXPECT_EQ(strands->GetShownPoints(), expected);
  follicle::test::addStraightStrand(
    groom.tile(3), kNodes, { 7, 7, 0 }, { 0, 0, 1 }, 1.0f, { 1, 0, 0 }, 0);
  strands->TilesChanged({ 3 });
  const long long whilePainting = strands->UpdateChunks();
  EXPECT_EQ(whilePainting,
    strands->GetChunkSource(strands->ChunkOfTile(3), true)->GetOutput()->GetNumberOfPoints());
  strands->SetPreview(false);
  // The full chunk changed meanwhile: it is rebuilt now, once.
  const long long released = strands->UpdateChunks();
  EXPECT_EQ(released,
    strands->GetChunkSource(strands->ChunkOfTile(3), false)->GetOutput()->GetNumberOfPoints());
  EXPECT_EQ(strands->UpdateChunks(), 0);
}

// A thickness map's widths reach the app's chunked view (issue 15): every chunk's source, full
// and preview, carries the Width array wherever it holds map strands, each map node a positive
// width; single strands have none of their own (0, or no array in a chunk of them alone).
TEST(VtkHairTiledStrands, ChunksCarryTheThicknessMapsWidths)
{
  hair::Groom groom = makeGroom();
  std::size_t mapNodes = 0;
  for (std::size_t t = 0; t < groom.tileCount(); ++t)
  {
    hair::StrandTile& tile = groom.tile(t);
    if (t != groom.singleStrandTileIndex())
    {
      tile.widths.assign(
        tile.strandCount(), glm::vec2(0.1f + 0.001f * static_cast<float>(t), 0.5f));
      mapNodes += tile.nodes.size();
    }
  }
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkHairTiledStrands> strands;
  strands->SetChunkCount(8);
  strands->SetPreviewStride(2);
  strands->SetGroom(&groom, renderer);
  strands->UpdateChunks();
  strands->SetPreview(true);
  strands->UpdateChunks();
  for (const bool preview : { false, true })
  {
    std::size_t widthNodes = 0;
    std::size_t zeroNodes = 0;
    for (int c = 0; c < strands->GetNumberOfChunks(); ++c)
    {
      vtkPolyData* data =
        strands->GetChunkSource(static_cast<std::size_t>(c), preview)->GetOutput();
      if (data->GetNumberOfPoints() == 0)
      {
        continue;
      }
      vtkDataArray* widths = data->GetPointData()->GetArray(follicle::strand_arrays::kWidth);
      if (!widths) // a chunk of single strands alone carries no widths
      {
        zeroNodes += static_cast<std::size_t>(data->GetNumberOfPoints());
        continue;
      }
      ASSERT_EQ(widths->GetNumberOfTuples(), data->GetNumberOfPoints());
      for (vtkIdType i = 0; i < widths->GetNumberOfTuples(); ++i)
      {
        (widths->GetTuple1(i) > 0.0 ? widthNodes : zeroNodes) += 1;
      }
    }
    if (!preview)
    {
      EXPECT_EQ(widthNodes, mapNodes);
      EXPECT_EQ(zeroNodes, 2u * kNodes); // the two single strands
    }
    else
    {
      EXPECT_GT(widthNodes, 0u);
      EXPECT_LT(widthNodes, mapNodes);
    }
  }
}
