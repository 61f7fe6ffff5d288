// Radial compactions small enough for CI, against what is known of frictionless random
// packings: spheres jam isostatically at random close packing, and the shape trends of the
// paper's Figure 4 (hexapods alpha = 1.5 and pentagons alpha = 2 denser than spheres,
// hexapods alpha = 5 looser; Zc near 12 for non-spherical grains).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "geometry/mass_properties.hpp"
#include "geometry/shape_generators.hpp"
#include "run/compaction_run.hpp"

namespace rdem {
namespace {

CompactionSummary compact(const std::string& kind, double alpha, int np, double coreMargin, std::uint64_t seed = 1,
                          bool periodic = false, double stiffen = 1.0) {
  ShapeSpec spec;
  spec.kind = kind;
  spec.alpha = alpha;
  spec.diameter = 1.0;
  Shape shape = generateShape(spec);
  moveToPrincipalFrame(shape);
  CompactionRun run;
  run.settings.shape = shape;
  run.settings.count = np;
  run.settings.seed = seed;
  run.settings.periodic = periodic;
  run.shapeLabel = kind;
  run.alpha = alpha;
  run.coreMargin = coreMargin;
  run.stiffen = stiffen;
  run.quiet = true;
  run.stop.maxSteps = 2000000;
  run.outDirectory = (std::filesystem::temp_directory_path() /
                      ("rdem_compaction_" + kind + std::to_string(alpha) + "_" + std::to_string(::getpid())))
                         .string();
  const CompactionSummary s = runCompaction(run);
  std::filesystem::remove_all(run.outDirectory);
  EXPECT_EQ(s.stoppedBy, "energy") << kind << " alpha " << alpha << " did not reach the stop criterion";
  EXPECT_LT(s.kineticOverElastic, 1e-4);
  EXPECT_NEAR(s.pressureBalance, 1.0, 1e-2) << "the membrane or the cell is not in equilibrium (eq. 6)";
  return s;
}

// Frictionless spheres jam at random close packing, phi_J = 0.639 in the bulk (O'Hern,
// Silbert, Liu & Nagel, Phys. Rev. E 68, 011306 (2003); 0.64 in Scott & Kilgour, J. Phys.
// D 2, 863 (1969)), and are isostatic: Z = 2 x 3 = 6 contacts per non-rattler grain.
// The wall orders and loosens the first layers (Mueller, Powder Technol. 72, 269 (1992)),
// so the whole sphere is looser than its core.
// Zc: soft spheres pressed past jamming gain contacts, Z - 6 = Z0 sqrt(phi - phi_J) with
// Z0 = 7.7 (O'Hern et al., Fig. 5), and an affine compression of mean overlap delta gives
// phi - phi_J = 3 phi_J delta / d; at the mean core overlap of 1e-3 d that is + 0.34. The
// core mean of N_core grains has a standard error of at most 1.5 / sqrt(N_core) (jammed
// frictionless packings spread their contact numbers with a standard deviation near 1.2;
// Agnolin & Roux, Phys. Rev. E 76, 061302 (2007)). Zc must lie within three standard
// errors of [6, 6 + that excess].
TEST(Compaction, FrictionlessSpheresJamIsostaticallyAtRandomClosePacking) {
  const CompactionSummary s = compact("sphere", 1.0, 500, 2.0);
  ASSERT_GT(s.coreGrains, 50);
  const double softExcess = 7.7 * std::sqrt(3.0 * 0.639 * s.meanOverlapCoreOverD);
  const double standardError = 1.5 / std::sqrt(static_cast<double>(s.coreGrains));
  EXPECT_GT(s.Zc, 6.0 - 3.0 * standardError);
  EXPECT_LT(s.Zc, 6.0 + softExcess + 3.0 * standardError) << "soft excess " << softExcess;
  EXPECT_EQ(s.Z, s.Zc);  // spheres: one contact per neighbour
  // Finite core (about 110 grains) and 1e-3 overlaps: +-0.02 around phi_J.
  EXPECT_GT(s.phiCore, 0.62);
  EXPECT_LT(s.phiCore, 0.66);
  EXPECT_LT(s.phi, s.phiCore - 0.02);
  EXPECT_LT(s.meanOverlapOverD, 2e-3);  // k_n / (p d) = 1e3: effectively rigid
}

// The same compaction in a pressure-controlled periodic cell (rdem compact --periodic): no
// wall, every grain is in the bulk, so the whole packing is at random close packing. Zc over
// all N grains against the same bounds as above (soft excess from the mean overlap, three
// standard errors of 1.5 / sqrt(N)); Phi is phi_J plus the affine excess 3 phi_J delta / d,
// within +-0.015 for N = 500 (the spread of phi_J between packings of a few hundred grains,
// O'Hern et al., Fig. 9: about 0.01 at N = 256 and narrowing as N^-0.55).
TEST(Compaction, FrictionlessSpheresInAPeriodicCellJamAtRandomClosePackingEverywhere) {
  const CompactionSummary s = compact("sphere", 1.0, 500, 2.0, 1, /*periodic=*/true);
  EXPECT_TRUE(s.periodic);
  EXPECT_EQ(s.phi, s.phiCore);
  const double softExcess = 7.7 * std::sqrt(3.0 * 0.639 * s.meanOverlapOverD);
  const double standardError = 1.5 / std::sqrt(500.0);
  EXPECT_GT(s.Zc, 6.0 - 3.0 * standardError);
  EXPECT_LT(s.Zc, 6.0 + softExcess + 3.0 * standardError) << "soft excess " << softExcess;
  EXPECT_EQ(s.boundaryContacts, 0);
  const double affine = 3.0 * 0.639 * s.meanOverlapOverD;
  EXPECT_NEAR(s.phi - affine, 0.639, 0.015);
}

// The stiffening phase (rdem compact --stiffen) on the packing of the test above: the
// contacts 10 times stiffer, then the criterion again. Two closed forms hold at pressure p:
// - the virial, p = (1/3V) sum_c f_c l_c with f_c = k_n delta_c and l_c = d - delta_c, fixes
//   N_c <delta> = 3 p V / (k_n d) to O(delta/d) (1e-3 here): stiffened F times, <delta>
//   falls F times but for the change in the number of contacts N_c, which for frictionless
//   spheres (Z = Zc, 1 % rattlers) goes as Zc. Within 3 %: the rattlers' few contacts,
//   which Zc leaves out, and the pressure balance (1e-2, checked in compact()).
// - the excess contacts over isostaticity go as the square root of the overlap, Z - 6 =
//   Z0 (phi - phi_J)^beta with beta = 0.50 (O'Hern et al. 2003, Fig. 5, 0.49 +- 0.03 over
//   four decades). A single packing of 500 spheres scatters about that fit: sixteen of
//   them (seeds 1 to 8, each from two builds whose rounding differs) gave beta from 0.52
//   to 0.65, mean 0.57, standard deviation 0.04, so beta in [0.4, 0.7] here: the excess
//   shrinks 10^beta times, between 2.5 and 5.0 (1 if stiffening did nothing, 10 if the
//   excess went as the overlap).
// The packing fraction is the soft one's but for the affine relaxation, 3 phi delta / d
// (3e-3 at most; 5e-3 with a rearrangement's share).
TEST(Compaction, StiffeningFrictionlessSpheresShrinksTheirExcessContactsAsTheSquareRootOfTheOverlap) {
  const double factor = 10.0;
  const CompactionSummary s = compact("sphere", 1.0, 500, 2.0, 1, /*periodic=*/true, factor);
  EXPECT_EQ(s.stiffen, factor);
  EXPECT_GT(s.steps, s.stepsSoft);
  const double standardError = 1.5 / std::sqrt(500.0);
  const double softExcess = 7.7 * std::sqrt(3.0 * 0.639 * s.meanOverlapOverDSoft);
  EXPECT_GT(s.ZcSoft, 6.0 - 3.0 * standardError);
  EXPECT_LT(s.ZcSoft, 6.0 + softExcess + 3.0 * standardError);
  const double contactsRatio = s.Zc / s.ZcSoft;
  EXPECT_NEAR(s.meanOverlapOverDSoft / s.meanOverlapOverD, factor * contactsRatio, 0.03 * factor * contactsRatio);
  ASSERT_GT(s.Zc, 6.0) << "below isostaticity: not a jammed packing";
  const double shrink = (s.ZcSoft - 6.0) / (s.Zc - 6.0);
  EXPECT_GT(shrink, std::pow(factor, 0.4));
  EXPECT_LT(shrink, std::pow(factor, 0.7));
  EXPECT_NEAR(s.phiCore, s.phiCoreSoft, 5e-3);
}

// Paper, Figure 4(a): Phi(alpha = 1.5) ~ 0.68 > Phi0 ~ 0.62 > Phi(alpha = 5) ~ 0.40.
TEST(Compaction, HexapodsOfAlpha1_5PackDenserThanSpheres) {
  const CompactionSummary spheres = compact("sphere", 1.0, 300, 1.0);
  const CompactionSummary hexapods = compact("hexapod", 1.5, 300, 1.0);
  EXPECT_GT(hexapods.phiCore, spheres.phiCore + 0.02);
  EXPECT_NEAR(hexapods.Zc, 12.0, 0.1 * 12.0);
}

TEST(Compaction, HexapodsOfAlpha5PackLooserThanSpheres) {
  const CompactionSummary spheres = compact("sphere", 1.0, 300, 1.0);
  const CompactionSummary hexapods = compact("hexapod", 5.0, 300, 1.0);
  EXPECT_LT(hexapods.phiCore, spheres.phiCore - 0.1);
  EXPECT_NEAR(hexapods.Zc, 12.0, 0.1 * 12.0);
}

// Paper, Figure 4(b): Phi(alpha = 2) ~ 0.72 for pentagons. Their Zc in the core of this
// small sample comes out below 12 (10.64 +- 0.17 at Np = 300; the next test checks it away
// from the wall): the core is near the wall, and near-spherical thick plates are about
// isostatic or below, as near-spherical ellipsoids are (Donev et al., Science 303, 990
// (2004)); the constraint count over all non-rattlers, boundary contacts included, is what
// is checked to be isostatic here.
TEST(Compaction, PentagonsOfAlpha2PackDenserThanSpheres) {
  const CompactionSummary spheres = compact("sphere", 1.0, 300, 1.0);
  const CompactionSummary plates = compact("pentagon", 2.0, 300, 1.0);
  EXPECT_GT(plates.phiCore, spheres.phiCore + 0.02);
  EXPECT_NEAR(plates.isostaticity, 1.0, 0.1);
  EXPECT_GT(plates.nTriple + plates.nDouble, 0);  // the plates do stack and lean on faces
}

// Issue 3: pentagons alpha = 2 with Zc within 10 % of the paper's 12. Zc must be measured
// in a core that is bulk, and at Np = 300 the core ball (R minus one bounding diameter) is
// within two plate sizes of the wall, whose layer lacks neighbours: Zc = 10.64 +- 0.17 over
// three seeds there. It rises with Np towards the bulk value (seed 1, measured 2026-12-17:
// 10.97 at Np = 600 and 11.09 at 1 000 with this core margin of 1, 11.37 at 2 000 and at
// 8 385 with the default margin of 2; experiments/figure4/np_dependence, np8385), so
// the check is made at Np = 1 000, the smallest size that runs in CI with a margin over the
// seeds' scatter. Its core still holds a few hundred grains.
TEST(Compaction, PentagonsOfAlpha2AwayFromTheWallHaveZcNear12) {
  const CompactionSummary plates = compact("pentagon", 2.0, 1000, 1.0);
  ASSERT_GT(plates.coreGrains, 200);
  EXPECT_NEAR(plates.Zc, 12.0, 0.1 * 12.0);
}

}  // namespace
}  // namespace rdem
