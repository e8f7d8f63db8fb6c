// POREQST (the paper's eqs. 2.5-2.8 and figure 4) at single material points, with the EDM3 set
// of data/materials.md: each expected value is derived by hand from the equations in the
// comment beside it (numbers to 6+ digits), not from the implementation.
#include <gtest/gtest.h>

#include <cmath>

#include "materials/eos/eos.hpp"
#include "materials/porosity/poreqst.hpp"

namespace {

using namespace crater;
using porosity::Branch;

// Dense graphite, eq. (2.2): rho_s = 2265 kg/m^3, K_s = 34.4 GPa, Gamma = 0.24.
const eos::Eos kDense = eos::LinearMieGruneisen{2265.0, 34.4e9, 0.24, 710.0, 293.0};

porosity::Poreqst edm3(bool tensile_failure = true) {
  porosity::Poreqst m;
  m.rho0 = 1754.0;
  m.K0 = 9.6e9;
  m.G0 = 4.6e9;
  m.Y0 = 140e6;
  m.rho_s = 2265.0;
  m.K_s = 34.4e9;
  m.gamma = 0.24;
  m.compaction = {{1777.0, 1850.0, 1950.0, 2050.0, 2150.0, 2265.0, 2400.0},
                  {0.20e9, 0.35e9, 0.60e9, 0.95e9, 1.40e9, 2.00e9, 2.80e9}};
  m.P_l = 150e6;
  m.eps_g = 0.10;
  m.e_melt = 6e6;
  m.tensile_failure = tensile_failure;
  m.prepare(kDense);
  return m;
}

// evaluate() of a virgin (rho_i = rho0), undamaged point with no deviator unless given.
porosity::Result at(const porosity::Poreqst& m, double rho, double e = 0.0, double rho_i = 1754.0,
                    double s_min = 0.0, double s_max = 0.0, double eps_p = 0.0,
                    bool damaged = false) {
  return porosity::evaluate(m, kDense, rho, e, rho_i, s_min, s_max, eps_p, damaged);
}

// The paper's update of figure 4, written out: rho_i = (K_s f rho T_f - P rho_s (1 + L1)) /
// (K_s f - P L1), T_f = 1 + Gamma rho_s e / K_s, with the hand value of L1 below.
double paper_rho_i(double rho, double e, double p) {
  const double L1 = 7.867253751, Ks = 34.4e9, rs = 2265.0;
  const double f = 1.0 - e / 6e6, tf = 1.0 + 0.24 * rs * e / Ks;
  return (Ks * f * rho * tf - p * rs * (1.0 + L1)) / (Ks * f - p * L1);
}

TEST(Poreqst, DerivedConstantsL1AndRho1) {
  const auto m = edm3();
  // alpha0 = 2265 / 1754 = 1.291334094; L1 = (34.4 / 9.6 - alpha0) / (alpha0 - 1)
  //        = (3.583333333 - 1.291334094) / 0.291334094 = 7.867253751 (materials.md: ~7.87).
  EXPECT_NEAR(m.alpha0, 1.291334094, 1e-9);
  EXPECT_NEAR(m.L1, 7.867253751, 1e-8);
  // rho_1: K_s mu (1 - Gamma mu / 2) = -P_l, mu = rho_1 / rho_s - 1, the root near 0 of
  // (Gamma K_s / 2) mu^2 - K_s mu - P_l = 0: mu = (K_s - sqrt(K_s^2 + 2 Gamma K_s P_l)) /
  // (Gamma K_s) = -4.358186e-3, rho_1 = 2265 (1 + mu) = 2255.1287 kg/m^3 (materials.md: ~2255).
  EXPECT_NEAR(m.rho_1, 2255.128709, 1e-5);
  EXPECT_NEAR(eos::evaluate(kDense, m.rho_1, 0.0).p, -150e6, 1e-3);
}

TEST(Poreqst, ElasticBranchStartsWithBulkModulusK0) {
  const auto m = edm3();
  // K_i(rho0) = K_s / (alpha0 + L1 (alpha0 - 1)) = K_s / (alpha0 + K_s / K0 - alpha0) = K0, so
  // at e = 0 (T_f = 1) P_i = K0 (rho / rho0 - 1): a relative compression of 1e-5 gives 96 kPa,
  // and dP/drho rho0 = K0.
  for (double strain : {1e-5, -1e-5, 1e-3}) {
    const auto r = at(m, 1754.0 * (1.0 + strain));
    EXPECT_EQ(r.branch, Branch::elastic) << strain;
    EXPECT_NEAR(r.p, 9.6e9 * strain, 1e-9 * 9.6e6) << strain;
    EXPECT_EQ(r.rho_i, 1754.0);  // no change of intermediate surface
  }
  const double slope = (at(m, 1760.0).p - at(m, 1750.0).p) / 10.0;
  EXPECT_NEAR(slope * 1754.0, 9.6e9, 1e-6 * 9.6e9);
  // Squared bulk sound speed at rest: dP/drho = K_i T_f / rho_i = K0 / rho0 (P = 0).
  EXPECT_NEAR(at(m, 1754.0).c2, 9.6e9 / 1754.0, 1e-9 * 9.6e9 / 1754.0);
}

TEST(Poreqst, LoadingFollowsTheCompactionSurface) {
  const auto m = edm3();
  // Sigma_c by hand from the table (linear between points, linear extrapolation beyond):
  //   1800: 0.20 + (23/73) 0.15 = 0.2472603 GPa      2000: 0.60 + 0.5 x 0.35 = 0.775 GPa
  //   2200: 1.40 + (50/115) 0.60 = 1.6608696 GPa     2450: 2.80 + (50/135) 0.80 = 3.0962963 GPa
  //   1760: 0.20 - (17/73) 0.15 = 0.1650685 GPa (below the first point)
  EXPECT_NEAR(m.compaction_stress(1800.0), 0.2472603e9, 1e2);
  EXPECT_NEAR(m.compaction_stress(1760.0), 0.1650685e9, 1e2);
  EXPECT_NEAR(m.compaction_stress(2450.0), 3.0962963e9, 1e2);
  // Confined compaction from the virgin surface (P_i = K0 (rho / rho0 - 1) is far above
  // Sigma_c + S_min at these densities): P = Sigma_c + S_min, i.e. P - S_min = Sigma_c f(e).
  const double s_min = -60e6, s_max = 30e6;  // a uniaxial-strain deviator (-2q/3, q/3, q/3)
  struct Case {
    double rho, e, sigma_c;
  };
  for (const Case& c : {Case{1800.0, 0.0, 0.2472603e9}, Case{2000.0, 0.0, 0.775e9},
                        Case{2200.0, 0.0, 1.6608696e9}, Case{2450.0, 0.0, 3.0962963e9},
                        // e = 1.2 MJ/kg: f = 1 - 1.2 / 6 = 0.8, sigma_c = 0.8 x 0.775 GPa
                        Case{2000.0, 1.2e6, 0.62e9}}) {
    const auto r = at(m, c.rho, c.e, 1754.0, s_min, s_max);
    EXPECT_EQ(r.branch, Branch::compaction) << c.rho;
    EXPECT_NEAR(r.p - s_min, c.sigma_c, 1e-6 * c.sigma_c) << c.rho;
    EXPECT_GT(r.rho_i, 1754.0) << c.rho;  // the intermediate surface moved up
  }
  // Below the first table point on the extrapolated segment: a strongly deviatoric state at
  // 1760 (P_i - S_min = 32.84 + 200 MPa > 165.07 MPa) is clamped at 165.07 - 200 MPa.
  const auto low = at(m, 1760.0, 0.0, 1754.0, -200e6, 100e6);
  EXPECT_EQ(low.branch, Branch::compaction);
  EXPECT_NEAR(low.p, 0.1650685e9 - 200e6, 1e2);
  // Same density without the deviator: P_i = 9.6 GPa x 6 / 1754 = 32.84 MPa < 165.07 MPa.
  EXPECT_EQ(at(m, 1760.0).branch, Branch::elastic);
}

TEST(Poreqst, UnloadingFollowsTheNewIntermediateSurface) {
  const auto m = edm3();
  // Compaction to 2100 at e = 0 without deviator: P = Sigma_c(2100) = 0.95 + 0.5 x 0.45 =
  // 1.175 GPa; the paper's update gives rho_i = (34.4e9 x 2100 - 1.175e9 x 2265 x 8.867254) /
  // (34.4e9 - 1.175e9 x 7.867254) = 1933.5728 kg/m^3.
  const auto load = at(m, 2100.0);
  ASSERT_EQ(load.branch, Branch::compaction);
  EXPECT_NEAR(load.p, 1.175e9, 1.0);
  EXPECT_NEAR(load.rho_i, 1933.5728, 1e-3);
  EXPECT_NEAR(load.rho_i, paper_rho_i(2100.0, 0.0, load.p), 1e-9 * 2100.0);
  // The new surface passes through the clamped point: P_i(2100, 0, rho_i) = 1.175 GPa.
  EXPECT_NEAR(porosity::intermediate_pressure(m, 2100.0, 0.0, load.rho_i), 1.175e9, 1.0);
  // Unloading on it with K_i of eq. (2.5): alpha_i = 2265 / 1933.5728 = 1.171405,
  // K_i = 34.4e9 / (alpha_i + L1 (alpha_i - 1)) = 13.651302 GPa, P = K_i (rho / rho_i - 1).
  const double ri = load.rho_i, Ki = 13.651302e9;
  for (double rho : {2090.0, 2000.0, 1950.0}) {
    const auto r = at(m, rho, 0.0, ri);
    EXPECT_EQ(r.branch, Branch::elastic) << rho;
    EXPECT_NEAR(r.p, Ki * (rho / ri - 1.0), 1e-6 * 1.175e9) << rho;
    EXPECT_EQ(r.rho_i, ri);
  }
  // Unloaded to P = 0: the density is rho_i (e = 0, T_f = 1) ...
  EXPECT_NEAR(at(m, ri, 0.0, ri).p, 0.0, 1e-3);
  // ... and rho_i / T_f when warm: e = 0.3 MJ/kg, T_f = 1 + 0.24 x 2265 x 3e5 / 34.4e9.
  const double tf = 1.0 + 0.24 * 2265.0 * 3e5 / 34.4e9;
  EXPECT_NEAR(at(m, ri / tf, 3e5, ri).p, 0.0, 1e-3);
  // Compaction with a deviator and energy: the surface through (rho, e, P) again.
  const auto warm = at(m, 2150.0, 6e5, 1754.0, -80e6, 40e6);
  ASSERT_EQ(warm.branch, Branch::compaction);
  EXPECT_NEAR(warm.rho_i, paper_rho_i(2150.0, 6e5, warm.p), 1e-9 * 2150.0);
  EXPECT_NEAR(porosity::intermediate_pressure(m, 2150.0, 6e5, warm.rho_i), warm.p, 1e-9 * warm.p);
}

TEST(Poreqst, TensionClampedOnTheReopeningCurve) {
  const auto m = edm3(/*tensile_failure=*/false);
  // rho = 1700 on the virgin surface: P_i = 9.6e9 (1700 / 1754 - 1) = -295.553 MPa, below
  // sigma_o = -150 MPa x 1700 / 2255.1287 = -113.0756 MPa (P_s at 1700 is -8.6 GPa, also below):
  // P = sigma_o + S_max = -113.0756 + 20 = -93.0756 MPa.
  const auto r = at(m, 1700.0, 0.0, 1754.0, -40e6, 20e6);
  ASSERT_EQ(r.branch, Branch::reopening);
  EXPECT_NEAR(r.p, -93.0756e6, 1e2);
  // The new (re-opened) surface by the paper's update: rho_i = 1717.7767 < rho0, and it
  // passes through the clamped point.
  EXPECT_NEAR(r.rho_i, 1717.7767, 1e-3);
  EXPECT_NEAR(r.rho_i, paper_rho_i(1700.0, 0.0, r.p), 1e-9 * 1700.0);
  EXPECT_NEAR(porosity::intermediate_pressure(m, 1700.0, 0.0, r.rho_i), r.p, 1e-3);
  // Just above the curve: rho = 1740, P_i = -76.6249 MPa > sigma_o(1740) = -115.7362 MPa.
  const auto above = at(m, 1740.0);
  EXPECT_EQ(above.branch, Branch::elastic);
  EXPECT_NEAR(above.p, -76.6249e6, 1e2);
  // Warm: sigma_o scales with f(e) = 1 - 1.5 / 6 = 0.75 (the virgin surface at e = 1.5 MJ/kg
  // is still far below it at 1650 kg/m^3).
  const auto warm = at(m, 1650.0, 1.5e6);
  ASSERT_EQ(warm.branch, Branch::reopening);
  EXPECT_NEAR(warm.p, -150e6 * 1650.0 / 2255.128709 * 0.75, 1e2);
}

TEST(Poreqst, TensionBeyondTheReopeningCurveFails) {
  const auto m = edm3(/*tensile_failure=*/true);
  const auto r = at(m, 1700.0, 0.0, 1754.0, -40e6, 20e6);
  EXPECT_EQ(r.branch, Branch::failed);
  EXPECT_EQ(r.p, 0.0);
  // Above the curve nothing fails.
  EXPECT_EQ(at(m, 1740.0).branch, Branch::elastic);
}

TEST(Poreqst, PlasticStrainAboveEpsGRemovesTheTensileStrength) {
  const auto m = edm3(/*tensile_failure=*/true);
  // eps_p = 0.09 <= eps_g = 0.10: the small tension P_i(1740) = -76.62 MPa is carried.
  EXPECT_EQ(at(m, 1740.0, 0.0, 1754.0, 0.0, 0.0, 0.09).branch, Branch::elastic);
  // eps_p = 0.11 > eps_g: P_l = 0, sigma_o = 0, so any tension fails, even 1 kPa.
  EXPECT_EQ(at(m, 1740.0, 0.0, 1754.0, 0.0, 0.0, 0.11).branch, Branch::failed);
  const double rho = 1754.0 * (1.0 - 1e3 / 9.6e9);  // P_i = -1 kPa
  EXPECT_EQ(at(m, rho, 0.0, 1754.0, 0.0, 0.0, 0.11).branch, Branch::failed);
  // Compression is unaffected.
  EXPECT_EQ(at(m, 1760.0, 0.0, 1754.0, 0.0, 0.0, 0.11).branch, Branch::elastic);
  // Without tensile failure the point is clamped at sigma_o + S_max = 0 + S_max.
  const auto noff = at(edm3(false), 1740.0, 0.0, 1754.0, -10e6, 5e6, 0.11);
  EXPECT_EQ(noff.branch, Branch::reopening);
  EXPECT_NEAR(noff.p, 5e6, 1e-6);
}

TEST(Poreqst, CompleteDensificationSwitchesToTheDenseEos) {
  const auto m = edm3();
  // rho = 2500, e = 0: P_s = K_s mu (1 - Gamma mu / 2), mu = 2500 / 2265 - 1 = 0.1037528:
  // 3.5246585 GPa > Sigma_c(2500) = 2.80 + (100/135) 0.80 = 3.3925926 GPa: dense (and from the
  // virgin surface P_i = 9.6e9 x 746 / 1754 = 4.083 GPa > P_s, so only the compaction test
  // sends it there).
  const auto r = at(m, 2500.0);
  EXPECT_EQ(r.branch, Branch::dense);
  EXPECT_NEAR(r.p, 3.5246585e9, 1e3);
  EXPECT_EQ(r.c2, eos::evaluate(kDense, 2500.0, 0.0).c2);
  // Heated and fully compacted (rho = rho_i = rho_s, e = 1 MJ/kg): P_s = Gamma rho e =
  // 543.6 MPa, P_i = K_s f (T_f - 1) = 34.4e9 x (5/6) x 0.01580233 = 453.0 MPa < P_s: the
  // "P_s > P_i" test of figure 4 selects the dense EOS.
  const auto hot = at(m, 2265.0, 1e6, 2265.0);
  EXPECT_EQ(hot.branch, Branch::dense);
  EXPECT_NEAR(hot.p, 543.6e6, 1.0);
  EXPECT_NEAR(porosity::intermediate_pressure(m, 2265.0, 1e6, 2265.0), 453.0e6, 1.0);
}

TEST(Poreqst, PorousYieldAndShearModulusOfEq26) {
  const auto m = edm3();
  // f = 0.5; Y_g(0.5 GPa) = 0.35 GPa (Yg1), so Y_g f = 0.175 GPa.
  //   rho_i = rho0 (alpha0): Y_g f / (alpha0 + (Y_g / Y0 - alpha0)) = Y0 f = 70 MPa;
  //   rho_i = rho_s (alpha 1): Y_g f = 175 MPa;
  //   rho_i = 2000: alpha = 1.1325, L2 = (2.5 - alpha0) / (alpha0 - 1) = 4.148728,
  //     Y_i = 0.175e9 / (1.1325 + 4.148728 x 0.1325) = 104.030037 MPa.
  EXPECT_NEAR(porosity::porous_modulus(m, 0.175e9, 0.5, 140e6, 1754.0), 70e6, 1e-3);
  EXPECT_NEAR(porosity::porous_modulus(m, 0.175e9, 0.5, 140e6, 2265.0), 0.175e9, 1e-3);
  EXPECT_NEAR(porosity::porous_modulus(m, 0.175e9, 0.5, 140e6, 2000.0), 104.030037e6, 1.0);
  // Shear modulus, f = 0.5, G_g(0) = 10 GPa: G0 f = 2.3 GPa at rho0, 5 GPa at rho_s; at 2000:
  // L3 = (10 / 4.6 - alpha0) / (alpha0 - 1) = 3.029439, G_i = 5e9 / (1.1325 + 3.029439 x
  // 0.1325) = 3.2596634 GPa.
  EXPECT_NEAR(porosity::porous_modulus(m, 5e9, 0.5, 4.6e9, 1754.0), 2.3e9, 1e-2);
  EXPECT_NEAR(porosity::porous_modulus(m, 5e9, 0.5, 4.6e9, 2265.0), 5e9, 1e-2);
  EXPECT_NEAR(porosity::porous_modulus(m, 5e9, 0.5, 4.6e9, 2000.0), 3.2596634e9, 1e2);
  // Re-opened beyond the virgin porosity (rho_i < rho0): alpha_i clamped to alpha0, Y0 f.
  EXPECT_NEAR(porosity::porous_modulus(m, 0.175e9, 0.5, 140e6, 1700.0), 70e6, 1e-3);
  // Melted (f = 0) or no dense strength: nothing.
  EXPECT_EQ(porosity::porous_modulus(m, 0.0, 0.0, 140e6, 2000.0), 0.0);
}

TEST(Poreqst, DamagedMaterialCarriesNoTension) {
  const auto m = edm3();
  // Tension that would fail or be clamped: zero pressure instead, and no new failure.
  for (double rho : {1600.0, 1700.0, 1740.0, 1753.0}) {
    const auto r = at(m, rho, 0.0, 1754.0, -40e6, 20e6, 0.0, /*damaged=*/true);
    EXPECT_EQ(r.p, 0.0) << rho;
    EXPECT_NE(r.branch, Branch::failed) << rho;
    EXPECT_NE(r.branch, Branch::reopening) << rho;
  }
  // Compression unchanged: the same compaction pressure as undamaged material.
  const auto d = at(m, 2000.0, 0.0, 1754.0, -60e6, 30e6, 0.0, true);
  const auto u = at(m, 2000.0, 0.0, 1754.0, -60e6, 30e6, 0.0, false);
  EXPECT_EQ(d.branch, Branch::compaction);
  EXPECT_EQ(d.p, u.p);
  EXPECT_EQ(d.rho_i, u.rho_i);
}

TEST(Poreqst, PrepareRejectsMeaninglessParameters) {
  auto m = edm3();
  m.rho0 = 2300.0;  // denser than rho_s
  EXPECT_THROW(m.prepare(kDense), std::invalid_argument);
  m = edm3();
  m.K0 = 30e9;  // K_s / K0 = 1.147 <= alpha0 = 1.291: L1 < 0
  EXPECT_THROW(m.prepare(kDense), std::invalid_argument);
  m = edm3();
  m.compaction = {{1800.0}, {0.3e9}};  // one point: no slope to extrapolate
  EXPECT_THROW(m.prepare(kDense), std::invalid_argument);
}

}  // namespace
