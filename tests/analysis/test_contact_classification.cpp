// Eq. 8 classification on hand-built pairs whose contact regions are known by construction:
// stacked pentagonal plates (triple), a plate's edge on the other's face (double), crossed
// edges and a vertex on a face (simple), plates side by side (simple), hexapods (simple),
// rounded boxes (solid: outward normals), and non-convex skeletons (several regions).
// The elementary contacts come from the real narrow phase at range 0 (the touching ones).
// Plates: makePentagon(4, 0.5), circumradius 2, vertices at angles 72k deg in the z = 0
// plane; R_i + R_j = 1, overlaps of 1e-3; default tolerances: gap bound
// 1 + 0.02 * 0.5 = 1.01, angle 0.02 rad.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "analysis/contact_classification.hpp"
#include "contact/narrow_phase.hpp"
#include "geometry/shape_generators.hpp"
#include "support/posed_grain.hpp"

using namespace rdem;

namespace {

constexpr double kOverlap = 1e-3;
const double kInradius = 2.0 * std::cos(kPi / 5.0);  // centre to edge of the plates: 1.618

Quat rotation(double angle, const Vec3& axis) { return Quat(Eigen::AngleAxisd(angle, axis.normalized())); }

using Posed = rdem::support::PosedGrain;

Posed pose(const Shape& s, const Quat& q, const Vec3& x) { return rdem::support::poseGrain(s, q, x); }

double lowest(const Posed& p) {
  double z = 1e300;
  for (const Vec3& v : p.vertices) z = std::min(z, v.z());
  return z;
}

double highest(const Posed& p) {
  double z = -1e300;
  for (const Vec3& v : p.vertices) z = std::max(z, v.z());
  return z;
}

/// Pose s (rotated by q) with its lowest skeleton point at height z over (x, y).
Posed poseLowestAt(const Shape& s, const Quat& q, double x, double y, double z) {
  const Posed probe = pose(s, q, Vec3::Zero());
  return pose(s, q, Vec3(x, y, z - lowest(probe)));
}

/// Pose plate a (rotated by q, centred over (x, y)) on b so that their deepest elementary
/// contact has overlap -kOverlap. The narrow phase's distances are exact (tested against
/// brute force in tests/contact), and the overlap changes by n_z dz ~ dz with the height.
Posed poseAtOverlap(const Shape& s, const Quat& q, double x, double y, const Posed& b) {
  double z = s.radius + b.shape->radius;
  for (int iteration = 0; iteration < 20; ++iteration) {
    const Posed a = pose(s, q, Vec3(x, y, z));
    std::vector<ContactGeometry> all;
    findContacts(a.view(), b.view(), 10.0, all);
    double deepest = 1e300;
    for (const ContactGeometry& c : all) deepest = std::min(deepest, c.overlap);
    if (std::abs(deepest + kOverlap) < 1e-13) return a;
    z -= deepest + kOverlap;
  }
  ADD_FAILURE() << "placement did not converge";
  return pose(s, q, Vec3(x, y, z));
}

struct Outcome {
  std::vector<ContactGeometry> elementary;
  PairClassification counts;
};

Outcome classify(const Posed& a, const Posed& b, const ClassificationTolerances& tol = {}) {
  Outcome out;
  findContacts(a.view(), b.view(), 0.0, out.elementary);
  std::vector<Contact> contacts;
  for (const ContactGeometry& g : out.elementary) contacts.push_back(Contact{0, 1, g});
  out.counts = classifyPair(a.view(), b.view(), contacts.data(), static_cast<int>(contacts.size()), tol);
  return out;
}

void expectCounts(const Outcome& o, int simple, int doubles, int triples) {
  EXPECT_EQ(o.counts.simple, simple);
  EXPECT_EQ(o.counts.doubles, doubles);
  EXPECT_EQ(o.counts.triples, triples);
}

}  // namespace

// Parallel plates, one turned and shifted: the contacts are the corners of the overlap
// polygon (several elementary contacts), one face-face contact.
TEST(ContactClassification, StackedPlatesAreOneTriple) {
  const Shape plate = makePentagon(4.0, 0.5);
  const Posed b = pose(plate, Quat::Identity(), Vec3::Zero());
  const Posed a = pose(plate, rotation(0.5, Vec3::UnitZ()), Vec3(0.3, 0.2, 1.0 - kOverlap));
  const Outcome o = classify(a, b);
  ASSERT_GE(o.elementary.size(), 3u);
  expectCounts(o, 0, 0, 1);
  EXPECT_EQ(o.counts.weighted(), 3);
}

// Tilt 1e-3 rad about x: the plate's points span at most 4 in y, so its face rises by at
// most 4e-3 over the overlap: from overlap -1e-3 to +3e-3 < 0.01 = gapFraction R. Still
// face-face, although the lifted corners are no longer elementary contacts. With
// gapFraction = 1e-3 (bound 5e-4 above contact) the same lift, of about 3e-3 across the
// overlap polygon, is too much: no longer a triple.
TEST(ContactClassification, PlatesTiltedBelowTheToleranceAreStillOneTriple) {
  const Shape plate = makePentagon(4.0, 0.5);
  const Posed b = pose(plate, Quat::Identity(), Vec3::Zero());
  const Quat q = rotation(1e-3, Vec3::UnitX()) * rotation(kPi / 5.0, Vec3::UnitZ());
  const Posed a = poseAtOverlap(plate, q, 0.0, 0.0, b);
  const Outcome o = classify(a, b);
  ASSERT_GE(o.elementary.size(), 1u);
  expectCounts(o, 0, 0, 1);

  ClassificationTolerances strict;
  strict.gapFraction = 1e-3;
  EXPECT_EQ(classify(a, b, strict).counts.triples, 0);
}

// Tilt 0.1 rad about x (5 times the angle tolerance; lift 0.38 across the plate): the
// plate's lowest corner region rests on the other's boundary. No edge of one is parallel
// to the other's face within 0.02 rad (the closest has slope 0.1 sin 18 deg = 0.031), so
// every elementary contact is simple.
TEST(ContactClassification, PlatesTiltedWellAboveTheToleranceAreNotATriple) {
  const Shape plate = makePentagon(4.0, 0.5);
  const Posed b = pose(plate, Quat::Identity(), Vec3::Zero());
  const Quat q = rotation(0.1, Vec3::UnitX()) * rotation(kPi / 5.0, Vec3::UnitZ());
  const Posed a = poseAtOverlap(plate, q, 0.0, 0.0, b);
  const Outcome o = classify(a, b);
  ASSERT_GE(o.elementary.size(), 1u);
  expectCounts(o, static_cast<int>(o.elementary.size()), 0, 0);
}

// A vertical plate standing on one edge in the middle of the other plate: the edge
// (length 2.35, at x = 0) lies inside the face; two vertex-face contacts, one double.
TEST(ContactClassification, PlateEdgeLyingOnAFaceIsOneDouble) {
  const Shape plate = makePentagon(4.0, 0.5);
  const Posed b = pose(plate, Quat::Identity(), Vec3::Zero());
  // Turned by 36 deg, the plate has an edge at x = +1.618 along y; rotating by 90 deg
  // about y brings that edge to the bottom, along y.
  const Quat q = rotation(kPi / 2.0, Vec3::UnitY()) * rotation(kPi / 5.0, Vec3::UnitZ());
  const Posed a = poseLowestAt(plate, q, 0.0, 0.0, 1.0 - kOverlap);
  const Outcome o = classify(a, b);
  ASSERT_EQ(o.elementary.size(), 2u);
  for (const ContactGeometry& c : o.elementary) EXPECT_EQ(c.type, ContactType::VertexFace);
  expectCounts(o, 0, 1, 0);
}

// A plate tilted about its edge at x = 1.618 cos(theta), which lies along y, overhangs the
// other plate's boundary (whose half-width there is at most 0.63 < 1.18): the contacts are the two
// crossings of that edge with the boundary edges. theta = 0.01 passes the angle test for
// the faces but lifts the far corner of their overlap by about 3.2 * 0.01 = 0.032 > 0.01,
// so this is face-edge, not face-face; theta = 0.3 fails both: face-edge too.
TEST(ContactClassification, PlateTiltedAboutAnEdgeOverhangingTheFaceIsOneDouble) {
  const Shape plate = makePentagon(4.0, 0.5);
  const Posed b = pose(plate, Quat::Identity(), Vec3::Zero());
  for (double theta : {0.01, 0.3}) {
    const Quat q = rotation(theta, Vec3::UnitY()) * rotation(kPi / 5.0, Vec3::UnitZ());
    const Posed a = poseLowestAt(plate, q, 0.0, 0.0, 1.0 - kOverlap);
    const Outcome o = classify(a, b);
    ASSERT_EQ(o.elementary.size(), 2u) << "theta " << theta;
    for (const ContactGeometry& c : o.elementary) EXPECT_EQ(c.type, ContactType::EdgeEdge);
    expectCounts(o, 0, 1, 0);
  }
}

// Two vertical plates in perpendicular planes, the lower one's top edge along x, the
// upper one's bottom edge along y, crossing at the origin: one edge-edge contact.
TEST(ContactClassification, PlateEdgesCrossingAreOneSimple) {
  const Shape plate = makePentagon(4.0, 0.5);
  // The edge at x = -1.618 along y goes to y = +1.618 along x (turn by -90 deg about z),
  // then to the top (90 deg about x): plate b in the xz plane.
  const Quat qb = rotation(kPi / 2.0, Vec3::UnitX()) * rotation(-kPi / 2.0, Vec3::UnitZ());
  const Posed probeB = pose(plate, qb, Vec3::Zero());
  const Posed b = pose(plate, qb, Vec3(0, 0, -highest(probeB)));
  // The same edge to the bottom, along y (turn by -90 deg about y): plate a in the yz plane.
  const Posed a = poseLowestAt(plate, rotation(-kPi / 2.0, Vec3::UnitY()), 0.0, 0.0, 1.0 - kOverlap);
  const Outcome o = classify(a, b);
  ASSERT_EQ(o.elementary.size(), 1u);
  EXPECT_EQ(o.elementary[0].type, ContactType::EdgeEdge);
  EXPECT_NEAR(o.elementary[0].overlap, -kOverlap, 1e-12);
  expectCounts(o, 1, 0, 0);
}

// A steep plate (69 deg) on one corner over the other's face: one vertex-face contact.
TEST(ContactClassification, PlateVertexOnAFaceIsOneSimple) {
  const Shape plate = makePentagon(4.0, 0.5);
  const Posed b = pose(plate, Quat::Identity(), Vec3::Zero());
  const Quat q = rotation(0.4, Vec3::UnitZ()) * rotation(1.2, Vec3::UnitY());
  const Posed probe = pose(plate, q, Vec3::Zero());
  const Vec3 corner = *std::min_element(probe.vertices.begin(), probe.vertices.end(),
                                        [](const Vec3& x, const Vec3& y) { return x.z() < y.z(); });
  const Posed a = pose(plate, q, Vec3(0.2, -0.1, 1.0 - kOverlap) - corner);
  const Outcome o = classify(a, b);
  ASSERT_EQ(o.elementary.size(), 1u);
  EXPECT_EQ(o.elementary[0].type, ContactType::VertexFace);
  expectCounts(o, 1, 0, 0);
}

// Parallel plates 0.998 apart (within the gap bound), side by side: the upper plate,
// turned by 180 deg, has its edge parallel to the lower one's edge at x = -1.618, a
// lateral gap g away, shifted by 0.3 along it. g = 0.01 keeps the contact normal within
// 0.01 rad < angle of the faces' normals, so only the projection decides: with g = +0.01
// the faces do not overlap in projection, and the contact is a line contact between
// parallel edges (the two vertex-edge contacts at the ends of the common stretch), two
// simple; with g = -0.01 they overlap on a strip 0.01 wide: face-face.
TEST(ContactClassification, ParallelPlatesSideBySideAreNotATriple) {
  const Shape plate = makePentagon(4.0, 0.5);
  const Posed b = pose(plate, Quat::Identity(), Vec3::Zero());
  const double height = 0.998;
  const Quat turned = rotation(kPi, Vec3::UnitZ());
  {
    const double g = 0.01;  // distance sqrt(0.998^2 + 0.01^2) = 0.99805 < 1
    const Posed a = pose(plate, turned, Vec3(-2.0 * kInradius - g, 0.3, height));
    const Outcome o = classify(a, b);
    ASSERT_EQ(o.elementary.size(), 2u);
    for (const ContactGeometry& c : o.elementary)
      EXPECT_TRUE(c.type == ContactType::VertexEdge || c.type == ContactType::EdgeVertex);
    expectCounts(o, 2, 0, 0);
  }
  {
    const double g = -0.01;
    const Posed a = pose(plate, turned, Vec3(-2.0 * kInradius - g, 0.3, height));
    const Outcome o = classify(a, b);
    ASSERT_GE(o.elementary.size(), 3u);
    expectCounts(o, 0, 0, 1);
  }
}

// A vertical plate standing on its edge (length 2.35) inclined by a slope s in its own
// plane: only the lower end touches (the upper one is 2.35 s higher, > 1e-3). s = 0.003
// lifts the upper end by 0.007 < 0.01: still an edge on the face, one double holding one
// elementary contact; s = 0.01 (parallel within the angle) lifts it by 0.0235 > 0.01:
// a vertex on the face, simple.
TEST(ContactClassification, PlateEdgeLiftedBeyondTheGapBoundIsSimple) {
  const Shape plate = makePentagon(4.0, 0.5);
  const Posed b = pose(plate, Quat::Identity(), Vec3::Zero());
  for (double slope : {0.003, 0.01}) {
    const Quat q =
        rotation(slope, Vec3::UnitX()) * rotation(kPi / 2.0, Vec3::UnitY()) * rotation(kPi / 5.0, Vec3::UnitZ());
    const Posed a = poseLowestAt(plate, q, 0.0, 0.0, 1.0 - kOverlap);
    const Outcome o = classify(a, b);
    ASSERT_EQ(o.elementary.size(), 1u) << "slope " << slope;
    EXPECT_EQ(o.elementary[0].type, ContactType::VertexFace);
    if (slope < 0.005)
      expectCounts(o, 0, 1, 0);
    else
      expectCounts(o, 1, 0, 0);
  }
}

// A rod whose lower end rests on a plate 0.1 inside its straight edge at x = -1.618 and
// which rises outwards: over the face it spans only 0.1, so the gap test passes for any
// slope below 0.09 (lift < 0.01 - 0.001) and the angle decides. Slope 0.015 < 0.02: an edge
// on the face (double); slope 0.03 > 0.02: a vertex on the face (simple). Where the rod
// crosses the plate's edge its skeleton distance is 0.1 sin(s) + 0.999 cos(s) > 1 for both
// slopes (1.0004, 1.0016): one vertex-face contact either way.
TEST(ContactClassification, ShortEdgeOverlapIsHeldToTheAngleTolerance) {
  const Shape plate = makePentagon(4.0, 0.5);
  const Shape rod = makeSpherocylinder(2.0, 0.5);  // vertices (0, 0, -1) and (0, 0, 1)
  const Posed b = pose(plate, Quat::Identity(), Vec3::Zero());
  for (double slope : {0.015, 0.03}) {
    // (0, 0, 1) goes to (-cos slope, 0, sin slope): the upper end, outwards.
    const Quat q = rotation(-(kPi / 2.0 - slope), Vec3::UnitY());
    const Vec3 lowerEnd(-kInradius + 0.1, 0.2, 1.0 - kOverlap);
    const Posed a = pose(rod, q, lowerEnd - q * Vec3(0, 0, -1));
    const Outcome o = classify(a, b);
    ASSERT_EQ(o.elementary.size(), 1u) << "slope " << slope;
    EXPECT_EQ(o.elementary[0].type, ContactType::VertexFace);
    if (slope < 0.02)
      expectCounts(o, 0, 1, 0);
    else
      expectCounts(o, 1, 0, 0);
  }
}

// A non-convex grain with two parallel square faces side by side, 0.003 apart in height,
// joined by a bent wire over them (steep edges): lying on a plate, its lower square
// touches (four vertex-face contacts) and its upper square, 0.002 above contact, lies
// within the gap bound but touches nowhere. The two flat regions share no vertex of the
// grain: two patches, of which only the touching one counts.
TEST(ContactClassification, AFlatRegionThatTouchesNowhereIsNotAContact) {
  std::vector<Vec3> v = {Vec3(-1.0, -0.3, 0.003), Vec3(-0.4, -0.3, 0.003), Vec3(-0.4, 0.3, 0.003),
                         Vec3(-1.0, 0.3, 0.003),  Vec3(0.4, -0.3, 0.0),    Vec3(1.0, -0.3, 0.0),
                         Vec3(1.0, 0.3, 0.0),     Vec3(0.4, 0.3, 0.0),     Vec3(0.0, 0.0, 1.0)};
  const Shape steps = Shape::build("steps", 0.5, v, {{2, 8}, {8, 7}}, {{0, 1, 2, 3}, {4, 5, 6, 7}});
  const Shape plate = makePentagon(4.0, 0.5);
  const Posed b = pose(plate, Quat::Identity(), Vec3::Zero());
  const Posed a = pose(steps, Quat::Identity(), Vec3(0, 0, 1.0 - kOverlap));
  const Outcome o = classify(a, b);
  ASSERT_EQ(o.elementary.size(), 4u);
  for (const ContactGeometry& c : o.elementary) EXPECT_EQ(c.type, ContactType::VertexFace);
  expectCounts(o, 0, 0, 1);
}

// A square plate made of two coplanar triangles (as an OBJ mesh gives it), lying on a
// plate: each triangle lies on the face and holds some of the four corner contacts, but
// the two regions share the diagonal's vertices: one patch, one triple.
TEST(ContactClassification, CoplanarFacesOfAMeshAreOnePatch) {
  std::vector<Vec3> v = {Vec3(-0.8, -0.8, 0), Vec3(0.8, -0.8, 0), Vec3(0.8, 0.8, 0), Vec3(-0.8, 0.8, 0)};
  const Shape square = Shape::build("two_triangles", 0.5, v, {}, {{0, 1, 2}, {0, 2, 3}});
  ASSERT_EQ(square.faceCount(), 2);
  const Shape plate = makePentagon(4.0, 0.5);
  const Posed b = pose(plate, Quat::Identity(), Vec3::Zero());
  const Posed a = pose(square, rotation(0.3, Vec3::UnitZ()), Vec3(0.1, 0.0, 1.0 - kOverlap));
  const Outcome o = classify(a, b);
  ASSERT_EQ(o.elementary.size(), 4u);
  expectCounts(o, 0, 0, 1);
}

// A non-convex grain: a square face lying on a plate (four vertex-face contacts, normal
// +z) and, apart from it, a vertical wire pressing sideways on the plate's straight edge
// at x = -1.618 (edge-edge, overlap -5e-3, normal -x): the pair's deepest contact is the
// wire's, but the face region is judged along its own contacts: one triple, one simple.
TEST(ContactClassification, EachRegionIsJudgedAlongItsOwnContacts) {
  const double wireX = -kInradius - (1.0 - 5e-3);
  std::vector<Vec3> v = {Vec3(-0.5, -0.5, 0), Vec3(0.5, -0.5, 0),  Vec3(0.5, 0.5, 0),
                         Vec3(-0.5, 0.5, 0),  Vec3(wireX, 0, 0.5), Vec3(wireX, 0, -1.5)};
  const Shape grain = Shape::build("face_and_wire", 0.5, v, {{4, 5}}, {{0, 1, 2, 3}});
  const Shape plate = makePentagon(4.0, 0.5);
  const Posed b = pose(plate, Quat::Identity(), Vec3::Zero());
  // The face at height 0.999; the wire, 1 - 5e-3 from the plate's edge, spans its level.
  const Posed a = pose(grain, Quat::Identity(), Vec3(0, 0, 1.0 - kOverlap));
  const Outcome o = classify(a, b);
  ASSERT_EQ(o.elementary.size(), 5u);
  int edgeEdge = 0;
  for (const ContactGeometry& c : o.elementary) edgeEdge += c.type == ContactType::EdgeEdge;
  EXPECT_EQ(edgeEdge, 1);
  expectCounts(o, 1, 0, 1);
}

// Hexapods have no faces: every elementary contact is simple. b, shifted by (1, 1, 0.45)
// with the same orientation, has its x arm (y = 1, z = 0.45) cross a's y arm at (0, 1)
// and its y arm (x = 1) cross a's x arm at (1, 0), both 0.45 apart (< R_i + R_j = 0.5);
// every other pair of arms is 1 or more apart.
TEST(ContactClassification, CrossingHexapodArmsAreAllSimple) {
  const Shape hexapod = makeHexapod(4.0, 0.25);  // arms from -2 to 2
  const Posed a = pose(hexapod, Quat::Identity(), Vec3::Zero());
  const Posed b = pose(hexapod, Quat::Identity(), Vec3(1.0, 1.0, 0.45));
  const Outcome o = classify(a, b);
  ASSERT_EQ(o.elementary.size(), 2u);
  for (const ContactGeometry& c : o.elementary) EXPECT_EQ(c.type, ContactType::EdgeEdge);
  expectCounts(o, 2, 0, 0);
}

// Solid grains: rounded boxes stacked face on face are one triple (outward normals);
// a box resting on one of its edges on the other's top face is one double.
TEST(ContactClassification, SolidBoxesClassifyByTheirOutwardFaces) {
  const Shape box = makeBox(Vec3(2.0, 2.0, 1.0), 0.25);  // R_i + R_j = 0.5
  const Posed b = pose(box, Quat::Identity(), Vec3::Zero());
  const Posed stacked = poseLowestAt(box, rotation(0.3, Vec3::UnitZ()), 0.4, 0.2, 0.5 + 0.5 - kOverlap);
  const Outcome o = classify(stacked, b);
  ASSERT_GE(o.elementary.size(), 3u);
  expectCounts(o, 0, 0, 1);

  const Posed onEdge = poseLowestAt(box, rotation(kPi / 4.0, Vec3::UnitX()), 0.1, 0.0, 0.5 + 0.5 - kOverlap);
  const Outcome e = classify(onEdge, b);
  ASSERT_EQ(e.elementary.size(), 2u);
  expectCounts(e, 0, 1, 0);
}

TEST(ContactClassification, NoContactsGiveZeroCounts) {
  const Shape plate = makePentagon(4.0, 0.5);
  const Posed b = pose(plate, Quat::Identity(), Vec3::Zero());
  const Posed a = pose(plate, Quat::Identity(), Vec3(0, 0, 1.0 - kOverlap));
  const PairClassification none = classifyPair(a.view(), b.view(), nullptr, 0);
  EXPECT_EQ(none.weighted(), 0);
}
