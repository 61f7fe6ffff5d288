// Simulation::validate(): the costly invariants of a step, checked from scratch (RDEM_VALIDATE
// runs them after every step; tests call them directly). Brute force on purpose: every grain
// pair and every feature pair, so that nothing the fast paths assume is taken for granted.
#include <cmath>
#include <sstream>

#include "contact/narrow_phase.hpp"
#include "simulation/simulation.hpp"

namespace rdem {
namespace {

/// A contact's identity within its group (ContactStore's matching key).
bool sameIdentity(const ContactGeometry& a, const ContactGeometry& b) {
  return a.type == b.type && a.featureI == b.featureI && a.featureJ == b.featureJ;
}

/// Whether feature `id` of kind `kind` (0 vertex, 1 edge, 2 face) exists in `s`.
bool hasFeature(const Shape& s, int kind, int id) {
  const int count = kind == 0 ? s.vertexCount() : kind == 1 ? s.edgeCount() : s.faceCount();
  return id >= 0 && id < count;
}

/// The feature kinds of grain i and grain j in a contact of type t (-1: j is a boundary).
std::pair<int, int> featureKinds(ContactType t) {
  switch (t) {
    case ContactType::VertexVertex:
      return {0, 0};
    case ContactType::VertexEdge:
      return {0, 1};
    case ContactType::EdgeVertex:
      return {1, 0};
    case ContactType::VertexFace:
      return {0, 2};
    case ContactType::FaceVertex:
      return {2, 0};
    case ContactType::EdgeEdge:
      return {1, 1};
    case ContactType::VertexBoundary:
      break;
  }
  return {0, -1};
}

bool finite(const ContactGeometry& g) {
  return g.normal.allFinite() && g.point.allFinite() && std::isfinite(g.overlap) && std::isfinite(g.weight);
}

}  // namespace

std::optional<std::string> Simulation::restartStateProblem(const RestartState& s) const {
  if (!(std::isfinite(s.timeStep) && s.timeStep > 0.0))
    return "its time step " + std::to_string(s.timeStep) + " is not > 0";
  if (!(std::isfinite(s.neighborSkin) && s.neighborSkin > 0.0))
    return "its Verlet skin " + std::to_string(s.neighborSkin) + " is not > 0";
  if (!std::isfinite(s.time) || s.step < 0 || s.listBuilds < 0)
    return "its time, step or list-build count is not valid";
  const int n = s.grains.size();
  for (int g = 0; g < n; ++g) {
    const std::string grain = "grain " + std::to_string(g);
    if (!(s.grains.position[g].allFinite() && s.grains.velocity[g].allFinite() &&
          s.grains.angularMomentum[g].allFinite() && s.grains.angularVelocity[g].allFinite() &&
          s.grains.force[g].allFinite() && s.grains.torque[g].allFinite() &&
          s.grains.orientation[g].coeffs().allFinite() && s.positionsAtListBuild[g].allFinite() &&
          s.orientationsAtListBuild[g].coeffs().allFinite()))
      return grain + " has a non-finite position, velocity, force or orientation";
    if (!(std::abs(s.grains.orientation[g].norm() - 1.0) < 1e-9 &&
          std::abs(s.orientationsAtListBuild[g].norm() - 1.0) < 1e-9))
      return grain + "'s orientation is not a unit quaternion";
  }
  for (size_t k = 0; k < s.grainContacts.size(); ++k) {
    const Contact& c = s.grainContacts[k];
    const auto [kindI, kindJ] = featureKinds(c.geometry.type);
    if (!(c.i >= 0 && c.i < c.j && c.j < n) || kindJ < 0 ||
        !hasFeature(shapes_[s.grains.shape[c.i]], kindI, c.geometry.featureI) ||
        !hasFeature(shapes_[s.grains.shape[c.j]], kindJ, c.geometry.featureJ) || !finite(c.geometry) ||
        !c.tangentialSpring.allFinite())
      return "grain contact " + std::to_string(k) + " names grains or features that do not exist, or is not finite";
  }
  for (size_t k = 0; k < s.boundaryContacts.size(); ++k) {
    const Contact& c = s.boundaryContacts[k];
    const bool exists = c.i >= 0 && c.i < n && c.j >= 0 && c.j < static_cast<int>(s.boundaries.size());
    bool featuresExist = false;
    if (exists && std::holds_alternative<MeshWall>(s.boundaries[c.j])) {
      // A mesh wall: an elementary contact between a grain feature and a feature of the
      // case's mesh (the checkpoint holds its pose only).
      const auto [kindI, kindJ] = featureKinds(c.geometry.type);
      const MeshWall* mesh =
          c.j < static_cast<int>(boundaries_.size()) ? std::get_if<MeshWall>(&boundaries_[c.j]) : nullptr;
      featuresExist = kindJ >= 0 && mesh && mesh->mesh &&
                      hasFeature(shapes_[s.grains.shape[c.i]], kindI, c.geometry.featureI) &&
                      hasFeature(mesh->mesh->shape, kindJ, c.geometry.featureJ);
    } else if (exists) {
      featuresExist = c.geometry.type == ContactType::VertexBoundary &&
                      hasFeature(shapes_[s.grains.shape[c.i]], 0, c.geometry.featureI) && c.geometry.featureJ >= 0;
    }
    if (!featuresExist || !finite(c.geometry) || !c.tangentialSpring.allFinite())
      return "boundary contact " + std::to_string(k) +
             " names a grain, boundary or vertex that does not exist, or is not finite";
  }
  const auto springsFit = [](const std::vector<AngularSprings>& springs, size_t contacts) {
    if (!springs.empty() && springs.size() != contacts) return false;
    for (const AngularSprings& a : springs)
      if (!(a.rolling.allFinite() && std::isfinite(a.twisting) && a.torque.allFinite())) return false;
    return true;
  };
  if (!springsFit(s.grainAngularSprings, s.grainContacts.size()) ||
      !springsFit(s.boundaryAngularSprings, s.boundaryContacts.size()))
    return "its rolling and twisting springs are not one per contact, or are not finite";
  const auto monotone = [](const std::vector<size_t>& groups, size_t size) {
    if (groups.empty() || groups.front() != 0 || groups.back() != size) return false;
    for (size_t k = 1; k < groups.size(); ++k)
      if (groups[k] < groups[k - 1]) return false;
    return true;
  };
  if (!monotone(s.grainContactGroups, s.grainContacts.size()) ||
      !monotone(s.boundaryContactGroups, s.boundaryContacts.size()))
    return "its contact groups are not increasing offsets into its contacts";
  for (int g = 0; g + 1 < static_cast<int>(s.boundaryContactGroups.size()) && g < n; ++g)
    for (size_t k = s.boundaryContactGroups[g]; k < s.boundaryContactGroups[g + 1]; ++k)
      if (s.boundaryContacts[k].i != g) return "boundary contact " + std::to_string(k) + " is not in its grain's group";
  for (size_t b = 0; b < s.boundaries.size(); ++b)
    if (auto failure = std::visit([](const auto& boundary) { return boundary.failure(); }, s.boundaries[b]))
      return boundaryLabel(s.boundaries[b], static_cast<int>(b)) + ": " + *failure;
  return std::nullopt;
}

std::vector<std::string> Simulation::validate() const {
  std::vector<std::string> problems;
  const auto report = [&](const std::string& what) {
    if (problems.size() < 20) problems.push_back(what);
  };
  const int n = grains_.size();
  const auto& pairs = neighbors_.pairs();

  // Orientations stay unit quaternions (the drift renormalises them).
  for (int g = 0; g < n; ++g)
    if (!(std::abs(grains_.orientation[g].norm() - 1.0) < 1e-12))
      report("grain " + std::to_string(g) + ": orientation of norm " + std::to_string(grains_.orientation[g].norm()));

  // The neighbour list: pairs strictly increasing in (i, j) with i < j, and its per-grain
  // index lists exactly each grain's pairs, in pair order, with the right side bit.
  for (size_t p = 0; p < pairs.size(); ++p) {
    if (!(pairs[p].first < pairs[p].second) || pairs[p].first < 0 || pairs[p].second >= n)
      report("neighbour pair " + std::to_string(p) + " is not (i < j) of two grains");
    if (p > 0 && !(pairs[p - 1] < pairs[p])) report("neighbour pairs " + std::to_string(p) + " are not sorted");
  }
  const auto& begin = neighbors_.pairsOfGrainBegin();
  const auto& byGrain = neighbors_.pairsOfGrain();
  if (static_cast<int>(begin.size()) != n + 1 || byGrain.size() != 2 * pairs.size()) {
    report("the per-grain pair index does not have the sizes of the pairs");
  } else {
    for (int g = 0; g < n; ++g)
      for (int e = begin[g]; e < begin[g + 1]; ++e) {
        const int p = byGrain[e] >> 1;
        const int side = byGrain[e] & 1;
        if (p < 0 || p >= static_cast<int>(pairs.size()) || (side ? pairs[p].second : pairs[p].first) != g)
          report("the per-grain pair index of grain " + std::to_string(g) + " names a pair it is not in");
        if (e > begin[g] && (byGrain[e - 1] >> 1) >= p)
          report("the per-grain pair index of grain " + std::to_string(g) + " is not in pair order");
      }
  }

  // Contact groups: one per pair (grain contacts) and one per grain (boundary contacts),
  // contiguous, in order, each holding its own pair's or grain's contacts.
  const std::vector<Contact>& grain = grainContacts().contacts();
  const std::vector<size_t>& groups = grainContacts().groupBegin();
  if (groups.size() != pairs.size() + 1 || groups.back() != grain.size()) {
    report("the grain contacts are not grouped by the neighbour pairs");
  } else {
    for (size_t p = 0; p < pairs.size(); ++p) {
      if (groups[p] > groups[p + 1]) report("contact group " + std::to_string(p) + " ends before it begins");
      for (size_t k = groups[p]; k < groups[p + 1] && k < grain.size(); ++k)
        if (grain[k].i != pairs[p].first || grain[k].j != pairs[p].second)
          report("contact " + std::to_string(k) + " is not of its group's pair");
    }
  }
  const std::vector<Contact>& boundary = boundaryContacts_.contacts();
  const std::vector<size_t>& boundaryGroups = boundaryContacts_.groupBegin();
  if (boundaryGroups.size() != static_cast<size_t>(n) + 1 || boundaryGroups.back() != boundary.size()) {
    report("the boundary contacts are not grouped by grain");
  } else {
    for (int g = 0; g < n; ++g)
      for (size_t k = boundaryGroups[g]; k < boundaryGroups[g + 1]; ++k)
        if (boundary[k].i != g || boundary[k].j < 0 || boundary[k].j >= static_cast<int>(boundaries_.size()))
          report("boundary contact " + std::to_string(k) + " is not of grain " + std::to_string(g) + " and a boundary");
  }
  if (!problems.empty()) return problems;  // the searches below rely on the structure above

  // Every touching grain pair is a neighbour pair, and every elementary contact that the full
  // narrow phase (all feature pairs, no candidates) finds is among the pair's contacts.
  std::vector<ContactGeometry> found;
  size_t p = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      while (p < pairs.size() && pairs[p] < std::make_pair(i, j)) ++p;
      const bool listed = p < pairs.size() && pairs[p] == std::make_pair(i, j);
      // Across a periodic cell's faces: the image of j nearest to i, and the pair's own.
      const LatticeImage image = lattice_.nearestImage(grains_.position[i] - grains_.position[j]);
      if (listed && neighbors_.images()[p] != image)
        report("grains " + std::to_string(i) + " and " + std::to_string(j) + " are paired with an image of j that is " +
               "not the nearest");
      std::vector<Vec3> imageVertices;
      const PosedShape a = posed_.view(i), b = isOrigin(image)
                                                   ? posed_.view(j)
                                                   : translated(posed_.view(j), lattice_.shift(image), imageVertices);
      const double reach = a.shape->boundingRadius + b.shape->boundingRadius;
      if ((a.center - b.center).squaredNorm() >= reach * reach) continue;
      found.clear();
      findContacts(a, b, cohesion_.range, found, handover_);
      if (found.empty()) continue;
      if (!listed) {
        report("grains " + std::to_string(i) + " and " + std::to_string(j) + " touch but are not a neighbour pair");
        continue;
      }
      for (const ContactGeometry& c : found) {
        bool present = false;
        for (size_t k = groups[p]; k < groups[p + 1] && !present; ++k)
          present = sameIdentity(grain[k].geometry, c) && grain[k].geometry.image == image;
        if (!present)
          report("grains " + std::to_string(i) + " and " + std::to_string(j) + ": a contact of type " +
                 std::to_string(static_cast<int>(c.type)) + " (features " + std::to_string(c.featureI) + ", " +
                 std::to_string(c.featureJ) + ") is missing: the candidates lost it");
      }
    }
  // Every boundary contact that each boundary finds is there.
  for (int g = 0; g < n; ++g)
    for (int b = 0; b < static_cast<int>(boundaries_.size()); ++b) {
      found.clear();
      std::visit([&](const auto& bound) { bound.findContacts(posed_.view(g), cohesion_.range, found); },
                 boundaries_[b]);
      size_t listed = 0;
      for (size_t k = boundaryGroups[g]; k < boundaryGroups[g + 1]; ++k) listed += boundary[k].j == b;
      if (listed != found.size())
        report("grain " + std::to_string(g) + " has " + std::to_string(listed) + " contacts with " +
               boundaryLabel(boundaries_[b], b) + ", its search finds " + std::to_string(found.size()));
    }
  return problems;
}

}  // namespace rdem
