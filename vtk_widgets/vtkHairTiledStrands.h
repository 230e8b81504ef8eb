#pragma once
/**
 * @class vtkHairTiledStrands
 * @brief A groom drawn as chunks of tiles, each chunk its own strand source, mapper and actor,
 * so that regrowing a few tiles rebuilds and re-uploads only the chunks holding them.
 *
 * The chunks are runs of consecutive tiles laid out by strand count (about 1/ChunkCount of the
 * groom each, empty tiles counted as a little weight so that painting on bare skin does not
 * make one huge chunk), and the single-strand tile is a chunk of its own. Each chunk also has
 * a preview: every PreviewStride-th strand. With Preview on, only the previews are drawn —
 * what a view shows while the mouse paints — and the full chunks that changed meanwhile are
 * rebuilt once, when Preview goes off again.
 *
 * Every chunk actor takes the shading and width of GetAppearance() (call AppearanceChanged()
 * after changing it). In Marschner shading they all read one vtkHairSelfShadow cast by the full
 * chunks (GetSelfShadow()), so every strand shadows every other; while Preview is on it is
 * frozen (the strands being painted keep the last still frame's shadow).
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include "vtkHairStrandActor.h" // for GetAppearance

#include <vtkObject.h>
#include <vtkSmartPointer.h>

#include <cstddef>
#include <vector>

class vtkHairStrandSource;
class vtkPolyDataMapper;
class vtkRenderer;

namespace hair
{
class Groom;
}

class VTKHAIRWIDGETS_EXPORT vtkHairTiledStrands : public vtkObject
{
public:
  static vtkHairTiledStrands* New();
  // clang-format off
  vtkTypeMacro(vtkHairTiledStrands, vtkObject)
    // clang-format on
    void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The groom (not owned) and the renderer the chunk actors go into; lays the chunks out.
  void SetGroom(const hair::Groom* groom, vtkRenderer* renderer);
  /// The groom's strands all changed (a full regrow): lays the chunks out again.
  void GroomChanged();
  /// These tiles were regrown in place: their chunks will be rebuilt at the next update.
  void TilesChanged(const std::vector<std::size_t>& tiles);

  ///@{
  /// Draw only the previews (every PreviewStride-th strand), e.g. while the user paints.
  void SetPreview(bool preview);
  bool GetPreview() const { return this->Preview; }
  void SetPreviewStride(int stride);
  int GetPreviewStride() const { return this->PreviewStride; }
  ///@}

  ///@{
  /// Shows or hides every chunk.
  void SetVisibility(bool visible);
  bool GetVisibility() const { return this->Visible; }
  ///@}

  /// The actor whose shading and width settings every chunk copies.
  vtkHairStrandActor* GetAppearance() { return this->Appearance; }
  /// The hair's shadow on itself that every chunk actor reads.
  vtkHairSelfShadow* GetSelfShadow() { return this->Shadow; }
  void AppearanceChanged();

  /// How many strands the chunks are aimed to split into (default 64). Takes effect at the
  /// next layout (SetGroom or GroomChanged).
  void SetChunkCount(int count);

  int GetNumberOfChunks() const { return static_cast<int>(this->Chunks.size()); }
  /// The chunk holding tile @p tile.
  std::size_t ChunkOfTile(std::size_t tile) const;
  /// The source of chunk @p i, full or preview.
  vtkHairStrandSource* GetChunkSource(std::size_t i, bool preview) const;

  /**
   * Brings every shown chunk up to date now, as a render would, and returns the points that
   * had to be rebuilt (and so will be re-uploaded). Also kept as GetLastUpdatedPoints().
   */
  long long UpdateChunks();
  long long GetLastUpdatedPoints() const { return this->LastUpdatedPoints; }
  /// Points of what is shown now (the previews in preview mode).
  long long GetShownPoints() const;

protected:
  vtkHairTiledStrands();
  ~vtkHairTiledStrands() override;

private:
  vtkHairTiledStrands(const vtkHairTiledStrands&) = delete;
  void operator=(const vtkHairTiledStrands&) = delete;

  struct Part
  {
    vtkSmartPointer<vtkHairStrandSource> Source;
    vtkSmartPointer<vtkPolyDataMapper> Mapper;
    vtkSmartPointer<vtkHairStrandActor> Actor;
  };
  struct Chunk
  {
    std::vector<std::size_t> Tiles;
    Part Full;
    Part Reduced;
  };
  Part MakePart(int stride);
  void Layout();
  void UpdateVisibility();

  const hair::Groom* Groom = nullptr;
  vtkRenderer* Renderer = nullptr; // not owned: the renderer owns the actors it holds
  std::vector<Chunk> Chunks;
  std::vector<std::size_t> TileChunk;
  vtkSmartPointer<vtkHairStrandActor> Appearance;
  vtkSmartPointer<vtkHairSelfShadow> Shadow;
  bool Preview = false;
  bool Visible = true;
  int PreviewStride = 4;
  int ChunkCount = 64;
  long long LastUpdatedPoints = 0;
};
