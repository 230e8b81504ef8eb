// vtkHairTiledStrands: chunks cover every tile once, a regrown tile rebuilds only its chunk, the
// preview keeps every n-th strand; vtkHairStrandSource's tile selection and stride.
#include "vtkHairTiledStrands.h"
#include "TestScenes.h"
#include "vtkHairStrandSource.h"

#include <gtest/gtest.h>

#include <vtkNew.h>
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
