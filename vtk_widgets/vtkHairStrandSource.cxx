#include "vtkHairStrandSource.h"

#include "hair/core/Parallel.h"
#include "hair/growth/Groom.h"
#include "hair/io/StrandIO.h"

#include <vtkAbstractArray.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedIntArray.h>

#include <glm/geometric.hpp>

#include <sys/mman.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkHairStrandSource);

namespace
{
// The node arrays are copied into VTK's point array with one memcpy per tile.
static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "glm::vec3 must be three packed floats");

/// A display colour in [0, 1] → 8 bits; out-of-range and NaN inputs are clamped, not wrapped.
unsigned char toByte(float value)
{
  const float c = std::isnan(value) ? 0.0f : std::clamp(value, 0.0f, 1.0f);
  return static_cast<unsigned char>(std::lround(c * 255.0f));
}

/**
 * Unit tangents of one strand: central differences inside, one-sided at the ends. A node whose
 * neighbours coincide has no direction of its own; it borrows its neighbour's so that shaders
 * never normalise a zero vector. Only a strand collapsed to a point gets zero tangents.
 */
void strandTangents(const glm::vec3* p, vtkIdType n, glm::vec3* t)
{
  if (n < 2)
  {
    std::fill(t, t + n, glm::vec3(0.0f));
    return;
  }
  vtkIdType firstValid = -1;
  for (vtkIdType j = 0; j < n; ++j)
  {
    const glm::vec3 d = p[std::min(j + 1, n - 1)] - p[std::max<vtkIdType>(j - 1, 0)];
    const float length = glm::length(d);
    if (length > 1e-20f && std::isfinite(length))
    {
      t[j] = d / length;
      if (firstValid < 0)
      {
        firstValid = j;
      }
    }
    else
    {
      t[j] = j > 0 ? t[j - 1] : glm::vec3(0.0f);
    }
  }
  if (firstValid > 0)
  {
    std::fill(t, t + firstValid, t[firstValid]);
  }
}

/// Normalised arc length; a strand of zero length falls back to the node index.
void strandParameters(const glm::vec3* p, vtkIdType n, float* s)
{
  if (n < 2)
  {
    std::fill(s, s + n, 0.0f);
    return;
  }
  s[0] = 0.0f;
  double total = 0.0;
  for (vtkIdType j = 1; j < n; ++j)
  {
    total += glm::length(p[j] - p[j - 1]);
    s[j] = static_cast<float>(total);
  }
  for (vtkIdType j = 1; j < n; ++j)
  {
    s[j] = total > 0.0 && std::isfinite(total) ? static_cast<float>(s[j] / total)
                                               : static_cast<float>(j) / static_cast<float>(n - 1);
  }
  // Exactly 1 at the tip, whatever the rounding of the running sum.
  s[n - 1] = 1.0f;
}
/**
 * Gives @p array @p values uninitialised values. Large buffers are 2 MiB aligned and advised
 * as transparent huge pages: the first build writes ~60 MB of fresh memory for 100k strands,
 * and on the test machines a 4 KiB page fault costs ~15 µs (80 MB: ~350 ms), a 2 MiB one about
 * as much as 512 of them together cost zeroing alone (80 MB: ~10 ms). VTK frees the buffer
 * with free(), which aligned_alloc memory allows. Small arrays take VTK's own allocation.
 */
template<typename Array>
void allocateValues(Array* array, vtkIdType values)
{
  using Value = typename Array::ValueType;
  constexpr std::size_t hugePage = std::size_t(2) << 20;
  const std::size_t bytes = static_cast<std::size_t>(values) * sizeof(Value);
  if (bytes < 2 * hugePage)
  {
    array->SetNumberOfValues(values);
    return;
  }
  const std::size_t rounded = (bytes + hugePage - 1) / hugePage * hugePage;
  void* memory = std::aligned_alloc(hugePage, rounded);
  if (!memory)
  {
    array->SetNumberOfValues(values); // let VTK report the failure its own way
    return;
  }
#ifdef MADV_HUGEPAGE
  // Advice only: where THP is off this changes nothing and the pages are 4 KiB.
  madvise(memory, rounded, MADV_HUGEPAGE);
#endif
  array->SetArray(static_cast<Value*>(memory), values, 0, Array::VTK_DATA_ARRAY_FREE);
}

/**
 * @p previous if only this source still holds it (so rewriting it in place cannot change data
 * anyone else kept), else a new array; sized to @p tuples × @p components either way. Reusing
 * the buffers matters: page-faulting fresh memory is most of a first build (allocateValues).
 */
template<typename Array>
vtkSmartPointer<Array> reuseOrNew(vtkSmartPointer<Array>& previous,
  vtkIdType tuples,
  int components,
  const char* name)
{
  const bool reusable = previous && previous->GetReferenceCount() == 1; // held by us alone
  if (!reusable)
  {
    previous = vtkSmartPointer<Array>::New();
  }
  vtkSmartPointer<Array> array = previous;
  array->SetName(name);
  if (!reusable || array->GetNumberOfComponents() != components ||
    array->GetNumberOfTuples() != tuples)
  {
    array->SetNumberOfComponents(components);
    allocateValues(array.Get(), tuples * components);
  }
  return array;
}

/// Cells of @p strands strands of @p nodes consecutive points each, as offsets + connectivity.
template<typename IdArray>
void setStrandCells(vtkCellArray* lines, vtkIdType strands, vtkIdType nodes)
{
  using Id = typename IdArray::ValueType;
  auto connectivity = vtkSmartPointer<IdArray>::New();
  auto offsets = vtkSmartPointer<IdArray>::New();
  allocateValues(connectivity.Get(), strands * nodes);
  allocateValues(offsets.Get(), strands + 1);
  Id* connectivityIds = connectivity->GetPointer(0);
  Id* offsetIds = offsets->GetPointer(0);
  offsetIds[strands] = static_cast<Id>(strands * nodes);
  constexpr vtkIdType chunk = 4096;
  hair::parallelFor(static_cast<std::size_t>((strands + chunk - 1) / chunk),
    0,
    [&](std::size_t chunkIndex)
    {
      const vtkIdType begin = static_cast<vtkIdType>(chunkIndex) * chunk;
      const vtkIdType end = std::min(begin + chunk, strands);
      for (vtkIdType s = begin; s < end; ++s)
      {
        offsetIds[s] = static_cast<Id>(s * nodes);
      }
      for (vtkIdType j = begin * nodes; j < end * nodes; ++j)
      {
        connectivityIds[j] = static_cast<Id>(j);
      }
    });
  lines->SetData(offsets, connectivity);
}
} // namespace

/// The arrays of the last output, kept for reuse (see reuseOrNew).
struct vtkHairStrandSource::BufferCache
{
  vtkSmartPointer<vtkFloatArray> Points;
  vtkSmartPointer<vtkUnsignedCharArray> Colours;
  vtkSmartPointer<vtkFloatArray> Tangents;
  vtkSmartPointer<vtkFloatArray> Parameters;
  vtkSmartPointer<vtkFloatArray> Widths;
  vtkSmartPointer<vtkIdTypeArray> StrandIds;
  vtkSmartPointer<vtkCellArray> Lines;
  vtkIdType NodesPerStrand = 0;
};

vtkHairStrandSource::~vtkHairStrandSource() = default;

vtkHairStrandSource::vtkHairStrandSource()
  : Buffers(std::make_unique<BufferCache>())
{
  this->SetNumberOfInputPorts(0);
}

void vtkHairStrandSource::SetGroom(const hair::Groom* groom)
{
  if (this->Groom != groom)
  {
    this->Groom = groom;
    this->Modified();
  }
}

void vtkHairStrandSource::SetTiles(std::vector<std::size_t> tiles)
{
  this->Tiles = std::move(tiles);
  this->Modified();
}

void vtkHairStrandSource::SetAllTiles()
{
  if (this->Tiles)
  {
    this->Tiles.reset();
    this->Modified();
  }
}

void vtkHairStrandSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Groom: " << static_cast<const void*>(this->Groom) << "\n";
  if (this->Groom)
  {
    os << indent << "Strands: " << this->Groom->strandCount() << "\n";
    os << indent << "NodesPerStrand: " << this->Groom->nodesPerStrand() << "\n";
    os << indent << "Tiles: " << this->Groom->tileCount() << "\n";
  }
  os << indent << "SelectedTiles: "
     << (this->Tiles ? std::to_string(this->Tiles->size()) : std::string("all")) << "\n";
  os << indent << "StrandStride: " << this->StrandStride << "\n";
  os << indent << "StrandAttributes: " << (this->StrandAttributes ? "on" : "off") << "\n";
}

namespace
{
/**
 * The per-strand arrays of a strand file, for @p tiles with every @p stride-th strand kept:
 * Length (float), Texel (unsigned int), StrandColour (float RGB, the exact colour) and RootUV
 * (float pair; NaN where the tile has none).
 */
void addStrandAttributes(vtkCellData* cells,
  const std::vector<const hair::StrandTile*>& tiles,
  std::size_t stride,
  vtkIdType strandCount)
{
  vtkNew<vtkFloatArray> lengths;
  lengths->SetName(follicle::strand_arrays::kLength);
  lengths->SetNumberOfValues(strandCount);
  vtkNew<vtkUnsignedIntArray> texels;
  texels->SetName(follicle::strand_arrays::kTexel);
  texels->SetNumberOfValues(strandCount);
  vtkNew<vtkFloatArray> colours;
  colours->SetName(follicle::strand_arrays::kStrandColour);
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(strandCount);
  vtkNew<vtkFloatArray> rootUvs;
  rootUvs->SetName(follicle::strand_arrays::kRootUv);
  rootUvs->SetNumberOfComponents(2);
  rootUvs->SetNumberOfTuples(strandCount);
  const float unknown = std::numeric_limits<float>::quiet_NaN();
  vtkIdType out = 0;
  for (const hair::StrandTile* tile : tiles)
  {
    const bool hasUvs = tile->rootUvs.size() == tile->strandCount();
    for (std::size_t s = 0; s < tile->strandCount(); s += stride, ++out)
    {
      lengths->SetValue(out, tile->lengths[s]);
      texels->SetValue(out, tile->texels[s]);
      const float rgb[3] = { tile->colours[s].x, tile->colours[s].y, tile->colours[s].z };
      colours->SetTypedTuple(out, rgb);
      const float uv[2] = { hasUvs ? tile->rootUvs[s].x : unknown,
        hasUvs ? tile->rootUvs[s].y : unknown };
      rootUvs->SetTypedTuple(out, uv);
    }
  }
  cells->AddArray(lengths);
  cells->AddArray(texels);
  cells->AddArray(colours);
  cells->AddArray(rootUvs);
}
} // namespace

int vtkHairStrandSource::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!output)
  {
    vtkErrorMacro("No output poly data.");
    return 0;
  }
  // The pipeline has emptied the output before calling us; the last run's arrays survive in
  // this->Buffers, and reuseOrNew() takes those that nobody else holds any more.
  output->Initialize();
  const hair::Groom* groom = this->Groom;
  if (!groom || groom->nodesPerStrand() <= 0)
  {
    if (this->StrandAttributes)
    {
      addStrandAttributes(output->GetCellData(), {}, 1, 0);
    }
    return 1;
  }

  const vtkIdType nodes = groom->nodesPerStrand();
  const auto allTiles = groom->tiles();
  std::vector<const hair::StrandTile*> tiles;
  if (this->Tiles)
  {
    tiles.reserve(this->Tiles->size());
    for (std::size_t t : *this->Tiles)
    {
      if (t < allTiles.size())
      {
        tiles.push_back(&allTiles[t]);
      }
    }
  }
  else
  {
    tiles.reserve(allTiles.size());
    for (const hair::StrandTile& tile : allTiles)
    {
      tiles.push_back(&tile);
    }
  }
  const auto stride = static_cast<std::size_t>(this->StrandStride);
  // Strands kept of a tile of n strands: indices 0, stride, 2 stride, ... below n.
  const auto kept = [stride](std::size_t n) { return (n + stride - 1) / stride; };
  vtkIdType strandCount = 0;
  for (const hair::StrandTile* tile : tiles)
  {
    // A tile whose node array does not match its strand count would make us read past its end.
    if (tile->nodes.size() != tile->strandCount() * static_cast<std::size_t>(nodes))
    {
      vtkErrorMacro("Groom tile holds " << tile->nodes.size() << " nodes for "
                                        << tile->strandCount() << " strands of " << nodes
                                        << " nodes.");
      return 0;
    }
    strandCount += static_cast<vtkIdType>(kept(tile->strandCount()));
  }
  const vtkIdType pointCount = strandCount * nodes;

  auto points = vtkSmartPointer<vtkPoints>::New();
  vtkSmartPointer<vtkFloatArray> pointArray =
    reuseOrNew(this->Buffers->Points, pointCount, 3, "Points");
  points->SetData(pointArray);
  auto* xyz = reinterpret_cast<glm::vec3*>(pointArray->GetPointer(0));

  // Per-strand colours, gathered so that the strand loop below need not know tiles; tiles are
  // copied in parallel, so that the fresh point buffer is also faulted in by every thread.
  std::vector<glm::vec3> linearColours(static_cast<std::size_t>(strandCount));
  // Each strand's root width and tip share where its tile has them (a thickness map); the
  // Width array exists only when some tile does. Strands without get (0, 0): no width of their
  // own (vtkHairStrandActor draws them at its LineWidth / WorldWidth).
  const bool anyWidths = std::any_of(tiles.begin(),
    tiles.end(),
    [](const hair::StrandTile* tile)
    { return tile->strandCount() > 0 && tile->widths.size() == tile->strandCount(); });
  std::vector<glm::vec2> strandWidths(anyWidths ? static_cast<std::size_t>(strandCount) : 0);
  {
    std::vector<vtkIdType> firstStrand(tiles.size() + 1, 0);
    for (std::size_t t = 0; t < tiles.size(); ++t)
    {
      firstStrand[t + 1] = firstStrand[t] + static_cast<vtkIdType>(kept(tiles[t]->strandCount()));
    }
    hair::parallelFor(tiles.size(),
      0,
      [&](std::size_t t)
      {
        const hair::StrandTile& tile = *tiles[t];
        if (tile.strandCount() == 0)
        {
          return;
        }
        if (anyWidths && tile.widths.size() == tile.strandCount())
        {
          vtkIdType out = firstStrand[t];
          for (std::size_t s = 0; s < tile.strandCount(); s += stride, ++out)
          {
            strandWidths[static_cast<std::size_t>(out)] = tile.widths[s];
          }
        }
        if (stride == 1)
        {
          std::memcpy(
            xyz + firstStrand[t] * nodes, tile.nodes.data(), tile.nodes.size() * sizeof(glm::vec3));
          std::copy(
            tile.colours.begin(), tile.colours.end(), linearColours.begin() + firstStrand[t]);
          return;
        }
        vtkIdType out = firstStrand[t];
        for (std::size_t s = 0; s < tile.strandCount(); s += stride, ++out)
        {
          std::memcpy(xyz + out * nodes,
            tile.nodes.data() + s * static_cast<std::size_t>(nodes),
            static_cast<std::size_t>(nodes) * sizeof(glm::vec3));
          linearColours[static_cast<std::size_t>(out)] = tile.colours[s];
        }
      });
  }

  auto colours =
    reuseOrNew(this->Buffers->Colours, pointCount, 3, follicle::strand_arrays::kColour);
  auto tangents =
    reuseOrNew(this->Buffers->Tangents, pointCount, 3, follicle::strand_arrays::kTangent);
  auto parameters =
    reuseOrNew(this->Buffers->Parameters, pointCount, 1, follicle::strand_arrays::kStrandParameter);
  vtkSmartPointer<vtkFloatArray> widths;
  if (anyWidths)
  {
    widths = reuseOrNew(this->Buffers->Widths, pointCount, 1, follicle::strand_arrays::kWidth);
  }
  auto strandIds =
    reuseOrNew(this->Buffers->StrandIds, strandCount, 1, follicle::strand_arrays::kStrandId);

  // Same strand and node counts as last time: the cells are the same, keep them as they are.
  vtkSmartPointer<vtkCellArray>& oldLines = this->Buffers->Lines;
  const bool keepCells = oldLines && oldLines->GetReferenceCount() == 1 &&
    oldLines->GetNumberOfCells() == strandCount &&
    oldLines->GetNumberOfConnectivityIds() == pointCount && this->Buffers->NodesPerStrand == nodes;
  if (!keepCells)
  {
    oldLines = vtkSmartPointer<vtkCellArray>::New();
  }
  vtkSmartPointer<vtkCellArray> lines = oldLines;
  unsigned char* rgb = colours->GetPointer(0);
  auto* tangent = reinterpret_cast<glm::vec3*>(tangents->GetPointer(0));
  float* parameter = parameters->GetPointer(0);
  vtkIdType* ids = strandIds->GetPointer(0);
  float* width = widths ? widths->GetPointer(0) : nullptr;

  // Strands are independent: each thread fills whole chunks of strands. (libhair's loop, not
  // vtkSMPTools: VTK 9.1's vtkSMPTools.h does not compile as C++20.)
  constexpr vtkIdType chunk = 2048;
  const auto chunks = static_cast<std::size_t>((strandCount + chunk - 1) / chunk);
  hair::parallelFor(chunks,
    0,
    [&](std::size_t chunkIndex)
    {
      const vtkIdType begin = static_cast<vtkIdType>(chunkIndex) * chunk;
      const vtkIdType end = std::min(begin + chunk, strandCount);
      for (vtkIdType s = begin; s < end; ++s)
      {
        const vtkIdType first = s * nodes;
        const glm::vec3& c = linearColours[static_cast<std::size_t>(s)];
        const unsigned char encoded[3] = { toByte(c.x), toByte(c.y), toByte(c.z) };
        for (vtkIdType j = first; j < first + nodes; ++j)
        {
          std::memcpy(rgb + 3 * j, encoded, 3);
        }
        strandTangents(xyz + first, nodes, tangent + first);
        strandParameters(xyz + first, nodes, parameter + first);
        if (width)
        {
          // The exports' and the path tracer's node widths (hair::strandNodeWidths).
          const glm::vec2 w = strandWidths[static_cast<std::size_t>(s)];
          for (vtkIdType j = 0; j < nodes; ++j)
          {
            width[first + j] = hair::taperedNodeWidth(
              w.x, w.x * w.y, static_cast<std::size_t>(j), static_cast<std::size_t>(nodes));
          }
        }
        ids[s] = s;
      }
    });

  if (!keepCells)
  {
    // 32-bit cells where the ids fit: half the memory to fault in and to read at upload.
    if (pointCount <= std::numeric_limits<std::int32_t>::max())
    {
      setStrandCells<vtkTypeInt32Array>(lines, strandCount, nodes);
    }
    else
    {
      setStrandCells<vtkTypeInt64Array>(lines, strandCount, nodes);
    }
  }
  this->Buffers->NodesPerStrand = nodes;
  // Reused arrays changed in place: mappers compare modification times before re-uploading.
  pointArray->Modified();
  colours->Modified();
  tangents->Modified();
  parameters->Modified();
  strandIds->Modified();
  if (widths)
  {
    widths->Modified();
  }

  output->SetPoints(points);
  output->SetLines(lines);
  output->GetPointData()->AddArray(colours);
  output->GetPointData()->SetScalars(colours);
  output->GetPointData()->AddArray(tangents);
  output->GetPointData()->AddArray(parameters);
  if (widths)
  {
    output->GetPointData()->AddArray(widths);
  }
  output->GetCellData()->AddArray(strandIds);
  if (this->StrandAttributes)
  {
    addStrandAttributes(output->GetCellData(), tiles, stride, strandCount);
  }
  return 1;
}
