#pragma once
/// \file
/// Editing a grading curve: a table of (diameter in mm, percent passing) points and its
/// chart on a logarithmic diameter axis, with live D10, D30, D60, Cu, Cc, the NG/WG class,
/// the equal-mass interval split and the empirical internal-stability verdicts. An invalid
/// curve is shown as invalid with the reason and never handed on. After packing, the
/// realised curve of the specimen is drawn beside the asked one.

#include <QWidget>

#include <optional>

#include "scene/scene.hpp"

class QComboBox;
class QLabel;
class QSpinBox;
class QTableWidget;
class QChart;
class QLineSeries;
class QScatterSeries;
class QLogValueAxis;
class QValueAxis;

namespace soilfabric {
struct ResultFile;
}

namespace soilfabric::ui {

class GsdEditor : public QWidget {
  Q_OBJECT
 public:
  explicit GsdEditor(QWidget* parent = nullptr);

  /// Shows `gsd` (replacing the points) for a specimen `specimen`.
  void setGsd(const GsdSection& gsd, const SpecimenSection& specimen);
  /// The edited curve, or nullopt while the table does not form a valid curve.
  std::optional<GsdSection> gsd() const { return valid_; }
  /// Why the curve is invalid (empty when valid).
  QString problem() const { return problem_; }

  /// Draws the realised grading of a packed specimen beside the asked one; null clears it.
  void showRealised(const ResultFile* specimen);
  /// Marks the overlapping zone (mm) on the chart; from >= to clears it.
  void showOverlapZone(double d_from_mm, double d_to_mm);

  /// Recomputes with another specimen (the particle counts depend on it).
  void setSpecimen(const SpecimenSection& specimen);

  QTableWidget* pointTable() const { return points_; }
  QTableWidget* intervalTable() const { return intervals_; }
  QLabel* summaryLabel() const { return summary_; }
  QSpinBox* intervalCount() const { return interval_count_; }
  QComboBox* presets() const { return presets_; }
  /// Moves sieve point `row` to (`d_mm`, `percent`), as dragging it on the chart does.
  void movePoint(int row, double d_mm, double percent);

 signals:
  /// The curve changed and is valid.
  void changed();

 private:
  void tableEdited();
  void addPoint();
  void removePoint();
  void recompute();
  void fillTable(const std::vector<GradingPoint>& points);

  QTableWidget* points_ = nullptr;
  QTableWidget* intervals_ = nullptr;
  QLabel* summary_ = nullptr;
  QLabel* criteria_ = nullptr;
  QSpinBox* interval_count_ = nullptr;
  QComboBox* presets_ = nullptr;
  QChart* chart_ = nullptr;
  QLineSeries* asked_ = nullptr;
  QScatterSeries* asked_points_ = nullptr;
  QLineSeries* realised_ = nullptr;
  QLineSeries* zone_ = nullptr;
  QLogValueAxis* x_axis_ = nullptr;
  QValueAxis* y_axis_ = nullptr;
  SpecimenSection specimen_;
  std::optional<GsdSection> valid_;
  QString problem_;
  bool filling_ = false;
};

}  // namespace soilfabric::ui
