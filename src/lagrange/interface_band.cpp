#include "lagrange/interface_band.hpp"

#include <algorithm>

namespace crater {

void mark_interface_band(const Mesh& m, const State& s, int width, std::vector<std::uint8_t>& band,
                         std::vector<signed char>& dominant, std::vector<std::uint8_t>& scratch) {
  const std::size_t nc = m.cell_count();
  band.assign(nc, 0);
  scratch.assign(nc, 0);
  dominant.assign(nc, -1);
  const std::size_t nmat = s.mat.size();
  // Dominant material of each cell; a cell holding two or more materials is an interface cell.
#pragma omp parallel for schedule(static)
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      int best = -1, present = 0;
      double best_vf = 0.0;
      for (std::size_t k = 0; k < nmat; ++k) {
        const double f = s.mat[k].vf[c];
        if (f <= 0.0) continue;
        ++present;
        if (f > best_vf) {
          best_vf = f;
          best = static_cast<int>(k);
        }
      }
      dominant[c] = static_cast<signed char>(best);
      scratch[c] = present > 1 ? 1 : 0;
    }
    // ... or one whose dominant material differs from a face neighbour's.
#pragma omp parallel for schedule(static)
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      const signed char d = dominant[c];
      bool differs = false;
      if (i > 0) differs |= dominant[m.cell(i - 1, j)] != d;
      if (i + 1 < m.nx) differs |= dominant[m.cell(i + 1, j)] != d;
      if (j > 0) differs |= dominant[m.cell(i, j - 1)] != d;
      if (j + 1 < m.ny) differs |= dominant[m.cell(i, j + 1)] != d;
      if (differs) band[c] = 1;  // band holds the interface cells for now
    }
#pragma omp parallel for schedule(static)
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      scratch[c] = static_cast<std::uint8_t>(scratch[c] | band[c]);
    }
  // Dilate by `width`: along i from scratch into band, then along j from band into scratch
  // (a separable max over the square), and the result back into band.
  auto dilate = [&](const std::vector<std::uint8_t>& from, std::vector<std::uint8_t>& to,
                    bool along_i) {
#pragma omp parallel for schedule(static)
    for (int j = 0; j < m.ny; ++j)
      for (int i = 0; i < m.nx; ++i) {
        const int at = along_i ? i : j, last = (along_i ? m.nx : m.ny) - 1;
        std::uint8_t b = 0;
        for (int d = std::max(0, at - width); d <= std::min(last, at + width) && !b; ++d)
          b = from[along_i ? m.cell(d, j) : m.cell(i, d)];
        to[m.cell(i, j)] = b;
      }
  };
  dilate(scratch, band, true);
  dilate(band, scratch, false);
  band.swap(scratch);
}

}  // namespace crater
