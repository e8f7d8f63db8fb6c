#pragma once
// The impact diagnostics' files in the output directory (docs/diagnostics.md), each written
// atomically (io/atomic_file.hpp).
#include <filesystem>
#include <vector>

#include "diagnostics/contour.hpp"
#include "diagnostics/crater_profile.hpp"

namespace crater::diagnostics {

// crater_profile.csv: header `r,depth`, one row per radial column (centre radius, profile
// depth, m).
void write_crater_profile_csv(const std::filesystem::path& path, const CraterProfile& p);

// projectile_outline.csv: header `contour,r,z`, the outline polylines point by point in order
// (contour = polyline index from 0; a closed loop repeats its first point).
void write_outline_csv(const std::filesystem::path& path, const std::vector<Polyline>& lines);

}  // namespace crater::diagnostics
