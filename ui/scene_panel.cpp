#include "scene_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QVBoxLayout>

#include "common/error.hpp"
#include "scene/scene_reader.hpp"
#include "scene/scene_writer.hpp"

namespace soilfabric::ui {

namespace {

double parseNumber(const QLineEdit* edit, const QString& key) {
  bool ok = false;
  const double v = edit->text().trimmed().toDouble(&ok);
  if (!ok)
    throw InputError::field(key.toStdString(), edit->text().toStdString(), "must be a number");
  return v;
}

QString shown(double v) { return QString::number(v, 'g', 6); }

}  // namespace

ScenePanel::ScenePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto group = [&](const QString& title) {
    auto* box = new QGroupBox(title, this);
    auto* form = new QFormLayout(box);
    layout->addWidget(box);
    return form;
  };

  QFormLayout* specimen = group(tr("Specimen"));
  shape_ = new QComboBox(this);
  shape_->setObjectName("specimen.container");
  shape_->addItems({"box", "cylinder"});
  shape_->setToolTip(tr("Container and oedometer cell: a box, or an upright cylinder"));
  specimen->addRow(tr("container"), shape_);
  box_x_ = new QLineEdit(this);
  box_y_ = new QLineEdit(this);
  box_z_ = new QLineEdit(this);
  box_x_->setObjectName("container.x");
  box_y_->setObjectName("container.y");
  box_z_->setObjectName("container.z");
  auto* box_row = new QHBoxLayout;
  for (QLineEdit* e : {box_x_, box_y_, box_z_}) {
    box_row->addWidget(e);
    connect(e, &QLineEdit::editingFinished, this, &ScenePanel::edited);
  }
  box_row->addWidget(new QLabel("mm", this));
  size_label_ = new QLabel(this);
  specimen->addRow(size_label_, box_row);
  connect(shape_, &QComboBox::currentIndexChanged, this, [this] {
    showShape();
    emit edited();
  });
  showShape();
  addNumber(specimen, "specimen.porosity", tr("porosity"), "-", 1.0,
            tr("Target porosity n of the specimen, 0 < n < 1"),
            [](Scene& s) { return &s.specimen.porosity; });
  addNumber(specimen, "specimen.density", tr("grain density"), "kg/m³", 1.0,
            tr("Density of the solid grains, > 0"), [](Scene& s) { return &s.specimen.density; });
  arrangement_ = new QComboBox(this);
  arrangement_->setObjectName("arrangement");
  arrangement_->addItems({"layer-wise", "discrete"});
  arrangement_->setToolTip(
      tr("Layer-wise (LA): coarse grains first, in layers; discrete (DA): "
         "sizes mixed"));
  specimen->addRow(tr("arrangement"), arrangement_);
  fill_ = new QComboBox(this);
  fill_->addItems({"complete", "original"});
  fill_->setToolTip(tr("complete: every particle placed; original: the published front rules"));
  specimen->addRow(tr("fill"), fill_);
  densify_ = new QCheckBox(tr("densify a column taller than the box"), this);
  densify_->setToolTip(
      tr("specimen.densify: a short frictionless DEM relaxation brings a "
         "complete packing that grew too tall down to the box height"));
  specimen->addRow(tr("densify"), densify_);
  connect(densify_, &QCheckBox::toggled, this, &ScenePanel::edited);
  seed_ = new QSpinBox(this);
  seed_->setRange(0, 1 << 30);
  seed_->setToolTip(tr("Random seed of the packing (specimen.seed)"));
  specimen->addRow(tr("seed"), seed_);

  QFormLayout* contact = group(tr("Contact law"));
  addNumber(contact, "contact.kn", tr("normal stiffness Kn"), "N/m", 1.0, tr("> 0"),
            [](Scene& s) { return &s.contact.kn; });
  addNumber(contact, "contact.kt", tr("tangential stiffness Kt"), "N/m", 1.0, tr(">= 0"),
            [](Scene& s) { return &s.contact.kt; });
  addNumber(contact, "contact.gn", tr("normal damping Gn"), "1/s", 1.0,
            tr("Viscous damping per effective mass, >= 0"), [](Scene& s) { return &s.contact.gn; });
  addNumber(contact, "contact.gt", tr("tangential damping Gt"), "1/s", 1.0, tr(">= 0"),
            [](Scene& s) { return &s.contact.gt; });
  addNumber(contact, "contact.mu", tr("friction μ"), "-", 1.0, tr("Coulomb coefficient, >= 0"),
            [](Scene& s) { return &s.contact.mu; });
  addNumber(contact, "contact.beta", tr("rolling stiffness β"), "-", 1.0,
            tr("Kr = β Kt; 0 turns rolling resistance off"),
            [](Scene& s) { return &s.contact.beta; });
  addNumber(contact, "contact.eta", tr("rolling cap η"), "-", 1.0,
            tr("Rolling moment capped at η μ |Fn| R"), [](Scene& s) { return &s.contact.eta; });

  addOptional(contact, "contact.restitution", tr("restitution e"), "-", 1.0,
              tr("Rebound of a binary collision, 0 < e <= 1: sets Gn pair by pair, with or without "
                 "tension"),
              tr("off: use Gn"), [](Scene& s) { return &s.contact.restitution; });
  tension_ = new QCheckBox(tr("damped normal force may pull"), this);
  tension_->setToolTip(tr("contact.tension: off clamps the normal force at zero"));
  contact->addRow(tr("tension"), tension_);
  connect(tension_, &QCheckBox::toggled, this, &ScenePanel::edited);
  addOptional(contact, "contact.wall.kn", tr("wall stiffness Kn"), "N/m", 1.0,
              tr("Normal stiffness of particle-wall contacts"), tr("as particles"),
              [](Scene& s) { return &s.contact.wall.kn; });
  addOptional(contact, "contact.wall.mu", tr("wall friction μ"), "-", 1.0,
              tr("Friction of particle-wall contacts"), tr("as particles"),
              [](Scene& s) { return &s.contact.wall.mu; });
  addNumber(contact, "gravity", tr("gravity g_z"), "m/s²", 1.0,
            tr("Vertical gravitational acceleration; 0 in the oedometer of the method"),
            [](Scene& s) { return &s.gravity[2]; });

  QFormLayout* time = group(tr("Time and stop"));
  addNumber(time, "time.dt_safety", tr("time step fraction"), "-", 1.0,
            tr("Automatic step as a fraction of sqrt(m_min / k_max), 0 < f <= 1"),
            [](Scene& s) { return &s.time.dt_safety; });
  addNumber(time, "time.t_end", tr("time limit"), "ms", 1e-3,
            tr("Safety limit of the compaction (simulated time), > 0"),
            [](Scene& s) { return &s.time.t_end; });
  addNumber(time, "stop.kinetic_energy", tr("kinetic energy limit"), "J", 1.0,
            tr("Settled below this kinetic energy, > 0"),
            [](Scene& s) { return &s.stop.kinetic_energy; });
  dt_warn_ = new QCheckBox(tr("warn only"), this);
  dt_warn_->setToolTip(
      tr("time.dt_check \"warn\": a step above the stable limit runs with a "
         "warning instead of being refused (for runs that probe the limit)"));
  time->addRow(tr("step above the limit"), dt_warn_);
  connect(dt_warn_, &QCheckBox::toggled, this, &ScenePanel::edited);
  addOptional(time, "time.dt", tr("time step"), "s", 1.0,
              tr("A fixed step; refused above the stable limit"), tr("auto"),
              [](Scene& s) { return &s.time.dt; });
  addNumber(time, "time.output_every", tr("output interval"), "ms", 1e-3,
            tr("Time between stored samples of the time series, > 0"),
            [](Scene& s) { return &s.time.output_every; });
  addOptional(time, "stop.unbalanced_force", tr("unbalanced force limit"), "-", 1.0,
              tr("Settled also needs the unbalanced force ratio (static equilibrium) below this"),
              tr("off"), [](Scene& s) { return &s.stop.unbalanced_force; });

  QFormLayout* oedometer = group(tr("Oedometer"));
  mode_ = new QComboBox(this);
  mode_->setObjectName("oedometer.mode");
  mode_->addItems({"stress", "velocity"});
  mode_->setToolTip(tr("stress: servo to the target; velocity: set piston speed"));
  oedometer->addRow(tr("piston"), mode_);
  loading_ = new QComboBox(this);
  loading_->setObjectName("oedometer.loading");
  loading_->addItems({"dynamic", "quasi-static"});
  loading_->setToolTip(
      tr("dynamic: the servo loads with the scene's law alone (the method); quasi-static: "
         "each stage is first minimised onto its load, about 6x faster (minutes instead "
         "of hours for loose specimens), lower K0 (oedometer.loading, stress mode only)"));
  oedometer->addRow(tr("loading"), loading_);
  connect(mode_, &QComboBox::currentIndexChanged, this,
          [this](int mode) { loading_->setEnabled(mode == 0); });
  auto oedo = [](Scene& s) -> OedometerSection& {
    if (!s.oedometer) s.oedometer = OedometerSection{};
    return *s.oedometer;
  };
  addNumber(oedometer, "oedometer.stress", tr("vertical stress"), "kPa", 1e3,
            tr("Target vertical stress, > 0"), [oedo](Scene& s) { return &oedo(s).stress; });
  stages_ = addField(oedometer, "oedometer.stages", tr("stages"), "kPa",
                     tr("Staged loading: stresses applied in turn, comma-separated, kPa "
                        "(oedometer.stages); blank: the single stress above"));
  stages_->setPlaceholderText(tr("one stage at the stress above"));
  addNumber(oedometer, "oedometer.tolerance", tr("stress tolerance"), "-", 1.0,
            tr("Held when within this fraction of the target"),
            [oedo](Scene& s) { return &oedo(s).tolerance; });
  addOptional(oedometer, "oedometer.velocity", tr("piston speed"), "m/s", 1.0,
              tr("Set speed of the piston in velocity mode, > 0 compresses"), tr("servo"),
              [oedo](Scene& s) { return &oedo(s).velocity; });
  addNumber(oedometer, "oedometer.max_velocity", tr("piston speed limit"), "m/s", 1.0,
            tr("Largest piston speed of the servo, > 0"),
            [oedo](Scene& s) { return &oedo(s).max_velocity; });

  QFormLayout* fabric = group(tr("Primary fabric"));
  min_contacts_ = new QSpinBox(this);
  min_contacts_->setRange(1, 100);
  min_contacts_->setToolTip(tr("Load-carrying contacts a PF particle needs (fabric.min_contacts)"));
  fabric->addRow(tr("min contacts"), min_contacts_);
  addNumber(fabric, "fabric.force_threshold", tr("force threshold"), "N", 1.0,
            tr("A contact carries load above this normal force"),
            [](Scene& s) { return &s.fabric.force_threshold; });
  addOptional(fabric, "fabric.relative_threshold", tr("relative threshold"), "x mean", 1.0,
              tr("Instead of the force threshold: this multiple of the mean normal force"),
              tr("off: the force threshold"),
              [](Scene& s) { return &s.fabric.relative_threshold; });
  layout->addStretch(1);

  for (QComboBox* c : {arrangement_, fill_, mode_, loading_})
    connect(c, &QComboBox::currentIndexChanged, this, &ScenePanel::edited);
  for (QSpinBox* s : {seed_, min_contacts_})
    connect(s, &QSpinBox::valueChanged, this, &ScenePanel::edited);
}

QLineEdit* ScenePanel::addField(QFormLayout* form, const QString& key, const QString& label,
                                const QString& unit, const QString& tip) {
  auto* edit = new QLineEdit(this);
  edit->setObjectName(key);
  edit->setToolTip(tip);
  auto* row = new QHBoxLayout;
  row->addWidget(edit);
  row->addWidget(new QLabel(unit, this));
  form->addRow(label, row);
  connect(edit, &QLineEdit::editingFinished, this, &ScenePanel::edited);
  return edit;
}

QLineEdit* ScenePanel::addNumber(QFormLayout* form, const QString& key, const QString& label,
                                 const QString& unit, double scale, const QString& tip,
                                 std::function<double*(Scene&)> target) {
  QLineEdit* edit = addField(form, key, label, unit, QString("%1 (%2)").arg(tip, key));
  numbers_.push_back({key, edit, scale, std::move(target)});
  return edit;
}

QLineEdit* ScenePanel::addOptional(QFormLayout* form, const QString& key, const QString& label,
                                   const QString& unit, double scale, const QString& tip,
                                   const QString& blank,
                                   std::function<std::optional<double>*(Scene&)> target) {
  QLineEdit* edit =
      addField(form, key, label, unit, QString("%1; blank: %2 (%3)").arg(tip, blank, key));
  edit->setPlaceholderText(blank);
  optionals_.push_back({key, edit, scale, std::move(target)});
  return edit;
}

QLineEdit* ScenePanel::field(const QString& key) const {
  for (const NumberField& f : numbers_)
    if (f.key == key) return f.edit;
  for (const OptionalField& f : optionals_)
    if (f.key == key) return f.edit;
  return nullptr;
}

void ScenePanel::setScene(const Scene& scene) {
  base_ = scene;
  if (!base_.oedometer) base_.oedometer = OedometerSection{};
  const QSignalBlocker blocks[] = {QSignalBlocker(arrangement_), QSignalBlocker(fill_),
                                   QSignalBlocker(mode_), QSignalBlocker(seed_),
                                   QSignalBlocker(min_contacts_)};
  const Vec3 e = scene.specimen.container.extent();
  box_x_->setText(shown(e.x() * 1e3));
  box_y_->setText(shown(e.y() * 1e3));
  box_z_->setText(shown(e.z() * 1e3));
  {
    const QSignalBlocker block(shape_);
    shape_->setCurrentIndex(scene.specimen.container.shape() == Container::Shape::Box ? 0 : 1);
  }
  showShape();
  arrangement_->setCurrentIndex(scene.specimen.arrangement == Arrangement::LayerWise ? 0 : 1);
  fill_->setCurrentIndex(scene.specimen.fill == PackingFill::Complete ? 0 : 1);
  mode_->setCurrentIndex(base_.oedometer->mode == PistonMode::Stress ? 0 : 1);
  loading_->setCurrentIndex(base_.oedometer->loading == Loading::Dynamic ? 0 : 1);
  loading_->setEnabled(base_.oedometer->mode == PistonMode::Stress);
  seed_->setValue(static_cast<int>(scene.specimen.seed));
  min_contacts_->setValue(scene.fabric.min_contacts);
  for (const NumberField& f : numbers_) f.edit->setText(shown(*f.target(base_) / f.scale));
  for (const OptionalField& f : optionals_) {
    const std::optional<double>& v = *f.target(base_);
    f.edit->setText(v ? shown(*v / f.scale) : QString());
  }
  const QSignalBlocker block(tension_), block_warn(dt_warn_), block_densify(densify_);
  tension_->setChecked(scene.contact.tension);
  densify_->setChecked(scene.specimen.densify);
  dt_warn_->setChecked(scene.time.dt_check_warn);
  QStringList stages;
  for (double p : base_.oedometer->stages) stages << shown(p * 1e-3);
  stages_->setText(stages.join(", "));
}

void ScenePanel::showShape() {
  const bool box = shape_->currentIndex() == 0;
  size_label_->setText(box ? tr("box x, y, z") : tr("diameter, height"));
  box_y_->setVisible(box);
  box_x_->setToolTip(box ? tr("Box edge along x (specimen.container.box), mm, > 0")
                         : tr("Cylinder diameter (specimen.container.cylinder.diameter), mm, > 0"));
  box_y_->setToolTip(tr("Box edge along y (specimen.container.box), mm, > 0"));
  box_z_->setToolTip(
      box ? tr("Box edge along z, the loading axis (specimen.container.box), mm, > 0")
          : tr("Cylinder height (specimen.container.cylinder.height), mm, > 0"));
}

Scene ScenePanel::scene() const {
  Scene s = base_;
  if (shape_->currentIndex() == 0) {
    s.specimen.container =
        Container::box(Vec3(parseNumber(box_x_, "specimen.container.box") * 1e-3,
                            parseNumber(box_y_, "specimen.container.box") * 1e-3,
                            parseNumber(box_z_, "specimen.container.box") * 1e-3));
  } else {
    s.specimen.container =
        Container::cylinder(parseNumber(box_x_, "specimen.container.cylinder.diameter") * 1e-3,
                            parseNumber(box_z_, "specimen.container.cylinder.height") * 1e-3);
  }
  s.specimen.arrangement =
      arrangement_->currentIndex() == 0 ? Arrangement::LayerWise : Arrangement::Discrete;
  s.specimen.fill = fill_->currentIndex() == 0 ? PackingFill::Complete : PackingFill::Original;
  s.specimen.seed = static_cast<std::uint64_t>(seed_->value());
  s.fabric.min_contacts = min_contacts_->value();
  s.oedometer->mode = mode_->currentIndex() == 0 ? PistonMode::Stress : PistonMode::Velocity;
  // A velocity-driven piston loads dynamically whatever the (disabled) choice shows.
  s.oedometer->loading = s.oedometer->mode == PistonMode::Stress && loading_->currentIndex() == 1
                             ? Loading::QuasiStatic
                             : Loading::Dynamic;
  for (const NumberField& f : numbers_) *f.target(s) = parseNumber(f.edit, f.key) * f.scale;
  for (const OptionalField& f : optionals_) {
    std::optional<double>& v = *f.target(s);
    if (f.edit->text().trimmed().isEmpty())
      v.reset();
    else
      v = parseNumber(f.edit, f.key) * f.scale;
  }
  s.contact.tension = tension_->isChecked();
  s.specimen.densify = densify_->isChecked();
  s.time.dt_check_warn = dt_warn_->isChecked();
  s.oedometer->stages.clear();
  for (const QString& part : stages_->text().split(',', Qt::SkipEmptyParts)) {
    bool ok = false;
    const double kpa = part.trimmed().toDouble(&ok);
    if (!ok)
      throw InputError::field("oedometer.stages", stages_->text().toStdString(),
                              "must be stresses in kPa separated by commas");
    s.oedometer->stages.push_back(kpa * 1e3);
  }
  // The scene reader checks every range and names the key, as for a scene file.
  return parseScene(dumpScene(s), "the scene panel");
}

}  // namespace soilfabric::ui
