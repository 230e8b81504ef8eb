#include "vtkHairTiledStrands.h"

#include "vtkHairStrandActor.h"
#include "vtkHairStrandSource.h"

#include "hair/growth/Groom.h"

#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <numeric>

vtkStandardNewMacro(vtkHairTiledStrands);

vtkHairTiledStrands::vtkHairTiledStrands()
  : Appearance(vtkSmartPointer<vtkHairStrandActor>::New())
  , Shadow(vtkSmartPointer<vtkHairSelfShadow>::New())
{
}

vtkHairTiledStrands::~vtkHairTiledStrands()
{
  if (this->Renderer)
  {
    for (Chunk& chunk : this->Chunks)
    {
      this->Renderer->RemoveActor(chunk.Full.Actor);
      this->Renderer->RemoveActor(chunk.Reduced.Actor);
    }
  }
}

void vtkHairTiledStrands::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Chunks: " << this->Chunks.size() << "\n";
  os << indent << "ChunkCount: " << this->ChunkCount << "\n";
  os << indent << "Preview: " << this->Preview << "\n";
  os << indent << "PreviewStride: " << this->PreviewStride << "\n";
  os << indent << "Visible: " << this->Visible << "\n";
  os << indent << "LastUpdatedPoints: " << this->LastUpdatedPoints << "\n";
}

vtkHairTiledStrands::Part vtkHairTiledStrands::MakePart(int stride)
{
  Part part;
  part.Source = vtkSmartPointer<vtkHairStrandSource>::New();
  part.Source->SetGroom(this->Groom);
  part.Source->SetStrandStride(stride);
  part.Mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  part.Mapper->SetInputConnection(part.Source->GetOutputPort());
  part.Actor = vtkSmartPointer<vtkHairStrandActor>::New();
  part.Actor->SetMapper(part.Mapper);
  part.Actor->CopyAppearance(this->Appearance);
  part.Actor->SetSelfShadow(this->Shadow);
  if (stride == 1)
  {
    this->Shadow->AddCaster(part.Source); // the full chunks cast the shadow
  }
  part.Actor->PickableOff();
  if (this->Renderer)
  {
    this->Renderer->AddActor(part.Actor);
  }
  return part;
}

void vtkHairTiledStrands::SetGroom(const hair::Groom* groom, vtkRenderer* renderer)
{
  if (this->Renderer && this->Renderer != renderer)
  {
    for (Chunk& chunk : this->Chunks)
    {
      this->Renderer->RemoveActor(chunk.Full.Actor);
      this->Renderer->RemoveActor(chunk.Reduced.Actor);
    }
    this->Chunks.clear();
  }
  this->Groom = groom;
  this->Renderer = renderer;
  this->Layout();
}

void vtkHairTiledStrands::GroomChanged()
{
  this->Layout();
}

void vtkHairTiledStrands::SetChunkCount(int count)
{
  this->ChunkCount = std::max(1, count);
}

void vtkHairTiledStrands::Layout()
{
  std::vector<std::vector<std::size_t>> layout;
  const std::size_t tileCount = this->Groom ? this->Groom->tileCount() : 0;
  this->TileChunk.assign(tileCount, 0);
  if (tileCount > 0)
  {
    const std::size_t mapTiles = tileCount - 1;
    std::size_t strands = 0;
    for (std::size_t t = 0; t < mapTiles; ++t)
    {
      strands += this->Groom->tile(t).strandCount();
    }
    // An empty tile weighs a quarter of the mean, so bare regions split into chunks too.
    const double mean = std::max(
      1.0, static_cast<double>(strands) / static_cast<double>(std::max<std::size_t>(1, mapTiles)));
    const double emptyWeight = 0.25 * mean;
    double total = 0.0;
    for (std::size_t t = 0; t < mapTiles; ++t)
    {
      total += static_cast<double>(this->Groom->tile(t).strandCount()) + emptyWeight;
    }
    const double target = total / static_cast<double>(this->ChunkCount);
    double running = 0.0;
    std::vector<std::size_t> current;
    for (std::size_t t = 0; t < mapTiles; ++t)
    {
      current.push_back(t);
      running += static_cast<double>(this->Groom->tile(t).strandCount()) + emptyWeight;
      if (running >= target)
      {
        layout.push_back(std::move(current));
        current.clear();
        running = 0.0;
      }
    }
    if (!current.empty())
    {
      layout.push_back(std::move(current));
    }
    layout.push_back({ mapTiles }); // the single strands, placed and deleted one by one
  }
  // Reuse the existing parts (their actors are in the renderer already).
  while (this->Chunks.size() > layout.size())
  {
    Chunk& chunk = this->Chunks.back();
    if (this->Renderer)
    {
      this->Renderer->RemoveActor(chunk.Full.Actor);
      this->Renderer->RemoveActor(chunk.Reduced.Actor);
    }
    this->Chunks.pop_back();
  }
  this->Shadow->RemoveAllCasters();
  for (const Chunk& chunk : this->Chunks)
  {
    this->Shadow->AddCaster(chunk.Full.Source);
  }
  while (this->Chunks.size() < layout.size())
  {
    Chunk chunk;
    chunk.Full = this->MakePart(1);
    chunk.Reduced = this->MakePart(this->PreviewStride);
    this->Chunks.push_back(std::move(chunk));
  }
  for (std::size_t c = 0; c < layout.size(); ++c)
  {
    Chunk& chunk = this->Chunks[c];
    chunk.Tiles = layout[c];
    for (std::size_t t : chunk.Tiles)
    {
      this->TileChunk[t] = c;
    }
    for (Part* part : { &chunk.Full, &chunk.Reduced })
    {
      part->Source->SetGroom(this->Groom);
      part->Source->SetTiles(chunk.Tiles); // modifies the source: rebuilt at the next update
    }
  }
  this->UpdateVisibility();
  this->Modified();
}

void vtkHairTiledStrands::TilesChanged(const std::vector<std::size_t>& tiles)
{
  std::vector<std::size_t> chunks;
  for (std::size_t t : tiles)
  {
    if (t < this->TileChunk.size())
    {
      chunks.push_back(this->TileChunk[t]);
    }
  }
  std::sort(chunks.begin(), chunks.end());
  chunks.erase(std::unique(chunks.begin(), chunks.end()), chunks.end());
  for (std::size_t c : chunks)
  {
    this->Chunks[c].Full.Source->GroomChanged();
    this->Chunks[c].Reduced.Source->GroomChanged();
  }
  if (!chunks.empty())
  {
    this->Modified();
  }
}

void vtkHairTiledStrands::SetPreview(bool preview)
{
  if (this->Preview != preview)
  {
    this->Preview = preview;
    this->Shadow->SetFrozen(preview);
    this->UpdateVisibility();
    this->Modified();
  }
}

void vtkHairTiledStrands::SetPreviewStride(int stride)
{
  this->PreviewStride = std::max(1, stride);
  for (Chunk& chunk : this->Chunks)
  {
    chunk.Reduced.Source->SetStrandStride(this->PreviewStride);
  }
}

void vtkHairTiledStrands::SetVisibility(bool visible)
{
  if (this->Visible != visible)
  {
    this->Visible = visible;
    this->UpdateVisibility();
    this->Modified();
  }
}

void vtkHairTiledStrands::UpdateVisibility()
{
  for (Chunk& chunk : this->Chunks)
  {
    chunk.Full.Actor->SetVisibility(this->Visible && !this->Preview);
    chunk.Reduced.Actor->SetVisibility(this->Visible && this->Preview);
  }
}

void vtkHairTiledStrands::AppearanceChanged()
{
  for (Chunk& chunk : this->Chunks)
  {
    chunk.Full.Actor->CopyAppearance(this->Appearance);
    chunk.Reduced.Actor->CopyAppearance(this->Appearance);
  }
  this->Modified();
}

std::size_t vtkHairTiledStrands::ChunkOfTile(std::size_t tile) const
{
  return tile < this->TileChunk.size() ? this->TileChunk[tile] : 0;
}

vtkHairStrandSource* vtkHairTiledStrands::GetChunkSource(std::size_t i, bool preview) const
{
  if (i >= this->Chunks.size())
  {
    return nullptr;
  }
  return preview ? this->Chunks[i].Reduced.Source : this->Chunks[i].Full.Source;
}

long long vtkHairTiledStrands::UpdateChunks()
{
  long long rebuilt = 0;
  for (Chunk& chunk : this->Chunks)
  {
    Part& part = this->Preview ? chunk.Reduced : chunk.Full;
    vtkPolyData* before = part.Source->GetOutput();
    const vtkMTimeType stamp = before->GetMTime();
    part.Source->Update();
    vtkPolyData* after = part.Source->GetOutput();
    if (after->GetMTime() != stamp)
    {
      rebuilt += after->GetNumberOfPoints();
    }
  }
  this->LastUpdatedPoints = rebuilt;
  return rebuilt;
}

long long vtkHairTiledStrands::GetShownPoints() const
{
  long long points = 0;
  for (const Chunk& chunk : this->Chunks)
  {
    const Part& part = this->Preview ? chunk.Reduced : chunk.Full;
    points += part.Source->GetOutput()->GetNumberOfPoints();
  }
  return points;
}
