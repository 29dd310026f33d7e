#pragma once
/// \file
/// The scene's parameters other than the grading curve, as forms with units and tooltips:
/// specimen (container, porosity, density, seed, arrangement, fill), contact law, time and
/// stop, oedometer and fabric criterion. scene() checks the edits with the scene reader
/// itself, so the GUI refuses exactly what the CLI refuses, with the same message.

#include <QWidget>

#include <functional>
#include <optional>
#include <vector>

#include "scene/scene.hpp"

class QCheckBox;
class QComboBox;
class QLineEdit;
class QFormLayout;
class QLabel;
class QSpinBox;

namespace soilfabric::ui {

class ScenePanel : public QWidget {
  Q_OBJECT
 public:
  explicit ScenePanel(QWidget* parent = nullptr);

  /// Shows `scene`; keys without a field here are kept as they are.
  void setScene(const Scene& scene);
  /// The scene with the edits. Throws InputError naming the field (as in the scene file)
  /// if an edit is not a number or out of range.
  Scene scene() const;

  /// The field for scene key `key` (e.g. "specimen.porosity"), for tests; null if none.
  QLineEdit* field(const QString& key) const;
  QComboBox* arrangement() const { return arrangement_; }

 signals:
  /// Some field was edited.
  void edited();

 private:
  struct NumberField {
    QString key;  // scene-file key, for messages
    QLineEdit* edit;
    double scale;  // file value = shown value * scale
    std::function<double*(Scene&)> target;
  };
  /// A labelled line edit with its unit, named `key` (the scene key).
  QLineEdit* addField(QFormLayout* form, const QString& key, const QString& label,
                      const QString& unit, const QString& tip);
  QLineEdit* addNumber(QFormLayout* form, const QString& key, const QString& label,
                       const QString& unit, double scale, const QString& tip,
                       std::function<double*(Scene&)> target);
  /// A number that may be left blank (`blank` says what blank means, e.g. "auto").
  QLineEdit* addOptional(QFormLayout* form, const QString& key, const QString& label,
                         const QString& unit, double scale, const QString& tip,
                         const QString& blank,
                         std::function<std::optional<double>*(Scene&)> target);
  struct OptionalField {
    QString key;
    QLineEdit* edit;
    double scale;
    std::function<std::optional<double>*(Scene&)> target;
  };
  std::vector<OptionalField> optionals_;
  QCheckBox *tension_ = nullptr, *dt_warn_ = nullptr, *densify_ = nullptr;
  QLineEdit* stages_ = nullptr;  // comma-separated kPa

  Scene base_;
  std::vector<NumberField> numbers_;
  void showShape();             // the size fields and their label for the chosen container shape
  QComboBox* shape_ = nullptr;  // box or cylinder
  QLabel* size_label_ = nullptr;
  // Box: x, y, z edges; cylinder: diameter (x) and height (z), y hidden. mm.
  QLineEdit *box_x_ = nullptr, *box_y_ = nullptr, *box_z_ = nullptr;
  QComboBox *arrangement_ = nullptr, *fill_ = nullptr, *mode_ = nullptr, *loading_ = nullptr;
  QSpinBox *seed_ = nullptr, *min_contacts_ = nullptr;
};

}  // namespace soilfabric::ui
