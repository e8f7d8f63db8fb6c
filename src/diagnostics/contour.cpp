#include "diagnostics/contour.hpp"

#include <array>
#include <unordered_map>
#include <utility>

namespace crater::diagnostics {

namespace {

struct Lattice {
  const std::vector<double>& xs;
  const std::vector<double>& ys;
  const std::vector<double>& f;
  double level;

  [[nodiscard]] std::size_t nx() const { return xs.size(); }
  [[nodiscard]] double value(std::size_t a, std::size_t b) const { return f[b * nx() + a]; }
  [[nodiscard]] bool inside(std::size_t a, std::size_t b) const { return value(a, b) >= level; }
  // Edge ids: 2 p for the edge from point p = b nx + a to (a+1, b), 2 p + 1 for the edge to
  // (a, b+1).
  [[nodiscard]] std::size_t horizontal(std::size_t a, std::size_t b) const {
    return 2 * (b * nx() + a);
  }
  [[nodiscard]] std::size_t vertical(std::size_t a, std::size_t b) const {
    return 2 * (b * nx() + a) + 1;
  }
  // Where the level crosses edge `e` (linear interpolation between its end values).
  [[nodiscard]] std::pair<double, double> crossing(std::size_t e) const {
    const std::size_t p = e / 2, a = p % nx(), b = p / nx();
    const bool vert = e % 2 == 1;
    const std::size_t a1 = vert ? a : a + 1, b1 = vert ? b + 1 : b;
    const double f0 = value(a, b), f1 = value(a1, b1);
    const double t = f1 != f0 ? (level - f0) / (f1 - f0) : 0.5;
    return {xs[a] + t * (xs[a1] - xs[a]), ys[b] + t * (ys[b1] - ys[b])};
  }
};

}  // namespace

std::vector<Polyline> contour_lines(const std::vector<double>& xs, const std::vector<double>& ys,
                                    const std::vector<double>& f, double level) {
  const Lattice L{xs, ys, f, level};
  std::vector<std::array<std::size_t, 2>> segments;  // pairs of edge ids
  for (std::size_t b = 0; b + 1 < ys.size(); ++b)
    for (std::size_t a = 0; a + 1 < xs.size(); ++a) {
      // Corners bl, br, tr, tl; edge k joins corner k and corner k + 1 (mod 4).
      const std::array<bool, 4> in = {L.inside(a, b), L.inside(a + 1, b), L.inside(a + 1, b + 1),
                                      L.inside(a, b + 1)};
      const std::array<std::size_t, 4> edge = {L.horizontal(a, b), L.vertical(a + 1, b),
                                               L.horizontal(a, b + 1), L.vertical(a, b)};
      std::array<std::size_t, 4> cut{};
      int n = 0;
      for (int k = 0; k < 4; ++k)
        if (in[static_cast<std::size_t>(k)] != in[static_cast<std::size_t>((k + 1) % 4)])
          cut[static_cast<std::size_t>(n++)] = edge[static_cast<std::size_t>(k)];
      if (n == 2) {
        segments.push_back({cut[0], cut[1]});
      } else if (n == 4) {
        // Saddle: cut off each corner whose side differs from the square's centre (the two
        // edges beside corner k are k - 1 and k).
        const double centre =
            0.25 * (L.value(a, b) + L.value(a + 1, b) + L.value(a + 1, b + 1) + L.value(a, b + 1));
        const bool centre_in = centre >= level;
        for (std::size_t k = 0; k < 4; ++k)
          if (in[k] != centre_in) segments.push_back({edge[(k + 3) % 4], edge[k]});
      }
    }

  // Chain the segments through their shared edges.
  std::unordered_map<std::size_t, std::array<int, 2>> at_edge;
  for (std::size_t s = 0; s < segments.size(); ++s)
    for (std::size_t e : segments[s]) {
      auto [it, fresh] = at_edge.try_emplace(e, std::array<int, 2>{-1, -1});
      it->second[it->second[0] < 0 ? 0 : 1] = static_cast<int>(s);
    }
  std::vector<bool> used(segments.size(), false);
  std::vector<Polyline> lines;
  auto trace = [&](std::size_t s, std::size_t start_edge) {
    Polyline pl;
    auto add = [&](std::size_t e) {
      const auto [x, y] = L.crossing(e);
      // A lattice point exactly at the level is the crossing of each edge through it: once.
      if (!pl.x.empty() && pl.x.back() == x && pl.y.back() == y) return;
      pl.x.push_back(x);
      pl.y.push_back(y);
    };
    add(start_edge);
    std::size_t edge = start_edge;
    for (int seg = static_cast<int>(s); seg >= 0;) {
      used[static_cast<std::size_t>(seg)] = true;
      const auto& sg = segments[static_cast<std::size_t>(seg)];
      edge = sg[0] == edge ? sg[1] : sg[0];
      add(edge);
      const auto& nb = at_edge.at(edge);
      seg = -1;
      for (int cand : nb)
        if (cand >= 0 && !used[static_cast<std::size_t>(cand)]) seg = cand;
    }
    pl.closed = edge == start_edge && pl.x.size() > 2;
    lines.push_back(std::move(pl));
  };
  // Open chains first, from an end (an edge with one segment), then the closed loops.
  for (std::size_t s = 0; s < segments.size(); ++s)
    for (std::size_t e : segments[s])
      if (!used[s] && at_edge.at(e)[1] < 0) trace(s, e);
  for (std::size_t s = 0; s < segments.size(); ++s)
    if (!used[s]) trace(s, segments[s][0]);
  return lines;
}

}  // namespace crater::diagnostics
