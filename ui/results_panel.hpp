#pragma once
/// \file
/// Results of the analysis and of the running compaction: PF and LP per size interval by
/// number and by mass (stacked bars; clicking a bar highlights those particles in the 3D
/// view), the PF fractions, coordination number and overlapping zone, and the kinetic
/// energy and piston stress plotted live during compaction.

#include <QWidget>

#include <optional>

#include "analysis/fabric_report.hpp"
#include "model/particle_set.hpp"

class QLabel;
class QChart;
class QBarSet;
class QLineSeries;
class QValueAxis;
class QLogValueAxis;
class QTabWidget;

namespace soilfabric::ui {

class ResultsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ResultsPanel(QWidget* parent = nullptr);

  /// Shows the analysis `report` (null clears it).
  void showReport(const analysis::FabricReport* report);
  /// Clears the compaction plots for a new run.
  void startCompaction();
  /// Adds one point to the compaction plots: time (s), piston stress (Pa), kinetic energy
  /// (J), vertical strain (-).
  void addCompactionSample(double time, double piston_stress, double kinetic_energy,
                           double vertical_strain);

  QLabel* summaryLabel() const { return summary_; }
  /// Bars per interval, coarsest first (for tests).
  QBarSet* pfNumberBars() const { return pf_number_; }
  QBarSet* lpNumberBars() const { return lp_number_; }
  QBarSet* pfMassBars() const { return pf_mass_; }
  int compactionSamples() const;

 signals:
  /// A bar was clicked: interval `index` (0 coarsest) of class `fabric`.
  void intervalSelected(int index, soilfabric::FabricClass fabric);

 private:
  QChart* makeBarChart(const QString& title, const QString& unit, QBarSet* pf, QBarSet* lp,
                       QValueAxis** axis);

  QTabWidget* tabs_ = nullptr;
  QLabel* summary_ = nullptr;
  QBarSet *pf_number_ = nullptr, *lp_number_ = nullptr, *pf_mass_ = nullptr, *lp_mass_ = nullptr;
  QChart *number_chart_ = nullptr, *mass_chart_ = nullptr, *compaction_chart_ = nullptr,
         *strain_chart_ = nullptr;
  QLineSeries* stress_strain_ = nullptr;
  QValueAxis *strain_axis_ = nullptr, *strain_stress_axis_ = nullptr;
  double max_strain_ = 0;
  QValueAxis *number_axis_ = nullptr, *mass_axis_ = nullptr;
  QLineSeries *stress_ = nullptr, *kinetic_ = nullptr;
  QValueAxis *time_axis_ = nullptr, *stress_axis_ = nullptr;
  QLogValueAxis* kinetic_axis_ = nullptr;
  double max_time_ = 0, max_stress_ = 0, min_kinetic_ = 1e300, max_kinetic_ = 0;
};

}  // namespace soilfabric::ui
