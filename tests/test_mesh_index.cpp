// The padded linear indices of the mesh (src/mesh/mesh.hpp): cell_ij inverts cell(i, j) over
// the whole padded range, ghosts included.
#include <gtest/gtest.h>

#include "mesh/mesh.hpp"

namespace crater {
namespace {

TEST(MeshIndex, CellIjInvertsCellOverThePaddedRange) {
  const Mesh m(Geometry::planar, {0, 1, 2, 3}, {0, 1, 2});  // 3 x 2 cells
  ASSERT_EQ(m.sx, 3 + 2 * NG);
  for (int j = -NG; j < m.ny + NG; ++j)
    for (int i = -NG; i < m.nx + NG; ++i) {
      const auto [ci, cj] = m.cell_ij(m.cell(i, j));
      EXPECT_EQ(ci, i);
      EXPECT_EQ(cj, j);
    }
  // By hand: cell (2, 1) is at (1 + NG) sx + 2 + NG.
  const auto [i, j] = m.cell_ij(static_cast<std::size_t>((1 + NG) * m.sx + 2 + NG));
  EXPECT_EQ(i, 2);
  EXPECT_EQ(j, 1);
}

}  // namespace
}  // namespace crater
