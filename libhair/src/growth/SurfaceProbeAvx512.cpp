#include "SurfaceProbeAvx512.h"

// GCC 12's AVX-512 headers make their "undefined" registers from themselves, which its own
// uninitialised-use warnings flag inside every intrinsic that takes one (GCC bug 105593).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>

#include <algorithm>
#include <limits>

// The AVX2 probe (SurfaceProbe.cpp) over a whole strand group, 2 × kSurfaceLanes lanes in one
// 512-bit register: the same float operations in the same order, masks in place of blends, so
// each lane gets the bits the lane-by-lane reference gives. No lambdas here: they would not
// inherit the target.
#define HAIR_AVX512 __attribute__((target("avx512f")))

namespace hair
{
namespace
{
struct Axis16
{
  __m512 origin, scale, top, hi;
};

HAIR_AVX512 inline void makeAxes16(const DistanceFieldView& f, Axis16 axes[3])
{
  const float origin[3] = { f.origin.x, f.origin.y, f.origin.z };
  const int dims[3] = { f.nx, f.ny, f.nz };
  for (int a = 0; a < 3; ++a)
  {
    axes[a].origin = _mm512_set1_ps(origin[a]);
    axes[a].scale = _mm512_set1_ps(f.inverseVoxel);
    axes[a].top = _mm512_set1_ps(static_cast<float>(dims[a] - 1));
    axes[a].hi = _mm512_set1_ps(origin[a] + f.voxel * static_cast<float>(dims[a] - 1));
  }
}

/// offGridBoundDistanceField of 16 lanes.
HAIR_AVX512 inline __m512 offGrid16(const __m512 p[3], const Axis16 axes[3], __m512 bound)
{
  const __m512 zero = _mm512_setzero_ps();
  __m512 outside = zero;
  for (int a = 0; a < 3; ++a)
  {
    const __m512 below = _mm512_max_ps(_mm512_sub_ps(axes[a].origin, p[a]), zero);
    const __m512 above = _mm512_max_ps(_mm512_sub_ps(p[a], axes[a].hi), zero);
    const __m512 beyond = _mm512_add_ps(below, above);
    outside = a == 0 ? _mm512_mul_ps(beyond, beyond)
                     : _mm512_add_ps(outside, _mm512_mul_ps(beyond, beyond));
  }
  const __mmask16 isOutside = _mm512_cmp_ps_mask(outside, zero, _CMP_GT_OQ);
  if (isOutside == 0)
  {
    return bound;
  }
  const __m512 grown =
    _mm512_mul_ps(_mm512_sqrt_ps(_mm512_add_ps(outside, _mm512_mul_ps(bound, bound))),
      _mm512_set1_ps(1.0f - 1e-6f));
  return _mm512_mask_blend_ps(isOutside, bound, grown);
}

/// blockBoundDistanceField of 16 lanes.
HAIR_AVX512 inline __m512 blockBound16(const DistanceFieldView& f,
  const float* table,
  const __m512 p[3],
  const Axis16 axes[3])
{
  const int blocks[3] = { f.fx, f.fy, f.fz };
  __m512i cell[3];
  for (int a = 0; a < 3; ++a)
  {
    __m512 g = _mm512_mul_ps(_mm512_sub_ps(p[a], axes[a].origin), _mm512_set1_ps(f.inverseBlock));
    g = _mm512_min_ps(
      _mm512_max_ps(g, _mm512_setzero_ps()), _mm512_set1_ps(static_cast<float>(blocks[a] - 1)));
    cell[a] = _mm512_cvttps_epi32(g);
  }
  const __m512i index = _mm512_add_epi32(
    _mm512_mullo_epi32(
      _mm512_add_epi32(_mm512_mullo_epi32(cell[2], _mm512_set1_epi32(f.fy)), cell[1]),
      _mm512_set1_epi32(f.fx)),
    cell[0]);
  return offGrid16(p, axes, _mm512_i32gather_ps(index, table, 4));
}

HAIR_AVX512 inline __m512 lerp16(__m512 a, __m512 b, __m512 t)
{
  return _mm512_add_ps(a, _mm512_mul_ps(t, _mm512_sub_ps(b, a)));
}

struct Cells16
{
  __m512i base;
  __m512i k[3];
  __m512 w[3];
};

HAIR_AVX512 inline Cells16 cells16(const DistanceFieldView& f,
  const __m512 p[3],
  const Axis16 axes[3])
{
  const int dims[3] = { f.nx, f.ny, f.nz };
  Cells16 c;
  for (int a = 0; a < 3; ++a)
  {
    __m512 g = _mm512_mul_ps(_mm512_sub_ps(p[a], axes[a].origin), axes[a].scale);
    g = _mm512_min_ps(_mm512_max_ps(g, _mm512_setzero_ps()), axes[a].top);
    c.k[a] = _mm512_min_epi32(_mm512_cvttps_epi32(g), _mm512_set1_epi32(dims[a] - 2));
    c.w[a] = _mm512_sub_ps(g, _mm512_cvtepi32_ps(c.k[a]));
  }
  c.base = _mm512_add_epi32(
    _mm512_mullo_epi32(
      _mm512_add_epi32(_mm512_mullo_epi32(c.k[2], _mm512_set1_epi32(f.ny)), c.k[1]),
      _mm512_set1_epi32(f.nx)),
    c.k[0]);
  return c;
}

/// The lanes of @p active whose cell @p mask holds (cellMasked).
HAIR_AVX512 inline __mmask16 masked16(const DistanceFieldView& f,
  const std::uint64_t* mask,
  const Cells16& c,
  __mmask16 active)
{
  if (mask == nullptr)
  {
    return active;
  }
  const __m512i three = _mm512_set1_epi32(3);
  const __m512i word = _mm512_add_epi32(
    _mm512_mullo_epi32(
      _mm512_add_epi32(_mm512_mullo_epi32(_mm512_srli_epi32(c.k[2], 2), _mm512_set1_epi32(f.fy)),
        _mm512_srli_epi32(c.k[1], 2)),
      _mm512_set1_epi32(f.fx)),
    _mm512_srli_epi32(c.k[0], 2));
  const __m512i bit =
    _mm512_add_epi32(_mm512_add_epi32(_mm512_slli_epi32(_mm512_and_si512(c.k[2], three), 4),
                       _mm512_slli_epi32(_mm512_and_si512(c.k[1], three), 2)),
      _mm512_and_si512(c.k[0], three));
  const __m512i half = _mm512_add_epi32(_mm512_slli_epi32(word, 1), _mm512_srli_epi32(bit, 5));
  const __m512i bits = _mm512_mask_i32gather_epi32(
    _mm512_setzero_si512(), active, half, reinterpret_cast<const int*>(mask), 4);
  const __m512i one = _mm512_set1_epi32(1);
  const __m512i set =
    _mm512_and_si512(_mm512_srlv_epi32(bits, _mm512_and_si512(bit, _mm512_set1_epi32(31))), one);
  return active & _mm512_cmpeq_epi32_mask(set, one);
}

struct Corners16
{
  __m512 corner[8];
};

HAIR_AVX512 inline Corners16 corners16(const DistanceFieldView& f, const Cells16& c, __mmask16 mask)
{
  const int sy = f.nx;
  const int sz = f.nx * f.ny;
  Corners16 k;
  for (int i = 0; i < 8; ++i)
  {
    const int offset = (i & 1) + ((i >> 1) & 1) * sy + (i >> 2) * sz;
    k.corner[i] = _mm512_mask_i32gather_ps(
      _mm512_setzero_ps(), mask, _mm512_add_epi32(c.base, _mm512_set1_epi32(offset)), f.values, 4);
  }
  return k;
}

HAIR_AVX512 inline __m512 interpolate16(const Corners16& k, const Cells16& c)
{
  const __m512* v = k.corner;
  const __m512* w = c.w;
  const __m512 c00 = lerp16(v[0], v[1], w[0]);
  const __m512 c10 = lerp16(v[2], v[3], w[0]);
  const __m512 c01 = lerp16(v[4], v[5], w[0]);
  const __m512 c11 = lerp16(v[6], v[7], w[0]);
  const __m512 c0 = lerp16(c00, c10, w[1]);
  const __m512 c1 = lerp16(c01, c11, w[1]);
  return lerp16(c0, c1, w[2]);
}

HAIR_AVX512 inline void gradient16(const DistanceFieldView& f,
  const Corners16& k,
  const Cells16& c,
  __m512 g[3])
{
  const __m512* v = k.corner;
  const __m512* w = c.w;
  const __m512 dx = lerp16(lerp16(_mm512_sub_ps(v[1], v[0]), _mm512_sub_ps(v[3], v[2]), w[1]),
    lerp16(_mm512_sub_ps(v[5], v[4]), _mm512_sub_ps(v[7], v[6]), w[1]),
    w[2]);
  const __m512 dy = lerp16(lerp16(_mm512_sub_ps(v[2], v[0]), _mm512_sub_ps(v[3], v[1]), w[0]),
    lerp16(_mm512_sub_ps(v[6], v[4]), _mm512_sub_ps(v[7], v[5]), w[0]),
    w[2]);
  const __m512 dz = lerp16(lerp16(_mm512_sub_ps(v[4], v[0]), _mm512_sub_ps(v[5], v[1]), w[0]),
    lerp16(_mm512_sub_ps(v[6], v[2]), _mm512_sub_ps(v[7], v[3]), w[0]),
    w[1]);
  const __m512 scale = _mm512_set1_ps(f.inverseVoxel);
  g[0] = _mm512_mul_ps(dx, scale);
  g[1] = _mm512_mul_ps(dy, scale);
  g[2] = _mm512_mul_ps(dz, scale);
}

HAIR_AVX512 inline __m512 length16(__m512 x, __m512 y, __m512 z)
{
  return _mm512_sqrt_ps(
    _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(x, x), _mm512_mul_ps(y, y)), _mm512_mul_ps(z, z)));
}

/// roundGridCoordinate of 16 lanes: -1 where |x| ≥ 10⁹.
HAIR_AVX512 inline __m512i round16(__m512 x)
{
  const __m512 whole = _mm512_roundscale_ps(x, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC);
  const __m512 fraction = _mm512_sub_ps(x, whole);
  const __mmask16 up = _mm512_cmp_ps_mask(fraction, _mm512_set1_ps(0.5f), _CMP_GE_OQ);
  const __mmask16 down = _mm512_cmp_ps_mask(fraction, _mm512_set1_ps(-0.5f), _CMP_LE_OQ);
  const __m512i one = _mm512_set1_epi32(1);
  __m512i rounded = _mm512_cvttps_epi32(whole);
  rounded = _mm512_mask_add_epi32(rounded, up, rounded, one);
  rounded = _mm512_mask_sub_epi32(rounded, down, rounded, one);
  const __mmask16 inRange = _mm512_cmp_ps_mask(_mm512_abs_ps(x), _mm512_set1_ps(1e9f), _CMP_LT_OQ);
  return _mm512_mask_blend_epi32(inRange, _mm512_set1_epi32(-1), rounded);
}

/// lipschitzBoundDistanceField of the lanes in @p active (others: the lowest float).
HAIR_AVX512 inline __m512 lipschitz16(const DistanceFieldView& f,
  const __m512 q[3],
  const __m512 n[3],
  __mmask16 active)
{
  const float origin[3] = { f.origin.x, f.origin.y, f.origin.z };
  const int dims[3] = { f.nx, f.ny, f.nz };
  __m512 best = _mm512_set1_ps(-std::numeric_limits<float>::max());
  for (const float reach : { 0.75f, 1.25f })
  {
    const __m512 along = _mm512_set1_ps(reach * f.voxel);
    __m512i grid[3];
    __mmask16 valid = active;
    for (int a = 0; a < 3; ++a)
    {
      const __m512 g = _mm512_mul_ps(
        _mm512_sub_ps(_mm512_add_ps(q[a], _mm512_mul_ps(along, n[a])), _mm512_set1_ps(origin[a])),
        _mm512_set1_ps(f.inverseVoxel));
      grid[a] = round16(g);
      valid = valid & ~_mm512_cmpgt_epi32_mask(_mm512_setzero_si512(), grid[a]) &
        _mm512_cmpgt_epi32_mask(_mm512_set1_epi32(dims[a]), grid[a]);
    }
    if (valid == 0)
    {
      continue;
    }
    const __m512i index = _mm512_add_epi32(
      _mm512_mullo_epi32(
        _mm512_add_epi32(_mm512_mullo_epi32(grid[2], _mm512_set1_epi32(f.ny)), grid[1]),
        _mm512_set1_epi32(f.nx)),
      grid[0]);
    const __m512 value = _mm512_mask_i32gather_ps(_mm512_setzero_ps(), valid, index, f.values, 4);
    __m512 offset[3];
    for (int a = 0; a < 3; ++a)
    {
      const __m512 c = _mm512_add_ps(_mm512_set1_ps(origin[a]),
        _mm512_mul_ps(_mm512_set1_ps(f.voxel), _mm512_cvtepi32_ps(grid[a])));
      offset[a] = _mm512_sub_ps(q[a], c);
    }
    const __m512 candidate = _mm512_sub_ps(
      _mm512_sub_ps(value,
        _mm512_mul_ps(length16(offset[0], offset[1], offset[2]), _mm512_set1_ps(1.0f + 1e-5f))),
      _mm512_set1_ps(1e-6f * f.voxel));
    const __mmask16 better = valid & _mm512_cmp_ps_mask(best, candidate, _CMP_LT_OQ);
    best = _mm512_mask_blend_ps(better, best, candidate);
  }
  return best;
}
} // namespace

bool hasAvx512()
{
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") != 0;
}

HAIR_AVX512 bool probeAvx512(const DistanceFieldView& f,
  const SurfaceProbeLanes& in,
  unsigned mayCrossLanes)
{
  const auto mayCross = static_cast<__mmask16>(mayCrossLanes);
  const __m512 p[3] = { _mm512_loadu_ps(in.x), _mm512_loadu_ps(in.y), _mm512_loadu_ps(in.z) };
  Axis16 axes[3];
  makeAxes16(f, axes);
  const __m512 zero = _mm512_setzero_ps();
  const __m512 error = _mm512_set1_ps(in.fieldError);
  const __m512 target = _mm512_loadu_ps(in.target);
  const Cells16 cells = cells16(f, p, axes);
  const __mmask16 all = 0xFFFF;
  __mmask16 bandGroup = all;
  __mmask16 useBlock = all;
  __m512 far = zero;
  __m512i code = _mm512_set1_epi32(kBandGroupCode);
  if (f.rings != nullptr)
  {
    static_assert(kRingGroup == 2, "groups of 2³ cells: a shift by one");
    const __m512i group = _mm512_add_epi32(
      _mm512_mullo_epi32(_mm512_add_epi32(_mm512_mullo_epi32(_mm512_srli_epi32(cells.k[2], 1),
                                            _mm512_set1_epi32(f.ry)),
                           _mm512_srli_epi32(cells.k[1], 1)),
        _mm512_set1_epi32(f.rx)),
      _mm512_srli_epi32(cells.k[0], 1));
    code = _mm512_and_si512(_mm512_i32gather_epi32(group, f.rings, 1), _mm512_set1_epi32(0xFF));
    bandGroup = _mm512_cmpgt_epi32_mask(code, _mm512_set1_epi32(kBandGroupCode - 1));
    const __m512i ring = _mm512_mask_blend_epi32(bandGroup, code, _mm512_setzero_si512());
    useBlock = _mm512_cmpeq_epi32_mask(ring, _mm512_set1_epi32(kRingCap));
    const __m512 out = _mm512_mul_ps(
      _mm512_add_ps(_mm512_mul_ps(_mm512_cvtepi32_ps(_mm512_sub_epi32(ring, _mm512_set1_epi32(1))),
                      _mm512_set1_ps(f.ringStep)),
        _mm512_set1_ps(f.ringBase)),
      _mm512_set1_ps(1.0f - 1e-6f));
    far = _mm512_mask_blend_ps(bandGroup, out, zero);
  }
  far = offGrid16(p, axes, far);
  if (useBlock != 0)
  {
    far = _mm512_mask_blend_ps(useBlock, far, _mm512_max_ps(far, blockBound16(f, f.far, p, axes)));
  }
  __m512 clear = far;
  const __mmask16 thin = f.thin != nullptr ? mayCross : 0;
  if (thin != 0)
  {
    clear = _mm512_mask_blend_ps(thin, clear, _mm512_max_ps(far, blockBound16(f, f.thin, p, axes)));
  }
  const __m512 sure = _mm512_max_ps(target, error);
  const __mmask16 distant = _mm512_cmp_ps_mask(far, _mm512_add_ps(sure, error), _CMP_GE_OQ);
  const __m512 lowest = _mm512_add_ps(
    _mm512_mul_ps(_mm512_cvtepi32_ps(_mm512_sub_epi32(code, _mm512_set1_epi32(kBandGroupCode))),
      _mm512_set1_ps(f.groupStep)),
    _mm512_set1_ps(f.groupFloor));
  const __mmask16 floored = ~mayCross & ~distant & bandGroup &
    _mm512_cmp_ps_mask(
      lowest, _mm512_add_ps(sure, _mm512_set1_ps(kProbeFloorMargin * f.voxel)), _CMP_GE_OQ);
  const __mmask16 sampled = ~(distant | floored);
  const __m512 settledLower =
    _mm512_mask_blend_ps(floored, far, _mm512_max_ps(_mm512_sub_ps(lowest, error), far));
  __mmask16 bandBits = bandGroup & sampled;
  if (bandBits != 0)
  {
    bandBits = masked16(f, f.bandCells, cells, bandBits);
  }
  __mmask16 near = 0;
  const __m512 unknown = _mm512_set1_ps(std::numeric_limits<float>::quiet_NaN());
  _mm512_storeu_ps(in.phi, unknown);
  _mm512_storeu_ps(in.lower, settledLower);
  if (sampled != 0)
  {
    const __mmask16 inBand = bandBits & sampled;
    __m512 phi = _mm512_set1_ps(f.bandOutside);
    __mmask16 certified = 0;
    if (inBand != 0)
    {
      const Corners16 corners = corners16(f, cells, inBand);
      phi = _mm512_mask_blend_ps(inBand, phi, interpolate16(corners, cells));
      const __mmask16 unsure = inBand & _mm512_cmp_ps_mask(phi, target, _CMP_GE_OQ) &
        _mm512_cmp_ps_mask(phi, error, _CMP_LT_OQ);
      if (unsure != 0)
      {
        __m512 g[3];
        gradient16(f, corners, cells, g);
        const __m512 slope = length16(g[0], g[1], g[2]);
        const __mmask16 sloped = unsure & _mm512_cmp_ps_mask(slope, zero, _CMP_GT_OQ);
        const __m512 n[3] = {
          _mm512_div_ps(g[0], slope), _mm512_div_ps(g[1], slope), _mm512_div_ps(g[2], slope)
        };
        const __m512 bound = lipschitz16(f, p, n, sloped);
        certified = sloped & _mm512_cmp_ps_mask(bound, target, _CMP_GE_OQ);
      }
    }
    _mm512_storeu_ps(in.phi, _mm512_mask_blend_ps(sampled, unknown, phi));
    _mm512_storeu_ps(in.lower,
      _mm512_mask_blend_ps(sampled, settledLower, _mm512_max_ps(_mm512_sub_ps(phi, error), far)));
    clear = _mm512_mask_blend_ps(sampled, clear, _mm512_max_ps(_mm512_sub_ps(phi, error), clear));
    near = ~certified & sampled &
      (_mm512_cmp_ps_mask(phi, target, _CMP_LT_OQ) | _mm512_cmp_ps_mask(phi, error, _CMP_LT_OQ));
  }
  __mmask16 cross = 0;
  if (mayCross != 0)
  {
    const __m512 step = _mm512_loadu_ps(in.step);
    const __mmask16 longEnough =
      _mm512_cmp_ps_mask(step, _mm512_set1_ps(in.crossingMinimum), _CMP_GT_OQ);
    const __mmask16 uncovered =
      _mm512_cmp_ps_mask(_mm512_add_ps(_mm512_loadu_ps(in.clearBefore), clear), step, _CMP_LT_OQ);
    cross = mayCross & longEnough & uncovered;
  }
  const __m512 one = _mm512_set1_ps(1.0f);
  const __mmask16 rare = near | cross;
  _mm512_storeu_ps(in.clear, clear);
  _mm512_storeu_ps(in.cross, _mm512_mask_blend_ps(cross, zero, one));
  _mm512_storeu_ps(in.near, _mm512_mask_blend_ps(near, zero, one));
  _mm512_storeu_ps(in.rare, _mm512_mask_blend_ps(rare, zero, one));
  if (in.bitsWritten != nullptr)
  {
    *in.crossBits = cross;
    *in.nearBits = near;
    *in.bitsWritten = true;
  }
  return rare != 0;
}

namespace
{
/// The cells of samples k = 1 … pieces - 1 of the segment from @p previous to @p q, and which of
/// the 16 sample slots are samples.
HAIR_AVX512 inline __mmask16 segmentCells16(const DistanceFieldView& f,
  const Axis16 axes[3],
  const glm::vec3& previous,
  const glm::vec3& q,
  int pieces,
  Cells16& cells)
{
  const glm::vec3 d = q - previous;
  const float from[3] = { previous.x, previous.y, previous.z };
  const float along[3] = { d.x, d.y, d.z };
  // Samples 1 … pieces - 1, at most 15: one register.
  const __m512i k = _mm512_add_epi32(
    _mm512_set1_epi32(1), _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15));
  const __mmask16 valid = _mm512_cmpgt_epi32_mask(_mm512_set1_epi32(pieces), k);
  const __m512 t = _mm512_div_ps(_mm512_cvtepi32_ps(k), _mm512_set1_ps(static_cast<float>(pieces)));
  __m512 x[3];
  for (int a = 0; a < 3; ++a)
  {
    x[a] = _mm512_add_ps(_mm512_set1_ps(from[a]), _mm512_mul_ps(t, _mm512_set1_ps(along[a])));
  }
  cells = cells16(f, x, axes);
  return valid;
}

/// The first sample of @p near (cells whose mask holds a negative corner) inside, or -1.
HAIR_AVX512 inline int firstInsideOfCells16(const DistanceFieldView& f,
  const Cells16& cells,
  __mmask16 near)
{
  const __m512 phi = interpolate16(corners16(f, cells, near), cells);
  const auto inside =
    static_cast<unsigned>(near & _mm512_cmp_ps_mask(phi, _mm512_setzero_ps(), _CMP_LT_OQ));
  return inside != 0 ? 1 + __builtin_ctz(inside) : -1;
}
} // namespace

HAIR_AVX512 int firstInsideAvx512(const DistanceFieldView& f,
  const glm::vec3& previous,
  const glm::vec3& q,
  int pieces)
{
  Axis16 axes[3];
  makeAxes16(f, axes);
  Cells16 cells;
  const __mmask16 valid = segmentCells16(f, axes, previous, q, pieces, cells);
  const __mmask16 near = masked16(f, f.insideCells, cells, valid);
  return near == 0 ? -1 : firstInsideOfCells16(f, cells, near);
}

HAIR_AVX512 void blockBoundsAvx512(const DistanceFieldView& f,
  const float* table,
  const float* x,
  const float* y,
  const float* z,
  float* bounds)
{
  Axis16 axes[3];
  makeAxes16(f, axes);
  const __m512 p[3] = { _mm512_loadu_ps(x), _mm512_loadu_ps(y), _mm512_loadu_ps(z) };
  _mm512_storeu_ps(bounds, blockBound16(f, table, p, axes));
}

HAIR_AVX512 void firstInsideManyAvx512(const DistanceFieldView& f,
  const SegmentWalk* walks,
  int count,
  int* entries)
{
  Axis16 axes[3];
  makeAxes16(f, axes);
  constexpr int kBatch = 16;
  for (int first = 0; first < count; first += kBatch)
  {
    const int last = std::min(count, first + kBatch);
    // No branch on a mask read until all of the batch's are issued.
    __mmask16 near[kBatch];
    for (int w = first; w < last; ++w)
    {
      Cells16 cells;
      const SegmentWalk& walk = walks[w];
      const __mmask16 valid = segmentCells16(f, axes, walk.previous, walk.q, walk.pieces, cells);
      near[w - first] = masked16(f, f.insideCells, cells, valid);
    }
    for (int w = first; w < last; ++w)
    {
      const __mmask16 laneNear = near[w - first];
      if (laneNear == 0)
      {
        entries[w] = -1;
        continue;
      }
      Cells16 cells;
      const SegmentWalk& walk = walks[w];
      segmentCells16(f, axes, walk.previous, walk.q, walk.pieces, cells);
      entries[w] = firstInsideOfCells16(f, cells, laneNear);
    }
  }
}
} // namespace hair

#pragma GCC diagnostic pop
