#pragma once
// Named presets of one stage's panel (issue 3, item 1): the operator saves
// the current values under a name and picks a saved set from the combo box.
// They live in QSettings under "stagePresets/<type>/<name>" as JSON, beside
// the last-used values the panel keeps under "stagePanels/<type>/<key>".
#include <QString>
#include <QStringList>
#include <QWidget>

class QComboBox;
class QLabel;
class QToolButton;

namespace wb {

class StagePanel;

class StagePresetBar : public QWidget {
  Q_OBJECT

 public:
  explicit StagePresetBar(StagePanel* panel);

  // The saved names, sorted.
  QStringList presetNames() const;
  // Saves the panel's current (valid) values under `name`; false, with the
  // reason in the panel's status line, when the name is empty or the values invalid.
  bool savePreset(const QString& name);
  // Shows the preset `name` in the panel; false (status line) when it is
  // missing or no longer valid for the declaration (the values stay).
  bool applyPreset(const QString& name);
  bool deletePreset(const QString& name);

  QComboBox* combo() const { return combo_; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  QString group() const;
  void reload(const QString& select);
  void retranslate();

  StagePanel* panel_;
  QLabel* caption_ = nullptr;
  QComboBox* combo_ = nullptr;
  QToolButton* saveButton_ = nullptr;
  QToolButton* deleteButton_ = nullptr;
};

}  // namespace wb
