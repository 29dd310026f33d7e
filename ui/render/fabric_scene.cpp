#include "fabric_scene.hpp"

#include <algorithm>

#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkLegendBoxActor.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkOpenGLSphereMapper.h>
#include <vtkOpenGLStickMapper.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVariant.h>

#include "camera_placement.hpp"
#include "scene_content.hpp"

namespace soilfabric::render {

namespace {

vtkSmartPointer<vtkUnsignedCharArray> colourArray(const std::vector<std::uint8_t>& bytes) {
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetName("colour");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(static_cast<vtkIdType>(bytes.size() / 3));
  std::copy(bytes.begin(), bytes.end(), colours->GetPointer(0));
  return colours;
}

// One vertex cell per point: the impostor mappers draw points, and VTK skips cell-less data.
vtkSmartPointer<vtkCellArray> vertexCells(vtkIdType n) {
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->AllocateExact(n, n);
  for (vtkIdType i = 0; i < n; ++i) cells->InsertNextCell(1, &i);
  return cells;
}

void useColourArray(vtkPolyDataMapper* mapper) {
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("colour");
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
}

void styleText(vtkTextProperty* text, int size) {
  text->SetColor(kTextColour.r, kTextColour.g, kTextColour.b);
  text->SetFontSize(size);
  text->BoldOff();
  text->ItalicOff();
  text->ShadowOff();
}

// A colour bar for a continuous `legend`.
void fillColourBar(vtkScalarBarActor* bar, vtkLookupTable* table, const ColourLegend& legend) {
  const int n = 256;
  table->SetNumberOfTableValues(n);
  for (int i = 0; i < n; ++i) {
    const Rgb c = legend.map->at(i / double(n - 1));
    table->SetTableValue(i, c.r, c.g, c.b, 1.0);
  }
  table->SetTableRange(legend.min, legend.max);
  table->Build();
  bar->SetLookupTable(table);
  bar->SetNumberOfLabels(5);
  bar->SetTitle(legend.title.c_str());
  bar->Modified();
}

// A square swatch of colour `c` for a legend entry. An icon rather than a coloured symbol,
// because the legend box would colour the entry's text too.
vtkSmartPointer<vtkImageData> swatch(const Rgb& c) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  const int size = 16;
  image->SetDimensions(size, size, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  const auto bytes = toBytes(c);
  auto* pixel = static_cast<std::uint8_t*>(image->GetScalarPointer());
  for (int i = 0; i < size * size; ++i) std::copy(bytes.begin(), bytes.end(), pixel + 3 * i);
  return image;
}

bool sameParticleGeometry(const Frame& a, const Frame& b) {
  return a.particles.position == b.particles.position && a.particles.radius == b.particles.radius;
}

bool sameClip(const ClipSettings& a, const ClipSettings& b) {
  return a.mode == b.mode && a.axis == b.axis && a.position == b.position && a.width == b.width;
}

bool sameCamera(const CameraSettings& a, const CameraSettings& b) {
  return a.preset == b.preset && a.position == b.position && a.focal_point == b.focal_point &&
         a.view_up == b.view_up && a.zoom == b.zoom;
}

}  // namespace

struct FabricScene::Impl {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderer> axes_renderer;
  vtkNew<vtkAxesActor> axes;
  vtkNew<vtkCallbackCommand> sync_axes;

  vtkNew<vtkPolyData> particles;
  vtkNew<vtkOpenGLSphereMapper> particle_mapper;
  vtkNew<vtkActor> particle_actor;

  vtkNew<vtkPolyData> chains;
  vtkNew<vtkOpenGLStickMapper> chain_mapper;
  vtkNew<vtkActor> chain_actor;

  vtkNew<vtkPolyData> wall_outline, wall_planes;
  vtkNew<vtkPolyDataMapper> wall_outline_mapper, wall_plane_mapper;
  vtkNew<vtkActor> wall_outline_actor, wall_plane_actor;

  vtkNew<vtkLookupTable> particle_table, chain_table;
  vtkNew<vtkScalarBarActor> particle_bar, chain_bar;
  vtkNew<vtkLegendBoxActor> category_box;  // named swatches (PF/LP, intervals)
  vtkNew<vtkTextActor> category_title, chain_title;
  bool particle_legend_is_categorical = false;
  int text_size = 0;

  std::shared_ptr<const Frame> frame;
  RenderOptions options;
  std::vector<std::int32_t> visible;
  ForceChains force_chains;
  bool has_chains_shown = false;
  RebuildCounts counts;

  Impl() {
    renderer->SetBackground(kBackgroundColour.r, kBackgroundColour.g, kBackgroundColour.b);
    renderer->SetLayer(0);
    particle_mapper->SetInputData(particles);
    particle_mapper->SetScaleArray("radius");
    useColourArray(particle_mapper);
    particle_actor->SetMapper(particle_mapper);
    particle_actor->GetProperty()->SetSpecular(0.25);
    particle_actor->GetProperty()->SetSpecularPower(30);
    renderer->AddActor(particle_actor);

    chain_mapper->SetInputData(chains);
    chain_mapper->SetScaleArray("scale");
    chain_mapper->SetOrientationArray("orientation");
    useColourArray(chain_mapper);
    chain_actor->SetMapper(chain_mapper);
    renderer->AddActor(chain_actor);

    wall_outline_mapper->SetInputData(wall_outline);
    wall_outline_mapper->ScalarVisibilityOff();
    wall_outline_actor->SetMapper(wall_outline_mapper);
    wall_outline_actor->GetProperty()->SetColor(0.25, 0.25, 0.3);
    wall_outline_actor->GetProperty()->SetLineWidth(1.5);
    wall_outline_actor->GetProperty()->LightingOff();
    renderer->AddActor(wall_outline_actor);
    wall_plane_mapper->SetInputData(wall_planes);
    wall_plane_mapper->ScalarVisibilityOff();
    wall_plane_actor->SetMapper(wall_plane_mapper);
    wall_plane_actor->GetProperty()->SetColor(0.55, 0.6, 0.7);
    wall_plane_actor->GetProperty()->SetOpacity(0.15);
    renderer->AddActor(wall_plane_actor);

    for (vtkScalarBarActor* bar : {particle_bar.Get(), chain_bar.Get()}) {
      styleText(bar->GetTitleTextProperty(), 14);
      styleText(bar->GetLabelTextProperty(), 12);
      styleText(bar->GetAnnotationTextProperty(), 12);
      bar->SetLabelFormat("%.3g");
      bar->SetMaximumWidthInPixels(110);
      bar->UnconstrainedFontSizeOn();
      renderer->AddViewProp(bar);
    }
    category_box->BorderOff();
    category_box->BoxOff();
    category_box->SetPadding(2);
    styleText(category_box->GetEntryTextProperty(), 12);
    renderer->AddViewProp(category_box);
    styleText(category_title->GetTextProperty(), 14);
    category_title->GetTextProperty()->SetJustificationToLeft();
    category_title->GetTextProperty()->SetVerticalJustificationToTop();
    category_title->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    renderer->AddViewProp(category_title);
    particle_bar->SetPosition(0.84, 0.12);
    particle_bar->SetWidth(0.12);
    particle_bar->SetHeight(0.76);
    chain_bar->SetOrientationToHorizontal();
    chain_bar->SetTextPositionToPrecedeScalarBar();  // labels above the bar
    // A horizontal bar's title would overlap its labels: the title stands to its left.
    chain_bar->SetPosition(0.42, 0.0);
    chain_bar->SetWidth(0.4);
    chain_bar->SetHeight(0.11);
    styleText(chain_title->GetTextProperty(), 14);
    chain_title->GetTextProperty()->SetJustificationToRight();
    chain_title->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    chain_title->GetPositionCoordinate()->SetValue(0.41, 0.015);
    chain_title->SetInput("chain normal force (N)");
    renderer->AddViewProp(chain_title);
    chain_bar->SetMaximumHeightInPixels(70);
    chain_bar->SetMaximumWidthInPixels(600);

    // Nothing to explain before the first frame.
    for (vtkProp* legend :
         {static_cast<vtkProp*>(particle_bar.Get()), static_cast<vtkProp*>(chain_bar.Get()),
          static_cast<vtkProp*>(category_box.Get()), static_cast<vtkProp*>(category_title.Get()),
          static_cast<vtkProp*>(chain_title.Get())})
      legend->VisibilityOff();

    // The triad follows the main camera's direction at a fixed size in the corner.
    axes_renderer->SetLayer(1);
    axes_renderer->SetViewport(0.0, 0.0, 0.16, 0.16);
    axes_renderer->InteractiveOff();
    axes->SetShaftTypeToCylinder();
    axes->SetTotalLength(1, 1, 1);
    for (vtkCaptionActor2D* caption :
         {axes->GetXAxisCaptionActor2D(), axes->GetYAxisCaptionActor2D(),
          axes->GetZAxisCaptionActor2D()}) {
      styleText(caption->GetCaptionTextProperty(), 14);
    }
    axes_renderer->AddActor(axes);
    sync_axes->SetClientData(this);
    sync_axes->SetCallback(
        [](vtkObject*, unsigned long, void* self, void*) { static_cast<Impl*>(self)->syncAxes(); });
    renderer->AddObserver(vtkCommand::StartEvent, sync_axes);
  }

  // Text in proportion to the picture: pixel sizes fixed for 1200 px would crowd a small one.
  void scaleText() {
    const int h = renderer->GetSize()[1];
    const int title = std::clamp(h / 55, 8, 24), label = std::clamp(h / 65, 7, 20);
    if (title == text_size) return;
    text_size = title;
    for (vtkScalarBarActor* bar : {particle_bar.Get(), chain_bar.Get()}) {
      bar->GetTitleTextProperty()->SetFontSize(title);
      bar->GetLabelTextProperty()->SetFontSize(label);
    }
    category_title->GetTextProperty()->SetFontSize(title);
    chain_title->GetTextProperty()->SetFontSize(title);
  }

  void syncAxes() {
    scaleText();
    vtkCamera* main = renderer->GetActiveCamera();
    vtkCamera* corner = axes_renderer->GetActiveCamera();
    double dop[3];
    main->GetDirectionOfProjection(dop);
    corner->SetFocalPoint(0.4, 0.4, 0.4);
    corner->SetPosition(0.4 - 6 * dop[0], 0.4 - 6 * dop[1], 0.4 - 6 * dop[2]);
    corner->SetViewUp(main->GetViewUp());
    corner->SetViewAngle(30.0);
    axes_renderer->ResetCameraClippingRange();
  }

  void rebuildParticleGeometry() {
    const ParticleSet& p = frame->particles;
    const double scale = options.effectiveParticleScale();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(static_cast<vtkIdType>(visible.size()));
    vtkNew<vtkFloatArray> radius;
    radius->SetName("radius");
    radius->SetNumberOfTuples(static_cast<vtkIdType>(visible.size()));
    for (std::size_t k = 0; k < visible.size(); ++k) {
      const std::size_t i = static_cast<std::size_t>(visible[k]);
      points->SetPoint(static_cast<vtkIdType>(k), p.position[i].data());
      radius->SetValue(static_cast<vtkIdType>(k), static_cast<float>(scale * p.radius[i]));
    }
    particles->SetPoints(points);
    particles->SetVerts(vertexCells(points->GetNumberOfPoints()));
    particles->GetPointData()->AddArray(radius);
    ++counts.particle_geometry;
  }

  void rebuildParticleColours() {
    const ColourLegend legend = particleLegend(*frame, options);
    particles->GetPointData()->AddArray(
        colourArray(particleColours(*frame, visible, options, legend)));
    particles->Modified();
    particle_legend_is_categorical = legend.map == nullptr;
    if (particle_legend_is_categorical) {
      const int n = static_cast<int>(legend.categories.size());
      category_box->SetNumberOfEntries(n);
      // The icon is the swatch. The box wants a symbol too: one point without cells
      // draws nothing (a null or empty symbol makes VTK complain on every render).
      vtkNew<vtkPolyData> no_symbol;
      vtkNew<vtkPoints> origin;
      origin->InsertNextPoint(0, 0, 0);
      no_symbol->SetPoints(origin);
      for (int i = 0; i < n; ++i) {
        const auto& [name, c] = legend.categories[static_cast<std::size_t>(i)];
        double text[3] = {kTextColour.r, kTextColour.g, kTextColour.b};
        category_box->SetEntry(i, no_symbol, swatch(c), name.c_str(), text);
      }
      // About 4 % of the height per entry, at most 80 %, under the title at the top right.
      const double height = std::min(0.8, 0.045 * n);
      category_box->GetPositionCoordinate()->SetValue(0.80, 0.92 - height);
      category_box->GetPosition2Coordinate()->SetValue(0.19, height);
      category_title->SetInput(legend.title.c_str());
      category_title->GetPositionCoordinate()->SetValue(0.80, 0.97);
    } else {
      fillColourBar(particle_bar, particle_table, legend);
    }
    ++counts.particle_colours;
  }

  void rebuildChains() {
    force_chains = forceChains(*frame, options);
    const auto n = static_cast<vtkIdType>(force_chains.segments.size());
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(n);
    vtkNew<vtkFloatArray> orientation, scale;
    orientation->SetName("orientation");
    orientation->SetNumberOfComponents(3);
    orientation->SetNumberOfTuples(n);
    scale->SetName("scale");
    scale->SetNumberOfComponents(3);
    scale->SetNumberOfTuples(n);
    std::vector<std::uint8_t> bytes;
    bytes.reserve(3 * force_chains.segments.size());
    for (vtkIdType k = 0; k < n; ++k) {
      const ChainSegment& s = force_chains.segments[static_cast<std::size_t>(k)];
      const Vec3 mid = 0.5 * (s.from + s.to);
      const Vec3 d = s.to - s.from;
      const double length = d.norm();
      const Vec3 unit = length > 0.0 ? Vec3(d / length) : Vec3(Vec3::UnitZ());
      const double r = chainRadius(s.fn, force_chains);
      points->SetPoint(k, mid.data());
      orientation->SetTuple3(k, unit.x(), unit.y(), unit.z());
      scale->SetTuple3(k, length, r, r);
      const auto b = toBytes(chainColour(s.fn, force_chains));
      bytes.insert(bytes.end(), b.begin(), b.end());
    }
    chains->SetPoints(points);
    chains->SetVerts(vertexCells(n));
    chains->GetPointData()->AddArray(orientation);
    chains->GetPointData()->AddArray(scale);
    chains->GetPointData()->AddArray(colourArray(bytes));
    chains->Modified();
    ColourLegend legend;
    legend.map = &forceMap();
    legend.min = force_chains.threshold;
    legend.max = std::max(force_chains.max_force, force_chains.threshold * (1 + 1e-9) + 1e-300);
    fillColourBar(chain_bar, chain_table, legend);
    ++counts.chains;
  }

  void rebuildWalls() {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines, quads;
    for (const WallQuad& q : wallQuads(*frame)) {
      vtkIdType ids[4];
      for (int k = 0; k < 4; ++k) ids[k] = points->InsertNextPoint(q.corners[k].data());
      quads->InsertNextCell(4, ids);
      for (int k = 0; k < 4; ++k) {
        if (!q.outlined[static_cast<std::size_t>(k)]) continue;
        const vtkIdType edge[2] = {ids[k], ids[(k + 1) % 4]};
        lines->InsertNextCell(2, edge);
      }
    }
    wall_outline->SetPoints(points);
    wall_outline->SetLines(lines);
    wall_planes->SetPoints(points);
    wall_planes->SetPolys(quads);
    ++counts.walls;
  }

  void show(std::shared_ptr<const Frame> next, const RenderOptions& o) {
    const bool first = !frame;
    // Keep the shown frame alive until it has been compared with the new one.
    const std::shared_ptr<const Frame> previous = std::move(frame);
    const Frame* old = previous.get();
    const RenderOptions before = options;
    frame = std::move(next);
    options = o;
    const Frame& f = *frame;

    const bool same_frame = old == &f;
    const bool geometry_same = !first && (same_frame || sameParticleGeometry(*old, f));
    const bool classes_same =
        !first && (same_frame || (old->particles.fabric == f.particles.fabric &&
                                  old->particles.interval == f.particles.interval));
    const bool contacts_same = !first && (same_frame || old->contacts == f.contacts);
    const bool walls_same = !first && (same_frame || old->walls == f.walls);

    std::vector<std::int32_t> now_visible = visibleParticles(f, o);
    const bool visibility_same = !first && now_visible == visible;
    visible = std::move(now_visible);

    if (!geometry_same || !visibility_same ||
        before.effectiveParticleScale() != o.effectiveParticleScale())
      rebuildParticleGeometry();
    const bool colours_depend_on_contacts =
        o.colouring == ParticleColouring::Coordination || o.colouring == ParticleColouring::Force;
    if (!classes_same || !visibility_same || before.colouring != o.colouring ||
        before.loose != o.loose || (colours_depend_on_contacts && !contacts_same) ||
        before.highlight_interval != o.highlight_interval ||
        before.highlight_class != o.highlight_class || counts.particle_colours == 0)
      rebuildParticleColours();

    const bool chains_wanted = o.chains && !f.contacts.empty();
    if (chains_wanted &&
        (!has_chains_shown || !contacts_same || !geometry_same || !walls_same ||
         !sameClip(before.clip, o.clip) || before.chain_threshold.kind != o.chain_threshold.kind ||
         before.chain_threshold.value != o.chain_threshold.value ||
         before.chain_radius_factor != o.chain_radius_factor))
      rebuildChains();
    has_chains_shown = chains_wanted;
    chain_actor->SetVisibility(chains_wanted && !force_chains.segments.empty());

    if (!walls_same || (!geometry_same && f.walls.empty()) || counts.walls == 0) rebuildWalls();
    wall_outline_actor->SetVisibility(o.walls != WallDisplay::Off);
    wall_plane_actor->SetVisibility(o.walls == WallDisplay::Planes);

    const bool particle_legend = o.legend && !visible.empty();
    particle_bar->SetVisibility(particle_legend && !particle_legend_is_categorical);
    category_box->SetVisibility(particle_legend && particle_legend_is_categorical);
    category_title->SetVisibility(particle_legend && particle_legend_is_categorical);
    chain_bar->SetVisibility(o.legend && chain_actor->GetVisibility());
    chain_title->SetVisibility(chain_bar->GetVisibility());
    axes->SetVisibility(o.axes);

    if (first || !sameCamera(before.camera, o.camera)) applyCamera(o.camera);
  }

  void applyCamera(const CameraSettings& settings) {
    if (!frame) return;
    const int* size = renderer->GetSize();
    const double aspect = size[1] > 0 ? double(size[0]) / size[1] : 1.0;
    const CameraPlacement place = placeCamera(frameBounds(*frame), settings, aspect);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetFocalPoint(place.focal_point.data());
    camera->SetPosition(place.position.data());
    camera->SetViewUp(place.view_up.data());
    camera->SetViewAngle(place.view_angle);
    renderer->ResetCameraClippingRange();
  }
};

FabricScene::FabricScene() : impl_(std::make_unique<Impl>()) {}
FabricScene::~FabricScene() = default;

void FabricScene::show(std::shared_ptr<const Frame> frame, const RenderOptions& options) {
  impl_->show(std::move(frame), options);
}

void FabricScene::applyCamera(const CameraSettings& camera) { impl_->applyCamera(camera); }

void FabricScene::addTo(vtkRenderWindow* window) {
  window->SetNumberOfLayers(2);
  window->AddRenderer(impl_->renderer);
  window->AddRenderer(impl_->axes_renderer);
}

vtkRenderer* FabricScene::renderer() { return impl_->renderer; }

std::optional<std::int32_t> FabricScene::pick(double x, double y) {
  if (!impl_->frame) return std::nullopt;
  vtkRenderer* r = impl_->renderer;
  // The ray through the pixel, from the near to the far clipping plane.
  auto world = [r, x, y](double depth) {
    r->SetDisplayPoint(x, y, depth);
    r->DisplayToWorld();
    const double* p = r->GetWorldPoint();
    return Vec3(p[0] / p[3], p[1] / p[3], p[2] / p[3]);
  };
  const Vec3 near = world(0.0), far = world(1.0);
  return pickParticle(*impl_->frame, impl_->visible, impl_->options.effectiveParticleScale(), near,
                      far - near);
}

const FabricScene::RebuildCounts& FabricScene::rebuildCounts() const { return impl_->counts; }

FabricScene::Shown FabricScene::shown() const {
  Shown s;
  s.particles = impl_->visible.size();
  if (impl_->chain_actor->GetVisibility()) s.chains = impl_->force_chains.segments.size();
  s.chain_threshold = impl_->force_chains.threshold;
  s.chain_max_force = impl_->force_chains.max_force;
  return s;
}

}  // namespace soilfabric::render
