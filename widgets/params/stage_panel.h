#pragma once
// A stage's parameter panel, generated from its wb::StageDecl (DESIGN §2: one
// declaration per parameter): a slider and spin box with unit and range for
// Real/Integer (for a logScale() parameter a logarithmic slider and a spin box
// that steps relative to the value, issue 21 item 8), a check box for Boolean, a combo box for Choice, a line edit
// for Text, three spin boxes for a Vector3 and six (x, y, z, W, P, R) for a Matrix4 pose. Every change is validated
// through wb::validateParams; a valid set is emitted and remembered in QSettings, an invalid one shows its message in
// the panel's status line (never a dialog).
#include <QHash>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <nlohmann/json.hpp>

#include "algorithms/core/params.h"

class QCompleter;
class QLabel;
class QStringList;
class QSlider;

namespace wb {

class StagePanel : public QWidget {
  Q_OBJECT

 public:
  // `persist`: read and write the last-used values under QSettings "stagePanels/<type>/<key>".
  explicit StagePanel(const StageDecl& decl, QWidget* parent = nullptr, bool persist = true);

  const StageDecl& decl() const { return decl_; }
  // The last valid parameter set (every key present).
  const nlohmann::json& params() const { return params_; }
  // True when the editors' current values passed validation.
  bool isValid() const { return valid_; }

  // Sets one value (as a user edit would: validated, emitted, persisted when valid).
  void setValue(const std::string& key, const nlohmann::json& value);
  // Every parameter back to its declared default.
  void resetToDefaults();
  // Shows a whole parameter set at once (a saved preset): validated and
  // emitted once; keys it lacks keep their current values.
  void setParams(const nlohmann::json& params);
  // The slider of a Real/Integer parameter spans [lo, hi] (e.g. the cloud's
  // extent for pass-through limits, whose declared range is ±1e6 mm); a
  // logarithmic slider needs lo > 0.
  void setSliderRange(const std::string& key, double lo, double hi);
  // A Text parameter's editor offers these values in a drop-down (the arrow
  // at its end, or typing), e.g. the cloud's fields for pass-through; any
  // text may still be typed and is validated as before.
  void setSuggestions(const std::string& key, const QStringList& values);
  // The editor of `key` (QDoubleSpinBox, QSpinBox, QCheckBox, QComboBox or QLineEdit; for a Vector3 or
  // Matrix4 a widget holding its spin boxes "param_<key>_0" ...).
  QWidget* editor(const std::string& key) const;
  QSlider* slider(const std::string& key) const;

  // Parameters whose value belongs to the data, not to the method (issue 21
  // item 3): a range's limits, a box's corners and pose, a model's inlier
  // threshold. They are not remembered across sessions; the workbench sets
  // them from each new scan (setDataDefaults) unless the user set them for it.
  static bool followsData(const ParamDecl& p);
  // Values taken from the data: shown, validated and emitted as setParams
  // does, but not counted as the user's. A range's or box's lower end is
  // rounded down and its upper end up to what the editor shows, so that the
  // limits keep every point.
  void setDataDefaults(const nlohmann::json& values);
  // A new scan: no value is the user's any more.
  void forgetUserValues();
  // Whether the user set `key` (an editor, its slider, the histogram, the box
  // in the view, a preset) since forgetUserValues(). Changing a range's field
  // forgets its limits, unless the same change set them (a preset).
  bool userSet(const std::string& key) const;

  // The status line below the editors: counts and times, or an error in red.
  void setStatus(const QString& text, bool error = false);
  QString statusText() const;

 signals:
  // The current parameters as compact JSON, after each valid change.
  void paramsChanged(const QString& json);
  // The current editor values are invalid; `message` says why.
  void paramsInvalid(const QString& message);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  QObject* wheelGuard_ = nullptr;  // the wheel changes an editor only when it has the focus
  struct Row {
    const ParamDecl* decl = nullptr;
    QLabel* label = nullptr;
    QWidget* editor = nullptr;
    QSlider* slider = nullptr;
    double sliderLo = 0, sliderHi = 1;
    bool logSlider = false;  // a log-scale parameter: equal ratios along the slider
    QCompleter* completer = nullptr;
    bool userSet = false;  // see userSet()
    nlohmann::json exact;  // a Vector3's or Matrix4's value, unrounded by its spin boxes
  };
  void buildRow(const ParamDecl& p, int row);
  nlohmann::json editorValue(const Row& row) const;
  void showValue(Row& row, const nlohmann::json& value);
  bool showIfValid(Row& row, const nlohmann::json& value, QStringList& refused);
  void reportRefused(const QStringList& refused);
  static double sliderValue(const Row& row, int position);
  void syncSlider(Row& row);
  void onEdited();
  void noteUserValues(const nlohmann::json& before);
  void onPartEdited(Row& row, int part, double v);
  void retranslate();
  QString settingsKey(const ParamDecl& p) const;

  const StageDecl& decl_;
  bool persist_;
  bool updating_ = false;
  bool dataDefaulting_ = false;  // setDataDefaults is showing values: not the user's
  int sliderSource_ = -1;        // the row whose slider is setting its editor, which it then does not follow
  bool valid_ = true;
  nlohmann::json params_;
  std::vector<Row> rows_;
  QLabel* titleLabel_ = nullptr;
  QLabel* helpLabel_ = nullptr;
  QLabel* statusLabel_ = nullptr;
  QWidget* presetBar_ = nullptr;  // named presets (widgets/stage_presets.h)
};

}  // namespace wb
