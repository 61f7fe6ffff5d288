// Globally adaptive Gauss-Kronrod quadrature of vector-valued functions, the QAG
// strategy of QUADPACK (Piessens, de Doncker-Kapenga, Überhuber & Kahaner 1983): always
// bisect the panel with the largest error estimate (relative to each component's
// tolerance) until the summed estimates meet the tolerances. Used by mass_properties.cpp.
//
// The integration range is a list of segments (between known non-smooth points); each is
// integrated over t in [0, 1] through u = from + (to - from) φ(t), φ(t) = t²(3 - 2t). φ'
// vanishes at both ends, so a square-root edge at an end (sqrt(u - from) ~ t) becomes
// smooth in t and the rule converges fast there.
// Deterministic: the same inputs give the same panels and sums, with or without threads.
#pragma once

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace rdem::quadrature {

template <int N>
using Values = std::array<double, N>;

/// A Gauss-Kronrod pair on [-1, 1] (QUADPACK qk15, qk21): Kronrod nodes ±node[j] (the last
/// is the centre, 0) with weights kronrod[j]; node j odd is also a Gauss node, weight gauss[j/2].
template <int Half>
struct GaussKronrod {
  static constexpr int kPoints = 2 * Half - 1;
  std::array<double, Half> node, kronrod;
  std::array<double, Half / 2> gauss;
};

inline constexpr GaussKronrod<8> kGaussKronrod15 = {
    {0.991455371120812639206854697526329, 0.949107912342758524526189684047851, 0.864864423359769072789712788640926,
     0.741531185599394439863864773280788, 0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
     0.207784955007898467600689403773245, 0.0},
    {0.022935322010529224963732008058970, 0.063092092629978553290700663189204, 0.104790010322250183839876322541518,
     0.140653259715525918745189590510238, 0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
     0.204432940075298892414161999234649, 0.209482141084727828012999174891714},
    {0.129484966168869693270611432679082, 0.279705391489276667901467771423780, 0.381830050505118944950369775488975,
     0.417959183673469387755102040816327}};

inline constexpr GaussKronrod<11> kGaussKronrod21 = {
    {0.995657163025808080735527280689003, 0.973906528517171720077964012084452, 0.930157491355708226001207180059508,
     0.865063366688984510732096688423493, 0.780817726586416897063717578345042, 0.679409568299024406234327365114874,
     0.562757134668604683339000099272694, 0.433395394129247190799265943165784, 0.294392862701460198131126603103866,
     0.148874338981631210884826001129720, 0.0},
    {0.011694638867371874278064396062192, 0.032558162307964727478818972459390, 0.054755896574351996031381300244580,
     0.075039674810919952767043140916190, 0.093125454583697605535065465083366, 0.109387158802297641899210590325805,
     0.123491976262065851077600525278450, 0.134709217311473325928054001771707, 0.142775938577060080797094273138717,
     0.147739104901338491374841515972068, 0.149445554002916905664936468389821},
    {0.066671344308688137593568809893332, 0.149451349150580593145776339657697, 0.219086362515982043995534934228163,
     0.269266719309996355091226921569469, 0.295524224714752870173892994651338}};

inline constexpr double kMinPanelWidth = 1e-10;  // in t: about 33 bisections, the recursion guard

struct Segment {
  double from, to;
};

/// How a panel's error is estimated from its Gauss and Kronrod results G and K.
enum class ErrorEstimate {
  kAnalytic,  ///< QUADPACK's resasc·min(1, (200|K - G|/resasc)^1.5): for analytic integrands, K >> G
  kRaw,       ///< |K - G|: K no better than G, safe when non-smooth points may hide inside
};

template <int N>
struct Panel {
  int segment = 0;
  double t0 = 0.0, t1 = 0.0;
  Values<N> value{}, error{}, propagated{};  // propagated: the integrand's own error (inner integrals)
};

template <int N>
struct Quadrature {
  Values<N> value{}, error{}, propagated{};
  bool converged = false;
  int panels = 0;
};

/// One Gauss-Kronrod panel. The integrand f(u, value, propagatedError) fills both arrays.
template <int N, int Half, class Integrand>
Panel<N> evaluatePanel(const GaussKronrod<Half>& rule, const std::vector<Segment>& segments, int segment, double t0,
                       double t1, Integrand& f, ErrorEstimate estimate) {
  constexpr int points = GaussKronrod<Half>::kPoints;
  const double from = segments[segment].from, width = segments[segment].to - from;
  const double centre = 0.5 * (t0 + t1), half = 0.5 * (t1 - t0);
  std::array<Values<N>, points> values, propagated;
  std::array<double, points> jacobians;
  std::array<int, points> index;  // node k is ±rule.node[index[k]]
  for (int k = 0; k < points; ++k) {
    index[k] = k < Half ? k : points - 1 - k;
    const double t = centre + half * (k < Half - 1 ? -rule.node[index[k]] : rule.node[index[k]]);
    jacobians[k] = width * 6.0 * t * (1.0 - t);
    f(from + width * t * t * (3.0 - 2.0 * t), values[k], propagated[k]);
  }
  Panel<N> p;
  p.segment = segment;
  p.t0 = t0;
  p.t1 = t1;
  constexpr double epsilon = std::numeric_limits<double>::epsilon();
  for (int j = 0; j < N; ++j) {
    double kronrod = 0.0, gauss = 0.0, absolute = 0.0;
    for (int k = 0; k < points; ++k) {
      const int m = index[k];
      const double fk = jacobians[k] * values[k][j];
      kronrod += rule.kronrod[m] * fk;
      absolute += rule.kronrod[m] * std::abs(fk);
      if (m % 2 == 1) gauss += rule.gauss[m / 2] * fk;
      p.propagated[j] += half * rule.kronrod[m] * jacobians[k] * propagated[k][j];
    }
    double spread = 0.0;  // QUADPACK's resasc: ∫|f - mean|
    for (int k = 0; k < points; ++k)
      spread += rule.kronrod[index[k]] * std::abs(jacobians[k] * values[k][j] - 0.5 * kronrod);
    p.value[j] = kronrod * half;
    spread *= half;
    absolute *= half;
    double error = std::abs((kronrod - gauss) * half);
    if (estimate == ErrorEstimate::kAnalytic && spread != 0.0 && error != 0.0)
      error = spread * std::min(1.0, std::pow(200.0 * error / spread, 1.5));
    p.error[j] = std::max(error, 50.0 * epsilon * absolute);  // rounding floor
  }
  return p;
}

/// Integrate f over the segments. tolerance(total) gives each component's absolute
/// tolerance. maxPanels == 0: one panel per segment, no refinement, converged stays false.
/// Otherwise stops converged when error + propagated <= tolerance for every component, or
/// not converged at maxPanels or when only panels narrower than kMinPanelWidth are left.
/// With `parallel` the first panel of every segment is evaluated by OpenMP threads (f must
/// then be thread-safe); refinement is serial: one fork-join per call, which costs little
/// even on a busy machine, and the result does not depend on the threads.
template <int N, int Half, class Integrand, class Tolerance>
Quadrature<N> integrateAdaptively(const GaussKronrod<Half>& rule, const std::vector<Segment>& segments, Integrand& f,
                                  const Tolerance& tolerance, int maxPanels, ErrorEstimate estimate,
                                  bool parallel = false) {
  const int segmentCount = static_cast<int>(segments.size());
  std::vector<Panel<N>> panels(segmentCount);
#pragma omp parallel for schedule(dynamic) if (parallel && segmentCount > 1)
  for (int s = 0; s < segmentCount; ++s) panels[s] = evaluatePanel<N>(rule, segments, s, 0.0, 1.0, f, estimate);
  Quadrature<N> q;
  for (;;) {
    q.value.fill(0.0);
    q.error.fill(0.0);
    q.propagated.fill(0.0);
    for (const Panel<N>& p : panels)
      for (int j = 0; j < N; ++j) {
        q.value[j] += p.value[j];
        q.error[j] += p.error[j];
        q.propagated[j] += p.propagated[j];
      }
    q.panels = static_cast<int>(panels.size());
    if (maxPanels == 0) return q;
    const Values<N> tol = tolerance(q.value);
    q.converged = true;
    for (int j = 0; j < N; ++j) q.converged = q.converged && q.error[j] + q.propagated[j] <= tol[j];
    if (q.converged || q.panels >= maxPanels) return q;
    int worst = -1;
    double worstRatio = 0.0;
    for (int i = 0; i < q.panels; ++i) {
      if (panels[i].t1 - panels[i].t0 <= kMinPanelWidth) continue;
      for (int j = 0; j < N; ++j) {
        const double ratio = panels[i].error[j] > 0.0 ? panels[i].error[j] / tol[j] : 0.0;
        if (ratio > worstRatio) {
          worstRatio = ratio;
          worst = i;
        }
      }
    }
    if (worst < 0) return q;
    const Panel<N> old = panels[worst];
    const double mid = 0.5 * (old.t0 + old.t1);
    panels[worst] = evaluatePanel<N>(rule, segments, old.segment, old.t0, mid, f, estimate);
    panels.push_back(evaluatePanel<N>(rule, segments, old.segment, mid, old.t1, f, estimate));
  }
}

}  // namespace rdem::quadrature
