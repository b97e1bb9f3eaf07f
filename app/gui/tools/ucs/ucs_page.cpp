#include "app/gui/tools/ucs/ucs_page.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/math_constants.h"
#include "algorithms/io/cloud_io.h"
#include "widgets/decimal_spin_box.h"
#include "widgets/message_label.h"
#include "widgets/number_text.h"
#include "widgets/retranslate.h"
#include "widgets/save_path.h"
#include "widgets/view/cloud_view.h"

namespace wb {

const QString UcsPage::kConesOverlay = QStringLiteral("ucs cones");
const QString UcsPage::kFrameOverlay = QStringLiteral("ucs frame");
const QColor UcsPage::kApexColour = QColor(255, 0, 255);

namespace {

// Fixed decimals, and no "-0.000" for a value that rounds to zero.
QString triple(const Eigen::Vector3d& v, int decimals) {
  return QStringLiteral("%1, %2, %3")
      .arg(fixedText(v.x(), decimals), fixedText(v.y(), decimals), fixedText(v.z(), decimals));
}

// A parameter's label and help from its declaration (ucsDecl): one declaration per parameter.
QString paramText(const char* text) { return QCoreApplication::translate(WB_PARAM_SCOPE, text); }

QString matrixText(const char* name, const Eigen::Isometry3d& t) {
  QString s = QString::fromLatin1(name) + QCoreApplication::translate("wb::UcsPage", "  (rotation | translation, mm)") +
              QLatin1Char('\n');
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) s += QString::asprintf("%9.5f ", t.matrix()(r, c));
    s += QString::asprintf("%11.3f\n", t.matrix()(r, 3));
  }
  return s;
}

QTableWidget* makeTable(QWidget* parent, const char* name) {
  auto* table = new QTableWidget(parent);
  table->setObjectName(QString::fromLatin1(name));
  table->verticalHeader()->setVisible(false);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->setSelectionBehavior(QAbstractItemView::SelectRows);
  table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table->horizontalHeader()->setStretchLastSection(true);
  return table;
}

void setRow(QTableWidget* table, int row, const QStringList& cells, const QColor& background = QColor()) {
  for (int c = 0; c < cells.size(); ++c) {
    auto* item = new QTableWidgetItem(cells[c]);
    item->setTextAlignment(c == 0 ? Qt::AlignLeft | Qt::AlignVCenter : Qt::AlignRight | Qt::AlignVCenter);
    if (background.isValid()) item->setBackground(background);
    table->setItem(row, c, item);
  }
}

}  // namespace

// ---- The page ---------------------------------------------------------------

UcsPage::UcsPage(QWidget* parent) : QWidget(parent) { buildUi(); }

UcsPage::~UcsPage() {
  jobs_.cancelAndWait();
  scanReader_.cancelAndWait();
}

void UcsPage::buildUi() {
  auto* inputs = new QGroupBox(tr("Inputs"), this);
  auto* form = new QFormLayout(inputs);

  auto* scanRow = new QHBoxLayout;
  scanEdit_ = new QLineEdit(inputs);
  scanEdit_->setObjectName(QStringLiteral("scanEdit"));
  scanEdit_->setPlaceholderText(tr("the scan loaded in the main window, or a scan file"));
  openScanButton_ = new QPushButton(tr("Open scan…"), inputs);
  openScanButton_->setObjectName(QStringLiteral("openScanButton"));
  scanRow->addWidget(scanEdit_);
  scanRow->addWidget(openScanButton_);
  form->addRow(tr("Scan"), scanRow);
  scanInfo_ = new QLabel(tr("(no scan)"), inputs);
  scanInfo_->setObjectName(QStringLiteral("scanInfo"));
  scanInfo_->setWordWrap(true);
  form->addRow(QString(), scanInfo_);

  auto* taughtRow = new QHBoxLayout;
  taughtEdit_ = new QLineEdit(inputs);
  taughtEdit_->setObjectName(QStringLiteral("taughtEdit"));
  taughtEdit_->setPlaceholderText(tr("CSV x,y,z[,name] in the robot base, rows PA, PB, PC, …; empty: camera only"));
  browseTaughtButton_ = new QPushButton(tr("Browse…"), inputs);
  taughtRow->addWidget(taughtEdit_);
  taughtRow->addWidget(browseTaughtButton_);
  form->addRow(tr("Taught points"), taughtRow);
  taughtPreview_ = new QLabel(inputs);
  taughtPreview_->setObjectName(QStringLiteral("taughtPreview"));
  taughtPreview_->setWordWrap(true);
  taughtPreview_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  form->addRow(QString(), taughtPreview_);

  const ParamDecl& blocks = ucs::params::blocks();
  blocksSpin_ = new QSpinBox(inputs);
  blocksSpin_->setObjectName(QStringLiteral("blocksSpin"));
  blocksSpin_->setRange(int(blocks.min), int(blocks.max));
  blocksSpin_->setValue(blocks.default_value.get<int>());
  blocksSpin_->setSpecialValueText(tr("as many as found"));
  blocksSpin_->setToolTip(paramText(blocks.help));
  form->addRow(paramText(blocks.label), blocksSpin_);

  const ParamDecl& angle = ucs::params::halfAngle();
  auto* angleRow = new QHBoxLayout;
  fixAngleCheck_ = new QCheckBox(tr("Fix the machined half-angle at"), inputs);
  fixAngleCheck_->setObjectName(QStringLiteral("fixAngleCheck"));
  fixAngleCheck_->setToolTip(paramText(angle.help));
  angleSpin_ = new DecimalSpinBox(inputs);
  angleSpin_->setObjectName(QStringLiteral("angleSpin"));
  angleSpin_->setRange(std::max(angle.min, angle.step), angle.max);  // 0 means "fitted": the check box says that
  angleSpin_->setSingleStep(angle.step);
  angleSpin_->setDecimals(2);
  angleSpin_->setSuffix(QStringLiteral(" °"));
  angleSpin_->setValue(45);
  angleSpin_->setEnabled(false);
  angleRow->addWidget(fixAngleCheck_);
  angleRow->addWidget(angleSpin_, 1);
  form->addRow(paramText(angle.label), angleRow);

  const ParamDecl& zRule = ucs::params::zRule();
  zRuleBox_ = new QComboBox(inputs);
  zRuleBox_->setObjectName(QStringLiteral("zRuleBox"));
  for (std::size_t i = 0; i < zRule.choices.size(); ++i)
    zRuleBox_->addItem(
        i < zRule.choice_labels.size() ? paramText(zRule.choice_labels[i]) : QString::fromStdString(zRule.choices[i]),
        QString::fromStdString(zRule.choices[i]));
  zRuleBox_->setToolTip(paramText(zRule.help));
  form->addRow(paramText(zRule.label), zRuleBox_);
  zRuleHelp_ = new QLabel(inputs);
  zRuleHelp_->setObjectName(QStringLiteral("zRuleHelp"));
  zRuleHelp_->setWordWrap(true);
  form->addRow(QString(), zRuleHelp_);

  checkpointsCheck_ = new QCheckBox(tr("Points after PC are checkpoints (not in the fit)"), inputs);
  checkpointsCheck_->setObjectName(QStringLiteral("checkpointsCheck"));
  checkpointsCheck_->setToolTip(paramText(ucs::params::fitPoints().help));
  form->addRow(tr("Checkpoints"), checkpointsCheck_);

  auto* buttons = new QHBoxLayout;
  runButton_ = new QPushButton(tr("Calibrate"), this);
  runButton_->setObjectName(QStringLiteral("runButton"));
  cancelButton_ = new QPushButton(tr("Cancel"), this);
  cancelButton_->setObjectName(QStringLiteral("cancelButton"));
  cancelButton_->setEnabled(false);
  saveButton_ = new QPushButton(tr("Save result…"), this);
  saveButton_->setObjectName(QStringLiteral("saveButton"));
  saveButton_->setEnabled(false);
  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("progress"));
  progress_->setRange(0, 1000);
  progress_->setTextVisible(false);
  stepLabel_ = new QLabel(this);
  stepLabel_->setMinimumWidth(90);
  for (QWidget* w :
       {static_cast<QWidget*>(runButton_), static_cast<QWidget*>(cancelButton_), static_cast<QWidget*>(saveButton_)})
    buttons->addWidget(w);
  buttons->addWidget(progress_, 1);
  buttons->addWidget(stepLabel_);

  statusLabel_ = makeMessageLabel(QStringLiteral("statusLabel"), this);
  errorLabel_ = makeMessageLabel(QStringLiteral("errorLabel"), this, MessageTone::Error);
  errorLabel_->hide();
  warningsLabel_ = makeMessageLabel(QStringLiteral("warningsLabel"), this, MessageTone::Warning);
  warningsLabel_->hide();

  transforms_ = new QPlainTextEdit(this);
  transforms_->setObjectName(QStringLiteral("transformsText"));
  transforms_->setReadOnly(true);
  transforms_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  transforms_->setLineWrapMode(QPlainTextEdit::NoWrap);
  transforms_->setPlaceholderText(tr("camera_T_ucs, base_T_ucs and base_T_camera after a calibration"));

  coneTable_ = makeTable(this, "coneTable");
  coneTable_->setColumnCount(9);
  coneTable_->setHorizontalHeaderLabels({tr("Block"), tr("Apex x (mm)"), tr("Apex y (mm)"), tr("Apex z (mm)"),
                                         tr("Axis"), tr("Half-angle (°)"), tr("RMS (mm)"), tr("Points"),
                                         tr("Apex σ x, y, z (mm)")});
  residualTable_ = makeTable(this, "residualTable");
  residualTable_->setColumnCount(12);
  // Seed 003 table 2: each point in the user frame as the camera and the robot see it, and the difference per axis.
  residualTable_->setHorizontalHeaderLabels({tr("Point"), tr("Role"), tr("Camera X"), tr("Camera Y"), tr("Camera Z"),
                                             tr("Robot X"), tr("Robot Y"), tr("Robot Z"), tr("ΔX"), tr("ΔY"), tr("ΔZ"),
                                             tr("|Δ| (mm)")});
  // Twelve short numeric columns share the width; the name and role columns fit their text.
  residualTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  for (int c : {0, 1}) residualTable_->horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
  residualTable_->setToolTip(
      tr("Positions in the user frame (mm): the fitted apex through base_T_camera (camera) and the taught point "
         "(robot); Δ = camera − robot."));

  view_ = new CloudView(this);
  view_->setObjectName(QStringLiteral("ucsView"));
  view_->setMinimumSize(400, 300);

  auto* left = new QWidget(this);
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  leftLayout->addWidget(inputs);
  leftLayout->addLayout(buttons);
  leftLayout->addWidget(statusLabel_);
  leftLayout->addWidget(errorLabel_);
  leftLayout->addWidget(warningsLabel_);
  leftLayout->addWidget(transforms_, 1);

  auto* conesCaption = new QLabel(tr("<b>Fitted cones</b> (scan frame)"), this);
  auto* residualCaption = new QLabel(
      tr("<b>Residuals and checkpoints</b> (user frame, camera − robot, as in Li et al. 2025, table 2)"), this);
  auto* tables = new QWidget(this);
  auto* tablesLayout = new QVBoxLayout(tables);
  tablesLayout->setContentsMargins(0, 0, 0, 0);
  tablesLayout->addWidget(conesCaption);
  tablesLayout->addWidget(coneTable_);
  tablesLayout->addWidget(residualCaption);
  tablesLayout->addWidget(residualTable_);
  auto* right = new QSplitter(Qt::Vertical, this);
  right->addWidget(view_);
  right->addWidget(tables);
  right->setStretchFactor(0, 3);
  right->setStretchFactor(1, 2);

  auto* splitter = new QSplitter(Qt::Horizontal, this);
  splitter->addWidget(left);
  splitter->addWidget(right);
  splitter->setStretchFactor(0, 2);
  splitter->setStretchFactor(1, 3);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(splitter);

  connect(openScanButton_, &QPushButton::clicked, this, &UcsPage::browseScan);
  connect(scanEdit_, &QLineEdit::returnPressed, this, [this] {
    const QString path = scanEdit_->text().trimmed();
    if (!path.isEmpty()) openScanFile(path);
  });
  connect(browseTaughtButton_, &QPushButton::clicked, this, &UcsPage::browseTaught);
  connect(taughtEdit_, &QLineEdit::editingFinished, this, &UcsPage::updateTaughtPreview);
  connect(fixAngleCheck_, &QCheckBox::toggled, angleSpin_, &QWidget::setEnabled);
  connect(zRuleBox_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, &UcsPage::updateZRuleHelp);
  connect(runButton_, &QPushButton::clicked, this, &UcsPage::run);
  connect(cancelButton_, &QPushButton::clicked, this, &UcsPage::cancel);
  for (JobRunner* jobs : {&jobs_, &scanReader_}) {
    connect(jobs, &JobRunner::progressChanged, progress_, &QProgressBar::setValue);
    connect(jobs, &JobRunner::stepChanged, stepLabel_, &QLabel::setText);
  }
  connect(&jobs_, &JobRunner::failed, this, [this](const QString& message) { onFinished(nullptr, message); });
  connect(&jobs_, &JobRunner::cancelled, this, [this] { onFinished(nullptr, tr("Cancelled.")); });
  connect(&scanReader_, &JobRunner::failed, this, [this](const QString& message) { onScanRead(nullptr, message); });
  connect(&scanReader_, &JobRunner::cancelled, this, [this] { onScanRead(nullptr, tr("Cancelled.")); });
  connect(saveButton_, &QPushButton::clicked, this, &UcsPage::saveDialog);
  updateZRuleHelp();
  updateTaughtPreview();
}

void UcsPage::updateZRuleHelp() {
  const ParamDecl& zRule = ucs::params::zRule();
  const std::size_t at = std::size_t(std::max(0, zRuleBox_->currentIndex()));
  zRuleHelp_->setText(at < zRule.choice_help.size() ? paramText(zRule.choice_help[at]) : QString());
}

// ---- Inputs -----------------------------------------------------------------

void UcsPage::setScan(CloudPtr scan) {
  scan_ = std::move(scan);
  scanFromFile_ = false;
  clearResult();
  view_->setCloud(scan_);
  if (!scan_) {
    scanInfo_->setText(tr("(no scan)"));
    return;
  }
  // A raw scan is in the sensor's frame: look at it from the sensor (the
  // origin), which sees into the cones, rather than from CloudView's default
  // corner, which may be behind the table.
  const Bounds b = view_->bounds();
  const Eigen::Vector3d centre = (0.5 * (b.min + b.max)).cast<double>();
  if (centre.norm() > 0) {
    const Eigen::Vector3d up = std::abs(centre.normalized().y()) < 0.9 ? Eigen::Vector3d(-Eigen::Vector3d::UnitY())
                                                                       : Eigen::Vector3d(Eigen::Vector3d::UnitZ());
    view_->setViewFrom(-centre, up);
  }
  scanInfo_->setText(tr("%1: %2 points, %3 × %4 × %5 mm")
                         .arg(QString::fromStdString(scan_->source))
                         .arg(scan_->size())
                         .arg(fixedText(b.max.x() - b.min.x(), 1), fixedText(b.max.y() - b.min.y(), 1),
                              fixedText(b.max.z() - b.min.z(), 1)));
  if (b.extent() < 5.0f)  // DESIGN §3: never scale silently
    scanInfo_->setText(scanInfo_->text() + QLatin1Char('\n') +
                       tr("Under 5 mm across: probably in metres. Scale it to millimetres in the main window "
                          "(or convert the file) before calibrating."));
  if (scanEdit_->text().isEmpty()) scanEdit_->setText(QString::fromStdString(scan_->source));
}

void UcsPage::offerLoadedScan(CloudPtr scan) {
  if (scanFromFile_ || isRunning() || !scan || scan == scan_) return;
  scanEdit_->setText(QString::fromStdString(scan->source));
  setScan(std::move(scan));
}

void UcsPage::openScanFile(const QString& path) {
  if (isRunning()) return;
  scanEdit_->setText(path);
  setBusy(true);
  statusLabel_->setText(tr("Reading %1…").arg(path));
  errorLabel_->hide();
  const std::string file = path.toStdString();
  scanReader_.start(path, [this, file](Progress& progress) -> JobRunner::Finish {
    CloudPtr cloud = readCloud(file, {}, progress);
    if (cloud->empty()) throwInput(file, "the cloud has no finite points");
    return [this, cloud] { onScanRead(cloud, QString()); };
  });
}

void UcsPage::onScanRead(CloudPtr scan, QString error) {
  setBusy(false);
  progress_->setValue(0);
  stepLabel_->clear();
  if (!scan) {
    // The shown scan stays: a bad file changes nothing.
    statusLabel_->clear();
    errorLabel_->setText(tr("Scan not read: %1").arg(error));
    errorLabel_->show();
    emit scanLoaded(false);
    return;
  }
  setScan(scan);
  scanFromFile_ = true;
  statusLabel_->setText(tr("Scan read. Choose the taught points (or none for the camera side only) and calibrate."));
  emit scanLoaded(true);
}

void UcsPage::setTaughtFile(const QString& path) {
  taughtEdit_->setText(path);
  updateTaughtPreview();
}

QString UcsPage::taughtPreview() const { return taughtPreview_->text(); }

// What was read from the taught file, so that a wrong column order or a
// missing row shows before the calibration runs.
void UcsPage::updateTaughtPreview() {
  const QString path = taughtEdit_->text().trimmed();
  setMessageTone(taughtPreview_, MessageTone::Plain);
  if (path.isEmpty()) {
    taughtPreview_->setText(tr("(no taught points: the user frame in the camera only)"));
    return;
  }
  try {
    const auto points = ucs::readTaughtPoints(path.toStdString());
    QStringList rows;
    for (std::size_t i = 0; i < points.size() && i < 6; ++i)
      rows << tr("%1 (%2) mm, line %3")
                  .arg(QString::fromStdString(points[i].name), triple(points[i].position, 2))
                  .arg(points[i].line);
    if (points.size() > 6) rows << tr("… and %1 more").arg(points.size() - 6);
    taughtPreview_->setText(tr("%n point(s) read from %1:", "", int(points.size())).arg(QFileInfo(path).fileName()) +
                            QStringLiteral("\n") + rows.join(QStringLiteral("\n")));
    if (points.size() < 3) {
      setMessage(taughtPreview_,
                 taughtPreview_->text() + QStringLiteral("\n") + tr("At least 3 (PA, PB, PC) are needed."),
                 MessageTone::Error);
    }
  } catch (const std::exception& e) {
    setMessage(taughtPreview_, QString::fromStdString(e.what()), MessageTone::Error);
  }
}

void UcsPage::browseScan() {
  QStringList patterns;
  for (const std::string& extension : knownCloudExtensions())
    patterns << QStringLiteral("*") + QString::fromStdString(extension);
  const QString filter = tr("Point clouds (%1);;All files (*)").arg(patterns.join(QLatin1Char(' ')));
  const QString path = QFileDialog::getOpenFileName(this, tr("Open the scan of the cone blocks"), QString(), filter);
  if (!path.isEmpty()) openScanFile(path);
}

void UcsPage::browseTaught() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Taught points"), QString(), tr("CSV (*.csv *.txt)"));
  if (!path.isEmpty()) setTaughtFile(path);
}

nlohmann::json UcsPage::paramsFromControls() const {
  nlohmann::json p = nlohmann::json::object();
  p[ucs::params::blocks().key] = blocksSpin_->value();
  p[ucs::params::halfAngle().key] = fixAngleCheck_->isChecked() ? angleSpin_->value() : 0.0;
  p[ucs::params::zRule().key] = zRuleBox_->currentData().toString().toStdString();
  p[ucs::params::fitPoints().key] = checkpointsCheck_->isChecked() ? 3 : 0;
  return p;
}

void UcsPage::setBusy(bool busy) {
  runButton_->setEnabled(!busy);
  cancelButton_->setEnabled(busy);
  openScanButton_->setEnabled(!busy);
  scanEdit_->setEnabled(!busy);
  saveButton_->setEnabled(!busy && result_ != nullptr);
}

// ---- Running ----------------------------------------------------------------

void UcsPage::run() {
  if (isRunning()) return;
  errorLabel_->hide();
  if (!scan_) {
    lastError_ = tr("No scan: open the scan of the cone blocks first.");
    errorLabel_->setText(lastError_);
    errorLabel_->show();
    emit finished(false);
    return;
  }
  // Everything the worker needs, copied from the controls on this thread.
  ucs::UcsInput input;
  input.scan = scan_;
  input.params = paramsFromControls();
  const QString taught = taughtEdit_->text().trimmed();
  input.taught_source = taught.toStdString();
  setBusy(true);
  progress_->setValue(0);
  statusLabel_->setText(tr("Finding the blocks and fitting the cones…"));

  jobs_.start(tr("Finding the blocks and fitting the cones…"),
              [this, input, taught](Progress& progress) mutable -> JobRunner::Finish {
                if (!input.taught_source.empty()) input.taught = ucs::readTaughtPoints(input.taught_source);
                auto result = std::make_shared<ucs::UcsResult>(ucs::calibrateUcs(input, progress));
                CloudPtr scan = input.scan;
                return [this, result, scan, taught] {
                  resultScan_ = scan;
                  resultTaught_ = taught;
                  onFinished(result, QString());
                };
              });
}

void UcsPage::cancel() {
  jobs_.cancel();
  scanReader_.cancel();
}

bool UcsPage::isRunning() const { return jobs_.isBusy() || scanReader_.isBusy(); }

void UcsPage::onFinished(std::shared_ptr<ucs::UcsResult> result, QString error) {
  stepLabel_->clear();
  lastError_ = error;
  if (!result) {
    // A refusal (a block missing, blocks merged, apexes in a line, ...): the
    // message alone, and no numbers left from an earlier run to be misread as this one's.
    clearResult();
    setBusy(false);
    progress_->setValue(0);
    statusLabel_->clear();
    errorLabel_->setText(tr("Not calibrated: %1").arg(error));
    errorLabel_->show();
    emit finished(false);
    return;
  }
  result_ = std::move(result);
  setBusy(false);
  progress_->setValue(1000);
  showResult();
  emit finished(true);
}

void UcsPage::clearResult() {
  result_.reset();
  resultScan_.reset();
  coneTable_->setRowCount(0);
  residualTable_->setRowCount(0);
  transforms_->clear();
  warningsLabel_->clear();
  warningsLabel_->hide();
  view_->removeOverlay(kConesOverlay);
  view_->removeOverlay(kFrameOverlay);
  if (view_->cloud()) view_->colourByHeight();
  saveButton_->setEnabled(false);
}

QString UcsPage::warningsText() const { return warningsLabel_->isVisible() ? warningsLabel_->text() : QString(); }

// ---- Showing the result -----------------------------------------------------

void UcsPage::showResult() {
  const ucs::UcsResult& r = *result_;
  errorLabel_->hide();

  QString status = tr("%n cone(s) fitted", "", int(r.cones.size()));
  if (r.has_robot) {
    double ss = 0;
    int fitted = 0;
    for (const auto& e : r.residuals)
      if (!e.checkpoint) {
        ss += e.distance_mm * e.distance_mm;
        ++fitted;
      }
    status += tr("; base_T_camera from %n taught point(s), residual RMS %1 mm", "", fitted)
                  .arg(fixedText(fitted ? std::sqrt(ss / fitted) : 0.0, 3));
  } else {
    status += tr("; no taught points: the user frame in the camera only");
  }
  statusLabel_->setText(status + QLatin1Char('.'));

  QStringList warnings;
  for (const auto& w : r.warnings) warnings << QStringLiteral("⚠ ") + QString::fromStdString(w);
  warningsLabel_->setText(warnings.join(QStringLiteral("\n")));
  warningsLabel_->setVisible(!warnings.isEmpty());

  // The cones.
  coneTable_->setRowCount(int(r.cones.size()));
  for (std::size_t i = 0; i < r.cones.size(); ++i) {
    const auto& c = r.cones[i];
    const auto& f = c.fit;
    setRow(coneTable_, int(i),
           {c.label.empty() ? tr("(unmatched)") : QString::fromStdString(c.label), fixedText(f.cone.apex.x(), 3),
            fixedText(f.cone.apex.y(), 3), fixedText(f.cone.apex.z(), 3), triple(f.cone.axis, 4),
            fixedText(f.cone.half_angle_deg, 3), fixedText(f.rms_mm, 4), QString::number(f.points),
            triple(f.apex_std_mm, 4)});
  }

  // The residuals and checkpoints, then a summary row: RMS over the fitted
  // points, or the mean absolute error of the checkpoints (seed 003 table 2).
  residualTable_->setRowCount(0);
  if (r.has_robot) {
    const int n = int(r.residuals.size());
    residualTable_->setRowCount(n + 1);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double sumDistance = 0;
    int checks = 0;
    Eigen::Vector3d ss = Eigen::Vector3d::Zero();
    double ssDistance = 0;
    int fitted = 0;
    for (int i = 0; i < n; ++i) {
      const auto& e = r.residuals[std::size_t(i)];
      setRow(
          residualTable_, i,
          {QString::fromStdString(e.label), e.checkpoint ? tr("checkpoint") : tr("fit"), fixedText(e.camera_ucs.x(), 3),
           fixedText(e.camera_ucs.y(), 3), fixedText(e.camera_ucs.z(), 3), fixedText(e.robot_ucs.x(), 3),
           fixedText(e.robot_ucs.y(), 3), fixedText(e.robot_ucs.z(), 3), fixedText(e.error_ucs_mm.x(), 3),
           fixedText(e.error_ucs_mm.y(), 3), fixedText(e.error_ucs_mm.z(), 3), fixedText(e.distance_mm, 3)},
          e.checkpoint ? QColor(235, 242, 255) : QColor());
      if (e.checkpoint) {
        sum += e.error_ucs_mm.cwiseAbs();
        sumDistance += e.distance_mm;
        ++checks;
      } else {
        ss += e.error_ucs_mm.cwiseAbs2();
        ssDistance += e.distance_mm * e.distance_mm;
        ++fitted;
      }
    }
    QStringList summary;
    if (checks > 0) {
      const Eigen::Vector3d m = sum / checks;
      summary << tr("Checkpoints") << tr("mean |Δ|");
      for (int k = 0; k < 6; ++k) summary << QString();
      summary << fixedText(m.x(), 3) << fixedText(m.y(), 3) << fixedText(m.z(), 3)
              << fixedText(sumDistance / checks, 3);
    } else {
      const Eigen::Vector3d m = (ss / std::max(fitted, 1)).cwiseSqrt();
      summary << tr("Fit") << tr("RMS");
      for (int k = 0; k < 6; ++k) summary << QString();
      summary << fixedText(m.x(), 3) << fixedText(m.y(), 3) << fixedText(m.z(), 3)
              << fixedText(std::sqrt(ssDistance / std::max(fitted, 1)), 3);
    }
    setRow(residualTable_, n, summary, QColor(240, 240, 240));
    for (int c = 0; c < summary.size(); ++c) {
      QFont bold = residualTable_->item(n, c)->font();
      bold.setBold(true);
      residualTable_->item(n, c)->setFont(bold);
    }
  }

  // The transforms.
  QString text = matrixText("camera_T_ucs", r.camera_T_ucs);
  if (r.has_robot) {
    text += QLatin1Char('\n') + matrixText("base_T_ucs", r.base_T_ucs);
    text += QLatin1Char('\n') + matrixText("base_T_camera", r.base_T_camera);
  } else {
    text += QLatin1Char('\n') + tr("base_T_ucs, base_T_camera: need the taught points.");
  }
  transforms_->setPlainText(text);
  drawResult();
}

// The scan dimmed to grey with each cone's fitted points lighter, the fitted
// cones, their apexes marked and labelled, the apex triangle, and the UCS
// axes: all through CloudView's overlays.
void UcsPage::drawResult() {
  const ucs::UcsResult& r = *result_;
  if (view_->cloud() == resultScan_ && resultScan_) {
    std::vector<std::uint8_t> rgb(3 * resultScan_->size(), 105);
    for (const auto& c : r.cones)
      for (int i : c.fit.inliers) {
        rgb[3 * std::size_t(i)] = 175;
        rgb[3 * std::size_t(i) + 1] = 205;
        rgb[3 * std::size_t(i) + 2] = 235;
      }
    view_->setPointColours(rgb);
  }
  // On top of the points: the apexes and the frame's origin lie under the
  // scanned cone walls, and the fitted cones coincide with the points.
  Overlay cones;
  cones.on_top = true;
  const double diameter = r.search.block_diameter_mm > 0 ? r.search.block_diameter_mm : 30.0;
  const double markerRadius = std::clamp(0.06 * diameter, 0.5, 6.0);
  Overlay::Polyline triangle;
  triangle.colour = QColor(255, 220, 0);
  triangle.width_px = 1.5f;
  triangle.closed = true;
  for (std::size_t i = 0; i < r.cones.size(); ++i) {
    const auto& f = r.cones[i].fit;
    Overlay::Cone cone;
    cone.apex = f.cone.apex;
    cone.axis = f.cone.axis;
    cone.half_angle_deg = f.cone.half_angle_deg;
    const double slant = f.rim_slant_mm > 0 ? f.rim_slant_mm : f.slant_max_mm;
    cone.height_mm = std::max(1.0, slant * std::cos(f.cone.half_angle_deg * kPi / 180));
    cone.colour = QColor(255, 150, 30);
    cone.opacity = 0.3;
    cones.cones.push_back(cone);
    Overlay::Marker marker;
    marker.centre = f.cone.apex;
    marker.radius_mm = markerRadius;
    marker.colour = kApexColour;
    cones.markers.push_back(marker);
    Overlay::Label label;
    // Beside the block's rim towards the user frame's -Y (below it on screen), clear of the UCS label at PA.
    const Eigen::Vector3d y = r.camera_T_ucs.linear().col(1);
    const Eigen::Vector3d down = -(y - y.dot(f.cone.axis) * f.cone.axis).normalized();
    label.position = f.cone.apex + cone.height_mm * f.cone.axis + 0.6 * diameter * down;
    label.text = r.cones[i].label.empty() ? QStringLiteral("?") : QString::fromStdString(r.cones[i].label);
    label.colour = QColor(255, 235, 60);
    label.font_px = 18;
    cones.labels.push_back(label);
    if (i < 3) triangle.points.push_back(f.cone.apex);
  }
  cones.polylines.push_back(triangle);
  view_->setOverlay(kConesOverlay, cones);

  Overlay frame;
  frame.on_top = true;
  Overlay::Frame ucsFrame;
  ucsFrame.pose = r.camera_T_ucs;
  ucsFrame.length_mm = r.cones.size() >= 2 ? 0.35 * (r.cones[1].fit.cone.apex - r.cones[0].fit.cone.apex).norm() : 20.0;
  ucsFrame.label = QStringLiteral("UCS");
  ucsFrame.width_px = 4.0f;
  frame.frames.push_back(ucsFrame);
  view_->setOverlay(kFrameOverlay, frame);

  // Into the cones along their mean axis (apex towards the opening), tilted
  // 30 degrees towards the user frame's -Y so that the cones read as hollow,
  // with +Y up on screen.
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  for (const auto& c : r.cones) axis += c.fit.cone.axis;
  if (axis.norm() > 0) {
    const Eigen::Vector3d y = r.camera_T_ucs.linear().col(1);
    const Eigen::Vector3d along = axis.normalized();
    const Eigen::Vector3d side = (y - y.dot(along) * along).normalized();
    view_->setViewFrom(std::cos(30 * kPi / 180) * along - std::sin(30 * kPi / 180) * side, side);
  }
  // Frame the blocks, not the whole scan (the table and stray points reach far beyond them).
  if (resultScan_) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
    for (const auto& c : r.cones)
      for (int i : c.block.indices) {
        const Eigen::Vector3d p = (*resultScan_->points)[std::size_t(i)].getVector3fMap().cast<double>();
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    if ((hi - lo).minCoeff() >= 0) {
      const Eigen::Vector3d margin = Eigen::Vector3d::Constant(0.1 * (hi - lo).maxCoeff());
      Bounds box;
      box.min = (lo - margin).cast<float>();
      box.max = (hi + margin).cast<float>();
      view_->fitViewTo(box);
    }
  }
}

QImage UcsPage::renderToImage() {
  QImage image = grab().toImage();
  QPainter painter(&image);
  painter.drawImage(view_->mapTo(this, QPoint(0, 0)), view_->renderToImage());
  return image;
}

// ---- Saving -----------------------------------------------------------------

void UcsPage::saveResult(const QString& path) const {
  if (!result_) throwInput(path.toStdString(), "nothing to save: run the calibration first");
  // The same file as weldbench-cli ucs --json, so that planning, export and
  // `ucs --check` read either.
  nlohmann::json j = ucs::ucsResultToJson(*result_);
  j["file"] = resultScan_ ? resultScan_->source : std::string();
  j["points"] = resultScan_ ? resultScan_->size() : 0;
  if (!resultTaught_.isEmpty()) j["robot"] = resultTaught_.toStdString();
  writeFileAtomically(path.toStdString(), j.dump(2) + "\n");
}

void UcsPage::saveDialog() {
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Save the user frame calibration"),
      proposedSavePath(resultScan_ ? QString::fromStdString(resultScan_->source) : QString(),
                       QStringLiteral("ucs.json")),
      tr("JSON (*.json)"));
  if (path.isEmpty()) return;
  try {
    saveResult(path);
    statusLabel_->setText(tr("Saved %1.").arg(path));
  } catch (const std::exception& e) {
    errorLabel_->setText(QString::fromStdString(e.what()));
    errorLabel_->show();
  }
}

void UcsPage::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateTexts(this);
  QWidget::changeEvent(event);
}

}  // namespace wb
