#include "results_panel.hpp"

#include <QBarCategoryAxis>
#include <QBarSet>
#include <QChartView>
#include <QLabel>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QStackedBarSeries>
#include <QTabWidget>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>

#include "colour_maps.hpp"

namespace soilfabric::ui {

namespace {

QColor qColour(const render::Rgb& c) {
  return QColor::fromRgbF(static_cast<float>(c.r), static_cast<float>(c.g),
                          static_cast<float>(c.b));
}

}  // namespace

ResultsPanel::ResultsPanel(QWidget* parent) : QWidget(parent) {
  summary_ = new QLabel(tr("No analysis yet: run Analyse after a compaction."), this);
  summary_->setObjectName("fabricSummary");
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  pf_number_ = new QBarSet(tr("PF"));
  lp_number_ = new QBarSet(tr("LP"));
  pf_mass_ = new QBarSet(tr("PF"));
  lp_mass_ = new QBarSet(tr("LP"));
  number_chart_ = makeBarChart(tr("Particles per interval"), tr("particles [-]"), pf_number_,
                               lp_number_, &number_axis_);
  mass_chart_ =
      makeBarChart(tr("Mass per interval"), tr("mass [g]"), pf_mass_, lp_mass_, &mass_axis_);

  compaction_chart_ = new QChart;
  compaction_chart_->legend()->setAlignment(Qt::AlignRight);  // height is scarce here
  stress_ = new QLineSeries;
  stress_->setName(tr("piston stress [kPa]"));
  kinetic_ = new QLineSeries;
  kinetic_->setName(tr("kinetic energy [J]"));
  time_axis_ = new QValueAxis;
  time_axis_->setTitleText(tr("time [ms]"));
  time_axis_->setLabelFormat("%.3g");
  stress_axis_ = new QValueAxis;
  stress_axis_->setTitleText(tr("stress [kPa]"));
  stress_axis_->setLabelFormat("%.3g");
  kinetic_axis_ = new QLogValueAxis;
  kinetic_axis_->setTitleText(tr("kinetic energy [J]"));
  kinetic_axis_->setLabelFormat("%.0e");
  compaction_chart_->addAxis(time_axis_, Qt::AlignBottom);
  compaction_chart_->addAxis(stress_axis_, Qt::AlignLeft);
  compaction_chart_->addAxis(kinetic_axis_, Qt::AlignRight);
  compaction_chart_->addSeries(stress_);
  compaction_chart_->addSeries(kinetic_);
  stress_->attachAxis(time_axis_);
  stress_->attachAxis(stress_axis_);
  kinetic_->attachAxis(time_axis_);
  kinetic_->attachAxis(kinetic_axis_);

  strain_chart_ = new QChart;
  strain_chart_->legend()->hide();
  stress_strain_ = new QLineSeries;
  stress_strain_->setName(tr("piston stress"));
  strain_axis_ = new QValueAxis;
  strain_axis_->setTitleText(tr("vertical strain [%]"));
  strain_axis_->setLabelFormat("%.3g");
  strain_stress_axis_ = new QValueAxis;
  strain_stress_axis_->setTitleText(tr("piston stress [kPa]"));
  strain_stress_axis_->setLabelFormat("%.3g");
  strain_chart_->addAxis(strain_axis_, Qt::AlignBottom);
  strain_chart_->addAxis(strain_stress_axis_, Qt::AlignLeft);
  strain_chart_->addSeries(stress_strain_);
  stress_strain_->attachAxis(strain_axis_);
  stress_strain_->attachAxis(strain_stress_axis_);

  tabs_ = new QTabWidget(this);
  for (auto [chart, name] :
       {std::pair{number_chart_, tr("By number")}, std::pair{mass_chart_, tr("By mass")},
        std::pair{compaction_chart_, tr("Compaction")}}) {
    auto* view = new QChartView(chart, tabs_);
    view->setRenderHint(QPainter::Antialiasing);
    tabs_->addTab(view, name);
  }
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(summary_);
  layout->addWidget(tabs_, 1);

  for (auto [bars, fabric] : {std::pair{pf_number_, FabricClass::PrimaryFabric},
                              std::pair{lp_number_, FabricClass::LooseParticle},
                              std::pair{pf_mass_, FabricClass::PrimaryFabric},
                              std::pair{lp_mass_, FabricClass::LooseParticle}}) {
    const FabricClass f = fabric;
    connect(bars, &QBarSet::clicked, this,
            [this, f](int index) { emit intervalSelected(index, f); });
  }
}

QChart* ResultsPanel::makeBarChart(const QString& title, const QString& unit, QBarSet* pf,
                                   QBarSet* lp, QValueAxis** axis) {
  pf->setColor(qColour(render::kPrimaryFabricColour));
  lp->setColor(qColour(render::kLooseColour));
  auto* series = new QStackedBarSeries;
  series->append(pf);
  series->append(lp);
  auto* chart = new QChart;
  chart->setToolTip(title);
  chart->legend()->setAlignment(Qt::AlignRight);
  chart->addSeries(series);
  auto* categories = new QBarCategoryAxis;
  categories->setTitleText(tr("interval d [mm], coarsest left"));
  chart->addAxis(categories, Qt::AlignBottom);
  series->attachAxis(categories);
  *axis = new QValueAxis;
  (*axis)->setTitleText(unit);
  chart->addAxis(*axis, Qt::AlignLeft);
  series->attachAxis(*axis);
  return chart;
}

void ResultsPanel::showReport(const analysis::FabricReport* report) {
  for (QBarSet* s : {pf_number_, lp_number_, pf_mass_, lp_mass_}) s->remove(0, s->count());
  for (QChart* chart : {number_chart_, mass_chart_}) {
    auto* categories = qobject_cast<QBarCategoryAxis*>(chart->axes(Qt::Horizontal).first());
    categories->clear();
  }
  if (report == nullptr) {
    summary_->setText(tr("No analysis yet: run Analyse after a compaction."));
    return;
  }
  const analysis::FabricResult& f = report->fabric;
  QStringList names;
  double max_count = 0, max_mass = 0;
  for (const analysis::IntervalFabric& r : f.intervals) {
    names << QString::number(r.interval.d * 1e3, 'g', 3);
    pf_number_->append(static_cast<double>(r.pf_count));
    lp_number_->append(static_cast<double>(r.count - r.pf_count));
    pf_mass_->append(r.pf_mass * 1e3);
    lp_mass_->append((r.mass - r.pf_mass) * 1e3);
    max_count = std::max(max_count, static_cast<double>(r.count));
    max_mass = std::max(max_mass, r.mass * 1e3);
  }
  for (QChart* chart : {number_chart_, mass_chart_})
    qobject_cast<QBarCategoryAxis*>(chart->axes(Qt::Horizontal).first())->append(names);
  number_axis_->setRange(0, std::max(1.0, max_count * 1.05));
  mass_axis_->setRange(0, std::max(1e-6, max_mass * 1.05));
  QString zone = f.overlap.exists ? tr("overlapping zone %1-%2 mm (%3 % of the mass)")
                                        .arg(f.overlap.d_from * 1e3, 0, 'g', 3)
                                        .arg(f.overlap.d_to * 1e3, 0, 'g', 3)
                                        .arg(f.overlap.mass_percent, 0, 'f', 1)
                                  : tr("no overlapping zone");
  summary_->setText(tr("Primary fabric: %1 % by number, %2 % by mass (%3 of %4 particles, >= %5 "
                       "contacts above %6 N). Coordination number %7 (%8 without rattlers); "
                       "%9.")
                        .arg(100 * f.pfFractionNumber(), 0, 'f', 1)
                        .arg(100 * f.pfFractionMass(), 0, 'f', 1)
                        .arg(f.pf_count)
                        .arg(f.particles)
                        .arg(f.criterion.min_contacts)
                        .arg(f.forces.threshold, 0, 'g', 3)
                        .arg(f.coordination_number, 0, 'f', 2)
                        .arg(f.coordination_number_without_rattlers, 0, 'f', 2)
                        .arg(zone));
}

void ResultsPanel::startCompaction() {
  stress_->clear();
  kinetic_->clear();
  stress_strain_->clear();
  max_time_ = max_stress_ = max_kinetic_ = max_strain_ = 0;
  min_kinetic_ = 1e300;
  tabs_->setCurrentIndex(2);
}

void ResultsPanel::addCompactionSample(double time, double piston_stress, double kinetic_energy,
                                       double vertical_strain) {
  stress_->append(time * 1e3, piston_stress * 1e-3);
  stress_strain_->append(100 * vertical_strain, piston_stress * 1e-3);
  max_strain_ = std::max(max_strain_, 100 * vertical_strain);
  strain_axis_->setRange(0, std::max(max_strain_ * 1.05, 1e-6));
  max_time_ = std::max(max_time_, time * 1e3);
  max_stress_ = std::max(max_stress_, piston_stress * 1e-3);
  time_axis_->setRange(0, std::max(max_time_, 1e-6));
  stress_axis_->setRange(0, std::max(max_stress_ * 1.05, 1e-6));
  strain_stress_axis_->setRange(0, std::max(max_stress_ * 1.05, 1e-6));
  if (kinetic_energy > 0) {  // a log axis cannot show zero
    kinetic_->append(time * 1e3, kinetic_energy);
    min_kinetic_ = std::min(min_kinetic_, kinetic_energy);
    max_kinetic_ = std::max(max_kinetic_, kinetic_energy);
    kinetic_axis_->setRange(min_kinetic_ / 2, max_kinetic_ * 2);
  }
}

int ResultsPanel::compactionSamples() const { return stress_->count(); }

}  // namespace soilfabric::ui
