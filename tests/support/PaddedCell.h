#pragma once
/**
 * @file PaddedCell.h
 * @brief One hexahedral cell's corner values as a 4×4×4 regular grid whose other points are all
 * outside (−1): the isosurface tests' way to extract a single marching-cubes case, closed.
 */
#include "hair/iso/ScalarField.h"

#include <array>
#include <cstddef>

namespace follicle::test
{
/// Values of one cell in VTK corner order (hair::kHexCorners), placed at grid points (1..2)³.
inline hair::RegularGrid paddedCell(const std::array<float, 8>& cell)
{
  hair::RegularGrid grid;
  grid.dims = { 4, 4, 4 };
  grid.values.assign(64, -1.0f);
  const auto& corner = hair::kHexCorners;
  for (int c = 0; c < 8; ++c)
  {
    grid.values[grid.index(1 + corner[c][0], 1 + corner[c][1], 1 + corner[c][2])] =
      cell[static_cast<std::size_t>(c)];
  }
  return grid;
}
} // namespace follicle::test
