#pragma once
/// \file
/// The SoilFabric main window. For now it opens a scene and shows its grading: the
/// characteristic sizes and the equal-mass interval table with particle counts.

#include <QMainWindow>
#include <QString>

#include "scene/scene.hpp"

class QLabel;
class QTableWidget;

namespace soilfabric::ui {

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  /// Starts with the built-in default scene.
  explicit MainWindow(QWidget* parent = nullptr);

  /// Loads the scene file at `path`. On failure keeps the current scene, returns false
  /// and puts the reason (naming the field) in `error`.
  bool openScene(const QString& path, QString* error);
  /// Shows `scene` (named `name` in the title).
  void showScene(const Scene& scene, const QString& name);

  /// The widgets tests look at.
  QTableWidget* intervalTable() const { return table_; }
  QLabel* summaryLabel() const { return summary_; }

 private:
  void openSceneDialog();
  void showAbout();

  QTableWidget* table_ = nullptr;
  QLabel* summary_ = nullptr;
};

}  // namespace soilfabric::ui
