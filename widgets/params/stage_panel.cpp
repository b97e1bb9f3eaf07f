#include "widgets/params/stage_panel.h"

#include <QAction>
#include <QActionGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QCompleter>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPainter>
#include <QPixmap>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QStringList>
#include <QStringListModel>
#include <QStyle>
#include <QStyleOption>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "algorithms/core/error.h"
#include "algorithms/core/pose_convention.h"
#include "widgets/decimal_spin_box.h"
#include "widgets/message_label.h"
#include "widgets/params/stage_presets.h"

namespace wb {

namespace {

constexpr int kSliderSteps = 1000;
// Spin boxes cannot hold infinities; declared ranges this wide are "unbounded".
constexpr double kSpinLimit = 1e9;

// Stage and parameter labels and help are QT_TRANSLATE_NOOP(WB_PARAM_SCOPE, ...) in the stage
// declarations. Not named tr(): inside StagePanel the class's own tr() (context "wb::StagePanel")
// would hide it.
QString paramText(const char* text) { return QCoreApplication::translate(WB_PARAM_SCOPE, text); }

int decimalsFor(const ParamDecl& p) {
  // A log-scale value: two digits below the slider's low end's first one (0.01 mm: 0.0035 settable).
  if (p.isLogScale()) return std::clamp(int(std::ceil(-std::log10(p.log_lo))) + 2, 0, 6);
  if (p.step <= 0) return 3;
  return std::clamp(int(std::ceil(-std::log10(p.step))) + 1, 0, 6);
}

// The largest of 1, 2 and 5 times a power of ten that is at most x (x > 0).
double oneTwoFiveBelow(double x) {
  const double e = std::floor(std::log10(x) + 1e-9);
  const double unit = std::pow(10.0, e), m = x / unit;
  return (m >= 5 - 1e-9 ? 5 : m >= 2 - 1e-9 ? 2 : 1) * unit;
}

// `v` rounded to two significant digits (a log slider's position as a value one would type).
double twoDigits(double v) {
  if (!(v > 0)) return v;
  const double unit = std::pow(10.0, std::floor(std::log10(v) + 1e-9) - 1);
  return std::round(v / unit) * unit;
}

// The spin box of a log-scale parameter: each step is a 1-2-5 step of about a
// tenth of the value (0.06 -> 0.065, 1 -> 1.1, 20 -> 22), landing on a multiple
// of that step; a step towards zero takes the step of the value just below,
// so that 0.1 goes down to 0.095 and back up to 0.1. Never finer than the last
// decimal. The text drops trailing zeros ("0.06 mm", "1 mm") and, like the
// base class, is written and read in the widget's locale ("0,035 mm" in German).
class ScaleSpinBox : public DecimalSpinBox {
 public:
  using DecimalSpinBox::DecimalSpinBox;

  static double stepFrom(double v, int direction, int decimals) {
    const double finest = std::pow(10.0, -decimals);
    const double a = std::fabs(v) / (direction * v < 0 ? 1.01 : 1.0);  // towards zero: the step below
    const double s = a > 0 ? std::max(finest, oneTwoFiveBelow(a / 10)) : finest;
    const double k = v / s;
    const double n = direction > 0 ? std::floor(k + 1e-6) + 1 : std::ceil(k - 1e-6) - 1;
    return n * s;
  }

  void stepBy(int steps) override {
    interpretText();  // a typed value not yet taken (keyboard tracking is off) is where the step starts
    double v = value();
    for (int k = 0; k < std::abs(steps); ++k) v = stepFrom(v, steps > 0 ? 1 : -1, decimals());
    setValue(std::clamp(v, minimum(), maximum()));
    selectAll();
  }

  QString textFromValue(double value) const override {
    QString text = QDoubleSpinBox::textFromValue(value);
    const QString point = locale().decimalPoint();
    if (decimals() > 0 && text.contains(point)) {
      while (text.endsWith(locale().zeroDigit())) text.chop(1);
      if (text.endsWith(point)) text.chop(point.size());
    }
    return text;
  }
};

// The wheel over an editor that does not have the focus scrolls the panel
// (its scroll area) instead of changing the value (issue 21 item 4: scrolling
// the panel turned a seed from 1 to 28 and re-ran the preview). The editors
// take the focus by click or Tab only, not by the wheel.
class WheelOnlyWhenFocused : public QObject {
 public:
  using QObject::QObject;
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() != QEvent::Wheel) return false;
    auto* w = qobject_cast<QWidget*>(watched);
    if (!w || w->hasFocus() || !w->parentWidget()) return false;
    // Up the parents until one takes it (the scroll area's viewport): Qt does
    // not pass on a wheel event sent from code, so this walks as it would.
    for (QWidget* p = w->parentWidget(); p; p = p->parentWidget()) {
      event->ignore();
      QCoreApplication::sendEvent(p, event);
      if (event->isAccepted() || p->isWindow()) break;
    }
    return true;
  }
};

void guardWheel(QWidget* editor, QObject* guard) {
  editor->setFocusPolicy(Qt::StrongFocus);
  editor->installEventFilter(guard);
}

// A Vector3's or a pose's number editor: the declared unit and decimals, no keyboard tracking.
DecimalSpinBox* partSpinBox(QWidget* parent, int decimals, double lo, double hi, double step, const QString& unit) {
  auto* spin = new DecimalSpinBox(parent);
  spin->setDecimals(decimals);
  spin->setRange(lo, hi);
  spin->setSingleStep(step);
  spin->setKeyboardTracking(false);
  if (!unit.isEmpty()) spin->setSuffix(QStringLiteral(" ") + unit);
  return spin;
}

// A rigid 4x4 as x, y, z (mm) and the rpy angles W, P, R (R = Rz(R)·Ry(P)·Rx(W), degrees):
// poseToValues' convention, as a teach pendant shows it. False for a value that is no rigid transform.
bool poseParts(const nlohmann::json& value, std::vector<double>& parts) {
  try {
    std::vector<double> m;
    for (const auto& r : value)
      for (const auto& x : r) m.push_back(x.get<double>());
    parts = poseToValues(poseFromValues(m, PoseConvention::Matrix, "the pose editor"), PoseConvention::Rpy);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

StagePanel::StagePanel(const StageDecl& decl, QWidget* parent, bool persist)
    : QWidget(parent), decl_(decl), persist_(persist) {
  updating_ = true;  // setRange and friends emit valueChanged while the rows are built
  setObjectName(QStringLiteral("stagePanel_") + QString::fromStdString(decl.type));
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  titleLabel_ = new QLabel(this);
  titleLabel_->setObjectName(QStringLiteral("stageTitle"));
  QFont bold = titleLabel_->font();
  bold.setBold(true);
  titleLabel_->setFont(bold);
  helpLabel_ = new QLabel(this);
  helpLabel_->setWordWrap(true);
  outer->addWidget(titleLabel_);
  outer->addWidget(helpLabel_);
  auto* grid = new QGridLayout;
  grid->setColumnStretch(1, 1);
  outer->addLayout(grid);
  rows_.reserve(decl.params.size());
  for (const ParamDecl& p : decl.params) buildRow(p, int(rows_.size()));
  // Presets live in QSettings beside the last-used values, so only a persisting panel offers them.
  if (persist_) {
    presetBar_ = new StagePresetBar(this);
    outer->addWidget(presetBar_);
  }
  statusLabel_ = new QLabel(this);
  statusLabel_->setObjectName(QStringLiteral("stageStatus"));
  statusLabel_->setWordWrap(true);
  statusLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  outer->addWidget(statusLabel_);

  // Last-used values; anything that no longer validates falls back to the default.
  nlohmann::json start = decl.defaults();
  if (persist_) {
    QSettings settings;
    for (const ParamDecl& p : decl.params) {
      if (followsData(p)) continue;  // the last scan's limits are not this one's
      const QString stored = settings.value(settingsKey(p)).toString();
      if (stored.isEmpty()) continue;
      const auto value = nlohmann::json::parse(stored.toStdString(), nullptr, false);
      if (value.is_discarded()) continue;
      nlohmann::json candidate = start;
      candidate[p.key] = value;
      try {
        start = validateParams(decl, candidate, "settings");
      } catch (const std::exception&) {
      }
    }
  }
  params_ = validateParams(decl, start, "defaults");
  for (Row& row : rows_) showValue(row, params_[row.decl->key]);
  updating_ = false;
  retranslate();
}

QString StagePanel::settingsKey(const ParamDecl& p) const {
  return QStringLiteral("stagePanels/%1/%2").arg(QString::fromStdString(decl_.type), QString::fromStdString(p.key));
}

void StagePanel::buildRow(const ParamDecl& p, int index) {
  auto* grid = static_cast<QGridLayout*>(static_cast<QVBoxLayout*>(layout())->itemAt(2)->layout());
  Row row;
  row.decl = &p;
  row.label = new QLabel(this);
  const QString name = QString::fromStdString(p.key);
  QWidget* editor = nullptr;
  const double lo = std::max(p.min, -kSpinLimit), hi = std::min(p.max, kSpinLimit);
  switch (p.type) {
    case ParamType::Real: {
      auto* spin = p.isLogScale() ? new ScaleSpinBox(this) : new DecimalSpinBox(this);
      spin->setDecimals(decimalsFor(p));
      spin->setRange(lo, hi);
      spin->setSingleStep(p.step > 0 ? p.step : 0.1);
      spin->setKeyboardTracking(false);
      if (!p.unit.empty()) spin->setSuffix(QStringLiteral(" ") + QString::fromStdString(p.unit));
      connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] { onEdited(); });
      editor = spin;
      break;
    }
    case ParamType::Integer: {
      auto* spin = new QSpinBox(this);
      spin->setRange(int(std::max(lo, -2147483647.0)), int(std::min(hi, 2147483647.0)));
      spin->setSingleStep(p.step >= 1 ? int(p.step) : 1);
      spin->setKeyboardTracking(false);
      if (!p.unit.empty()) spin->setSuffix(QStringLiteral(" ") + QString::fromStdString(p.unit));
      connect(spin, qOverload<int>(&QSpinBox::valueChanged), this, [this] { onEdited(); });
      editor = spin;
      break;
    }
    case ParamType::Boolean: {
      auto* box = new QCheckBox(this);
      connect(box, &QCheckBox::toggled, this, [this] { onEdited(); });
      editor = box;
      break;
    }
    case ParamType::Choice: {
      auto* combo = new QComboBox(this);
      for (std::size_t i = 0; i < p.choices.size(); ++i) {
        const QString value = QString::fromStdString(p.choices[i]);
        combo->addItem(i < p.choice_labels.size() ? paramText(p.choice_labels[i]) : value, value);
        if (i < p.choice_help.size()) combo->setItemData(int(i), paramText(p.choice_help[i]), Qt::ToolTipRole);
      }
      connect(combo, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { onEdited(); });
      editor = combo;
      break;
    }
    case ParamType::Text: {
      auto* edit = new QLineEdit(this);
      connect(edit, &QLineEdit::editingFinished, this, [this] { onEdited(); });
      editor = edit;
      break;
    }
    case ParamType::Vector3:
    case ParamType::Matrix4: {
      // Issue 21 item 10: a number editor per component (x, y, z; a pose's x, y, z and W, P, R), not a line of
      // JSON. The value itself is kept exact in the row (a box pose from the view or a session is not rounded to
      // what the spin boxes show); an edit replaces only the component edited.
      editor = new QWidget(this);
      auto* parts = new QGridLayout(editor);
      parts->setContentsMargins(0, 0, 0, 0);
      parts->setHorizontalSpacing(4);
      const bool pose = p.type == ParamType::Matrix4;
      const QString unit = QString::fromStdString(p.unit);
      const int count = pose ? 6 : 3;
      for (int k = 0; k < count; ++k) {
        const bool angle = pose && k >= 3;
        DecimalSpinBox* spin = angle ? partSpinBox(editor, 3, -180, 180, 1, QStringLiteral("\u00B0"))
                                     : partSpinBox(editor, decimalsFor(p), pose ? -kMaxPoseTranslationMm : lo,
                                                   pose ? kMaxPoseTranslationMm : hi, p.step > 0 ? p.step : 0.1, unit);
        if (angle) spin->setWrapping(true);
        spin->setObjectName(QStringLiteral("param_%1_%2").arg(name).arg(k));
        parts->addWidget(spin, k / 3, k % 3);
        connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
                [this, index, k](double v) { onPartEdited(rows_[std::size_t(index)], k, v); });
      }
      editor->setFocusProxy(parts->itemAt(0)->widget());
      break;
    }
  }
  editor->setObjectName(QStringLiteral("param_") + name);
  row.editor = editor;
  if (!wheelGuard_) wheelGuard_ = new WheelOnlyWhenFocused(this);
  if (p.type == ParamType::Vector3 || p.type == ParamType::Matrix4) {
    for (auto* spin : editor->findChildren<QDoubleSpinBox*>()) guardWheel(spin, wheelGuard_);
  } else if (p.type != ParamType::Boolean && p.type != ParamType::Text) {
    guardWheel(editor, wheelGuard_);
  }
  if (p.type == ParamType::Real || p.type == ParamType::Integer) {
    row.slider = new QSlider(Qt::Horizontal, this);
    row.slider->setObjectName(QStringLiteral("slider_") + name);
    row.slider->setRange(0, kSliderSteps);
    guardWheel(row.slider, wheelGuard_);
    if (p.isLogScale()) {
      // Equal ratios along the slider: a key is about x1.1, a page about x2.
      row.logSlider = true;
      row.sliderLo = p.log_lo;
      row.sliderHi = p.log_hi;
      const double decades = std::log10(p.log_hi / p.log_lo);
      row.slider->setSingleStep(std::max(1, int(std::lround(kSliderSteps * std::log10(1.1) / decades))));
      row.slider->setPageStep(std::max(1, int(std::lround(kSliderSteps * std::log10(2.0) / decades))));
    } else {
      // Unbounded ranges get a slider over a modest span until setSliderRange narrows it.
      row.sliderLo = std::isfinite(p.min) && p.min > -1e5 ? p.min : -1000;
      row.sliderHi = std::isfinite(p.max) && p.max < 1e5 ? p.max : std::max(row.sliderLo + 1, 1000.0);
    }
    connect(row.slider, &QSlider::valueChanged, this, [this, index](int position) {
      if (updating_) return;
      Row& r = rows_[std::size_t(index)];
      const double v = sliderValue(r, position);
      // The value follows the slider, not the slider the value: rounding the value
      // (two digits, a whole number) must not pull the handle back under the mouse
      // or undo a key press.
      sliderSource_ = index;
      if (auto* d = qobject_cast<QDoubleSpinBox*>(r.editor)) d->setValue(v);
      if (auto* s = qobject_cast<QSpinBox*>(r.editor)) s->setValue(int(std::lround(v)));
      sliderSource_ = -1;
    });
    grid->addWidget(row.label, 2 * index, 0);
    grid->addWidget(editor, 2 * index, 1);
    grid->addWidget(row.slider, 2 * index + 1, 0, 1, 2);
  } else if (p.type == ParamType::Vector3 || p.type == ParamType::Matrix4) {
    // The components under their label, over the panel's width.
    grid->addWidget(row.label, 2 * index, 0, 1, 2);
    grid->addWidget(editor, 2 * index + 1, 0, 1, 2);
  } else {
    grid->addWidget(row.label, 2 * index, 0);
    grid->addWidget(editor, 2 * index, 1);
  }
  rows_.push_back(row);
}

nlohmann::json StagePanel::editorValue(const Row& row) const {
  const ParamDecl& p = *row.decl;
  switch (p.type) {
    case ParamType::Real:
      return static_cast<QDoubleSpinBox*>(row.editor)->value();
    case ParamType::Integer:
      return static_cast<QSpinBox*>(row.editor)->value();
    case ParamType::Boolean:
      return static_cast<QCheckBox*>(row.editor)->isChecked();
    case ParamType::Choice:
      return static_cast<QComboBox*>(row.editor)->currentData().toString().toStdString();
    case ParamType::Text:
      return static_cast<QLineEdit*>(row.editor)->text().trimmed().toStdString();
    case ParamType::Vector3:
    case ParamType::Matrix4:
      return row.exact;
  }
  return nullptr;
}

void StagePanel::showValue(Row& row, const nlohmann::json& value) {
  const ParamDecl& p = *row.decl;
  switch (p.type) {
    case ParamType::Real:
      static_cast<QDoubleSpinBox*>(row.editor)->setValue(value.get<double>());
      break;
    case ParamType::Integer:
      static_cast<QSpinBox*>(row.editor)->setValue(value.get<int>());
      break;
    case ParamType::Boolean:
      static_cast<QCheckBox*>(row.editor)->setChecked(value.get<bool>());
      break;
    case ParamType::Choice: {
      auto* combo = static_cast<QComboBox*>(row.editor);
      combo->setCurrentIndex(std::max(0, combo->findData(QString::fromStdString(value.get<std::string>()))));
      break;
    }
    case ParamType::Text:
      static_cast<QLineEdit*>(row.editor)->setText(QString::fromStdString(value.get<std::string>()));
      break;
    case ParamType::Vector3:
    case ParamType::Matrix4: {
      std::vector<double> parts;
      if (p.type == ParamType::Vector3) {
        if (!value.is_array() || value.size() != 3) throw std::invalid_argument("not a vector3");
        for (const auto& x : value) parts.push_back(x.get<double>());
      } else if (!value.is_array() || !poseParts(value, parts)) {
        // Not rigid: kept as given, so that validation names the problem in the status line.
        parts.clear();
      }
      row.exact = value;
      const auto spins = row.editor->findChildren<QDoubleSpinBox*>();
      const bool was = updating_;
      updating_ = true;
      for (std::size_t k = 0; k < parts.size() && k < std::size_t(spins.size()); ++k) {
        spins[int(k)]->setValue(parts[k]);
      }
      updating_ = was;
      break;
    }
  }
  syncSlider(row);
}

void StagePanel::onPartEdited(Row& row, int part, double v) {
  if (updating_) return;
  if (row.decl->type == ParamType::Vector3) {
    nlohmann::json value = row.exact.is_array() && row.exact.size() == 3 ? row.exact : nlohmann::json::array({0, 0, 0});
    value[std::size_t(part)] = v;
    row.exact = value;
  } else {
    std::vector<double> parts;
    if (!poseParts(row.exact, parts)) {
      // The shown values stand for the pose (a pose that was not rigid is replaced by them).
      for (auto* spin : row.editor->findChildren<QDoubleSpinBox*>()) parts.push_back(spin->value());
    }
    parts[std::size_t(part)] = v;
    const Eigen::Matrix4d m = poseFromValues(parts, PoseConvention::Rpy, "the pose editor").matrix();
    nlohmann::json value = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) value.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
    row.exact = value;
  }
  onEdited();
}

double StagePanel::sliderValue(const Row& row, int position) {
  const double t = double(position) / kSliderSteps;
  if (row.logSlider) return twoDigits(row.sliderLo * std::pow(row.sliderHi / row.sliderLo, t));
  return row.sliderLo + (row.sliderHi - row.sliderLo) * t;
}

void StagePanel::syncSlider(Row& row) {
  if (!row.slider) return;
  double v = 0;
  if (auto* d = qobject_cast<QDoubleSpinBox*>(row.editor)) v = d->value();
  if (auto* s = qobject_cast<QSpinBox*>(row.editor)) v = s->value();
  const double t = row.logSlider ? (v > 0 ? std::log(v / row.sliderLo) / std::log(row.sliderHi / row.sliderLo) : 0.0)
                                 : (v - row.sliderLo) / std::max(1e-12, row.sliderHi - row.sliderLo);
  const bool was = updating_;
  updating_ = true;
  row.slider->setValue(int(std::lround(std::clamp(t, 0.0, 1.0) * kSliderSteps)));
  updating_ = was;
}

void StagePanel::onEdited() {
  if (updating_) return;
  for (std::size_t i = 0; i < rows_.size(); ++i)
    if (int(i) != sliderSource_) syncSlider(rows_[i]);
  nlohmann::json given = nlohmann::json::object();
  const nlohmann::json before = params_;
  try {
    for (const Row& row : rows_) given[row.decl->key] = editorValue(row);
    params_ = validateParams(decl_, given, paramText(decl_.label).toStdString());
  } catch (const std::exception& e) {
    valid_ = false;
    setStatus(QString::fromStdString(e.what()), true);
    emit paramsInvalid(QString::fromStdString(e.what()));
    return;
  }
  valid_ = true;
  noteUserValues(before);
  if (persist_) {
    QSettings settings;
    for (const ParamDecl& p : decl_.params)
      if (!followsData(p)) settings.setValue(settingsKey(p), QString::fromStdString(params_[p.key].dump()));
  }
  emit paramsChanged(QString::fromStdString(params_.dump()));
}

void StagePanel::setValue(const std::string& key, const nlohmann::json& value) {
  for (Row& row : rows_) {
    if (row.decl->key != key) continue;
    updating_ = true;
    QStringList refused;
    showIfValid(row, value, refused);
    updating_ = false;
    onEdited();
    reportRefused(refused);
    return;
  }
}

void StagePanel::resetToDefaults() {
  updating_ = true;
  const nlohmann::json d = decl_.defaults();
  for (Row& row : rows_) showValue(row, d[row.decl->key]);
  updating_ = false;
  onEdited();
}

void StagePanel::setParams(const nlohmann::json& params) {
  updating_ = true;
  QStringList refused;
  for (Row& row : rows_)
    if (params.contains(row.decl->key)) showIfValid(row, params[row.decl->key], refused);
  updating_ = false;
  onEdited();
  reportRefused(refused);
}

// A value of the wrong type (a preset, session or recipe saying "abc" for a
// number) cannot be shown: the editor keeps its value and the reason goes to
// the status line, so that the value never vanishes without a word. Values of
// the right type out of range are shown and flagged by onEdited's validation.
bool StagePanel::showIfValid(Row& row, const nlohmann::json& value, QStringList& refused) {
  try {
    showValue(row, value);
    return true;
  } catch (const std::exception&) {
    refused << tr("%1 = %2 is not a %3")
                   .arg(paramText(row.decl->label), QString::fromStdString(value.dump()),
                        QString::fromUtf8(paramTypeName(row.decl->type)));
    return false;
  }
}

void StagePanel::reportRefused(const QStringList& refused) {
  if (!refused.isEmpty())
    setStatus(tr("Not applied, kept the previous value: %1").arg(refused.join(QStringLiteral("; "))), true);
}

bool StagePanel::followsData(const ParamDecl& p) {
  switch (p.role) {
    case ParamRole::RangeMin:
    case ParamRole::RangeMax:
    case ParamRole::BoxMin:
    case ParamRole::BoxMax:
    case ParamRole::BoxPose:
    case ParamRole::InlierThreshold:
      return true;
    case ParamRole::None:
    case ParamRole::RangeField:
      return false;
  }
  return false;
}

void StagePanel::noteUserValues(const nlohmann::json& before) {
  bool fieldChanged = false;
  for (const Row& row : rows_)
    if (row.decl->role == ParamRole::RangeField &&
        before.value(row.decl->key, nlohmann::json()) != params_[row.decl->key])
      fieldChanged = true;
  for (Row& row : rows_) {
    if (!followsData(*row.decl)) continue;
    const std::string& key = row.decl->key;
    if (before.value(key, nlohmann::json()) != params_[key])
      row.userSet = !dataDefaulting_;
    else if (fieldChanged && (row.decl->role == ParamRole::RangeMin || row.decl->role == ParamRole::RangeMax))
      row.userSet = false;  // limits of the field before
  }
}

void StagePanel::setDataDefaults(const nlohmann::json& values) {
  nlohmann::json shown = values;
  for (const Row& row : rows_) {
    const std::string& key = row.decl->key;
    if (!shown.contains(key)) continue;
    const ParamRole role = row.decl->role;
    const bool lower = role == ParamRole::RangeMin || role == ParamRole::BoxMin,
               upper = role == ParamRole::RangeMax || role == ParamRole::BoxMax;
    if (!lower && !upper) continue;
    // Outwards to what the editor can show: a spin box rounds to its decimals.
    const double unit = std::pow(10.0, -decimalsFor(*row.decl));
    auto outwards = [&](double v) { return (lower ? std::floor(v / unit) : std::ceil(v / unit)) * unit; };
    if (shown[key].is_number()) {
      shown[key] = outwards(shown[key].get<double>());
    } else if (shown[key].is_array()) {
      for (auto& x : shown[key])
        if (x.is_number()) x = outwards(x.get<double>());
    }
  }
  dataDefaulting_ = true;
  setParams(shown);
  dataDefaulting_ = false;
  for (Row& row : rows_)
    if (shown.contains(row.decl->key)) row.userSet = false;
}

void StagePanel::forgetUserValues() {
  for (Row& row : rows_) row.userSet = false;
}

bool StagePanel::userSet(const std::string& key) const {
  for (const Row& row : rows_)
    if (row.decl->key == key) return row.userSet;
  return false;
}

void StagePanel::setSliderRange(const std::string& key, double lo, double hi) {
  for (Row& row : rows_) {
    if (row.decl->key != key || !row.slider || !(hi > lo) || (row.logSlider && !(lo > 0))) continue;
    row.sliderLo = lo;
    row.sliderHi = hi;
    syncSlider(row);
  }
}

void StagePanel::setSuggestions(const std::string& key, const QStringList& values) {
  for (Row& row : rows_) {
    if (row.decl->key != key || row.decl->type != ParamType::Text) continue;
    auto* edit = static_cast<QLineEdit*>(row.editor);
    if (!row.completer) {
      // Typing completes inline; the arrow at the end opens the whole list.
      row.completer = new QCompleter(new QStringListModel(edit), edit);
      row.completer->setCaseSensitivity(Qt::CaseInsensitive);
      row.completer->setCompletionMode(QCompleter::InlineCompletion);
      edit->setCompleter(row.completer);
      // The arrow of a combo box, drawn by the style, so that it reads as "a list".
      QPixmap arrow(16, 16);
      arrow.fill(Qt::transparent);
      {
        QPainter painter(&arrow);
        QStyleOption option;
        option.initFrom(edit);
        option.rect = arrow.rect();
        style()->drawPrimitive(QStyle::PE_IndicatorArrowDown, &option, &painter, edit);
      }
      QAction* open = edit->addAction(QIcon(arrow), QLineEdit::TrailingPosition);
      open->setObjectName(QStringLiteral("suggestions_") + QString::fromStdString(key));
      open->setToolTip(tr("Choose from the list"));
      QCompleter* completer = row.completer;
      connect(open, &QAction::triggered, edit, [this, edit, completer] {
        auto* menu = new QMenu(edit);
        menu->setObjectName(QStringLiteral("suggestionsMenu"));
        menu->setAttribute(Qt::WA_DeleteOnClose);
        // One value of the list: an exclusive group, drawn as radio buttons, not check boxes.
        auto* group = new QActionGroup(menu);
        group->setExclusive(true);
        for (const QString& v : static_cast<QStringListModel*>(completer->model())->stringList()) {
          QAction* pick = menu->addAction(v);
          pick->setCheckable(true);
          pick->setActionGroup(group);
          pick->setChecked(v == edit->text());
          connect(pick, &QAction::triggered, this, [this, edit, v] {
            edit->setText(v);
            onEdited();
          });
        }
        menu->popup(edit->mapToGlobal(QPoint(0, edit->height())));
      });
    }
    static_cast<QStringListModel*>(row.completer->model())->setStringList(values);
  }
}

QWidget* StagePanel::editor(const std::string& key) const {
  for (const Row& row : rows_)
    if (row.decl->key == key) return row.editor;
  return nullptr;
}

QSlider* StagePanel::slider(const std::string& key) const {
  for (const Row& row : rows_)
    if (row.decl->key == key) return row.slider;
  return nullptr;
}

void StagePanel::setStatus(const QString& text, bool error) {
  statusLabel_->setText(text);
  statusLabel_->setProperty("error", error);
  setProperty("statusIsError", error);
  setMessageTone(statusLabel_, error ? MessageTone::Error : MessageTone::Plain);
}

QString StagePanel::statusText() const { return statusLabel_->text(); }

void StagePanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

void StagePanel::retranslate() {
  titleLabel_->setText(paramText(decl_.label));
  helpLabel_->setText(paramText(decl_.help));
  for (Row& row : rows_) {
    const ParamDecl& p = *row.decl;
    row.label->setText(paramText(p.label));
    const QString tip = paramText(p.help) + QStringLiteral("\n") + QString::fromStdString(p.describeRange());
    row.label->setToolTip(tip);
    row.editor->setToolTip(tip);
    if (p.type == ParamType::Vector3 || p.type == ParamType::Matrix4) {
      // The components' names as prefixes: x, y, z and for a pose the rpy angles (a teach pendant's W, P, R).
      static const char* const names[6] = {QT_TR_NOOP("x "), QT_TR_NOOP("y "), QT_TR_NOOP("z "),
                                           QT_TR_NOOP("W "), QT_TR_NOOP("P "), QT_TR_NOOP("R ")};
      const QString poseTip =
          tip + QStringLiteral("\n") +
          tr("x, y, z: the translation; W, P, R: degrees about the fixed X, Y, Z axes, R = Rz(R)·Ry(P)·Rx(W).");
      const auto spins = row.editor->findChildren<QDoubleSpinBox*>();
      for (int k = 0; k < spins.size() && k < 6; ++k) {
        spins[k]->setPrefix(tr(names[k]));
        spins[k]->setToolTip(p.type == ParamType::Matrix4 ? poseTip : tip);
      }
    }
    if (row.slider) row.slider->setToolTip(tip);
  }
}

}  // namespace wb
