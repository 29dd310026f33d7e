#include "render_options.hpp"

#include <array>
#include <utility>

#include "common/error.hpp"

namespace soilfabric::render {

namespace {

template <typename Enum, std::size_t N>
Enum parseName(const std::array<std::pair<const char*, Enum>, N>& names, const std::string& text,
               const std::string& field) {
  std::string allowed = "one of";
  for (const auto& [name, value] : names) {
    if (text == name) return value;
    allowed += std::string(" ") + name;
  }
  throw InputError::field(field, text, allowed);
}

template <typename Enum, std::size_t N>
const char* nameOf(const std::array<std::pair<const char*, Enum>, N>& names, Enum value) {
  for (const auto& [name, v] : names)
    if (v == value) return name;
  return "?";
}

constexpr std::array<std::pair<const char*, ParticleColouring>, 4> kColourings{{
    {"interval", ParticleColouring::Interval},
    {"fabric", ParticleColouring::Fabric},
    {"coordination", ParticleColouring::Coordination},
    {"force", ParticleColouring::Force},
}};
constexpr std::array<std::pair<const char*, LooseDisplay>, 3> kLooseDisplays{{
    {"show", LooseDisplay::Show},
    {"fade", LooseDisplay::Fade},
    {"hide", LooseDisplay::Hide},
}};
constexpr std::array<std::pair<const char*, CameraPreset>, 4> kCameraPresets{{
    {"iso", CameraPreset::Iso},
    {"front", CameraPreset::Front},
    {"side", CameraPreset::Side},
    {"top", CameraPreset::Top},
}};
constexpr std::array<std::pair<const char*, WallDisplay>, 3> kWallDisplays{{
    {"outline", WallDisplay::Outline},
    {"planes", WallDisplay::Planes},
    {"off", WallDisplay::Off},
}};
constexpr std::array<std::pair<const char*, int>, 3> kAxes{{{"x", 0}, {"y", 1}, {"z", 2}}};

}  // namespace

const char* colouringName(ParticleColouring c) { return nameOf(kColourings, c); }
const char* looseDisplayName(LooseDisplay d) { return nameOf(kLooseDisplays, d); }
const char* cameraPresetName(CameraPreset p) { return nameOf(kCameraPresets, p); }
const char* wallDisplayName(WallDisplay w) { return nameOf(kWallDisplays, w); }

ParticleColouring parseColouring(const std::string& text, const std::string& field) {
  return parseName(kColourings, text, field);
}
LooseDisplay parseLooseDisplay(const std::string& text, const std::string& field) {
  return parseName(kLooseDisplays, text, field);
}
CameraPreset parseCameraPreset(const std::string& text, const std::string& field) {
  return parseName(kCameraPresets, text, field);
}
WallDisplay parseWallDisplay(const std::string& text, const std::string& field) {
  return parseName(kWallDisplays, text, field);
}
int parseAxis(const std::string& text, const std::string& field) {
  return parseName(kAxes, text, field);
}

}  // namespace soilfabric::render
