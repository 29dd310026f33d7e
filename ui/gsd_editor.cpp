#include "gsd_editor.hpp"

#include <QChartView>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QMouseEvent>
#include <QPushButton>
#include <QScatterSeries>
#include <QScrollArea>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <functional>

#include "analysis/internal_stability.hpp"
#include "common/error.hpp"
#include "gsd/gsd_report.hpp"
#include "io/result_file.hpp"
#include "scene/default_scene.hpp"
#include "scene/scene_reader.hpp"
#include "scene/study_presets.hpp"

namespace soilfabric::ui {

namespace {

// The grading chart, whose sieve points can be dragged: a press within 10 px of a point
// picks it up, moving drags it (diameter on the log axis, percent clamped to 0..100), and
// the editor's table follows.
class DraggablePointsView : public QChartView {
 public:
  DraggablePointsView(QChart* chart, QScatterSeries* points,
                      std::function<void(int, double, double)> moved, QWidget* parent)
      : QChartView(chart, parent), points_(points), moved_(std::move(moved)) {}

 protected:
  void mousePressEvent(QMouseEvent* event) override {
    dragging_ = -1;
    for (int i = 0; i < points_->count(); ++i) {
      const QPointF at = chart()->mapToPosition(points_->at(i), points_);
      if (QLineF(at, event->position()).length() <= 10.0) dragging_ = i;
    }
    if (dragging_ < 0) QChartView::mousePressEvent(event);
  }
  void mouseMoveEvent(QMouseEvent* event) override {
    if (dragging_ < 0) return QChartView::mouseMoveEvent(event);
    const QPointF value = chart()->mapToValue(event->position(), points_);
    moved_(dragging_, std::max(value.x(), 1e-6), std::clamp(value.y(), 0.0, 100.0));
  }
  void mouseReleaseEvent(QMouseEvent* event) override {
    if (dragging_ < 0) QChartView::mouseReleaseEvent(event);
    dragging_ = -1;
  }

 private:
  QScatterSeries* points_;
  std::function<void(int, double, double)> moved_;
  int dragging_ = -1;
};

}  // namespace

GsdEditor::GsdEditor(QWidget* parent) : QWidget(parent) {
  points_ = new QTableWidget(0, 2, this);
  points_->setObjectName("gsdPoints");
  points_->setHorizontalHeaderLabels({tr("diameter [mm]"), tr("passing [%]")});
  points_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  points_->setToolTip(
      tr("Sieve points of the grading curve: diameters increasing, percent "
         "passing from 0 to 100, never decreasing"));
  auto* add = new QPushButton(tr("Add point"), this);
  auto* remove = new QPushButton(tr("Remove point"), this);
  interval_count_ = new QSpinBox(this);
  interval_count_->setObjectName("gsdIntervals");
  interval_count_->setRange(1, 1000);
  interval_count_->setToolTip(tr("Number of equal-mass size intervals (gsd.intervals)"));
  presets_ = new QComboBox(this);
  presets_->setObjectName("gsdPresets");
  presets_->addItem(tr("Preset..."));
  presets_->addItem("default");
  for (const StudyPreset& p : kStudyPresets)
    presets_->addItem(QString::fromUtf8(p.name.data(), static_cast<int>(p.name.size())));
  presets_->setToolTip(tr("Load the grading curve of a preset (docs/gsd.md)"));
  connect(presets_, &QComboBox::activated, this, [this](int index) {
    if (index <= 0) return;
    const std::string_view json =
        index == 1 ? kDefaultSceneJson : kStudyPresets[static_cast<std::size_t>(index - 2)].json;
    const GsdSection gsd = parseScene(json, "preset").gsd;
    setGsd(gsd, specimen_);
    presets_->setCurrentIndex(0);
  });
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(presets_);
  buttons->addWidget(add);
  buttons->addWidget(remove);
  buttons->addWidget(new QLabel(tr("intervals"), this));
  buttons->addWidget(interval_count_);

  summary_ = new QLabel(this);
  summary_->setObjectName("gsdSummary");
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  criteria_ = new QLabel(this);
  criteria_->setObjectName("gsdCriteria");
  criteria_->setWordWrap(true);
  criteria_->setTextFormat(Qt::RichText);

  chart_ = new QChart;
  chart_->setTitle(tr("Grading curve"));
  asked_ = new QLineSeries;
  asked_->setName(tr("asked"));
  asked_points_ = new QScatterSeries;
  asked_points_->setName(tr("sieve points"));
  asked_points_->setMarkerSize(8);
  realised_ = new QLineSeries;
  realised_->setName(tr("realised (packed)"));
  zone_ = new QLineSeries;
  zone_->setName(tr("overlapping zone"));
  QPen zone_pen(QColor(200, 80, 20));
  zone_pen.setWidth(6);
  zone_->setPen(zone_pen);
  x_axis_ = new QLogValueAxis;
  x_axis_->setTitleText(tr("diameter d [mm]"));
  x_axis_->setLabelFormat("%g");
  x_axis_->setBase(10);
  x_axis_->setMinorTickCount(8);
  y_axis_ = new QValueAxis;
  y_axis_->setTitleText(tr("passing [%]"));
  y_axis_->setRange(0, 100);
  chart_->addAxis(x_axis_, Qt::AlignBottom);
  chart_->addAxis(y_axis_, Qt::AlignLeft);
  for (QXYSeries* s : {static_cast<QXYSeries*>(asked_), static_cast<QXYSeries*>(asked_points_),
                       static_cast<QXYSeries*>(realised_), static_cast<QXYSeries*>(zone_)}) {
    chart_->addSeries(s);
    s->attachAxis(x_axis_);
    s->attachAxis(y_axis_);
  }
  auto* chart_view = new DraggablePointsView(
      chart_, asked_points_,
      [this](int row, double d_mm, double percent) { movePoint(row, d_mm, percent); }, this);
  chart_view->setToolTip(tr("Drag a sieve point to change the curve"));
  chart_view->setRenderHint(QPainter::Antialiasing);
  chart_view->setMinimumHeight(220);

  intervals_ = new QTableWidget(0, 5, this);
  intervals_->setObjectName("intervalTable");
  intervals_->setHorizontalHeaderLabels(
      {tr("d begin [mm]"), tr("d end [mm]"), tr("d [mm]"), tr("mass [%]"), tr("count")});
  intervals_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  intervals_->setEditTriggers(QAbstractItemView::NoEditTriggers);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(points_, 1);
  layout->addLayout(buttons);
  layout->addWidget(summary_);
  layout->addWidget(chart_view, 2);
  auto* criteria_scroll = new QScrollArea(this);
  criteria_scroll->setWidget(criteria_);
  criteria_scroll->setWidgetResizable(true);
  criteria_scroll->setMaximumHeight(120);
  layout->addWidget(criteria_scroll);
  layout->addWidget(intervals_, 1);

  connect(points_, &QTableWidget::cellChanged, this, &GsdEditor::tableEdited);
  connect(add, &QPushButton::clicked, this, &GsdEditor::addPoint);
  connect(remove, &QPushButton::clicked, this, &GsdEditor::removePoint);
  connect(interval_count_, &QSpinBox::valueChanged, this, &GsdEditor::tableEdited);
}

void GsdEditor::setGsd(const GsdSection& gsd, const SpecimenSection& specimen) {
  specimen_ = specimen;
  filling_ = true;
  interval_count_->setValue(gsd.intervals);
  filling_ = false;
  fillTable(gsd.points);
  showRealised(nullptr);
  showOverlapZone(0, 0);
  recompute();
}

void GsdEditor::setSpecimen(const SpecimenSection& specimen) {
  specimen_ = specimen;
  recompute();
}

void GsdEditor::fillTable(const std::vector<GradingPoint>& points) {
  filling_ = true;
  points_->setRowCount(static_cast<int>(points.size()));
  for (int row = 0; row < points_->rowCount(); ++row) {
    const GradingPoint& p = points[static_cast<std::size_t>(row)];
    points_->setItem(row, 0, new QTableWidgetItem(QString::number(p.diameter * 1e3, 'g', 6)));
    points_->setItem(row, 1, new QTableWidgetItem(QString::number(p.percent_passing, 'g', 6)));
  }
  filling_ = false;
}

void GsdEditor::movePoint(int row, double d_mm, double percent) {
  if (row < 0 || row >= points_->rowCount()) return;
  filling_ = true;
  points_->item(row, 0)->setText(QString::number(d_mm, 'g', 4));
  points_->item(row, 1)->setText(QString::number(percent, 'g', 4));
  filling_ = false;
  recompute();
}

void GsdEditor::tableEdited() {
  if (!filling_) recompute();
}

void GsdEditor::addPoint() {
  // A new point halfway (on the log scale) between the last two, or after the last one.
  const int rows = points_->rowCount();
  double d = 1.0, p = 100.0;
  if (rows >= 2) {
    const double d0 = points_->item(rows - 2, 0)->text().toDouble();
    const double d1 = points_->item(rows - 1, 0)->text().toDouble();
    const double p0 = points_->item(rows - 2, 1)->text().toDouble();
    const double p1 = points_->item(rows - 1, 1)->text().toDouble();
    d = std::sqrt(std::max(d0, 1e-9) * std::max(d1, 1e-9));
    p = 0.5 * (p0 + p1);
    filling_ = true;
    points_->insertRow(rows - 1);
    points_->setItem(rows - 1, 0, new QTableWidgetItem(QString::number(d, 'g', 4)));
    points_->setItem(rows - 1, 1, new QTableWidgetItem(QString::number(p, 'g', 4)));
    filling_ = false;
  } else {
    filling_ = true;
    points_->insertRow(rows);
    points_->setItem(rows, 0, new QTableWidgetItem(QString::number(d)));
    points_->setItem(rows, 1, new QTableWidgetItem(QString::number(p)));
    filling_ = false;
  }
  recompute();
}

void GsdEditor::removePoint() {
  const int row = points_->currentRow() >= 0 ? points_->currentRow() : points_->rowCount() - 1;
  if (row < 0) return;
  points_->removeRow(row);
  recompute();
}

void GsdEditor::recompute() {
  GsdSection gsd;
  gsd.intervals = interval_count_->value();
  QString problem;
  for (int row = 0; row < points_->rowCount() && problem.isEmpty(); ++row) {
    bool ok_d = false, ok_p = false;
    const QTableWidgetItem* d = points_->item(row, 0);
    const QTableWidgetItem* p = points_->item(row, 1);
    const double dv = d ? d->text().toDouble(&ok_d) : 0.0;
    const double pv = p ? p->text().toDouble(&ok_p) : 0.0;
    if (!ok_d || !ok_p)
      problem = tr("row %1: diameter (mm) and percent passing must be numbers").arg(row + 1);
    gsd.points.push_back({dv * 1e-3, pv});
  }

  asked_->clear();
  asked_points_->clear();
  for (const GradingPoint& p : gsd.points) {
    if (p.diameter > 0) {
      asked_->append(p.diameter * 1e3, p.percent_passing);
      asked_points_->append(p.diameter * 1e3, p.percent_passing);
    }
  }
  std::optional<GsdReport> report;
  if (problem.isEmpty()) {
    try {
      report = makeGsdReport(gsd, specimen_);
    } catch (const Error& e) {
      problem = QString::fromStdString(e.what());
    }
  }
  if (!gsd.points.empty()) {
    double lo = 1e300, hi = 0;
    for (const GradingPoint& p : gsd.points) {
      if (p.diameter > 0) {
        lo = std::min(lo, p.diameter * 1e3);
        hi = std::max(hi, p.diameter * 1e3);
      }
    }
    if (hi > 0) x_axis_->setRange(lo / 1.5, hi * 1.5);
  }

  problem_ = problem;
  if (!report) {
    valid_.reset();
    summary_->setStyleSheet("color: #b00020;");
    summary_->setText(tr("Invalid grading curve: %1").arg(problem));
    criteria_->clear();
    intervals_->setRowCount(0);
    return;
  }
  valid_ = gsd;
  const GsdReport& r = *report;
  summary_->setStyleSheet("");
  summary_->setText(tr("D10 %1 mm   D30 %2 mm   D60 %3 mm   Cu %4   Cc %5   class %6   "
                       "particles %7")
                        .arg(r.d10 * 1e3, 0, 'g', 4)
                        .arg(r.d30 * 1e3, 0, 'g', 4)
                        .arg(r.d60 * 1e3, 0, 'g', 4)
                        .arg(r.cu, 0, 'g', 4)
                        .arg(r.cc, 0, 'g', 4)
                        .arg(gradingClassName(r.grading_class))
                        .arg(r.list.total_count));
  QString verdicts = tr("<b>Empirical internal stability</b> (computed from the curve):<br>");
  for (const analysis::StabilityVerdict& v : analysis::internalStabilityCriteria(r.curve)) {
    const char* colour = v.verdict == "stable"     ? "#1b7a2e"
                         : v.verdict == "unstable" ? "#b00020"
                                                   : "#a06000";
    verdicts += QString("%1: <span style='color:%2'>%3</span> (%4 = %5)<br>")
                    .arg(QString::fromStdString(v.name).toHtmlEscaped(), colour,
                         QString::fromStdString(v.verdict),
                         QString::fromStdString(v.quantity).toHtmlEscaped())
                    .arg(v.value, 0, 'g', 4);
  }
  for (const std::string& w : r.warnings) {
    verdicts += QString("<span style='color:#a06000'>%1</span><br>")
                    .arg(tr("Warning: %1").arg(QString::fromStdString(w).toHtmlEscaped()));
  }
  criteria_->setText(verdicts);
  intervals_->setRowCount(static_cast<int>(r.list.intervals.size()));
  for (int row = 0; row < intervals_->rowCount(); ++row) {
    const IntervalCount& c = r.list.intervals[static_cast<std::size_t>(row)];
    const QStringList cells = {QString::number(c.interval.d_begin * 1e3, 'g', 5),
                               QString::number(c.interval.d_end * 1e3, 'g', 5),
                               QString::number(c.interval.d * 1e3, 'g', 5),
                               QString::number(c.interval.mass_fraction * 100.0, 'g', 4),
                               QString::number(c.count)};
    for (int col = 0; col < cells.size(); ++col)
      intervals_->setItem(row, col, new QTableWidgetItem(cells[col]));
  }
  emit changed();
}

void GsdEditor::showRealised(const ResultFile* specimen) {
  realised_->clear();
  if (specimen == nullptr || specimen->particles.empty()) return;
  // Percent of the placed mass passing each diameter: sort the particles by size.
  const ParticleSet& p = specimen->particles;
  std::vector<std::pair<double, double>> size_mass;
  double total = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    size_mass.push_back({2e3 * p.radius[i], p.mass(i)});
    total += p.mass(i);
  }
  std::sort(size_mass.begin(), size_mass.end());
  double passing = 0;
  QList<QPointF> curve;
  for (std::size_t i = 0; i < size_mass.size(); ++i) {
    passing += size_mass[i].second;
    if (i + 1 == size_mass.size() || size_mass[i + 1].first != size_mass[i].first)
      curve.append(QPointF(size_mass[i].first, 100.0 * passing / total));
  }
  realised_->replace(curve);  // at once: point by point redraws the chart every time
}

void GsdEditor::showOverlapZone(double d_from_mm, double d_to_mm) {
  zone_->clear();
  if (!(d_from_mm < d_to_mm)) return;
  zone_->append(d_from_mm, 2.0);
  zone_->append(d_to_mm, 2.0);
}

}  // namespace soilfabric::ui
