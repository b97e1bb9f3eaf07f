#include "widgets/params/stage_presets.h"

#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSettings>
#include <QToolButton>
#include <algorithm>

#include "widgets/params/stage_panel.h"

namespace wb {

StagePresetBar::StagePresetBar(StagePanel* panel) : QWidget(panel), panel_(panel) {
  setObjectName(QStringLiteral("presetBar"));
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  caption_ = new QLabel(this);
  combo_ = new QComboBox(this);
  combo_->setObjectName(QStringLiteral("presetCombo"));
  // Editable: the operator types the name to save under in the same box.
  combo_->setEditable(true);
  combo_->setInsertPolicy(QComboBox::NoInsert);
  combo_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  combo_->setMinimumWidth(140);
  saveButton_ = new QToolButton(this);
  saveButton_->setObjectName(QStringLiteral("savePresetButton"));
  deleteButton_ = new QToolButton(this);
  deleteButton_->setObjectName(QStringLiteral("deletePresetButton"));
  row->addWidget(caption_);
  row->addWidget(combo_, 1);
  row->addWidget(saveButton_);
  row->addWidget(deleteButton_);

  connect(saveButton_, &QToolButton::clicked, this, [this] { savePreset(combo_->currentText()); });
  connect(deleteButton_, &QToolButton::clicked, this, [this] { deletePreset(combo_->currentText()); });
  // Picking a name from the list (mouse or arrow keys) applies it; typing does not.
  connect(combo_, qOverload<int>(&QComboBox::activated), this, [this](int index) {
    if (index >= 0) applyPreset(combo_->itemText(index));
  });
  reload(QString());
  retranslate();
}

QString StagePresetBar::group() const {
  return QStringLiteral("stagePresets/") + QString::fromStdString(panel_->decl().type);
}

QStringList StagePresetBar::presetNames() const {
  QSettings settings;
  settings.beginGroup(group());
  QStringList names = settings.childKeys();
  std::sort(names.begin(), names.end(), [](const QString& a, const QString& b) { return a.localeAwareCompare(b) < 0; });
  return names;
}

void StagePresetBar::reload(const QString& select) {
  const QSignalBlocker block(combo_);
  combo_->clear();
  combo_->addItems(presetNames());
  const int index = combo_->findText(select);
  combo_->setCurrentIndex(index);
  if (index < 0) combo_->setEditText(select);
  deleteButton_->setEnabled(combo_->count() > 0);
}

bool StagePresetBar::savePreset(const QString& given) {
  const QString name = given.trimmed();
  // '/' and '\' would make QSettings groups of the name.
  if (name.isEmpty() || name.contains('/') || name.contains('\\')) {
    panel_->setStatus(tr("Type a name for the preset (without / or \\) in the preset box, then Save."), true);
    return false;
  }
  if (!panel_->isValid()) {
    panel_->setStatus(tr("The values are not valid; the preset \"%1\" was not saved.").arg(name), true);
    return false;
  }
  QSettings settings;
  settings.setValue(group() + QLatin1Char('/') + name, QString::fromStdString(panel_->params().dump()));
  reload(name);
  panel_->setStatus(tr("Saved the preset \"%1\".").arg(name));
  return true;
}

bool StagePresetBar::applyPreset(const QString& name) {
  const QString text = QSettings().value(group() + QLatin1Char('/') + name).toString();
  const auto stored = nlohmann::json::parse(text.toStdString(), nullptr, false);
  nlohmann::json params;
  try {
    if (text.isEmpty() || stored.is_discarded() || !stored.is_object())
      throw std::runtime_error(tr("it is missing or not a JSON object").toStdString());
    // A preset saved by an older version may no longer fit the declaration: say so, change nothing.
    params = validateParams(panel_->decl(), stored, tr("preset \"%1\"").arg(name).toStdString());
  } catch (const std::exception& e) {
    panel_->setStatus(tr("The preset \"%1\" cannot be used: %2").arg(name, QString::fromStdString(e.what())), true);
    return false;
  }
  panel_->setParams(params);
  panel_->setStatus(tr("Preset \"%1\"").arg(name));
  return true;
}

bool StagePresetBar::deletePreset(const QString& name) {
  QSettings settings;
  const QString key = group() + QLatin1Char('/') + name.trimmed();
  if (name.trimmed().isEmpty() || !settings.contains(key)) return false;
  settings.remove(key);
  reload(QString());
  panel_->setStatus(tr("Deleted the preset \"%1\".").arg(name.trimmed()));
  return true;
}

void StagePresetBar::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

void StagePresetBar::retranslate() {
  caption_->setText(tr("Preset:"));
  combo_->lineEdit()->setPlaceholderText(tr("name"));
  combo_->setToolTip(tr("Pick a saved preset, or type a name and press Save to keep the current values."));
  saveButton_->setText(tr("Save"));
  deleteButton_->setText(tr("Delete"));
  deleteButton_->setToolTip(tr("Deletes the preset named in the box."));
}

}  // namespace wb
