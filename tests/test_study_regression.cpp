// The study's regression at coarse resolution (issue #5): the steel sphere into EDM3 deck
// (examples/steel_on_edm3.toml) swept over velocity with `crater sweep` at 50 um cells (5 per
// projectile radius; the paper's 12.5 um costs 64 times more), JC steel and Yg1 graphite, and the
// paper's qualitative findings asserted on the observables of summary.json:
//   PPD rises through R1, peaks between 1700 and 2700 m/s and falls below 75 % of its peak by
//   3500 m/s; with a 6 GPa spall strength the projectile is not damaged at or below 2685 m/s
//   and fails at and above 3200 m/s; the crater diameter does not decrease with velocity; a
//   lower P_l gives a larger crater.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Row {
  std::map<std::string, std::string> v;
  double num(const std::string& k) const { return std::stod(v.at(k)); }
};

// results.csv of a sweep (no quoted commas in the columns read here).
std::vector<Row> read_results(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::vector<std::string> cols;
  std::vector<Row> rows;
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string x;
    while (std::getline(ss, x, ',')) out.push_back(x);
    if (!s.empty() && s.back() == ',') out.emplace_back();
    return out;
  };
  if (std::getline(in, line)) cols = split(line);
  while (std::getline(in, line)) {
    const auto f = split(line);
    Row r;
    for (std::size_t k = 0; k < cols.size() && k < f.size(); ++k) r.v[cols[k]] = f[k];
    rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<Row> sweep(const fs::path& dir, const std::string& params) {
  fs::remove_all(dir);
  const std::string deck = std::string(CRATER_SOURCE_DIR) + "/examples/steel_on_edm3.toml";
  const std::string cmd = "'" + std::string(CRATER_BINARY) + "' sweep '" + deck + "' " + params +
                          " --set mesh.cell_size=50e-6 --set output.snapshots=false --jobs 2 -o '" +
                          dir.string() + "' > '" + dir.string() + ".log' 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(status, 0) << cmd;
  return read_results(dir / "results.csv");
}

TEST(StudyRegression, PpdRegimesProjectileFailureAndCraterAt50um) {
  const fs::path base = fs::temp_directory_path() / ("crater_study_" + std::to_string(getpid()));
  fs::create_directories(base);
  const std::vector<double> speeds = {1100, 1800, 2300, 2685, 3200, 3500};
  std::string list;
  for (double s : speeds) {
    if (!list.empty()) list += ',';
    list += std::to_string(static_cast<int>(s));
  }
  const auto rows = sweep(base / "speed", "--param objects.projectile.speed=" + list);
  ASSERT_EQ(rows.size(), speeds.size());
  std::vector<double> ppd, diam;
  std::vector<bool> failed;
  for (const Row& r : rows) {
    ASSERT_EQ(r.v.at("status"), "completed") << r.v.at("run");
    ppd.push_back(r.num("ppd_over_dp"));
    diam.push_back(r.num("crater_diameter_over_dp"));
    failed.push_back(r.v.at("projectile_failed") == "true");
    std::printf("[study] %5.0f m/s: PPD/d_p %.3f, crater D/d_p %.3f, projectile %s (damaged %.3f)\n",
                r.num("objects.projectile.speed"), ppd.back(), diam.back(),
                failed.back() ? "failed" : "intact", r.num("projectile_damaged_mass_fraction"));
  }
  // PPD: rises through R1, peak in [1700, 2700] m/s, below 75 % of the peak by 3500 m/s.
  EXPECT_GT(ppd[1], ppd[0]);
  const auto peak = std::max_element(ppd.begin(), ppd.end()) - ppd.begin();
  EXPECT_GE(speeds[peak], 1700.0);
  EXPECT_LE(speeds[peak], 2700.0);
  EXPECT_LT(ppd[5], 0.75 * ppd[peak]);
  // Projectile damage: none at or below 2685 m/s, failure at and above 3200 m/s.
  for (std::size_t k = 0; k < speeds.size(); ++k)
    EXPECT_EQ(failed[k], speeds[k] >= 3200.0) << speeds[k] << " m/s";
  // Crater diameter non-decreasing with velocity (within one fine cell, 50 um = 0.1 d_p).
  for (std::size_t k = 1; k < speeds.size(); ++k)
    EXPECT_GE(diam[k], diam[k - 1] - 0.1) << speeds[k] << " m/s";

  // A lower P_l gives a larger crater (2685 m/s).
  const auto pl = sweep(base / "pl", "--param materials.edm3_yg1.porosity.P_l=140e6,200e6");
  ASSERT_EQ(pl.size(), 2u);
  std::printf("[study] 2685 m/s: crater D/d_p %.3f at P_l = 140 MPa, %.3f at 200 MPa\n",
              pl[0].num("crater_diameter_over_dp"), pl[1].num("crater_diameter_over_dp"));
  EXPECT_GT(pl[0].num("crater_diameter_over_dp"), pl[1].num("crater_diameter_over_dp"));
  fs::remove_all(base);
}

}  // namespace
