#include <cstdio>
#include <memory>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "cli/snapshots.hpp"
#include "common/error.hpp"
#include "io/result_file.hpp"
#include "io/result_frame.hpp"
#include "offscreen/snapshot.hpp"

namespace soilfabric::cli {

namespace {

std::optional<Vec3> vectorOption(const Arguments& a, const std::string& option) {
  const auto v = a.triple(option);
  if (!v) return std::nullopt;
  return Vec3((*v)[0], (*v)[1], (*v)[2]);
}

int pixelOption(const Arguments& a, const std::string& option, int fallback) {
  const auto v = a.number(option, 1, false, "must be an integer 1..16384 (pixels)");
  if (!v) return fallback;
  if (*v != static_cast<int>(*v) || *v > 16384)
    throw InputError::field(option, *a.value(option), "must be an integer 1..16384 (pixels)");
  return static_cast<int>(*v);
}

render::ClipSettings clipOptions(const Arguments& a) {
  render::ClipSettings clip;
  if (a.value("--clip") && a.value("--slab"))
    throw InputError::field("--slab", *a.value("--slab"), "cannot be combined with --clip");
  if (auto axis = a.value("--clip")) {
    clip.mode = render::ClipSettings::Mode::HalfSpace;
    clip.axis = render::parseAxis(*axis, "--clip");
    clip.position = a.number("--clip-at", -1e300, false, "must be a coordinate (m)").value_or(0.0);
  } else if (auto slab_axis = a.value("--slab")) {
    clip.mode = render::ClipSettings::Mode::Slab;
    clip.axis = render::parseAxis(*slab_axis, "--slab");
    clip.position = a.number("--slab-at", -1e300, false, "must be a coordinate (m)").value_or(0.0);
    clip.width = a.number("--slab-width", 0, true, "must be a thickness > 0 (m)")
                     .value_or(std::numeric_limits<double>::quiet_NaN());
  }
  return clip;
}

}  // namespace

int runSnapshotCommand(const Args& args) {
  const Arguments a(args, {"snapshot",
                           {"--in",
                            "--png",
                            "--width",
                            "--height",
                            "--view",
                            "--camera-position",
                            "--camera-focal",
                            "--camera-up",
                            "--zoom",
                            "--colour",
                            "--loose",
                            "--chains",
                            "--chain-relative",
                            "--chain-force",
                            "--chain-radius",
                            "--particle-scale",
                            "--walls",
                            "--legend",
                            "--axes",
                            "--clip",
                            "--clip-at",
                            "--slab",
                            "--slab-at",
                            "--slab-width"},
                           {},
                           0});
  const std::string in = a.required("--in");
  const std::string png = a.required("--png");
  const int width = pixelOption(a, "--width", 1600);
  const int height = pixelOption(a, "--height", 1200);
  if (a.value("--chain-relative") && a.value("--chain-force"))
    throw InputError::field("--chain-force", *a.value("--chain-force"),
                            "cannot be combined with --chain-relative");

  const ResultFile result = readResultFile(in);
  auto frame = std::make_shared<const Frame>(frameFromResult(result));
  render::RenderOptions o = defaultRenderOptions(*frame);
  if (auto v = a.value("--view")) o.camera.preset = render::parseCameraPreset(*v, "--view");
  o.camera.position = vectorOption(a, "--camera-position");
  o.camera.focal_point = vectorOption(a, "--camera-focal");
  o.camera.view_up = vectorOption(a, "--camera-up");
  o.camera.zoom = a.number("--zoom", 0, true, "must be a factor > 0").value_or(1.0);
  if (auto v = a.value("--colour")) o.colouring = render::parseColouring(*v, "--colour");
  // Fading loose particles helps the PF/LP picture only.
  if (o.colouring != render::ParticleColouring::Fabric) o.loose = render::LooseDisplay::Show;
  if (auto v = a.value("--loose")) o.loose = render::parseLooseDisplay(*v, "--loose");
  o.chains = a.onOff("--chains", o.chains);
  if (auto v = a.number("--chain-relative", 0, false,
                        "must be a multiple >= 0 of the mean normal force"))
    o.chain_threshold = {render::ChainThreshold::Kind::RelativeToMean, *v};
  if (auto v = a.number("--chain-force", 0, false, "must be a force >= 0 (N)"))
    o.chain_threshold = {render::ChainThreshold::Kind::Absolute, *v};
  if (auto v = a.number("--chain-radius", 0, true, "must be a fraction > 0 of the median radius"))
    o.chain_radius_factor = *v;
  if (auto v = a.number("--particle-scale", 0, true, "must be a fraction > 0 of the radius"))
    o.particle_scale = *v;
  if (auto v = a.value("--walls")) o.walls = render::parseWallDisplay(*v, "--walls");
  o.legend = a.onOff("--legend", o.legend);
  o.axes = a.onOff("--axes", o.axes);
  o.clip = clipOptions(a);
  if (o.clip.mode == render::ClipSettings::Mode::Slab && !(o.clip.width > 0.0))
    o.clip.width = defaultSlabWidth(*frame, o.clip.axis);

  const render::Image image = render::renderSnapshot(frame, o, width, height);
  render::writePng(png, image);
  std::printf("wrote %s (%d x %d px, %zu particles, %s colouring%s)\n", png.c_str(), width, height,
              frame->particles.size(), render::colouringName(o.colouring),
              o.chains && !frame->contacts.empty() ? ", force chains" : "");
  return 0;
}

}  // namespace soilfabric::cli
