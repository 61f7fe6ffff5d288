#include "geometry/slice_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rdem {
namespace {

using quadrature::ErrorEstimate;
using quadrature::Segment;

const auto& kRule = quadrature::kGaussKronrod21;  // segments are analytic: a higher order pays
constexpr int kMaxPanels = 4000;
// Probes per component (plus two at t = kFirstSample of its ends, t the quadrature
// variable), and beside each candidate at kCandidateOffset of the component's width.
constexpr int kStructureSamples = 16;
constexpr double kFirstSample = 1e-6;
constexpr double kCandidateOffset = 1e-11;
// Bisection of a change down to kLocateWidth of the component: a kink located to δ costs an
// error ~δ² (and at a tangential change the two pieces agree to rounding over ~1e-8
// anyway); on to the last bit where the chord jumps by more than kJumpFraction of the
// shape's size (an error ~δ: a face nearly parallel to the lines makes a near-jump away
// from any shadow end).
constexpr double kLocateWidth = 1e-7;
constexpr double kJumpFraction = 1e-4;
constexpr size_t kMaxChanges = 256;         // per component: noise, not structure, beyond
constexpr int kMaxCertificationDepth = 40;  // bisections of one segment
// A structure change the certification cannot exclude on a range of width w moves an end
// by at most the bound h: an integrand error <= h·w, accepted when h <= kBudgetShare of
// the inner tolerance per unit width.
constexpr double kBudgetShare = 0.01;

/// A function on [a, b] known by its values and slopes at a and b, concave (an upper end)
/// or convex (a lower end). Bounds: concave: chord <= f <= min of the tangents; convex:
/// max of the tangents <= f <= chord. Both piecewise linear, with a kink where the
/// tangents meet. An infinite slope (a shadow end) makes that tangent useless.
struct Trace {
  double a, b, va, vb, sa, sb;
  bool concave;

  double chord(double y) const { return va + (vb - va) * (y - a) / (b - a); }
  double tangents(double y) const {
    const bool useA = std::isfinite(sa), useB = std::isfinite(sb);
    const double ta = va + sa * (y - a), tb = vb + sb * (y - b);
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (useA && useB) return concave ? std::min(ta, tb) : std::max(ta, tb);
    if (useA) return ta;
    if (useB) return tb;
    return concave ? inf : -inf;
  }
  double upper(double y) const { return concave ? tangents(y) : chord(y); }
  double lower(double y) const { return concave ? chord(y) : tangents(y); }
  double kink() const {
    if (!std::isfinite(sa) || !std::isfinite(sb) || sa == sb) return a;
    return std::clamp((vb - va + sa * a - sb * b) / (sa - sb), a, b);
  }
};

}  // namespace

std::uint64_t SliceIntegrator::structureAt(double y) { return columns_.columnMoments(slice_, y).structure; }

double SliceIntegrator::lengthAt(double y) { return columns_.columnMoments(slice_, y).length; }

void SliceIntegrator::lineState(double y, LineState& state) {
  state.y = y;
  state.structure = columns_.columnMoments(slice_, y).structure;
  state.ends.assign(slice_.active.size(), Ends{});
  for (const ZInterval& i : slice_.intervals)
    if (slice_.active[i.source].kind != ShapeSlice::Kind::Interior)
      state.ends[i.source] = {true, i.lo, i.hi, i.loSlope, i.hiSlope};
  state.intervals.clear();
  for (const ZInterval& i : slice_.intervals) state.intervals.push_back({i.source, i.lo, i.hi});
}

quadrature::Quadrature<6> SliceIntegrator::integrate(double x, bool adaptive, const ColumnValues& tolerance) {
  columns_.slice(x, slice_);
  segments_.clear();
  {
    double width = 0.0;
    for (const auto& [from, to] : slice_.components) width += to - from;
    const double s = columns_.size();
    const ColumnValues& t = tolerance;
    errorBudget_ = kBudgetShare * std::min({t[0], t[1] / s, t[2] / (s * s), t[3] / s, t[4] / (s * s), t[5] / (s * s)}) /
                   std::max(width, 1e-300);
  }
  auto candidate = slice_.candidates.begin();
  for (const auto& [from, to] : slice_.components) {
    const auto first = candidate;
    while (candidate != slice_.candidates.end() && *candidate < to) ++candidate;
    if (!adaptive) {
      double start = from;
      for (auto c = first; c != candidate; ++c) {
        segments_.push_back({start, *c});
        start = *c;
      }
      segments_.push_back({start, to});
      continue;
    }
    changes_.clear();
    probeStructure(from, to, first, candidate);
    const bool certify = !columns_.convex();  // a convex union cannot open gaps: probes suffice
    std::sort(changes_.begin(), changes_.end());
    const std::vector<double> changes = changes_;
    const double resolution = kLocateWidth * (to - from), duplicate = 1e-14 * (to - from);
    double start = from;
    for (double change : changes) {
      // Changes closer than the resolution are kept apart: a steep ramp lies between them.
      if (change - start <= duplicate || to - change <= duplicate) continue;
      if (certify)
        appendCertifiedSegments(start, change, resolution, 0);
      else
        segments_.push_back({start, change});
      start = change;
    }
    if (certify)
      appendCertifiedSegments(start, to, resolution, 0);
    else
      segments_.push_back({start, to});
  }
  auto column = [this](double y, ColumnValues& v, ColumnValues& e) {
    const ColumnMoments m = columns_.columnMoments(slice_, y);
    v = {m.length, y * m.length, y * y * m.length, m.first, y * m.first, m.second};
    e.fill(0.0);
  };
  const auto fixed = [&tolerance](const ColumnValues&) { return tolerance; };
  // Each segment's integrand is analytic: QUADPACK's error estimate is the right one.
  return quadrature::integrateAdaptively<6>(kRule, segments_, column, fixed, adaptive ? kMaxPanels : 0,
                                            ErrorEstimate::kAnalytic);
}

void SliceIntegrator::probeStructure(double from, double to, std::vector<double>::const_iterator firstCandidate,
                                     std::vector<double>::const_iterator endCandidate) {
  // A change between the two sides of a candidate is at the candidate, exactly; any other
  // change is located by bisection between the probes that differ.
  const double width = to - from;
  auto at = [&](double t) { return from + width * t * t * (3.0 - 2.0 * t); };
  probes_.clear();
  probes_.push_back({at(kFirstSample), 0, 0});
  for (int k = 0; k < kStructureSamples; ++k) probes_.push_back({at((k + 0.5) / kStructureSamples), 0, 0});
  probes_.push_back({at(1.0 - kFirstSample), 0, 0});
  int index = 1;
  for (auto c = firstCandidate; c != endCandidate; ++c, ++index) {
    const double offset = kCandidateOffset * width;
    probes_.push_back({std::max(*c - offset, 0.5 * (from + *c)), 0, -index});
    probes_.push_back({std::min(*c + offset, 0.5 * (*c + to)), 0, index});
  }
  std::sort(probes_.begin(), probes_.end(), [](const Probe& a, const Probe& b) { return a.y < b.y; });
  for (Probe& p : probes_) p.structure = structureAt(p.y);
  for (size_t k = 0; k + 1 < probes_.size(); ++k) {
    const Probe &p = probes_[k], &q = probes_[k + 1];
    if (p.structure == q.structure) continue;
    if (p.candidate < 0 && q.candidate == -p.candidate)
      changes_.push_back(*(firstCandidate + (q.candidate - 1)));
    else
      locateChanges(p.y, q.y, p.structure, q.structure, kLocateWidth * width);
  }
}

void SliceIntegrator::locateChanges(double lo, double hi, std::uint64_t loStructure, std::uint64_t hiStructure,
                                    double resolution) {
  if (changes_.size() >= kMaxChanges) return;  // noise, not structure: the adaptive rule copes
  const double mid = 0.5 * (lo + hi);
  if (hi - lo <= resolution || !(lo < mid && mid < hi)) {  // located (to the last bit at worst)
    if (resolution > 0.0 && std::abs(lengthAt(hi) - lengthAt(lo)) > kJumpFraction * columns_.size())
      return locateChanges(lo, hi, loStructure, hiStructure, 0.0);
    changes_.push_back(mid);
    return;
  }
  const std::uint64_t midStructure = structureAt(mid);
  if (midStructure != loStructure) locateChanges(lo, mid, loStructure, midStructure, resolution);
  if (midStructure != hiStructure) locateChanges(mid, hi, midStructure, hiStructure, resolution);
}

void SliceIntegrator::appendCertifiedSegments(double from, double to, double resolution, int depth) {
  // Certify between points just inside the segment (beyond the location uncertainty of its
  // ends) and on both sides of every shadow end inside it (where a primitive appears, so
  // that each certified range has the same primitives throughout). The gaps left out are
  // narrower than 1e-7 of the component: what they could hide costs ~1e-14.
  const double guard = 2.0 * resolution, offset = kCandidateOffset * (to - from);
  if (to - from <= 4.0 * guard || depth > kMaxCertificationDepth) {
    segments_.push_back({from, to});
    return;
  }
  struct Point {
    double y;
    bool gapFollows;  // the next point is across a candidate: not certified in between
  };
  std::vector<Point> points = {{from + guard, false}};
  const auto begin = std::upper_bound(slice_.candidates.begin(), slice_.candidates.end(), from + guard);
  for (auto c = begin; c != slice_.candidates.end() && *c < to - guard; ++c) {
    if (*c - offset > points.back().y)
      points.push_back({*c - offset, true});
    else
      points.back().gapFollows = true;
    points.push_back({*c + offset, false});
  }
  points.push_back({to - guard, false});
  const size_t changesBefore = changes_.size();
  struct Range {
    LineState a, b;
    int depth;
  };
  std::vector<Range> pending;
  lineState(points[0].y, first_);
  for (size_t k = 0; k + 1 < points.size(); ++k) {
    lineState(points[k + 1].y, last_);
    if (!points[k].gapFollows) pending.push_back({first_, last_, 0});
    while (!pending.empty() && changes_.size() < kMaxChanges) {
      Range r = std::move(pending.back());
      pending.pop_back();
      if (r.a.structure != r.b.structure) {
        locateChanges(r.a.y, r.b.y, r.a.structure, r.b.structure, resolution);
      } else if (possibleViolation(r.a, r.b) > errorBudget_ && r.b.y - r.a.y > resolution &&
                 r.depth < kMaxCertificationDepth) {
        LineState mid;
        lineState(0.5 * (r.a.y + r.b.y), mid);
        pending.push_back({mid, std::move(r.b), r.depth + 1});
        pending.push_back({std::move(r.a), std::move(mid), r.depth + 1});
      }
    }
    pending.clear();
    std::swap(first_, last_);
  }
  if (changes_.size() == changesBefore) {
    segments_.push_back({from, to});
    return;
  }
  // Changes the probes missed: split there and certify the pieces again.
  std::vector<double> found(changes_.begin() + static_cast<long>(changesBefore), changes_.end());
  changes_.resize(changesBefore);
  std::sort(found.begin(), found.end());
  double start = from;
  for (double change : found) {
    if (change <= start || change >= to) continue;
    appendCertifiedSegments(start, change, resolution, depth + 1);
    start = change;
  }
  appendCertifiedSegments(start, to, resolution, depth + 1);
}

double SliceIntegrator::possibleViolation(const LineState& a, const LineState& b) {
  // A change of the union needs two interval ends to cross where no third interval covers
  // them, and two ends can only cross once adjacent in z: so the order of each adjacent
  // pair is checked. Pairs strictly inside a third interval at both range ends are skipped
  // (they cross harmlessly; a cascade of such crossings exposing a pair inside the range
  // is not excluded, but would need several crossings within one short range). The
  // interior's ends never bound the union (they lie inside face slabs) and are left out.
  constexpr double inf = std::numeric_limits<double>::infinity();
  auto trace = [&](int end) {
    const Ends &ea = a.ends[end / 2], &eb = b.ends[end / 2];
    const bool upper = end % 2 == 1;
    return Trace{a.y,
                 b.y,
                 upper ? ea.hi : ea.lo,
                 upper ? eb.hi : eb.lo,
                 upper ? ea.hiSlope : ea.loSlope,
                 upper ? eb.hiSlope : eb.loSlope,
                 upper};
  };
  // How far e - f could rise above 0 on [a, b] (e below f at both ends), from the bounds.
  auto rise = [&](int lowerEnd, int upperEnd) {
    const Trace e = trace(lowerEnd), f = trace(upperEnd);
    if (e.va > f.va || e.vb > f.vb) return inf;  // the order differs at an end
    // Ends touching at a range end (equal value and slope: the same piece, e.g. a ball
    // shared by the capsules of a vertex, or pieces joined tangentially, e.g. a face's slab
    // and its edge's capsule) do not cross near it; their bounds could not show it.
    auto touching = [&](double ve, double vf, double se, double sf) {
      return std::abs(ve - vf) <= 1e-12 * columns_.size() && std::abs(se - sf) <= 1e-6 * (1.0 + std::abs(sf));
    };
    if (touching(e.va, f.va, e.sa, f.sa) || touching(e.vb, f.vb, e.sb, f.sb)) return 0.0;
    double worst = 0.0;
    for (double y : {a.y, b.y, e.kink(), f.kink()}) worst = std::max(worst, e.upper(y) - f.lower(y));
    return worst;
  };
  ends_.clear();
  for (int source = 0; source < static_cast<int>(a.ends.size()); ++source)
    if (a.ends[source].present && b.ends[source].present) {
      ends_.push_back(2 * source);
      ends_.push_back(2 * source + 1);
    }
  auto valueAt = [](const LineState& s, int end) { return end % 2 ? s.ends[end / 2].hi : s.ends[end / 2].lo; };
  // A pair strictly inside a third interval at both range ends crosses harmlessly there.
  auto covered = [&](const LineState& s, int p, int q) {
    const double lo = std::min(valueAt(s, p), valueAt(s, q)), hi = std::max(valueAt(s, p), valueAt(s, q));
    for (const auto& [source, from, to] : s.intervals)
      if (source != p / 2 && source != q / 2 && from < lo && hi < to) return true;
    return false;
  };
  std::sort(ends_.begin(), ends_.end(), [&](int p, int q) { return valueAt(a, p) < valueAt(a, q); });
  double worst = 0.0;
  for (size_t k = 0; k + 1 < ends_.size(); ++k) {
    const int p = ends_[k], q = ends_[k + 1];
    if (p / 2 == q / 2 || (covered(a, p, q) && covered(b, p, q))) continue;
    worst = std::max(worst, rise(p, q));
  }
  return worst;
}

}  // namespace rdem
