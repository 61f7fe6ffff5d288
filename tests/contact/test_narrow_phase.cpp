// Narrow phase against brute force: exact point-to-skeleton distances over dense samples
// of the other skeleton (tests/support/skeleton_sampling.hpp), on thousands of random
// relative poses of every generator's shape and a non-convex one; plus hand-built
// configurations whose contact sets are known in closed form.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>
#include <tuple>

#include "contact/contact_weight.hpp"
#include "contact/narrow_phase.hpp"
#include "geometry/shape_generators.hpp"
#include "support/skeleton_sampling.hpp"

using namespace rdem;
using rdem::support::PosedSkeleton;

namespace {

/// Two square faces sharing an edge at a right angle: a non-convex skeleton of faces.
Shape openBook(double radius) {
  std::vector<Vec3> v = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3(1, 0, 1), Vec3(0, 0, 1)};
  for (Vec3& p : v) p -= Vec3(0.5, 0.4, 0.4);
  return Shape::build("open_book", radius, v, {}, {{0, 1, 2, 3}, {0, 5, 4, 1}});
}

std::vector<Shape> allShapes() {
  std::vector<Shape> s;
  s.push_back(makeSphere(0.5));
  s.push_back(makeSpherocylinder(2.0, 0.5));
  s.push_back(makeHexapod(2.0, 0.5));   // alpha = 3
  s.push_back(makeHexapod(0.5, 0.5));   // alpha = 1.5, arm caps overlap
  s.push_back(makePentagon(1.0, 0.5));  // alpha = 2
  s.push_back(makePentagon(4.0, 0.5));  // alpha = 5, a thin plate
  s.push_back(makeBox(Vec3(1.0, 0.6, 0.3), 0.1));
  for (const char* k : {"tetrahedron", "cube", "octahedron", "dodecahedron", "icosahedron"})
    s.push_back(makePlatonic(k, 1.0, 0.1));
  s.push_back(openBook(0.15));
  return s;
}

struct Posed {
  PosedSkeleton skeleton;
  std::vector<Vec3> vertices, normals;
  PosedShape view() const { return {skeleton.shape, vertices.data(), normals.data(), skeleton.position}; }
};

Posed pose(const Shape& s, const Quat& q, const Vec3& x) {
  Posed p{{&s, q, x}, {}, {}};
  for (int v = 0; v < s.vertexCount(); ++v) p.vertices.push_back(p.skeleton.world(v));
  for (const Face& f : s.faces) p.normals.push_back(q * f.normal);
  return p;
}

/// Skeleton points of a contact, recovered from its point, normal and overlap.
std::pair<Vec3, Vec3> closestPoints(const ContactGeometry& c, double ri, double rj) {
  const Vec3 onJ = c.point - c.normal * (rj + 0.5 * c.overlap);
  const Vec3 onI = onJ + c.normal * (c.overlap + ri + rj);
  return {onI, onJ};
}

/// Distance from a point to one feature of a posed skeleton.
double featureDistance(const Vec3& p, const PosedSkeleton& s, char kind, int id) {
  if (kind == 'v') return (p - s.world(id)).norm();
  if (kind == 'e')
    return rdem::support::pointSegmentDistance(p, s.world(s.shape->edges[id][0]), s.world(s.shape->edges[id][1]));
  const Face& f = s.shape->faces[id];
  return std::abs((p - s.world(f.loop[0])).dot(s.orientation * f.normal));
}

std::pair<char, char> featureKinds(ContactType t) {
  switch (t) {
    case ContactType::VertexVertex:
      return {'v', 'v'};
    case ContactType::VertexEdge:
      return {'v', 'e'};
    case ContactType::EdgeVertex:
      return {'e', 'v'};
    case ContactType::VertexFace:
      return {'v', 'f'};
    case ContactType::FaceVertex:
      return {'f', 'v'};
    default:
      return {'e', 'e'};
  }
}

}  // namespace

TEST(NarrowPhase, DistanceMatchesBruteForceOnRandomPoses) {
  const std::vector<Shape> shapes = allShapes();
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int configurations = 0, touching = 0;
  for (size_t ia = 0; ia < shapes.size(); ++ia)
    for (size_t ib = ia; ib < shapes.size(); ++ib) {
      const Shape& A = shapes[ia];
      const Shape& B = shapes[ib];
      const double size = std::max(A.boundingRadius, B.boundingRadius);
      const double spacing = size / 30.0;
      const int poses = 60;
      for (int k = 0; k < poses; ++k) {
        Posed a = pose(A, rdem::support::randomRotation(rng), Vec3::Zero());
        const double centreDistance = (0.2 + 0.9 * unit(rng)) * (A.boundingRadius + B.boundingRadius);
        Posed b = pose(B, rdem::support::randomRotation(rng), centreDistance * rdem::support::randomUnitVector(rng));
        double cover = 0.0;
        double bruteForce = 1e300;
        for (const Vec3& p : rdem::support::sampleSkeleton(b.skeleton, spacing, cover))
          bruteForce = std::min(bruteForce, rdem::support::pointSkeletonDistance(p, a.skeleton));
        // Skeletons that cross or nest are beyond any admissible overlap (deeper than R).
        if (rdem::support::skeletonsInterpenetrate(a.skeleton, b.skeleton)) continue;
        ++configurations;
        // With a large range every local-minimum feature pair is reported.
        std::vector<ContactGeometry> contacts;
        findContacts(a.view(), b.view(), 100.0 * size, contacts);
        ASSERT_FALSE(contacts.empty());
        double best = 1e300;
        std::set<std::tuple<int, int, int>> keys;
        for (const ContactGeometry& c : contacts) {
          const double distance = c.overlap + A.radius + B.radius;
          best = std::min(best, distance);
          EXPECT_TRUE(keys.insert({int(c.type), c.featureI, c.featureJ}).second) << "contact reported twice";
          // The contact is realised by points on its two features, at the stated distance.
          auto [onI, onJ] = closestPoints(c, A.radius, B.radius);
          auto [kindI, kindJ] = featureKinds(c.type);
          EXPECT_LT(featureDistance(onI, a.skeleton, kindI, c.featureI), 1e-9 * size);
          EXPECT_LT(featureDistance(onJ, b.skeleton, kindJ, c.featureJ), 1e-9 * size);
          EXPECT_NEAR(c.normal.norm(), 1.0, 1e-12);
        }
        // Exact minimum <= the sampled minimum (samples are skeleton points) and the
        // sampled minimum exceeds the exact one by at most the covering radius.
        EXPECT_LE(best, bruteForce + 1e-12 * size) << A.name << " vs " << B.name;
        EXPECT_GE(best, bruteForce - cover) << A.name << " vs " << B.name;
        // No two contacts at the same place.
        for (size_t p = 0; p < contacts.size(); ++p)
          for (size_t q = p + 1; q < contacts.size(); ++q)
            EXPECT_GT(
                (contacts[p].point - contacts[q].point).norm() + std::abs(contacts[p].overlap - contacts[q].overlap),
                1e-9 * size)
                << A.name << " vs " << B.name << ": two contacts coincide";
        // Touching skeletons (sampled distance below R_i + R_j) have at least one contact at range 0.
        std::vector<ContactGeometry> touchingContacts;
        findContacts(a.view(), b.view(), 0.0, touchingContacts);
        if (bruteForce < A.radius + B.radius) {
          ++touching;
          EXPECT_FALSE(touchingContacts.empty()) << A.name << " vs " << B.name;
        }
        for (const ContactGeometry& c : touchingContacts) EXPECT_LT(c.overlap, 0.0);
      }
    }
  EXPECT_GT(configurations, 3000);
  EXPECT_GT(touching, 300);
}

// A sphere around a convex rounded box touches it in one place whatever the nearest
// feature (face, edge or corner): the exact distance is the box's distance field. Within
// the blend band of a seam (contact/handover_blend.hpp) the contacts on both sides stand,
// and for a box their weights are a partition of unity (its faces, edges and corners meet
// at right angles, so the blend factors of neighbouring regions multiply out to 1); the
// deepest of them is the distance field, none is deeper, and away from every seam there is
// one contact of weight 1.
TEST(NarrowPhase, SphereAroundBoxHasOneContactAtTheDistanceField) {
  const Vec3 half(0.5, 0.3, 0.2);
  Shape box = makeBox(2.0 * half, 0.1);
  Shape ball = makeSphere(0.25);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  int tested = 0, blended = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec3 x(coord(rng), coord(rng), coord(rng));
    const Vec3 outside = (x.cwiseAbs() - half).cwiseMax(0.0);
    const double skeletonDistance = outside.norm();  // distance from x to the box core
    if (skeletonDistance <= 1e-6) continue;          // centre inside the core: not a contact state
    Posed a = pose(ball, Quat::Identity(), x);
    Posed b = pose(box, Quat::Identity(), Vec3::Zero());
    std::vector<ContactGeometry> contacts;
    findContacts(a.view(), b.view(), 0.0, contacts);
    const double overlap = skeletonDistance - 0.35;
    if (overlap < 0.0) {
      ++tested;
      ASSERT_FALSE(contacts.empty()) << "at " << x.transpose();
      double weights = 0.0, deepest = 1e300;
      for (const ContactGeometry& c : contacts) {
        weights += c.weight;
        deepest = std::min(deepest, c.overlap);
        EXPECT_GE(c.overlap, overlap - 1e-12) << "at " << x.transpose();
      }
      EXPECT_NEAR(weights, 1.0, 1e-6) << "at " << x.transpose();
      EXPECT_NEAR(deepest, overlap, 1e-12) << "at " << x.transpose();
      blended += contacts.size() > 1;
      // Farther than the band from every seam (the planes of the box's faces through its
      // edges and corners): a single contact.
      const Vec3 fromSeams = (x.cwiseAbs() - half).cwiseAbs();
      if (fromSeams.minCoeff() > handoverBlendWidth(0.25, 0.1)) {
        EXPECT_EQ(contacts.size(), 1u) << "at " << x.transpose();
      }
    } else {
      EXPECT_TRUE(contacts.empty());
    }
  }
  EXPECT_GT(tested, 1000);
  EXPECT_GT(blended, 50);
}

// Stacked parallel pentagonal plates: the contacts are the corners of the overlap of the
// two pentagons (vertex-face where a corner of one lies inside the other, edge-edge
// where their edges cross), all at the same overlap.
TEST(NarrowPhase, StackedPlatesGiveTheCornersOfTheOverlapPolygon) {
  Shape plate = makePentagon(2.0, 0.1);
  const double gap = 0.19;  // skeleton distance: overlap = 0.19 - 0.2 = -0.01
  for (int k = 0; k < 12; ++k) {
    const double angle = 0.1 + 0.45 * k;
    const Vec3 shift(0.3 * std::cos(1.7 * k), 0.3 * std::sin(1.3 * k), gap);
    Posed a = pose(plate, Quat(Eigen::AngleAxisd(angle, Vec3::UnitZ())), shift);
    Posed b = pose(plate, Quat::Identity(), Vec3::Zero());
    std::vector<ContactGeometry> contacts;
    findContacts(a.view(), b.view(), 0.0, contacts);
    // Brute-force corners of the intersection of the two pentagons (2-D, z dropped):
    // vertices of one inside the other, plus crossings of edges.
    auto inside = [](const std::vector<Vec3>& poly, const Vec3& p) {
      for (size_t q = 0; q < poly.size(); ++q) {
        const Vec3 e = poly[(q + 1) % poly.size()] - poly[q];
        if (e.x() * (p.y() - poly[q].y()) - e.y() * (p.x() - poly[q].x()) <= 0) return false;
      }
      return true;
    };
    int corners = 0;
    for (const Vec3& v : a.vertices) corners += inside(b.vertices, v);
    for (const Vec3& v : b.vertices) corners += inside(a.vertices, v);
    for (size_t p = 0; p < 5; ++p)
      for (size_t q = 0; q < 5; ++q) {
        const Vec3 p0 = a.vertices[p], p1 = a.vertices[(p + 1) % 5], q0 = b.vertices[q], q1 = b.vertices[(q + 1) % 5];
        const double d = (p1.x() - p0.x()) * (q1.y() - q0.y()) - (p1.y() - p0.y()) * (q1.x() - q0.x());
        if (d == 0) continue;
        const double s = ((q0.x() - p0.x()) * (q1.y() - q0.y()) - (q0.y() - p0.y()) * (q1.x() - q0.x())) / d;
        const double t = ((q0.x() - p0.x()) * (p1.y() - p0.y()) - (q0.y() - p0.y()) * (p1.x() - p0.x())) / d;
        corners += (s > 0 && s < 1 && t > 0 && t < 1);
      }
    EXPECT_EQ(static_cast<int>(contacts.size()), corners) << "rotation " << angle;
    for (const ContactGeometry& c : contacts) {
      EXPECT_NEAR(c.overlap, gap - 0.2, 1e-12);
      EXPECT_NEAR(c.normal.z(), 1.0, 1e-12);
      EXPECT_TRUE(c.type == ContactType::VertexFace || c.type == ContactType::FaceVertex ||
                  c.type == ContactType::EdgeEdge);
    }
  }
}

// Two parallel spherocylinders side by side, offset along their axis: a line contact,
// represented by the two vertex-edge contacts at the ends of the common stretch.
TEST(NarrowPhase, ParallelRodsGiveTwoContactsAtTheEndsOfTheirCommonStretch) {
  Shape rod = makeSpherocylinder(2.0, 0.25);
  Posed a = pose(rod, Quat::Identity(), Vec3(0.49, 0, 0.6));
  Posed b = pose(rod, Quat::Identity(), Vec3(0, 0, 0));
  std::vector<ContactGeometry> contacts;
  findContacts(a.view(), b.view(), 0.0, contacts);
  ASSERT_EQ(contacts.size(), 2u);
  std::set<double> heights;
  for (const ContactGeometry& c : contacts) {
    EXPECT_TRUE(c.type == ContactType::VertexEdge || c.type == ContactType::EdgeVertex);
    EXPECT_NEAR(c.overlap, 0.49 - 0.5, 1e-12);
    EXPECT_NEAR(c.normal.x(), 1.0, 1e-12);
    heights.insert(std::round(c.point.z() * 1e9) / 1e9);
  }
  // The common stretch runs from z = -0.4 (lower end of a) to z = 1 (upper end of b).
  EXPECT_EQ(heights, (std::set<double>{-0.4, 1.0}));
}

// A rod lying on a plate: edge on face = two vertex-face contacts at the rod's ends.
TEST(NarrowPhase, RodLyingOnAPlateGivesTwoVertexFaceContacts) {
  Shape plate = makePentagon(4.0, 0.2);
  Shape rod = makeSpherocylinder(1.0, 0.2);
  Posed a = pose(rod, Quat(Eigen::AngleAxisd(kPi / 2, Vec3::UnitY())), Vec3(0.1, 0.2, 0.39));
  Posed b = pose(plate, Quat::Identity(), Vec3::Zero());
  std::vector<ContactGeometry> contacts;
  findContacts(a.view(), b.view(), 0.0, contacts);
  ASSERT_EQ(contacts.size(), 2u);
  for (const ContactGeometry& c : contacts) {
    EXPECT_EQ(c.type, ContactType::VertexFace);
    EXPECT_NEAR(c.overlap, -0.01, 1e-12);
  }
}

// Two hexapods interlocked so that two pairs of arms cross: one edge-edge contact each.
TEST(NarrowPhase, CrossingHexapodArmsGiveOneEdgeEdgeContactPerCrossing) {
  Shape hexapod = makeHexapod(4.0, 0.25);  // arms from -2 to 2
  // b's x-arm passes just over a's z-arm... shift b by (1, 1, 0.49)? Use explicit geometry:
  // a at the origin; b shifted by (0.49, 0, 1): b's y-arm (x=0.49, z=1) crosses a's z-arm
  // (x=y=0) at distance 0.49 and b's z-arm (x=0.49, y=0) runs parallel to a's z-arm.
  Posed a = pose(hexapod, Quat::Identity(), Vec3::Zero());
  Posed b = pose(hexapod, Quat(Eigen::AngleAxisd(0.3, Vec3::UnitX())), Vec3(0.49, 0, 0));
  std::vector<ContactGeometry> contacts;
  findContacts(a.view(), b.view(), 0.0, contacts);
  // b (rotated about x) : its y- and z-arms both cross a's y- and z-arms... count by brute
  // force: every pair of non-parallel arms whose closest points are interior and < 0.5 apart.
  int expected = 0;
  for (int ea = 0; ea < 3; ++ea)
    for (int eb = 0; eb < 3; ++eb) {
      const Vec3 p0 = a.vertices[2 * ea], u = a.vertices[2 * ea + 1] - p0;
      const Vec3 q0 = b.vertices[2 * eb], v = b.vertices[2 * eb + 1] - q0;
      if (u.cross(v).norm() < 1e-9) continue;
      // distance between the lines via the common perpendicular
      const Vec3 n = u.cross(v).normalized();
      const double lineDistance = std::abs((q0 - p0).dot(n));
      expected += lineDistance < 0.5;
    }
  int edgeEdge = 0;
  for (const ContactGeometry& c : contacts) edgeEdge += c.type == ContactType::EdgeEdge;
  EXPECT_EQ(edgeEdge, expected);
  EXPECT_GE(edgeEdge, 2);
}

// Two convex rounded rods that are not parallel touch at exactly one point, the closest
// points of their segments, whichever features realise it (edge-edge, vertex-edge or
// vertex-vertex): no double counting where a contact hands over from one type to another.
TEST(NarrowPhase, ConvexRodsTouchAtExactlyOnePoint) {
  Shape rod = makeSpherocylinder(2.0, 0.3);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int touching = 0;
  for (int k = 0; k < 20000; ++k) {
    Posed a = pose(rod, rdem::support::randomRotation(rng), Vec3::Zero());
    Posed b = pose(rod, rdem::support::randomRotation(rng), 2.6 * unit(rng) * rdem::support::randomUnitVector(rng));
    // Exact segment-segment distance by dense 1-D minimisation over a's segment of the
    // exact point-segment distance (convex in s, so golden-section search is exact).
    const Vec3 p0 = a.vertices[0], p1 = a.vertices[1], q0 = b.vertices[0], q1 = b.vertices[1];
    auto g = [&](double s) { return rdem::support::pointSegmentDistance(p0 + s * (p1 - p0), q0, q1); };
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 200; ++it) {
      const double m1 = lo + (hi - lo) * 0.381966, m2 = hi - (hi - lo) * 0.381966;
      (g(m1) < g(m2) ? hi : lo) = (g(m1) < g(m2) ? m2 : m1);
    }
    const double distance = std::min({g(0.5 * (lo + hi)), g(0.0), g(1.0)});
    if (distance < 1e-6) continue;  // crossing axes
    std::vector<ContactGeometry> contacts;
    findContacts(a.view(), b.view(), 0.0, contacts);
    if (distance < 0.6) {
      ++touching;
      ASSERT_EQ(contacts.size(), 1u) << "distance " << distance;
      EXPECT_NEAR(contacts[0].overlap, distance - 0.6, 1e-9);
    } else {
      EXPECT_TRUE(contacts.empty());
    }
  }
  EXPECT_GT(touching, 2000);
}

// The spheres' shortcut must give what the general narrow phase gives, bit for bit: same
// contacts (or none), over random poses near contact, unequal radii and coincident centres.
TEST(NarrowPhase, PointContactIsTheGeneralContactOfTwoSpheres) {
  const Shape small = makeSphere(0.3), large = makeSphere(0.7);
  ASSERT_TRUE(isPoint(small) && isPoint(large));
  ASSERT_FALSE(isPoint(makeSpherocylinder(2.0, 0.5)));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  int touching = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Shape& a = trial % 2 ? small : large;
    const Shape& b = trial % 3 ? large : small;
    const Vec3 x = trial == 0 ? Vec3(0.1, 0.2, 0.3) : Vec3(u(rng), u(rng), u(rng));
    const Posed pa = pose(a, Quat(Eigen::AngleAxisd(u(rng), Vec3(u(rng), u(rng), 1.0).normalized())), x);
    const Posed pb = pose(b, Quat::Identity(), Vec3(0.1, 0.2, 0.3));
    for (double range : {0.0, 0.2}) {
      std::vector<ContactGeometry> general;
      findContacts(pa.view(), pb.view(), range, general);
      ContactGeometry shortcut;
      const bool found = pointContact(pa.view(), pb.view(), range, shortcut);
      ASSERT_EQ(found, general.size() == 1) << "trial " << trial;
      ASSERT_LE(general.size(), 1u);
      if (!found) continue;
      touching += range == 0.0;
      const ContactGeometry& g = general[0];
      EXPECT_EQ(shortcut.type, g.type);
      EXPECT_EQ(shortcut.featureI, g.featureI);
      EXPECT_EQ(shortcut.featureJ, g.featureJ);
      EXPECT_EQ(shortcut.overlap, g.overlap);
      EXPECT_EQ(shortcut.normal, g.normal);
      EXPECT_EQ(shortcut.point, g.point);
    }
  }
  EXPECT_GT(touching, 400);  // the poses do reach contact, often
}

// Sticks (hexapods, spherocylinders) take a short cut: one sub-element pair per pair of
// edges, the one holding the segments' closest points. The same shapes with the short cut
// turned off (sticksOnly = false: every sub-element pair through the Voronoi rules) give
// the same contacts, bit for bit, on random poses and on nearly parallel and end-to-end
// ones, where ties and line contacts arise.
TEST(NarrowPhase, SticksGiveTheContactsOfTheGeneralRulesBitForBit) {
  std::vector<Shape> sticks = {makeHexapod(2.0, 0.5), makeHexapod(0.5, 0.5), makeSpherocylinder(2.0, 0.5),
                               makeSpherocylinder(0.3, 0.5)};
  for (const Shape& s : sticks) ASSERT_TRUE(s.sticksOnly) << s.name;
  std::vector<Shape> general = sticks;
  for (Shape& s : general) s.sticksOnly = false;
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int compared = 0, contacts = 0, parallel = 0;
  for (size_t ia = 0; ia < sticks.size(); ++ia)
    for (size_t ib = ia; ib < sticks.size(); ++ib)
      for (int k = 0; k < 3000; ++k) {
        const Quat qa = rdem::support::randomRotation(rng);
        Quat qb = rdem::support::randomRotation(rng);
        // A third of the poses: b turned from a by a tiny angle (1e-9 to 1e-2 rad), so that
        // edges are parallel or nearly so.
        if (k % 3 == 0)
          qb = Quat(Eigen::AngleAxisd(std::pow(10.0, -9.0 + 7.0 * unit(rng)), rdem::support::randomUnitVector(rng))) *
               qa;
        const double reach = sticks[ia].boundingRadius + sticks[ib].boundingRadius;
        const Vec3 xb = (0.05 + 1.0 * unit(rng)) * reach * rdem::support::randomUnitVector(rng);
        Posed a = pose(sticks[ia], qa, Vec3::Zero()), b = pose(sticks[ib], qb, xb);
        Posed ga = pose(general[ia], qa, Vec3::Zero()), gb = pose(general[ib], qb, xb);
        if (rdem::support::skeletonsInterpenetrate(a.skeleton, b.skeleton)) continue;
        const double range = 0.5 * (sticks[ia].radius + sticks[ib].radius);
        std::vector<ContactGeometry> fast, reference;
        findContacts(a.view(), b.view(), range, fast);
        findContacts(ga.view(), gb.view(), range, reference);
        ASSERT_EQ(fast.size(), reference.size()) << sticks[ia].name << " vs " << sticks[ib].name << ", pose " << k;
        for (size_t c = 0; c < fast.size(); ++c) {
          EXPECT_EQ(fast[c].type, reference[c].type);
          EXPECT_EQ(fast[c].featureI, reference[c].featureI);
          EXPECT_EQ(fast[c].featureJ, reference[c].featureJ);
          EXPECT_EQ(fast[c].overlap, reference[c].overlap);
          EXPECT_EQ(fast[c].normal, reference[c].normal);
          EXPECT_EQ(fast[c].point, reference[c].point);
        }
        ++compared;
        contacts += static_cast<int>(fast.size());
        parallel += k % 3 == 0 && fast.size() > 1;
      }
  EXPECT_GT(compared, 20000);
  EXPECT_GT(contacts, 20000);
  EXPECT_GT(parallel, 500);  // line contacts: two vertex-edge contacts on one pair of edges
}
