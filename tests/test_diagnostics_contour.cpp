// Marching squares (diagnostics/contour.hpp): exact on a linear field, closed loops, saddles.
#include <gtest/gtest.h>

#include <cmath>

#include "diagnostics/contour.hpp"

namespace crater {
namespace {

std::vector<double> lattice(int n, double lo, double step) {
  std::vector<double> v;
  for (int k = 0; k < n; ++k) v.push_back(lo + step * k);
  return v;
}

TEST(DiagnosticsContour, LinearFieldGivesTheExactLine) {
  // Non-uniform lattice; f = x + 2 y is linear, so edge interpolation is exact. The line passes
  // exactly through the lattice point (0.5, 0.35): it appears once.
  const std::vector<double> xs = {0.0, 0.1, 0.25, 0.5, 0.6, 1.0};
  const std::vector<double> ys = {0.0, 0.3, 0.35, 0.7, 1.0};
  std::vector<double> f;
  for (double y : ys)
    for (double x : xs) f.push_back(x + 2.0 * y);
  const auto lines = diagnostics::contour_lines(xs, ys, f, 1.2);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_FALSE(lines[0].closed);
  ASSERT_GE(lines[0].x.size(), 3u);
  for (std::size_t k = 0; k < lines[0].x.size(); ++k)
    EXPECT_NEAR(lines[0].x[k] + 2.0 * lines[0].y[k], 1.2, 1e-14);
  // Consecutive points are distinct and ordered along the line (y decreasing or increasing).
  const double dir = lines[0].y[1] - lines[0].y[0];
  for (std::size_t k = 1; k < lines[0].y.size(); ++k)
    EXPECT_GT((lines[0].y[k] - lines[0].y[k - 1]) * dir, 0.0);
}

TEST(DiagnosticsContour, BumpGivesOneClosedLoop) {
  const auto xs = lattice(21, -1.0, 0.1), ys = lattice(21, -1.0, 0.1);
  std::vector<double> f;
  for (double y : ys)
    for (double x : xs) f.push_back(1.0 - (x * x + y * y));  // level 0.75: the circle r = 0.5
  const auto lines = diagnostics::contour_lines(xs, ys, f, 0.75);
  ASSERT_EQ(lines.size(), 1u);
  const auto& pl = lines[0];
  EXPECT_TRUE(pl.closed);
  EXPECT_EQ(pl.x.front(), pl.x.back());
  EXPECT_EQ(pl.y.front(), pl.y.back());
  // Linear interpolation of a quadratic along an edge 0.1 long: within 0.1^2 / 4 of r = 0.5.
  for (std::size_t k = 0; k < pl.x.size(); ++k)
    EXPECT_NEAR(std::hypot(pl.x[k], pl.y[k]), 0.5, 0.0025);
  EXPECT_GE(pl.x.size(), 17u);  // at least the 16 crossings of the circle with the lattice rows
}

TEST(DiagnosticsContour, SaddleIsResolvedByTheCentre) {
  // One square (values listed row by row from y = 0), inside corners (0, 0) and (1, 1). Centre
  // inside: the inside corners connect, the two outside corners are cut off; centre outside: the
  // inside corners are cut off.
  const std::vector<double> xs = {0.0, 1.0}, ys = {0.0, 1.0};
  const auto high = diagnostics::contour_lines(xs, ys, {1.0, 0.0, 0.2, 1.0}, 0.5);  // mean 0.55
  const auto low = diagnostics::contour_lines(xs, ys, {1.0, 0.0, 0.0, 1.0}, 0.6);   // mean 0.5
  ASSERT_EQ(high.size(), 2u);
  ASSERT_EQ(low.size(), 2u);
  // Centre inside: segments cut the outside corners (1, 0) and (0, 1).
  for (const auto& pl : high) {
    const double cx = 0.5 * (pl.x[0] + pl.x[1]), cy = 0.5 * (pl.y[0] + pl.y[1]);
    EXPECT_TRUE((cx > 0.5 && cy < 0.5) || (cx < 0.5 && cy > 0.5)) << cx << " " << cy;
  }
  // Centre outside: segments cut the inside corners (0, 0) and (1, 1).
  for (const auto& pl : low) {
    const double cx = 0.5 * (pl.x[0] + pl.x[1]), cy = 0.5 * (pl.y[0] + pl.y[1]);
    EXPECT_TRUE((cx < 0.5 && cy < 0.5) || (cx > 0.5 && cy > 0.5)) << cx << " " << cy;
  }
}

}  // namespace
}  // namespace crater
