// lagrange/interface_band: the cells within `width` of a material interface, against bands drawn
// by hand on small meshes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lagrange/interface_band.hpp"

namespace crater {
namespace {

std::vector<double> nodes(int n) {
  std::vector<double> x(n + 1);
  for (int i = 0; i <= n; ++i) x[i] = i;
  return x;
}

struct Grid {
  Mesh mesh;
  State state;
  Grid(int nx, int ny, int nmat) : mesh(Geometry::planar, nodes(nx), nodes(ny)) {
    state.resize(nmat, mesh.cell_count(), mesh.node_count());
  }
  void put(int i, int j, std::size_t k, double f) { state.mat[k].vf[mesh.cell(i, j)] = f; }
  // The band as rows of '#' (in) and '.' (out), top row first.
  std::string band_picture(int width) {
    std::vector<std::uint8_t> band, scratch;
    std::vector<signed char> dominant;
    mark_interface_band(mesh, state, width, band, dominant, scratch);
    std::string out;
    for (int j = mesh.ny - 1; j >= 0; --j) {
      for (int i = 0; i < mesh.nx; ++i) out += band[mesh.cell(i, j)] ? '#' : '.';
      out += '\n';
    }
    return out;
  }
};

// Two pure materials meeting at a face (x = 4 of 9 columns, one row): the two cells beside the
// face are interface cells (their neighbour's material differs), the band spreads `width` from
// each.
TEST(InterfaceBand, PureMaterialsMeetingAtAFace) {
  Grid g(9, 1, 3);
  for (int i = 0; i < 9; ++i) g.put(i, 0, i < 4 ? 1 : 2, 1.0);
  EXPECT_EQ(g.band_picture(1), "..####...\n");
  EXPECT_EQ(g.band_picture(2), ".######..\n");
}

// One mixed cell in the middle of a single material (7 x 5): the band is the square of side
// 2 width + 1 around it, the mixed cell's neighbours included (their dominant material is the
// same, so only the mixed cell itself is an interface cell).
TEST(InterfaceBand, MixedCellGivesASquare) {
  Grid g(7, 5, 3);
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 7; ++i) g.put(i, j, 1, 1.0);
  g.put(3, 2, 1, 0.6);
  g.put(3, 2, 2, 0.4);
  EXPECT_EQ(g.band_picture(1),
            ".......\n"
            "..###..\n"
            "..###..\n"
            "..###..\n"
            ".......\n");
}

// Void counts as a material: a block against void has its edge in the band; a uniform field
// has no band at all.
TEST(InterfaceBand, VoidIsAMaterialAndAUniformFieldHasNone) {
  Grid g(4, 6, 2);
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 4; ++i) g.put(i, j, 1, 1.0);
  EXPECT_EQ(g.band_picture(2), "....\n....\n....\n....\n....\n....\n");
  for (int j = 3; j < 6; ++j)
    for (int i = 0; i < 4; ++i) {
      g.put(i, j, 1, 0.0);
      g.put(i, j, 0, 1.0);
    }
  // Rows 2 and 3 are the interface cells; width 1 adds rows 1 and 4.
  EXPECT_EQ(g.band_picture(1), "....\n####\n####\n####\n####\n....\n");
}

}  // namespace
}  // namespace crater
