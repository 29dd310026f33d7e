#pragma once
/// \file
/// The colour scales of the pictures, defined once so the legend and the drawn colours
/// agree. Each map takes t in [0, 1] (clamped) to an RGB colour with components in [0, 1].

#include <array>
#include <cstdint>
#include <vector>

namespace soilfabric::render {

struct Rgb {
  double r = 0, g = 0, b = 0;
};

/// A piecewise-linear colour map through control colours spaced evenly over [0, 1].
class ColourMap {
 public:
  explicit ColourMap(std::vector<Rgb> stops) : stops_(std::move(stops)) {}
  Rgb at(double t) const;

 private:
  std::vector<Rgb> stops_;
};

/// Size intervals: dark blue-violet (coarsest, t = 0) through teal to yellow (finest),
/// perceptually ordered like viridis.
const ColourMap& sizeMap();
/// Normal force: pale yellow (weak) through orange and red to near black (strongest).
const ColourMap& forceMap();
/// Coordination number: light grey-blue (0 contacts) to deep blue.
const ColourMap& coordinationMap();

inline constexpr Rgb kPrimaryFabricColour{0.90, 0.45, 0.13};  ///< PF: burnt orange.
inline constexpr Rgb kLooseColour{0.35, 0.60, 0.85};          ///< LP: steel blue.
inline constexpr Rgb kUnclassifiedColour{0.62, 0.62, 0.62};   ///< Not analysed: grey.
inline constexpr Rgb kBackgroundColour{1.0, 1.0, 1.0};        ///< White, for print.
inline constexpr Rgb kTextColour{0.1, 0.1, 0.1};

/// `c` moved the fraction `amount` (0..1) towards `toward`.
Rgb blend(const Rgb& c, const Rgb& toward, double amount);

/// As 8-bit RGB.
std::array<std::uint8_t, 3> toBytes(const Rgb& c);

}  // namespace soilfabric::render
