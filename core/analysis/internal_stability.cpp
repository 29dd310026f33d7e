#include "analysis/internal_stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace soilfabric::analysis {

namespace {

// Resolution of the scans along the curve.
constexpr int kScanPoints = 2000;

struct ShapeCurvePoint {
  double d, f, h;  // diameter (m), percent finer than d, percent between d and 4d
};

// Kenney and Lau's shape curve up to F <= f_max, log-spaced in diameter.
std::vector<ShapeCurvePoint> shapeCurve(const GradingCurve& curve, double f_max) {
  std::vector<ShapeCurvePoint> out;
  const double lo = std::log(curve.minDiameter()), hi = std::log(curve.maxDiameter());
  for (int k = 0; k <= kScanPoints; ++k) {
    const double d = std::exp(lo + (hi - lo) * k / kScanPoints);
    const double f = curve.percentPassing(d);
    if (f <= 0.0) continue;
    if (f > f_max) break;
    out.push_back({d, f, curve.percentPassing(4.0 * d) - f});
  }
  return out;
}

// The shape-curve criteria (Kenney and Lau, Li and Fannin): the smallest `ratio` over the
// curve up to F = f_max sets the value and the delimiting size; stable if it is >= 1.
template <typename Ratio>
StabilityVerdict weakestOnShapeCurve(const GradingCurve& curve, double f_max, Ratio ratio,
                                     StabilityVerdict v) {
  double worst = std::numeric_limits<double>::max();
  for (const ShapeCurvePoint& p : shapeCurve(curve, f_max)) {
    const double r = ratio(p);
    if (r < worst) {
      worst = r;
      v.delimiting_size = p.d;
      v.finer_mass_percent = p.f;
    }
  }
  v.value = worst == std::numeric_limits<double>::max() ? 0.0 : worst;
  v.verdict = v.value >= 1.0 ? "stable" : "unstable";
  return v;
}

// Kenney and Lau evaluate narrowly graded soils (Cu <= 3) up to F = 30 %, widely graded
// ones up to 20 %.
double kenneyLauFMax(const GradingCurve& curve) { return curve.uniformity() <= 3.0 ? 30.0 : 20.0; }

StabilityVerdict kenneyLau(const GradingCurve& curve) {
  const double f_max = kenneyLauFMax(curve);
  StabilityVerdict v{"Kenney and Lau (1986)",
                     "Kenney, T.C. and Lau, D. (1985), Internal stability of granular filters, "
                     "Can. Geotech. J. 22(2) 215-225; Reply (1986), Can. Geotech. J. 23(3) "
                     "420-423",
                     "(H/F)min for F <= " + std::to_string(static_cast<int>(f_max)) + " %",
                     0.0,
                     "stable if >= 1",
                     "stable",
                     std::nullopt,
                     std::nullopt};
  return weakestOnShapeCurve(
      curve, f_max, [](const ShapeCurvePoint& p) { return p.h / p.f; }, v);
}

StabilityVerdict liFannin(const GradingCurve& curve) {
  const double f_max = kenneyLauFMax(curve);
  StabilityVerdict v{
      "Li and Fannin (2008)",
      "Li, M. and Fannin, R.J. (2008), Comparison of two criteria for internal "
      "stability of granular soil, Can. Geotech. J. 45(9) 1303-1309",
      "min H / min(F, 15) for F <= " + std::to_string(static_cast<int>(f_max)) + " %",
      0.0,
      "stable if >= 1 (H >= F below F = 15 %, H >= 15 % above)",
      "stable",
      std::nullopt,
      std::nullopt};
  return weakestOnShapeCurve(
      curve, f_max, [](const ShapeCurvePoint& p) { return p.h / std::min(p.f, 15.0); }, v);
}

StabilityVerdict kezdi(const GradingCurve& curve) {
  StabilityVerdict v{"Kezdi (1979)",
                     "Kezdi, A. (1979), Soil Physics: Selected Topics, Developments in "
                     "Geotechnical Engineering 25, Elsevier",
                     "max D'15c / d'85f over every split of the curve",
                     0.0,
                     "stable if <= 4",
                     "stable",
                     std::nullopt,
                     std::nullopt};
  // Split at S % passing: the fine part's d'85 is the size at 0.85 S, the coarse part's
  // D'15 the size at S + 0.15 (100 - S).
  double worst = 0.0;
  for (int k = 1; k < kScanPoints; ++k) {
    const double s = 100.0 * k / kScanPoints;
    const double ratio = curve.diameterAt(s + 0.15 * (100.0 - s)) / curve.diameterAt(0.85 * s);
    if (ratio > worst) {
      worst = ratio;
      v.delimiting_size = curve.diameterAt(s);
      v.finer_mass_percent = s;
    }
  }
  v.value = worst;
  v.verdict = worst <= 4.0 ? "stable" : "unstable";
  return v;
}

StabilityVerdict burenkova(const GradingCurve& curve) {
  const double h1 = curve.diameterAt(90.0) / curve.diameterAt(60.0);
  const double h2 = curve.diameterAt(90.0) / curve.diameterAt(15.0);
  const double lower = 0.76 * std::log10(h2) + 1.0, upper = 1.86 * std::log10(h2) + 1.0;
  return {"Burenkova (1993)",
          "Burenkova, V.V. (1993), Assessment of suffusion in non-cohesive and graded soils, "
          "Proc. 1st Int. Conf. Geo-Filters, Karlsruhe, Balkema, 357-360",
          "h' = D90/D60 against h'' = D90/D15 (h'' = " + std::to_string(h2) + ")",
          h1,
          "stable if 0.76 log10(h'') + 1 < h' < 1.86 log10(h'') + 1",
          (h1 > lower && h1 < upper) ? "stable" : "unstable",
          std::nullopt,
          std::nullopt};
}

StabilityVerdict wanFell(const GradingCurve& curve) {
  const double h1 = curve.diameterAt(90.0) / curve.diameterAt(60.0);
  const double h2 = curve.diameterAt(90.0) / curve.diameterAt(15.0);
  const double z = 3.875 * std::log10(h2) - 3.591 * h1 + 2.436;
  const double p = 1.0 / (1.0 + std::exp(-z));
  return {"Wan and Fell (2008)",
          "Wan, C.F. and Fell, R. (2008), Assessing the potential of internal instability and "
          "suffusion in embankment dams and their foundations, J. Geotech. Geoenviron. Eng. "
          "134(3) 401-407 (modified Burenkova method, sand-gravel with <= 10 % non-plastic "
          "fines)",
          "probability of internal instability P = 1 / (1 + exp(-Z)), Z = 3.875 log10(D90/D15) "
          "- 3.591 D90/D60 + 2.436",
          p,
          "unstable if P >= 0.5 (the logistic model's classification boundary)",
          p < 0.5 ? "stable" : "unstable",
          std::nullopt,
          std::nullopt};
}

StabilityVerdict istomina(const GradingCurve& curve) {
  const double cu = curve.uniformity();
  return {"Istomina (1957)",
          "Istomina, V.S. (1957), Filtration stability of soils, Gostroizdat, Moscow (in "
          "Russian); limits as commonly quoted",
          "Cu = D60/D10",
          cu,
          "stable if <= 10, transitional if <= 20, unstable above",
          cu <= 10.0 ? "stable" : (cu <= 20.0 ? "transitional" : "unstable"),
          std::nullopt,
          std::nullopt};
}

}  // namespace

std::vector<StabilityVerdict> internalStabilityCriteria(const GradingCurve& curve) {
  return {kenneyLau(curve), liFannin(curve), kezdi(curve),
          burenkova(curve), wanFell(curve),  istomina(curve)};
}

}  // namespace soilfabric::analysis
