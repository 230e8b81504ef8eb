#include "hair/surface/DistanceField.h"

#include "hair/core/Error.h"
#include "hair/core/Parallel.h"
#include "hair/surface/FaceGrid.h"
#include "hair/surface/ParametricSurface.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace hair
{
namespace
{
/// 2D orientation of (u, v, p), evaluated for the edge in a canonical order (lexicographic by
/// position) so that the two faces of an edge compute it identically; a zero is decided as for
/// p moved by (ε, ε²) (simulation of simplicity), so every column crosses a closed surface
/// consistently even through edges and vertices. Returns the sign for the edge as given (u, v).
int edgeSide(const glm::dvec2& u, const glm::dvec2& v, const glm::dvec2& p)
{
  const bool swapped = v.x < u.x || (v.x == u.x && v.y < u.y);
  const glm::dvec2 a = swapped ? v : u;
  const glm::dvec2 b = swapped ? u : v;
  const double e = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
  int sign = 0;
  if (e != 0.0)
  {
    sign = e > 0.0 ? 1 : -1;
  }
  else if (a.y != b.y)
  {
    sign = a.y > b.y ? 1 : -1; // d e / d p.x = a.y - b.y
  }
  else
  {
    sign = b.x > a.x ? 1 : -1; // d e / d p.y = b.x - a.x (a != b: the face is not degenerate)
  }
  return swapped ? -sign : sign;
}

/// One crossing of a grid column with the surface: where, and +1 entering / -1 leaving upwards.
struct Crossing
{
  float z;
  int delta;
};
} // namespace

void DistanceField::allocate(const glm::vec3& lo,
  const glm::vec3& hi,
  const DistanceFieldOptions& options,
  float fill)
{
  if (!(glm::all(glm::lessThanEqual(lo, hi))) ||
    !std::isfinite(lo.x + lo.y + lo.z + hi.x + hi.y + hi.z))
  {
    throw Error("distance field: the surface has no finite bounding box");
  }
  const std::size_t budget = std::max<std::size_t>(options.maxVoxels, 64);
  glm::vec3 extent = glm::max(hi - lo, glm::vec3(1e-6f * (1.0f + glm::length(hi - lo))));
  // The margin (outer band and a voxel) depends on the voxel size: two rounds settle it.
  float voxel = std::cbrt(extent.x * extent.y * extent.z / static_cast<float>(budget));
  for (int round = 0; round < 3; ++round)
  {
    const float outside = options.bandOutside > 0.0f ? options.bandOutside : 1.5f * voxel;
    const glm::vec3 box = extent + glm::vec3(2.0f * (outside + 2.0f * voxel));
    voxel = std::cbrt(box.x * box.y * box.z / static_cast<float>(budget));
    // Very flat boxes: at least 2 points an axis.
    voxel = std::min(voxel, std::max({ box.x, box.y, box.z }) / 2.0f);
  }
  for (;;)
  {
    bandOutside_ = options.bandOutside > 0.0f ? options.bandOutside : 1.5f * voxel;
    bandInside_ = options.bandInside > 0.0f ? options.bandInside : 1.5f * voxel;
    const float margin = bandOutside_ + 1.5f * voxel;
    const glm::vec3 start = lo - glm::vec3(margin);
    std::size_t total = 1;
    for (int a = 0; a < 3; ++a)
    {
      dims_[static_cast<std::size_t>(a)] =
        std::max(2, static_cast<int>(std::ceil((extent[a] + 2.0f * margin) / voxel)) + 1);
      total *= static_cast<std::size_t>(dims_[static_cast<std::size_t>(a)]);
    }
    if (total <= budget || voxel > std::max({ extent.x, extent.y, extent.z }))
    {
      origin_ = start;
      voxel_ = voxel;
      values_.assign(total, fill);
      return;
    }
    voxel *= 1.02f; // rounding up the dimensions went over the budget
  }
}

namespace
{
/// Chessboard rings of a block grid: breadth first over the 26 neighbours from the blocks whose
/// ring is 0, through the blocks @p passable allows (all when null); the rest stay `unknown`.
void chessboardRings(const std::array<int, 3>& dims,
  std::vector<int>& rings,
  const std::vector<char>* passable)
{
  const int unknown = std::numeric_limits<int>::max();
  const auto index = [&](int x, int y, int z)
  {
    return (static_cast<std::size_t>(z) * static_cast<std::size_t>(dims[1]) +
             static_cast<std::size_t>(y)) *
      static_cast<std::size_t>(dims[0]) +
      static_cast<std::size_t>(x);
  };
  std::vector<std::size_t> frontier;
  for (std::size_t b = 0; b < rings.size(); ++b)
  {
    if (rings[b] == 0)
    {
      frontier.push_back(b);
    }
  }
  for (int ring = 1; !frontier.empty(); ++ring)
  {
    std::vector<std::size_t> next;
    for (const std::size_t b : frontier)
    {
      const int x = static_cast<int>(b % static_cast<std::size_t>(dims[0]));
      const int y = static_cast<int>(
        (b / static_cast<std::size_t>(dims[0])) % static_cast<std::size_t>(dims[1]));
      const int z = static_cast<int>(
        b / (static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1])));
      for (int dz = -1; dz <= 1; ++dz)
      {
        for (int dy = -1; dy <= 1; ++dy)
        {
          for (int dx = -1; dx <= 1; ++dx)
          {
            const int nx = x + dx;
            const int ny = y + dy;
            const int nz = z + dz;
            if (nx < 0 || ny < 0 || nz < 0 || nx >= dims[0] || ny >= dims[1] || nz >= dims[2])
            {
              continue;
            }
            const std::size_t n = index(nx, ny, nz);
            if (rings[n] == unknown && (passable == nullptr || (*passable)[n]))
            {
              rings[n] = ring;
              next.push_back(n);
            }
          }
        }
      }
    }
    frontier = std::move(next);
  }
}
} // namespace

std::vector<DistanceField::BlockKind> DistanceField::buildFarBound()
{
  // Block (bx, by, bz) holds the grid points kFarBlock × (bx, by, bz) ... + kFarBlock (shared
  // corners included, so every cell of the grid lies in one block). A block the band reaches (a
  // value inside the band) may hold the surface; the others are at least k - 1 blocks from any
  // surface point, k their chessboard distance in blocks to a block that may.
  for (int a = 0; a < 3; ++a)
  {
    const auto u = static_cast<std::size_t>(a);
    farDims_[u] = std::max(1, (dims_[u] - 1 + kFarBlock - 1) / kFarBlock);
  }
  const std::size_t blocks = static_cast<std::size_t>(farDims_[0]) *
    static_cast<std::size_t>(farDims_[1]) * static_cast<std::size_t>(farDims_[2]);
  const int unknown = std::numeric_limits<int>::max();
  const auto blockIndex = [&](int x, int y, int z)
  {
    return (static_cast<std::size_t>(z) * static_cast<std::size_t>(farDims_[1]) +
             static_cast<std::size_t>(y)) *
      static_cast<std::size_t>(farDims_[0]) +
      static_cast<std::size_t>(x);
  };
  std::vector<int> rings(blocks, unknown);
  std::vector<float> highest(blocks, -std::numeric_limits<float>::max());
  std::vector<BlockKind> kinds(blocks, BlockKind::Outside);
  // Block by block, planes of blocks in parallel: each block's largest value and whether the
  // band reaches it, over its own grid points (a maximum and an "any": the same in any order).
  parallelFor(static_cast<std::size_t>(farDims_[2]),
    0,
    [&](std::size_t planeIndex)
    {
      const int z = static_cast<int>(planeIndex);
      const int k0 = z * kFarBlock;
      const int k1 = std::min(k0 + kFarBlock, dims_[2] - 1);
      for (int y = 0; y < farDims_[1]; ++y)
      {
        const int j0 = y * kFarBlock;
        const int j1 = std::min(j0 + kFarBlock, dims_[1] - 1);
        for (int x = 0; x < farDims_[0]; ++x)
        {
          const int i0 = x * kFarBlock;
          const int i1 = std::min(i0 + kFarBlock, dims_[0] - 1);
          float top = -std::numeric_limits<float>::max();
          bool band = false;
          for (int k = k0; k <= k1; ++k)
          {
            for (int j = j0; j <= j1; ++j)
            {
              const float* row = values_.data() +
                (static_cast<std::size_t>(k) * static_cast<std::size_t>(dims_[1]) +
                  static_cast<std::size_t>(j)) *
                  static_cast<std::size_t>(dims_[0]);
              for (int i = i0; i <= i1; ++i)
              {
                const float v = row[i];
                top = std::max(top, v);
                band = band || (v < bandOutside_ && v > -bandInside_);
              }
            }
          }
          const std::size_t b = blockIndex(x, y, z);
          highest[b] = top;
          rings[b] = band ? 0 : unknown;
          // Without a value in the band a block is all outer band or all inner band (the
          // distance would pass through the band between them): buildCellMasks needs no more.
          kinds[b] =
            band ? BlockKind::Band : (top <= -bandInside_ ? BlockKind::Inside : BlockKind::Outside);
        }
      }
    });
  // The thin parts: blocks of the surface without a block two rings deep inside near them.
  std::vector<char> deep(blocks, 0);
  std::vector<int> depth(blocks, unknown);
  for (std::size_t b = 0; b < blocks; ++b)
  {
    deep[b] = rings[b] != 0 && highest[b] <= -bandInside_ ? 1 : 0;
    depth[b] = rings[b] == 0 ? 0 : unknown;
  }
  chessboardRings(farDims_, depth, &deep);
  // Thin parts: blocks of the band with no block two deep within two blocks (thinBound); for a
  // root's first segment, with no block wholly inside within two blocks (rootThinBound).
  std::vector<int> thinRings(blocks, unknown);
  std::vector<int> rootThinRings(blocks, unknown);
  thinBlocks_ = 0;
  rootThinBlocks_ = 0;
  for (int z = 0; z < farDims_[2]; ++z)
  {
    for (int y = 0; y < farDims_[1]; ++y)
    {
      for (int x = 0; x < farDims_[0]; ++x)
      {
        const std::size_t b = blockIndex(x, y, z);
        if (rings[b] != 0)
        {
          continue;
        }
        int deepest = 0; // the deepest block within two blocks, up to 2
        for (int dz = -2; dz <= 2 && deepest < 2; ++dz)
        {
          for (int dy = -2; dy <= 2 && deepest < 2; ++dy)
          {
            for (int dx = -2; dx <= 2 && deepest < 2; ++dx)
            {
              const int nx = x + dx;
              const int ny = y + dy;
              const int nz = z + dz;
              if (nx >= 0 && ny >= 0 && nz >= 0 && nx < farDims_[0] && ny < farDims_[1] &&
                nz < farDims_[2] && depth[blockIndex(nx, ny, nz)] != unknown)
              {
                deepest = std::max(deepest, std::min(2, depth[blockIndex(nx, ny, nz)]));
              }
            }
          }
        }
        if (deepest < 2)
        {
          thinRings[b] = 0;
          ++thinBlocks_;
        }
        if (deepest < 1)
        {
          rootThinRings[b] = 0;
          ++rootThinBlocks_;
        }
      }
    }
  }
  chessboardRings(farDims_, rings, nullptr);
  chessboardRings(farDims_, thinRings, nullptr);
  chessboardRings(farDims_, rootThinRings, nullptr);
  const float block = static_cast<float>(kFarBlock) * voxel_;
  const auto bound = [&](int ring)
  {
    // No block to be near (an empty grid, no thin part): nothing is.
    return ring == unknown ? std::numeric_limits<float>::max()
                           : static_cast<float>(std::max(0, ring - 1)) * block;
  };
  far_.assign(blocks, 0.0f);
  thin_.assign(blocks, 0.0f);
  rootThin_.assign(blocks, 0.0f);
  for (std::size_t b = 0; b < blocks; ++b)
  {
    // Inside the body the bound is 0: a node there is never taken for one far outside.
    far_[b] = rings[b] != 0 && highest[b] <= -bandInside_ ? 0.0f : bound(rings[b]);
    thin_[b] = bound(thinRings[b]);
    rootThin_[b] = bound(rootThinRings[b]);
  }
  return kinds;
}

namespace
{
/// The index of block (x, y, z) in a table of nx × ny × … blocks, x fastest.
std::size_t blockIndex(int z, int y, int x, int nx, int ny)
{
  return (static_cast<std::size_t>(z) * static_cast<std::size_t>(ny) +
           static_cast<std::size_t>(y)) *
    static_cast<std::size_t>(nx) +
    static_cast<std::size_t>(x);
}
} // namespace

void DistanceField::buildCellMasks(const std::vector<BlockKind>& kinds, int threads)
{
  const int nx = dims_[0];
  const int ny = dims_[1];
  const int nz = dims_[2];
  const std::size_t blocks = static_cast<std::size_t>(farDims_[0]) *
    static_cast<std::size_t>(farDims_[1]) * static_cast<std::size_t>(farDims_[2]);
  bandCells_.assign(blocks, 0u);
  insideCells_.assign(blocks, 0u);
  if (nx < 2 || ny < 2 || nz < 2)
  {
    return;
  }
  const std::size_t slice = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  const float outside = bandOutside_;
  // Planes of blocks in parallel: no two share a word. A block without a value in the band is
  // uniform (buildFarBound): outside, no bit; inside, every cell of it both bits. Only the band's
  // blocks are read, cell by cell.
  parallelFor(static_cast<std::size_t>(farDims_[2]),
    threads,
    [&](std::size_t blockPlane)
    {
      const int bz = static_cast<int>(blockPlane);
      // Per grid point of the block (5 × 5 of a plane of cells): whether it or its +z
      // neighbour is not at the outer band (bit 0) / is negative (bit 1); then the same over +y
      // and +x: the cell's.
      constexpr std::size_t kSide = kFarBlock + 1;
      std::array<unsigned char, kSide * kSide> column{};
      for (int by = 0; by < farDims_[1]; ++by)
      {
        for (int bx = 0; bx < farDims_[0]; ++bx)
        {
          const std::size_t word = blockIndex(bz, by, bx, farDims_[0], farDims_[1]);
          const BlockKind kind = kinds[word];
          if (kind == BlockKind::Outside)
          {
            continue;
          }
          const int x0 = bx * kFarBlock;
          const int y0 = by * kFarBlock;
          const int z0 = bz * kFarBlock;
          const int cx = std::min(kFarBlock, nx - 1 - x0); // cells of the block along each axis
          const int cy = std::min(kFarBlock, ny - 1 - y0);
          const int cz = std::min(kFarBlock, nz - 1 - z0);
          std::uint64_t band = 0;
          std::uint64_t inside = 0;
          for (int dz = 0; dz < cz; ++dz)
          {
            const float* lower = values_.data() + static_cast<std::size_t>(z0 + dz) * slice;
            const float* upper = lower + slice;
            if (kind == BlockKind::Inside)
            {
              for (int dy = 0; dy < cy; ++dy)
              {
                for (int dx = 0; dx < cx; ++dx)
                {
                  const std::uint64_t bit = std::uint64_t{ 1 } << (dz * 16 + dy * 4 + dx);
                  band |= bit;
                  inside |= bit;
                }
              }
              continue;
            }
            for (int dy = 0; dy <= cy; ++dy)
            {
              const std::size_t row =
                static_cast<std::size_t>(y0 + dy) * static_cast<std::size_t>(nx) +
                static_cast<std::size_t>(x0);
              for (int dx = 0; dx <= cx; ++dx)
              {
                const float a = lower[row + static_cast<std::size_t>(dx)];
                const float b = upper[row + static_cast<std::size_t>(dx)];
                column[static_cast<std::size_t>(dy) * kSide + static_cast<std::size_t>(dx)] =
                  static_cast<unsigned char>(
                    ((a != outside || b != outside) ? 1 : 0) | ((a < 0.0f || b < 0.0f) ? 2 : 0));
              }
            }
            for (int dy = 0; dy < cy; ++dy)
            {
              const unsigned char* r = column.data() + static_cast<std::size_t>(dy) * kSide;
              const unsigned char* next = r + kSide;
              for (int dx = 0; dx < cx; ++dx)
              {
                const unsigned cell = r[dx] | r[dx + 1] | next[dx] | next[dx + 1];
                const std::uint64_t bit = std::uint64_t{ 1 } << (dz * 16 + dy * 4 + dx);
                band |= (cell & 1u) != 0 ? bit : 0u;
                inside |= (cell & 2u) != 0 ? bit : 0u;
              }
            }
          }
          bandCells_[word] = band;
          insideCells_[word] = inside;
        }
      }
    });
}

namespace
{
/// out[x] = the least of in[x - 1], in[x], in[x + 1] (those that exist), over a row of @p n.
void rowMinimum3(const std::uint8_t* in, std::uint8_t* out, int n)
{
  if (n == 1)
  {
    out[0] = in[0];
    return;
  }
  out[0] = std::min(in[0], in[1]);
  for (int x = 1; x + 1 < n; ++x)
  {
    out[x] = std::min(std::min(in[x - 1], in[x]), in[x + 1]);
  }
  out[n - 1] = std::min(in[n - 2], in[n - 1]);
}

/**
 * One raster pass of the chessboard chamfer over an nx × ny × nz byte grid @p rings: each value
 * becomes at most one more than each of its 13 neighbours earlier in the pass (the 9 of the plane
 * before, 3 of the row before, the point before), @p direction +1 forwards, -1 backwards. A
 * forward and a backward pass give every point its chessboard distance to the zeros (Rosenfeld
 * and Pfaltz's two-pass scan, exact for the 26-neighbour unit mask), capped where it starts.
 */
void chessboardPass(std::uint8_t* rings, int nx, int ny, int nz, int direction)
{
  const std::size_t slice = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  std::vector<std::uint8_t> rowMinimum(slice);
  std::vector<std::uint8_t> planeMinimum(slice); // the plane before's 3 × 3 minima
  std::vector<std::uint8_t> before(static_cast<std::size_t>(nx));
  const auto nxs = static_cast<std::size_t>(nx);
  for (int step = 0; step < nz; ++step)
  {
    const int z = direction > 0 ? step : nz - 1 - step;
    std::uint8_t* plane = rings + static_cast<std::size_t>(z) * slice;
    const bool hasPlane = step > 0;
    if (hasPlane)
    {
      const std::uint8_t* previous = plane - direction * static_cast<std::ptrdiff_t>(slice);
      for (int y = 0; y < ny; ++y)
      {
        rowMinimum3(previous + static_cast<std::size_t>(y) * nxs,
          rowMinimum.data() + static_cast<std::size_t>(y) * nxs,
          nx);
      }
      for (int y = 0; y < ny; ++y)
      {
        const std::uint8_t* mid = rowMinimum.data() + static_cast<std::size_t>(y) * nxs;
        const std::uint8_t* lo = y > 0 ? mid - nxs : mid;
        const std::uint8_t* hi = y + 1 < ny ? mid + nxs : mid;
        std::uint8_t* out = planeMinimum.data() + static_cast<std::size_t>(y) * nxs;
        for (std::size_t x = 0; x < nxs; ++x)
        {
          out[x] = std::min(std::min(lo[x], mid[x]), hi[x]);
        }
      }
    }
    for (int rowStep = 0; rowStep < ny; ++rowStep)
    {
      const int y = direction > 0 ? rowStep : ny - 1 - rowStep;
      std::uint8_t* row = plane + static_cast<std::size_t>(y) * nxs;
      // The neighbours before in other rows, at once (the values are at most kRingCap).
      std::uint8_t* candidate = before.data();
      if (rowStep > 0)
      {
        rowMinimum3(row - direction * static_cast<std::ptrdiff_t>(nxs), candidate, nx);
      }
      else
      {
        std::fill(before.begin(), before.end(), static_cast<std::uint8_t>(kRingCap));
      }
      if (hasPlane)
      {
        const std::uint8_t* fromPlane = planeMinimum.data() + static_cast<std::size_t>(y) * nxs;
        for (std::size_t x = 0; x < nxs; ++x)
        {
          candidate[x] = std::min(candidate[x], fromPlane[x]);
        }
      }
      for (std::size_t x = 0; x < nxs; ++x)
      {
        candidate[x] = static_cast<std::uint8_t>(candidate[x] + 1);
      }
      // Along the row: the point before, finished.
      auto previous = static_cast<unsigned>(kRingCap);
      for (int xStep = 0; xStep < nx; ++xStep)
      {
        const auto x = static_cast<std::size_t>(direction > 0 ? xStep : nx - 1 - xStep);
        const unsigned value = std::min(
          { static_cast<unsigned>(row[x]), static_cast<unsigned>(candidate[x]), previous + 1u });
        row[x] = static_cast<std::uint8_t>(value);
        previous = value;
      }
    }
  }
}
} // namespace

void DistanceField::buildRings(int threads)
{
  const int cellsAlong[3] = { dims_[0] - 1, dims_[1] - 1, dims_[2] - 1 };
  for (int a = 0; a < 3; ++a)
  {
    ringDims_[static_cast<std::size_t>(a)] =
      std::max(1, (cellsAlong[a] + kRingGroup - 1) / kRingGroup);
  }
  const int rx = ringDims_[0];
  const int ry = ringDims_[1];
  const int rz = ringDims_[2];
  const std::size_t slice = static_cast<std::size_t>(rx) * static_cast<std::size_t>(ry);
  const std::size_t total = slice * static_cast<std::size_t>(rz);
  // Three bytes past the end: the probe reads each ring as the low byte of a 32-bit word.
  rings_.assign(total + 3, static_cast<std::uint8_t>(kRingCap));
  if (cellsAlong[0] < 1 || cellsAlong[1] < 1 || cellsAlong[2] < 1 || bandCells_.empty())
  {
    // No bound: every group as the band's, its floor the lowest value there is.
    std::fill(rings_.begin(), rings_.end(), static_cast<std::uint8_t>(kBandGroupCode));
    return;
  }
  std::uint8_t* rings = rings_.data();
  // The groups with a cell of the band are the zeros (a block's 4³ cells are 2³ whole groups).
  static_assert(kFarBlock == 4 && kRingGroup == 2, "a block holds 2³ whole groups");
  parallelFor(static_cast<std::size_t>(farDims_[2]),
    threads,
    [&](std::size_t blockZ)
    {
      for (int by = 0; by < farDims_[1]; ++by)
      {
        for (int bx = 0; bx < farDims_[0]; ++bx)
        {
          const std::uint64_t word =
            bandCells_[blockIndex(static_cast<int>(blockZ), by, bx, farDims_[0], farDims_[1])];
          if (word == 0)
          {
            continue;
          }
          // The block's 2³ groups, each 2³ cells of the word (bit z·16 + y·4 + x).
          for (int g = 0; g < 8; ++g)
          {
            const int gx = g & 1;
            const int gy = (g >> 1) & 1;
            const int gz = g >> 2;
            const std::uint64_t cells = std::uint64_t{ 0x330033 } << (gz * 32 + gy * 8 + gx * 2);
            const int x = bx * 2 + gx;
            const int y = by * 2 + gy;
            const int z = static_cast<int>(blockZ) * 2 + gz;
            if ((word & cells) != 0 && x < rx && y < ry && z < rz)
            {
              rings[static_cast<std::size_t>(z) * slice +
                static_cast<std::size_t>(y) * static_cast<std::size_t>(rx) +
                static_cast<std::size_t>(x)] = 0;
            }
          }
        }
      }
    });
  chessboardPass(rings, rx, ry, rz, 1);
  chessboardPass(rings, rx, ry, rz, -1);
  // The band's groups: the floor of their lowest grid value, rounded down to a code. The minima
  // over each group's 3 × 3 × 3 grid points, axis by axis, planes of groups in parallel.
  const DistanceFieldView v = view();
  const int nx = dims_[0];
  const int ny = dims_[1];
  const int nz = dims_[2];
  const auto span = [](int group, int n)
  { return std::min(group * kRingGroup + kRingGroup, n - 1); };
  parallelFor(static_cast<std::size_t>(rz),
    threads,
    [&](std::size_t groupZ)
    {
      const int z = static_cast<int>(groupZ);
      std::vector<float> alongX(static_cast<std::size_t>(ny) * static_cast<std::size_t>(rx));
      std::vector<float> lowest(slice, std::numeric_limits<float>::max());
      for (int k = z * kRingGroup; k <= span(z, nz); ++k)
      {
        for (int j = 0; j < ny; ++j)
        {
          const float* row = values_.data() +
            (static_cast<std::size_t>(k) * static_cast<std::size_t>(ny) +
              static_cast<std::size_t>(j)) *
              static_cast<std::size_t>(nx);
          float* out = alongX.data() + static_cast<std::size_t>(j) * static_cast<std::size_t>(rx);
          for (int x = 0; x < rx; ++x)
          {
            float m = row[static_cast<std::ptrdiff_t>(x) * kRingGroup];
            for (int i = x * kRingGroup + 1; i <= span(x, nx); ++i)
            {
              m = std::min(m, row[i]);
            }
            out[x] = m;
          }
        }
        for (int y = 0; y < ry; ++y)
        {
          float* out = lowest.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(rx);
          for (int j = y * kRingGroup; j <= span(y, ny); ++j)
          {
            const float* in =
              alongX.data() + static_cast<std::size_t>(j) * static_cast<std::size_t>(rx);
            for (int x = 0; x < rx; ++x)
            {
              out[x] = std::min(out[x], in[x]);
            }
          }
        }
      }
      std::uint8_t* codes = rings + static_cast<std::size_t>(z) * slice;
      for (std::size_t g = 0; g < slice; ++g)
      {
        if (codes[g] != 0)
        {
          continue;
        }
        int floor = static_cast<int>(std::clamp(
          std::floor((lowest[g] - v.groupFloor) / v.groupStep), 0.0f, kBandGroupFloors - 1.0f));
        while (floor > 0 && groupFloorDistanceField(v, kBandGroupCode + floor) > lowest[g])
        {
          --floor; // the code's arithmetic, not the division's, decides
        }
        codes[g] = static_cast<std::uint8_t>(kBandGroupCode + floor);
      }
    });
}

float DistanceField::thinBound(const glm::vec3& p) const
{
  return thin_.empty() ? 0.0f : thinBoundDistanceField(view(), p.x, p.y, p.z);
}

float DistanceField::rootThinBound(const glm::vec3& p) const
{
  return rootThin_.empty() ? 0.0f : rootThinBoundDistanceField(view(), p.x, p.y, p.z);
}

float DistanceField::farBound(const glm::vec3& p) const
{
  return far_.empty() ? 0.0f : farBoundDistanceField(view(), p.x, p.y, p.z);
}

DistanceFieldView DistanceField::view() const
{
  DistanceFieldView v;
  v.values = values_.empty() ? nullptr : values_.data();
  v.nx = dims_[0];
  v.ny = dims_[1];
  v.nz = dims_[2];
  v.origin = origin_;
  v.voxel = voxel_;
  v.inverseVoxel = 1.0f / voxel_;
  v.bandOutside = bandOutside_;
  v.bandInside = bandInside_;
  v.far = far_.empty() ? nullptr : far_.data();
  v.thin = thin_.empty() ? nullptr : thin_.data();
  v.rootThin = rootThin_.empty() ? nullptr : rootThin_.data();
  v.fx = farDims_[0];
  v.fy = farDims_[1];
  v.fz = farDims_[2];
  v.inverseBlock = 1.0f / (static_cast<float>(kFarBlock) * voxel_);
  v.bandCells = bandCells_.empty() ? nullptr : bandCells_.data();
  v.insideCells = insideCells_.empty() ? nullptr : insideCells_.data();
  v.rings = rings_.empty() ? nullptr : rings_.data();
  v.rx = ringDims_[0];
  v.ry = ringDims_[1];
  v.rz = ringDims_[2];
  v.ringBase = bandOutside_ - fieldErrorBound(voxel_);
  v.ringStep = static_cast<float>(kRingGroup) * voxel_;
  // Floors from below -bandInside (every value's floor) to bandOutside, a little lower for
  // rounding.
  v.groupStep = (bandOutside_ + bandInside_) / static_cast<float>(kBandGroupFloors - 1);
  v.groupFloor = -bandInside_ - 1e-6f * (bandOutside_ + bandInside_);
  return v;
}

float DistanceField::at(int i, int j, int k) const
{
  return values_[(static_cast<std::size_t>(k) * static_cast<std::size_t>(dims_[1]) +
                   static_cast<std::size_t>(j)) *
      static_cast<std::size_t>(dims_[0]) +
    static_cast<std::size_t>(i)];
}

float DistanceField::sample(const glm::vec3& p) const
{
  if (values_.empty())
  {
    return std::numeric_limits<float>::max();
  }
  return sampleDistanceField(view(), p.x, p.y, p.z);
}

glm::vec3 DistanceField::gradient(const glm::vec3& p) const
{
  return values_.empty() ? glm::vec3(0.0f) : distanceFieldGradient(view(), p);
}

glm::vec3 distanceFieldGradient(const DistanceFieldView& v, const glm::vec3& p)
{
  const std::array<int, 3> dims{ v.nx, v.ny, v.nz };
  std::array<int, 3> i{};
  glm::vec3 f(0.0f);
  for (int a = 0; a < 3; ++a)
  {
    const auto u = static_cast<std::size_t>(a);
    const auto top = static_cast<float>(dims[u] - 1);
    const float g = std::clamp((p[a] - v.origin[a]) * v.inverseVoxel, 0.0f, top);
    i[u] = std::min(static_cast<int>(g), dims[u] - 2);
    f[a] = g - static_cast<float>(i[u]);
  }
  const float* base = v.values + static_cast<std::ptrdiff_t>((i[2] * v.ny + i[1]) * v.nx + i[0]);
  const auto at = [&](int x, int y, int z) { return base[(z * v.ny + y) * v.nx + x]; };
  const auto lerp = [](float a, float b, float t) { return a + t * (b - a); };
  // ∂/∂x of the trilinear interpolant: the x-differences, interpolated in y and z; alike for y, z.
  const float dx = lerp(lerp(at(1, 0, 0) - at(0, 0, 0), at(1, 1, 0) - at(0, 1, 0), f.y),
    lerp(at(1, 0, 1) - at(0, 0, 1), at(1, 1, 1) - at(0, 1, 1), f.y),
    f.z);
  const float dy = lerp(lerp(at(0, 1, 0) - at(0, 0, 0), at(1, 1, 0) - at(1, 0, 0), f.x),
    lerp(at(0, 1, 1) - at(0, 0, 1), at(1, 1, 1) - at(1, 0, 1), f.x),
    f.z);
  const float dz = lerp(lerp(at(0, 0, 1) - at(0, 0, 0), at(1, 0, 1) - at(1, 0, 0), f.x),
    lerp(at(0, 1, 1) - at(0, 1, 0), at(1, 1, 1) - at(1, 1, 0), f.x),
    f.y);
  return glm::vec3(dx, dy, dz) * v.inverseVoxel;
}

DistanceField DistanceField::fromClosedMesh(const TriangleMesh& closed,
  const DistanceFieldOptions& options)
{
  DistanceField field;
  if (closed.faces.empty())
  {
    throw Error("distance field: the surface has no faces");
  }
  glm::vec3 lo(std::numeric_limits<float>::max());
  glm::vec3 hi(std::numeric_limits<float>::lowest());
  for (const auto& f : closed.faces)
  {
    for (const std::uint32_t v : f)
    {
      lo = glm::min(lo, closed.positions[v]);
      hi = glm::max(hi, closed.positions[v]);
    }
  }
  // +∞ until the faces near each grid point have written its squared distance.
  field.allocate(lo, hi, options, std::numeric_limits<float>::infinity());
  const int nx = field.dims_[0];
  const int ny = field.dims_[1];
  const int nz = field.dims_[2];
  const float h = field.voxel_;
  const glm::vec3 origin = field.origin_;
  const float reach = std::max(field.bandOutside_, field.bandInside_);
  const std::size_t slice = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);

  // Squared unsigned distances within the band, into values_ (+∞ where no face is near). Each
  // face visits, row by row, only the grid points near its prism: within the band of its plane
  // and of the planes through its edges, whose limits are linear along a row. Slabs of z planes
  // run in parallel, each face in every slab it reaches, faces in spatial order so that the rows
  // they write stay in cache; the minimum does not depend on the order.
  auto& distance = field.values_;
  const int slabs = std::max(1, std::min(nz, 4 * defaultThreadCount()));
  const int slabDepth = (nz + slabs - 1) / slabs;
  struct Face
  {
    glm::vec3 a, b, c;
    glm::vec3 n;                      // unit normal (zero when degenerate)
    std::array<glm::vec3, 3> edge;    // b - a, c - b, a - c
    std::array<float, 3> inverseEdge; // 1 / |edge|², 0 when degenerate
    std::array<glm::vec3, 3> inward;  // unit, in the face's plane, towards its inside
    glm::vec3 lo, hi;                 // bounding box grown by the band
    glm::vec3 centre;                 // of the bounding sphere grown by the band, in grid units
    float radius;
    bool planar; // false: degenerate, only its edges count
  };
  std::vector<Face> faces(closed.faces.size());
  std::vector<std::vector<std::uint32_t>> slabFaces(static_cast<std::size_t>(slabs));
  std::vector<std::uint64_t> order(closed.faces.size());
  const float coarse = 8.0f * h;
  for (std::uint32_t fi = 0; fi < closed.faces.size(); ++fi)
  {
    const auto& t = closed.faces[fi];
    Face& f = faces[fi];
    f.a = closed.positions[t[0]];
    f.b = closed.positions[t[1]];
    f.c = closed.positions[t[2]];
    const glm::vec3 cross = glm::cross(f.b - f.a, f.c - f.a);
    const float area = glm::length(cross);
    f.n = area > 0.0f ? cross / area : glm::vec3(0.0f);
    f.planar = area > 0.0f;
    f.edge = { f.b - f.a, f.c - f.b, f.a - f.c };
    for (std::size_t k = 0; k < 3; ++k)
    {
      const float l2 = glm::dot(f.edge[k], f.edge[k]);
      f.inverseEdge[k] = l2 > 0.0f ? 1.0f / l2 : 0.0f;
      const glm::vec3 m = glm::cross(f.n, f.edge[k]); // inward for a counter-clockwise face
      const float ml = glm::length(m);
      f.inward[k] = ml > 0.0f ? m / ml : glm::vec3(0.0f);
    }
    f.lo = glm::min(f.a, glm::min(f.b, f.c)) - glm::vec3(reach);
    f.hi = glm::max(f.a, glm::max(f.b, f.c)) + glm::vec3(reach);
    const glm::vec3 centre = (f.a + f.b + f.c) / 3.0f - origin;
    f.centre = centre / h;
    f.radius = (std::sqrt(std::max({ glm::dot(f.a - origin - centre, f.a - origin - centre),
                  glm::dot(f.b - origin - centre, f.b - origin - centre),
                  glm::dot(f.c - origin - centre, f.c - origin - centre) })) *
                   1.0001f +
                 reach) /
      h;
    const auto key = [&](float v)
    { return static_cast<std::uint64_t>(std::max(0.0f, v / coarse)); };
    order[fi] = (key(centre.y) << 42) | (key(centre.z) << 21) | key(centre.x);
    const int z0 = std::max(0, static_cast<int>(std::ceil((f.lo.z - origin.z) / h)));
    const int z1 = std::min(nz - 1, static_cast<int>(std::floor((f.hi.z - origin.z) / h)));
    for (int s = z0 / slabDepth; z0 <= z1 && s <= std::min(slabs - 1, z1 / slabDepth); ++s)
    {
      slabFaces[static_cast<std::size_t>(s)].push_back(fi);
    }
  }
  for (auto& list : slabFaces)
  {
    std::sort(list.begin(),
      list.end(),
      [&](std::uint32_t l, std::uint32_t r)
      { return order[l] < order[r] || (order[l] == order[r] && l < r); });
  }
  const float reach2 = reach * reach;
  parallelFor(static_cast<std::size_t>(slabs),
    options.threads,
    [&](std::size_t s)
    {
      const int zFrom = static_cast<int>(s) * slabDepth;
      const int zTo = std::min(nz - 1, zFrom + slabDepth - 1);
      for (const std::uint32_t fi : slabFaces[s])
      {
        const Face& f = faces[fi];
        const int z0 = std::max(zFrom, static_cast<int>(std::ceil((f.lo.z - origin.z) / h)));
        const int z1 = std::min(zTo, static_cast<int>(std::floor((f.hi.z - origin.z) / h)));
        const int y0 = std::max(0, static_cast<int>(std::ceil((f.lo.y - origin.y) / h)));
        const int y1 = std::min(ny - 1, static_cast<int>(std::floor((f.hi.y - origin.y) / h)));
        const int xLo = std::max(0, static_cast<int>(std::ceil((f.lo.x - origin.x) / h)));
        const int xHi = std::min(nx - 1, static_cast<int>(std::floor((f.hi.x - origin.x) / h)));
        for (int z = z0; z <= z1; ++z)
        {
          for (int y = y0; y <= y1; ++y)
          {
            const glm::vec3 p0 =
              origin + glm::vec3(0.0f, static_cast<float>(y) * h, static_cast<float>(z) * h);
            // The ball around the face, then each limit l(x) = l0 + slope x >= -reach (|plane| <
            // reach: two of them) bounds x.
            const float dy = static_cast<float>(y) - f.centre.y;
            const float dz = static_cast<float>(z) - f.centre.z;
            const float rx2 = f.radius * f.radius - dy * dy - dz * dz;
            if (rx2 < 0.0f)
            {
              continue;
            }
            const float rx = std::sqrt(rx2);
            float from = std::max(static_cast<float>(xLo), f.centre.x - rx);
            float to = std::min(static_cast<float>(xHi), f.centre.x + rx);
            const auto limit = [&](float l0, float slope)
            {
              if (std::abs(slope) > 1e-7f)
              {
                const float x = (-reach - l0) / slope;
                if (slope > 0.0f)
                {
                  from = std::max(from, x - 1.0f);
                }
                else
                {
                  to = std::min(to, x + 1.0f);
                }
              }
              else if (l0 < -reach)
              {
                to = -1.0f;
              }
            };
            const float plane0 = glm::dot(p0 - f.a, f.n);
            limit(plane0, f.n.x * h);
            limit(-plane0, -f.n.x * h);
            limit(glm::dot(p0 - f.a, f.inward[0]), f.inward[0].x * h);
            limit(glm::dot(p0 - f.b, f.inward[1]), f.inward[1].x * h);
            limit(glm::dot(p0 - f.c, f.inward[2]), f.inward[2].x * h);
            const int x0 = std::max(xLo, static_cast<int>(std::ceil(from)));
            const int x1 = std::min(xHi, static_cast<int>(std::floor(to)));
            if (x0 > x1)
            {
              continue;
            }
            float* row = distance.data() + static_cast<std::size_t>(z) * slice +
              static_cast<std::size_t>(y) * static_cast<std::size_t>(nx);
            // Branch-free: inside the prism the plane's distance, else the nearest edge's.
            for (int x = x0; x <= x1; ++x)
            {
              const glm::vec3 p(p0.x + static_cast<float>(x) * h, p0.y, p0.z);
              const glm::vec3 pa = p - f.a;
              const glm::vec3 pb = p - f.b;
              const glm::vec3 pc = p - f.c;
              const float plane = glm::dot(pa, f.n);
              const bool inside = f.planar && glm::dot(pa, f.inward[0]) >= 0.0f &&
                glm::dot(pb, f.inward[1]) >= 0.0f && glm::dot(pc, f.inward[2]) >= 0.0f;
              const auto segment = [](const glm::vec3& d, const glm::vec3& e, float inverse)
              {
                float t = glm::dot(d, e) * inverse;
                t = t < 0.0f ? 0.0f : (t > 1.0f ? 1.0f : t);
                const glm::vec3 r = d - t * e;
                return glm::dot(r, r);
              };
              const float e0 = segment(pa, f.edge[0], f.inverseEdge[0]);
              const float e1 = segment(pb, f.edge[1], f.inverseEdge[1]);
              const float e2 = segment(pc, f.edge[2], f.inverseEdge[2]);
              const float edges = e0 < e1 ? (e0 < e2 ? e0 : e2) : (e1 < e2 ? e1 : e2);
              float d2 = inside ? plane * plane : edges;
              d2 = d2 < reach2 ? d2 : std::numeric_limits<float>::infinity();
              row[x] = d2 < row[x] ? d2 : row[x];
            }
          }
        }
      }
    });

  // The sign: along each grid column (x, y), the winding count of the closed surface below each
  // grid point, from the faces the column passes through (compressed rows by column).
  struct ColumnHit
  {
    std::uint32_t column;
    Crossing crossing;
  };
  std::vector<ColumnHit> hits;
  hits.reserve(closed.faces.size() * 2);
  for (const auto& f : closed.faces)
  {
    const glm::dvec3 a(closed.positions[f[0]]);
    const glm::dvec3 b(closed.positions[f[1]]);
    const glm::dvec3 c(closed.positions[f[2]]);
    const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (area == 0.0)
    {
      continue; // seen edge-on from above: its neighbours take the columns
    }
    const int orientation = area > 0.0 ? 1 : -1;
    const auto first = [&](double v, double o, int n)
    { return std::clamp(static_cast<int>(std::floor((v - o) / h)), 0, n - 1); };
    const auto last = [&](double v, double o, int n)
    { return std::clamp(static_cast<int>(std::ceil((v - o) / h)), 0, n - 1); };
    const int x0 = first(std::min({ a.x, b.x, c.x }), origin.x, nx);
    const int x1 = last(std::max({ a.x, b.x, c.x }), origin.x, nx);
    const int y0 = first(std::min({ a.y, b.y, c.y }), origin.y, ny);
    const int y1 = last(std::max({ a.y, b.y, c.y }), origin.y, ny);
    const glm::dvec2 a2(a);
    const glm::dvec2 b2(b);
    const glm::dvec2 c2(c);
    for (int y = y0; y <= y1; ++y)
    {
      for (int x = x0; x <= x1; ++x)
      {
        // Grid coordinates as the samples see them (float), then exact in double.
        const glm::dvec2 p(static_cast<double>(origin.x + static_cast<float>(x) * h),
          static_cast<double>(origin.y + static_cast<float>(y) * h));
        if (edgeSide(a2, b2, p) != orientation || edgeSide(b2, c2, p) != orientation ||
          edgeSide(c2, a2, p) != orientation)
        {
          continue;
        }
        // z of the face above (x, y), by its plane.
        const double w0 = ((b2.x - p.x) * (c2.y - p.y) - (b2.y - p.y) * (c2.x - p.x)) / area;
        const double w1 = ((c2.x - p.x) * (a2.y - p.y) - (c2.y - p.y) * (a2.x - p.x)) / area;
        const double z = w0 * a.z + w1 * b.z + (1.0 - w0 - w1) * c.z;
        // Wound outward: a face seen counter-clockwise from above (+z) faces up, so the column
        // leaves the inside going up through it.
        hits.push_back(
          { static_cast<std::uint32_t>(y * nx + x), { static_cast<float>(z), -orientation } });
      }
    }
  }
  std::vector<std::uint32_t> start(slice + 1, 0);
  for (const ColumnHit& hit : hits)
  {
    ++start[hit.column + 1];
  }
  for (std::size_t i = 0; i < slice; ++i)
  {
    start[i + 1] += start[i];
  }
  std::vector<Crossing> crossings(hits.size());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (const ColumnHit& hit : hits)
    {
      crossings[fill[hit.column]++] = hit.crossing;
    }
  }
  const float inside = field.bandInside_;
  const float outside = field.bandOutside_;
  parallelFor(static_cast<std::size_t>(ny),
    options.threads,
    [&](std::size_t y)
    {
      // The row's columns side by side, z outermost, so the grid is written in memory order.
      const std::size_t row = y * static_cast<std::size_t>(nx);
      std::vector<std::uint32_t> next(static_cast<std::size_t>(nx));
      std::vector<int> winding(static_cast<std::size_t>(nx), 0);
      for (int x = 0; x < nx; ++x)
      {
        const std::size_t column = row + static_cast<std::size_t>(x);
        std::sort(crossings.data() + start[column],
          crossings.data() + start[column + 1],
          [](const Crossing& l, const Crossing& r)
          { return l.z < r.z || (l.z == r.z && l.delta < r.delta); });
        next[static_cast<std::size_t>(x)] = start[column];
      }
      for (int z = 0; z < nz; ++z)
      {
        const float pz = origin.z + static_cast<float>(z) * h;
        float* value = distance.data() + static_cast<std::size_t>(z) * slice + row;
        for (std::size_t x = 0; x < static_cast<std::size_t>(nx); ++x)
        {
          const std::uint32_t end = start[row + x + 1];
          while (next[x] != end && crossings[next[x]].z < pz)
          {
            winding[x] += crossings[next[x]++].delta;
          }
          const float d = std::sqrt(value[x]); // squared until here
          value[x] = winding[x] > 0 ? -std::min(d, inside) : std::min(d, outside);
        }
      }
    });
  field.buildCellMasks(field.buildFarBound(), options.threads);
  field.buildRings(options.threads);
  return field;
}

DistanceField DistanceField::fromSurface(const ParametricSurface& surface,
  const DistanceFieldOptions& options)
{
  DistanceField field;
  glm::vec3 lo(0.0f);
  glm::vec3 hi(0.0f);
  surface.bounds(lo, hi);
  field.allocate(lo, hi, options, 0.0f); // every value is written below
  const int nx = field.dims_[0];
  const int ny = field.dims_[1];
  const int nz = field.dims_[2];
  const float h = field.voxel_;
  const float reach = std::max(field.bandOutside_, field.bandInside_);
  parallelFor(static_cast<std::size_t>(nz),
    options.threads,
    [&](std::size_t z)
    {
      for (int y = 0; y < ny; ++y)
      {
        for (int x = 0; x < nx; ++x)
        {
          const glm::vec3 p = field.origin_ +
            glm::vec3(
              static_cast<float>(x) * h, static_cast<float>(y) * h, static_cast<float>(z) * h);
          // Far from the surface only the side counts, and costs less than the distance.
          const float d = surface.distanceLowerBound(p) >= reach
            ? (surface.contains(p) ? -reach : reach)
            : surface.signedDistance(p).distance;
          const std::size_t index =
            (z * static_cast<std::size_t>(ny) + static_cast<std::size_t>(y)) *
              static_cast<std::size_t>(nx) +
            static_cast<std::size_t>(x);
          field.values_[index] =
            d < 0.0f ? -std::min(-d, field.bandInside_) : std::min(d, field.bandOutside_);
        }
      }
    });
  field.buildCellMasks(field.buildFarBound(), options.threads);
  field.buildRings(options.threads);
  return field;
}
} // namespace hair
