// `crater material` POREQST paths end to end (examples/materials/edm3.toml, material edm3):
// confined loading ends on the compaction surface, unloading on the intermediate surface of the
// paper's update formula at zero axial stress, tension fails on the re-opening curve; the
// errors; and the figure 1 / figure 5 plot script.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// EDM3 (data/materials.md) and derived constants (derivations in test_porosity_poreqst.cpp).
constexpr double kRho0 = 1754.0, kRhoS = 2265.0, kKs = 34.4e9, kGamma = 0.24, kEmelt = 6e6;
constexpr double kL1 = 7.867253751, kRho1 = 2255.128709, kPl = 150e6;

double softening(double e) {
  return 1.0 - e / kEmelt;
}
// Sigma_c at 2100 kg/m^3: 0.95 + (50 / 100) (1.40 - 0.95) = 1.175 GPa (table of materials.md).
constexpr double kSigmaC2100 = 1.175e9;

// K_i of eq. (2.5) and P_i on the surface rho_i.
double k_i(double rho_i, double e) {
  const double a = kRhoS / rho_i;
  return kKs * softening(e) / (a + kL1 * (a - 1.0));
}
double p_i(double rho, double e, double rho_i) {
  const double tf = 1.0 + kGamma * kRhoS * e / kKs;
  return k_i(rho_i, e) * (rho * tf / rho_i - 1.0);
}

// One CSV row by column name.
using Row = std::map<std::string, double>;

class PorousMaterialCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("crater_porous_material_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  int run(const std::string& cmd) {
    const std::string full = "cd '" + dir_.string() + "' && " + cmd + " >stdout.txt 2>stderr.txt";
    const int status = std::system(full.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  // Quoted binary path (built by appending: GCC 12 warns falsely on "'" + std::string).
  static std::string binary() {
    std::string s(1, '\'');
    s += CRATER_BINARY;
    s += '\'';
    return s;
  }
  int crater(const std::string& args) { return run(binary() + " material " + deck() + " " + args); }
  std::string slurp(const std::string& name) {
    std::ifstream in(dir_ / name);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  std::vector<Row> csv(const std::string& name) {
    std::ifstream in(dir_ / name);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> names;
    std::stringstream hs(line);
    for (std::string n; std::getline(hs, n, ',');) names.push_back(n);
    std::vector<Row> rows;
    while (std::getline(in, line)) {
      Row row;
      std::stringstream ss(line);
      std::size_t k = 0;
      for (std::string cell; std::getline(ss, cell, ','); ++k) row[names.at(k)] = std::stod(cell);
      rows.push_back(row);
    }
    return rows;
  }
  static std::string deck() {
    return std::string(CRATER_SOURCE_DIR) + "/examples/materials/edm3.toml --material edm3";
  }
  fs::path dir_;
};

TEST_F(PorousMaterialCli, OedometricLoadingEndsOnTheCompactionSurface) {
  ASSERT_EQ(crater("--path oedometric --density 2100 -o out"), 0) << slurp("stderr.txt");
  const auto rows = csv("out/material.csv");
  ASSERT_EQ(rows.size(), 1001u);  // the initial state and --steps 1000
  EXPECT_EQ(rows.front().at("rho"), kRho0);
  // The first step is elastic with the oedometric modulus K0 + 4 G0 / 3 = 15.733 GPa:
  // axial stress / |exx| within the step's relative change of the moduli (1e-3).
  const Row& first = rows[1];
  EXPECT_EQ(first.at("branch"), 0.0);
  EXPECT_NEAR(first.at("axial_stress") / -first.at("exx"), 9.6e9 + 4.0 / 3.0 * 4.6e9, 2e7);
  const Row& end = rows.back();
  EXPECT_NEAR(end.at("rho"), 2100.0, 1e-6);
  EXPECT_EQ(end.at("branch"), 2.0);  // compaction
  // On sigma_c = Sigma_c(rho) f(e) exactly (10 significant digits), and on Sigma_c within 1 %
  // (f(e) = 1 - e / 6 MJ/kg, e = the work of the loading, ~50 kJ/kg).
  EXPECT_NEAR(end.at("axial_stress"), kSigmaC2100 * softening(end.at("sie")), 1e-8 * kSigmaC2100);
  EXPECT_NEAR(end.at("axial_stress") / kSigmaC2100, 1.0, 0.01);
  // In confined compression S_min = S_xx, so the axial stress is P - S_min (figure 4's test).
  EXPECT_NEAR(end.at("S_min"), end.at("S_xx"), 1.0);
  // rho_i by the paper's update through (rho, e, P): rho_i = (K_s f rho T_f - P rho_s (1 +
  // L1)) / (K_s f - P L1).
  const double f = softening(end.at("sie")), tf = 1.0 + kGamma * kRhoS * end.at("sie") / kKs;
  const double P = end.at("P");
  EXPECT_NEAR(end.at("rho_i"),
              (kKs * f * 2100.0 * tf - P * kRhoS * (1.0 + kL1)) / (kKs * f - P * kL1), 1e-5);
  EXPECT_TRUE(fs::exists(dir_ / "out/surfaces.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "out/material.toml"));
}

TEST_F(PorousMaterialCli, UnloadingEndsAtZeroAxialStressOnTheIntermediateSurface) {
  ASSERT_EQ(crater("--path oedometric --density 2100 --unload -o out"), 0) << slurp("stderr.txt");
  const auto rows = csv("out/material.csv");
  Row top;
  for (const auto& r : rows)
    if (r.at("leg") == 0.0) top = r;
  const Row& end = rows.back();
  EXPECT_EQ(end.at("leg"), 1.0);
  EXPECT_EQ(end.at("branch"), 0.0);  // elastic, not failed
  // Zero axial stress (the bisected last increment), the intermediate surface of the top of the
  // loading (no change on unloading), and P_i of eq. (2.5) at the end state.
  EXPECT_NEAR(end.at("axial_stress"), 0.0, 1e-6 * top.at("axial_stress"));
  EXPECT_EQ(end.at("rho_i"), top.at("rho_i"));
  EXPECT_NEAR(end.at("P"), p_i(end.at("rho"), end.at("sie"), end.at("rho_i")), 1e-6 * top.at("P"));
  // P ~ 0 against the top pressure and rho ~ rho_i: under uniaxial strain the zero-axial-stress
  // state keeps P = S_xx, bounded by the reversed yield (2/3) Y_i (~95 MPa here), so
  // rho T_f / rho_i - 1 = P / K_i <= 2 Y_i / (3 K_i) (~0.6 %).
  EXPECT_NEAR(end.at("P"), end.at("S_xx"), 1e-6 * top.at("P"));
  EXPECT_LE(end.at("P"), 2.0 / 3.0 * end.at("yield") * 1.01);
  EXPECT_LT(std::abs(end.at("P")), 0.1 * top.at("P"));
  const double bound = 2.0 * end.at("yield") / (3.0 * k_i(end.at("rho_i"), end.at("sie")));
  EXPECT_GT(end.at("rho"), end.at("rho_i"));
  EXPECT_LT(end.at("rho") / end.at("rho_i") - 1.0, bound * 1.01);
  EXPECT_LT(end.at("rho") / end.at("rho_i") - 1.0, 0.007);
  // The plastic strain of the loading (0.106) exceeds eps_g = 0.10: P_l = 0 (sigma_o = 0).
  EXPECT_GT(top.at("eps_p"), 0.10);
  EXPECT_EQ(end.at("sigma_o"), 0.0);
}

TEST_F(PorousMaterialCli, TensionFailsOnTheReopeningCurve) {
  // From the virgin state, and after loading to 1950 kg/m^3 (eps_p < eps_g) and unloading.
  for (const std::string extra : {"", " --density 1950"}) {
    SCOPED_TRACE(extra);
    ASSERT_EQ(crater("--path tension" + extra + " -o out"), 0) << slurp("stderr.txt");
    const auto rows = csv("out/material.csv");
    ASSERT_GE(rows.size(), 3u);
    const Row& failed = rows.back();
    const Row& before = rows[rows.size() - 2];
    EXPECT_EQ(failed.at("leg"), 2.0);
    EXPECT_EQ(failed.at("branch"), 4.0);  // failed: cavitation
    EXPECT_EQ(failed.at("damage"), 1.0);
    EXPECT_EQ(failed.at("P"), 0.0);
    EXPECT_EQ(failed.at("S_xx"), 0.0);
    EXPECT_EQ(before.at("damage"), 0.0);
    EXPECT_LT(before.at("eps_p"), 0.10);
    // Eq. (2.8): P - S_max = sigma_o <=> first principal stress -P + S_max = P_l (rho/rho_1) f.
    const double limit = kPl * before.at("rho") / kRho1 * softening(before.at("sie"));
    EXPECT_NEAR(before.at("first_principal") / limit, 1.0, 0.02);
    EXPECT_NEAR(before.at("first_principal"), -before.at("sigma_o"), 1e-6 * limit);
    EXPECT_LT(before.at("rho"), before.at("rho_i"));  // in tension on its surface
  }
}

TEST_F(PorousMaterialCli, TensionWithoutFailureStopsOnTheReopeningCurve) {
  ASSERT_EQ(crater("--path tension --set materials.edm3.porosity.tensile_failure=false -o out"), 0)
      << slurp("stderr.txt");
  const auto rows = csv("out/material.csv");
  const Row& end = rows.back();
  EXPECT_EQ(end.at("branch"), 1.0);  // re-opening, clamped: P = sigma_o + S_max
  EXPECT_EQ(end.at("damage"), 0.0);
  EXPECT_NEAR(end.at("P"), end.at("sigma_o") + end.at("S_max"), 1e-6 * kPl);
  // The leg stops at the onset: the paper's update through the clamped point gives rho_i at
  // (not above) rho0.
  EXPECT_LE(end.at("rho_i"), kRho0);
  EXPECT_GT(end.at("rho_i"), kRho0 - 0.01);
}

TEST_F(PorousMaterialCli, BadInputExits2) {
  EXPECT_EQ(crater("--path oedometric -o out"), 2);
  EXPECT_NE(slurp("stderr.txt").find("--density"), std::string::npos) << slurp("stderr.txt");
  EXPECT_EQ(crater("--path oedometric --density 1700 -o out"), 2);
  EXPECT_NE(slurp("stderr.txt").find("density = 1700"), std::string::npos) << slurp("stderr.txt");
  EXPECT_EQ(crater("--path pure_shear -o out"), 2);
  EXPECT_NE(slurp("stderr.txt").find("oedometric and tension"), std::string::npos);
  // A dense material has no porous paths.
  EXPECT_EQ(run(binary() + " material " + CRATER_SOURCE_DIR +
                "/examples/materials/graphite_dense.toml --material graphite_yg1 --path "
                "oedometric --density 2300 -o out"),
            2);
  EXPECT_NE(slurp("stderr.txt").find("porosity"), std::string::npos) << slurp("stderr.txt");
}

TEST_F(PorousMaterialCli, Figures1And5PlotScript) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const std::string src = CRATER_SOURCE_DIR;
  ASSERT_EQ(run("/usr/bin/python3 '" + src + "/tools/plot_poreqst.py' --crater " + binary() +
                " --deck " + src + "/examples/materials/edm3.toml --material edm3 -o fig"),
            0)
      << slurp("stderr.txt");
  EXPECT_TRUE(fs::exists(dir_ / "fig/oedometric/material.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "fig/path/surfaces.csv"));
  ASSERT_TRUE(fs::exists(dir_ / "fig/poreqst.png"));
  EXPECT_GT(fs::file_size(dir_ / "fig/poreqst.png"), 40000u);
}

}  // namespace
