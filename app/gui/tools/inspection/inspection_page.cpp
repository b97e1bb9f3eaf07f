#include "app/gui/tools/inspection/inspection_page.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDateTime>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QSysInfo>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/params.h"
#include "algorithms/inspection/standard_texts.h"
#include "algorithms/inspection/weld_standards.h"
#include "algorithms/io/cloud_io.h"
#include "app/gui/tools/inspection/tjoint_drawing.h"
#include "app/gui/tools/inspection/tjoint_pdf.h"
#include "production/job.h"
#include "widgets/decimal_spin_box.h"
#include "widgets/message_label.h"
#include "widgets/number_text.h"
#include "widgets/retranslate.h"
#include "widgets/save_path.h"
#include "widgets/view/cloud_view.h"

namespace wb {

// ---- The cross-section and the chart ------------------------------------------

class CrossSectionView : public QWidget {
 public:
  explicit CrossSectionView(QWidget* parent) : QWidget(parent) { setMinimumSize(300, 260); }
  void setSlice(std::shared_ptr<const TJointResult> r, int index) {
    result_ = std::move(r);
    index_ = index;
    update();
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    if (!result_ || index_ < 0 || index_ >= int(result_->slices.size())) {
      p.fillRect(rect(), palette().base());
      p.setPen(palette().placeholderText().color());
      p.drawText(rect(), Qt::AlignCenter, InspectionPage::tr("The cross-section of the current slice appears here."));
      return;
    }
    paintCrossSection(p, QRectF(rect()), *result_, result_->slices[std::size_t(index_)]);
  }

 private:
  std::shared_ptr<const TJointResult> result_;
  int index_ = -1;
};

class SizeChartView : public QWidget {
 public:
  std::function<void(int)> onPick;  // a click picks the nearest slice

  explicit SizeChartView(QWidget* parent) : QWidget(parent) { setMinimumSize(360, 200); }
  void setData(std::shared_ptr<const TJointResult> r, std::vector<ChartLimit> limits, const QString& note,
               int current) {
    result_ = std::move(r);
    limits_ = std::move(limits);
    note_ = note;
    current_ = current;
    update();
  }
  std::vector<ChartLimit> limits() const { return limits_; }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    if (!result_) {
      p.fillRect(rect(), palette().base());
      p.setPen(palette().placeholderText().color());
      p.drawText(rect(), Qt::AlignCenter, InspectionPage::tr("h, b and the throat along the weld appear here."));
      return;
    }
    paintSizeChart(p, QRectF(rect()), *result_, limits_, current_, note_);
  }
  void mousePressEvent(QMouseEvent* e) override {
    double s0 = 0, s1 = 0;
    if (!result_ || !onPick || !sizeChartSRange(*result_, s0, s1)) return;
    const QRectF plot = sizeChartPlotRect(QRectF(rect()));
    const double s = s0 + (e->pos().x() - plot.left()) / plot.width() * (s1 - s0);
    int best = 0;
    for (int i = 0; i < int(result_->slices.size()); ++i)
      if (std::abs(result_->slices[std::size_t(i)].s_mm - s) < std::abs(result_->slices[std::size_t(best)].s_mm - s))
        best = i;
    onPick(best);
  }

 private:
  std::shared_ptr<const TJointResult> result_;
  std::vector<ChartLimit> limits_;
  QString note_;
  int current_ = -1;
};

// ---- Helpers ----------------------------------------------------------------

namespace {

// A spin box set up from a declared parameter (range, step, default, help).
QDoubleSpinBox* spinFor(const ParamDecl& d, QWidget* parent) {
  auto* s = new DecimalSpinBox(parent);
  s->setRange(d.min_exclusive ? d.min + d.step : d.min, std::min(d.max, 1e6));
  s->setSingleStep(d.step > 0 ? d.step : 0.1);
  s->setDecimals(2);
  s->setValue(d.default_value.get<double>());
  if (!d.unit.empty()) s->setSuffix(QStringLiteral(" ") + QString::fromStdString(d.unit));
  s->setToolTip(QCoreApplication::translate(WB_PARAM_SCOPE, d.help));
  return s;
}

// A word of the grade (verdict, status, level) in the UI language.
QString standardWord(const std::string& word) { return QCoreApplication::translate(kStandardScope, word.c_str()); }

// A reason or note of the grade in the UI language: the fixed reason whole,
// and the imperfection name it starts with ("Excessive convexity (502): ...").
// The measured rest of a composed reason stays as the library writes it.
QString standardReason(const std::string& reason) {
  if (reason == kEveryCheckWithinLimits) return standardWord(reason);
  for (const char* name : kImperfectionNames) {
    const std::size_t n = std::char_traits<char>::length(name);
    if (reason.compare(0, n, name) == 0)
      return QCoreApplication::translate(kStandardScope, name) + QString::fromStdString(reason.substr(n));
  }
  return QString::fromStdString(reason);
}

QString badgeStyle(const std::string& verdict, bool required) {
  const QColor c = verdictColour(verdict);
  return QStringLiteral(
             "QLabel { background: %1; color: white; font-weight: bold; border-radius: 9px; "
             "padding: 3px 12px; border: %2; }")
      .arg(c.name(), required ? QStringLiteral("3px solid #1d1f24") : QStringLiteral("3px solid transparent"));
}

}  // namespace

// ---- The page -------------------------------------------------------------------

InspectionPage::InspectionPage(QWidget* parent) : QWidget(parent) { buildUi(); }

InspectionPage::~InspectionPage() {
  jobs_.cancelAndWait();
  loader_.cancelAndWait();
}

void InspectionPage::buildUi() {
  auto label = [](const char* text) { return QCoreApplication::translate(WB_PARAM_SCOPE, text); };

  auto* inputs = new QGroupBox(tr("Inspection"), this);
  auto* grid = new QGridLayout(inputs);
  openButton_ = new QPushButton(tr("Open scan…"), inputs);
  openButton_->setObjectName(QStringLiteral("openScanButton"));
  scanLabel_ = new QLabel(tr("(no scan)"), inputs);
  scanLabel_->setObjectName(QStringLiteral("scanLabel"));
  scanLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  methodBox_ = new QComboBox(inputs);
  methodBox_->setObjectName(QStringLiteral("methodBox"));
  const ParamDecl& method = tjoint_params::method();
  for (std::size_t i = 0; i < method.choices.size(); ++i)
    methodBox_->addItem(
        i < method.choice_labels.size() ? label(method.choice_labels[i]) : QString::fromStdString(method.choices[i]),
        QString::fromStdString(method.choices[i]));
  methodBox_->setToolTip(QCoreApplication::translate(WB_PARAM_SCOPE, method.help));
  stepSpin_ = spinFor(tjoint_params::sliceStep(), inputs);
  stepSpin_->setObjectName(QStringLiteral("sliceStepSpin"));
  standardBox_ = new QComboBox(inputs);
  standardBox_->setObjectName(QStringLiteral("standardBox"));
  standardBox_->addItem(QString::fromStdString(iso5817FilletTable().data.value("standard", "ISO 5817")),
                        QStringLiteral("iso"));
  standardBox_->addItem(QString::fromStdString(awsD11FilletTable().data.value("standard", "AWS D1.1")),
                        QStringLiteral("aws"));
  levelBox_ = new QComboBox(inputs);
  levelBox_->setObjectName(QStringLiteral("levelBox"));
  const ParamDecl& level = grading_params::level();
  for (const std::string& c : level.choices) levelBox_->addItem(QString::fromStdString(c));
  levelBox_->setCurrentText(QString::fromStdString(level.default_value.get<std::string>()));
  levelBox_->setToolTip(QCoreApplication::translate(WB_PARAM_SCOPE, level.help));
  throatSpin_ = spinFor(grading_params::nominalThroat(), inputs);
  throatSpin_->setObjectName(QStringLiteral("nominalThroatSpin"));
  throatSpin_->setSpecialValueText(tr("not given"));
  legSpin_ = spinFor(grading_params::nominalLeg(), inputs);
  legSpin_->setObjectName(QStringLiteral("nominalLegSpin"));
  legSpin_->setSpecialValueText(tr("not given"));

  grid->addWidget(openButton_, 0, 0);
  grid->addWidget(scanLabel_, 0, 1, 1, 8);
  int row = 1, col = 0;
  auto add = [&](const QString& text, QWidget* w) {
    grid->addWidget(new QLabel(text, inputs), row, col++, Qt::AlignRight);
    grid->addWidget(w, row, col++);
  };
  add(label(method.label), methodBox_);
  add(label(tjoint_params::sliceStep().label), stepSpin_);
  add(tr("Standard"), standardBox_);
  add(label(level.label), levelBox_);
  row = 2, col = 0;
  add(label(grading_params::nominalThroat().label), throatSpin_);
  add(label(grading_params::nominalLeg().label), legSpin_);

  runButton_ = new QPushButton(tr("Run"), inputs);
  runButton_->setObjectName(QStringLiteral("runButton"));
  cancelButton_ = new QPushButton(tr("Cancel"), inputs);
  cancelButton_->setObjectName(QStringLiteral("cancelButton"));
  cancelButton_->setEnabled(false);
  progress_ = new QProgressBar(inputs);
  progress_->setObjectName(QStringLiteral("progressBar"));
  progress_->setRange(0, 1000);
  progress_->setTextVisible(false);
  htmlButton_ = new QPushButton(tr("Export HTML…"), inputs);
  htmlButton_->setObjectName(QStringLiteral("exportHtmlButton"));
  pdfButton_ = new QPushButton(tr("Export PDF…"), inputs);
  pdfButton_->setObjectName(QStringLiteral("exportPdfButton"));
  htmlButton_->setEnabled(false);
  pdfButton_->setEnabled(false);
  jobButton_ = new QPushButton(tr("Save as job…"), inputs);
  jobButton_->setObjectName(QStringLiteral("saveJobButton"));
  jobButton_->setToolTip(
      tr("These settings as a production job: weldbench-cli run-job or watch inspects every scan "
         "of a station with them and records the results"));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(runButton_);
  buttons->addWidget(cancelButton_);
  buttons->addWidget(progress_, 1);
  buttons->addWidget(htmlButton_);
  buttons->addWidget(pdfButton_);
  buttons->addWidget(jobButton_);
  grid->addLayout(buttons, 2, 4, 1, 5);
  grid->setColumnStretch(8, 1);

  statusLabel_ = makeMessageLabel(QStringLiteral("statusLabel"), this);

  // The 3D view and the cross-section with its values.
  view_ = new CloudView(this);
  view_->setObjectName(QStringLiteral("inspectionView"));
  section_ = new CrossSectionView(this);
  section_->setObjectName(QStringLiteral("crossSection"));
  auto* valuesBox = new QGroupBox(tr("This slice"), this);
  auto* form = new QFormLayout;
  const std::vector<std::pair<std::string, QString>> rows = {{"s", tr("Position s")},
                                                             {"h", tr("Leg height h")},
                                                             {"b", tr("Leg width b")},
                                                             {"throat", tr("Throat a")},
                                                             {"convexity", tr("Convexity")},
                                                             {"face", tr("Face width")},
                                                             {"toes", tr("Toe angles (base / rib)")},
                                                             {"area", tr("Area")},
                                                             {"asymmetry", tr("Asymmetry |h − b|")},
                                                             {"points", tr("Points")},
                                                             {"verdict", QString()}};
  for (const auto& [key, text] : rows) {
    auto* v = new QLabel(valuesBox);
    v->setObjectName(QStringLiteral("value_") + QString::fromStdString(key));
    v->setTextInteractionFlags(Qt::TextSelectableByMouse);
    values_[key] = v;
    if (key == "verdict") {
      // Under the form, across the box: the reasons are long and wrap there.
      v->setTextFormat(Qt::RichText);
      v->setWordWrap(true);
      v->setAlignment(Qt::AlignLeft | Qt::AlignTop);
      // The rest of the box is the label's: a wrapped label's height-for-width
      // is not honoured inside the splitter.
      v->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Expanding);
      continue;
    }
    form->addRow(text, v);
  }
  auto* verdictCaption = new QLabel(tr("Verdict of this slice"), valuesBox);
  auto* valuesLayout = new QVBoxLayout;
  valuesLayout->addLayout(form);
  valuesLayout->addWidget(verdictCaption);
  valuesLayout->addWidget(values_["verdict"], 1);
  valuesBox->setLayout(valuesLayout);
  valuesBox->setMinimumWidth(300);
  valuesBox->setMaximumWidth(360);
  auto* sectionPanel = new QWidget(this);
  auto* sectionLayout = new QHBoxLayout(sectionPanel);
  sectionLayout->setContentsMargins(0, 0, 0, 0);
  sectionLayout->addWidget(section_, 1);
  sectionLayout->addWidget(valuesBox);
  auto* splitter = new QSplitter(Qt::Horizontal, this);
  splitter->addWidget(view_);
  splitter->addWidget(sectionPanel);
  splitter->setStretchFactor(0, 2);
  splitter->setStretchFactor(1, 3);
  splitter->setSizes({600, 900});

  // The slice scrubber.
  sliceSlider_ = new QSlider(Qt::Horizontal, this);
  sliceSlider_->setObjectName(QStringLiteral("sliceSlider"));
  sliceSlider_->setEnabled(false);
  sliceSpin_ = new QSpinBox(this);
  sliceSpin_->setObjectName(QStringLiteral("sliceSpin"));
  sliceSpin_->setEnabled(false);
  sliceLabel_ = new QLabel(this);
  sliceLabel_->setObjectName(QStringLiteral("sliceLabel"));
  sliceLabel_->setMinimumWidth(260);
  auto* scrub = new QHBoxLayout;
  scrub->addWidget(new QLabel(tr("Slice"), this));
  scrub->addWidget(sliceSlider_, 1);
  scrub->addWidget(sliceSpin_);
  scrub->addWidget(sliceLabel_);

  // The chart and the verdicts.
  chart_ = new SizeChartView(this);
  chart_->setObjectName(QStringLiteral("sizeChart"));
  chart_->onPick = [this](int i) { setCurrentSlice(i); };
  auto* verdicts = new QGroupBox(tr("Verdict"), this);
  verdicts->setObjectName(QStringLiteral("verdictBox"));
  auto* vl = new QGridLayout(verdicts);
  headlineBadge_ = new QLabel(verdicts);
  headlineBadge_->setObjectName(QStringLiteral("headlineBadge"));
  headlineReason_ = new QLabel(verdicts);
  headlineReason_->setObjectName(QStringLiteral("headlineReason"));
  headlineReason_->setWordWrap(true);
  vl->addWidget(headlineBadge_, 0, 0, Qt::AlignTop);
  vl->addWidget(headlineReason_, 0, 1);
  for (int i = 0; i < 3; ++i) {  // ISO 5817 has three levels, AWS D1.1 one
    auto* b = new QLabel(verdicts);
    auto* r = new QLabel(verdicts);
    b->setObjectName(QStringLiteral("levelBadge%1").arg(i));
    r->setObjectName(QStringLiteral("levelReason%1").arg(i));
    r->setWordWrap(true);
    r->setTextFormat(Qt::RichText);  // escaped reasons, grey notes
    r->setTextInteractionFlags(Qt::TextSelectableByMouse);
    b->setAlignment(Qt::AlignCenter);
    vl->addWidget(b, i + 1, 0, Qt::AlignTop);
    vl->addWidget(r, i + 1, 1);
    levelBadges_.emplace_back(b, r);
  }
  notesLabel_ = new QLabel(verdicts);
  notesLabel_->setObjectName(QStringLiteral("notesLabel"));
  notesLabel_->setWordWrap(true);
  notesLabel_->setTextFormat(Qt::RichText);
  notesLabel_->setStyleSheet(QStringLiteral("color: #666"));
  angleLabel_ = new QLabel(verdicts);
  angleLabel_->setObjectName(QStringLiteral("angleLabel"));
  angleLabel_->setWordWrap(true);
  warningsLabel_ = makeMessageLabel(QStringLiteral("warningsLabel"), verdicts, MessageTone::Warning);
  vl->addWidget(notesLabel_, 4, 0, 1, 2);
  vl->addWidget(angleLabel_, 5, 0, 1, 2);
  vl->addWidget(warningsLabel_, 6, 0, 1, 2);
  vl->setColumnStretch(1, 1);
  vl->setRowStretch(7, 1);
  auto* bottom = new QHBoxLayout;
  bottom->addWidget(chart_, 3);
  bottom->addWidget(verdicts, 2);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(inputs);
  layout->addWidget(statusLabel_);
  layout->addWidget(splitter, 5);
  layout->addLayout(scrub);
  layout->addLayout(bottom, 3);

  connect(openButton_, &QPushButton::clicked, this, &InspectionPage::browseScan);
  connect(runButton_, &QPushButton::clicked, this, &InspectionPage::run);
  connect(cancelButton_, &QPushButton::clicked, this, &InspectionPage::cancel);
  connect(&jobs_, &JobRunner::progressChanged, progress_, &QProgressBar::setValue);
  // The controls and the status line say "running" from the job's start to the
  // turn its outcome is shown, never longer: a step reported at the end does not outlive it.
  connect(&jobs_, &JobRunner::started, this, [this] { showRunning(true); });
  connect(&jobs_, &JobRunner::stepChanged, this, [this](const QString& step) {
    if (jobs_.isBusy()) setStatus(tr("Inspecting: %1…").arg(step), false);
  });
  connect(&jobs_, &JobRunner::failed, this, [this](const QString& message) { onFinished(nullptr, message); });
  connect(&jobs_, &JobRunner::cancelled, this, [this] { onFinished(nullptr, tr("Cancelled."), true); });
  connect(sliceSlider_, &QSlider::valueChanged, this, &InspectionPage::showSlice);
  // The spin box counts slices from 1, as the label beside it does; the slider from 0.
  connect(sliceSpin_, qOverload<int>(&QSpinBox::valueChanged), sliceSlider_,
          [this](int number) { sliceSlider_->setValue(number - 1); });
  // Grading options regrade the last result; they need no new run.
  connect(levelBox_, &QComboBox::currentTextChanged, this, &InspectionPage::regrade);
  connect(standardBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    levelBox_->setEnabled(!awsSelected());
    regrade();
  });
  connect(throatSpin_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &InspectionPage::regrade);
  connect(legSpin_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &InspectionPage::regrade);
  connect(htmlButton_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export the HTML report"), proposedReportPath(QStringLiteral("html")), tr("HTML report (*.html)"));
    if (path.isEmpty()) return;
    try {
      exportHtml(path);
      setStatus(tr("Report written to %1.").arg(path), false);
    } catch (const std::exception& e) {
      setStatus(QString::fromStdString(e.what()), true);
    }
  });
  connect(pdfButton_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export the PDF report"), proposedReportPath(QStringLiteral("pdf")), tr("PDF report (*.pdf)"));
    if (path.isEmpty()) return;
    try {
      exportPdf(path);
      setStatus(tr("Report written to %1.").arg(path), false);
    } catch (const std::exception& e) {
      setStatus(QString::fromStdString(e.what()), true);
    }
  });
  connect(jobButton_, &QPushButton::clicked, this, &InspectionPage::saveJobDialog);
  clearResult();
  setStatus(tr("Open a scan of a T-joint and press Run."), false);
}

void InspectionPage::saveJob(const QString& path, const QString& partType, const QString& station,
                             const QString& database, const QString& recipe) const {
  const bool paper = isPaperMethod(methodBox_->currentData().toString().toStdString());
  nlohmann::json options;
  options[tjoint_params::method().key] = methodBox_->currentData().toString().toStdString();
  options[(paper ? tjoint_params::paperSliceStep() : tjoint_params::sliceStep()).key] = stepSpin_->value();
  options[grading_params::level().key] = levelBox_->currentText().toStdString();
  if (throatSpin_->value() > 0) options[grading_params::nominalThroat().key] = throatSpin_->value();
  if (legSpin_->value() > 0) options[grading_params::nominalLeg().key] = legSpin_->value();
  if (!recipe.isEmpty()) options["recipe"] = recipe.toStdString();
  const nlohmann::json job = {{"version", 1},
                              {"command", "tjoint"},
                              {"options", options},
                              {"part_type", partType.trimmed().toStdString()},
                              {"station", station.trimmed().toStdString()},
                              {"database", database.trimmed().toStdString()}};
  const std::string text = job.dump(2) + "\n";
  production::parseJob(text, path.toStdString());  // what run-job would refuse, refused before writing
  writeFileAtomically(path.toStdString(), text);
}

void InspectionPage::saveJobDialog() {
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Save as job"));
  auto* form = new QFormLayout(&dialog);
  auto* part = new QLineEdit(QSettings().value(QStringLiteral("inspectionPage/jobPartType")).toString(), &dialog);
  part->setPlaceholderText(tr("e.g. bracket-T6"));
  auto* station = new QLineEdit(
      QSettings().value(QStringLiteral("inspectionPage/jobStation"), QSysInfo::machineHostName()).toString(), &dialog);
  auto* database = new QLineEdit(
      QSettings().value(QStringLiteral("inspectionPage/jobDatabase"), QStringLiteral("results.sqlite")).toString(),
      &dialog);
  database->setToolTip(tr("An SQLite file (relative to the job) or a postgresql:// connection string"));
  form->addRow(tr("Part type:"), part);
  form->addRow(tr("Station:"), station);
  form->addRow(tr("Database:"), database);
  auto* box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  connect(box, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(box, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  form->addRow(box);
  if (dialog.exec() != QDialog::Accepted) return;
  QString path = QFileDialog::getSaveFileName(
      this, tr("Save the job"),
      proposedSavePath(cloud_ ? QString::fromStdString(cloud_->source) : QString(), QStringLiteral("job.json")),
      tr("Jobs (*.json)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".json");
  // The recipe beside the job, named relative to it (the job and its recipe move together).
  QString recipe;
  const QString recipePath = QFileInfo(path).dir().filePath(QFileInfo(path).completeBaseName() + "_recipe.json");
  if (jobRecipe_ && jobRecipe_(recipePath)) recipe = QFileInfo(recipePath).fileName();
  try {
    saveJob(path, part->text(), station->text(), database->text(), recipe);
  } catch (const std::exception& e) {
    setStatus(QString::fromStdString(e.what()), true);
    return;
  }
  QSettings().setValue(QStringLiteral("inspectionPage/jobPartType"), part->text());
  QSettings().setValue(QStringLiteral("inspectionPage/jobStation"), station->text());
  QSettings().setValue(QStringLiteral("inspectionPage/jobDatabase"), database->text());
  setStatus(tr("Job written to %1: weldbench-cli run-job %2 SCAN… or watch %2 --folder IN/")
                .arg(path, QFileInfo(path).fileName()),
            false);
}

// ---- Inputs -------------------------------------------------------------------------

void InspectionPage::setMethod(const QString& method) {
  const int i = methodBox_->findData(method);
  if (i >= 0) methodBox_->setCurrentIndex(i);
}
void InspectionPage::setLevel(const QString& level) { levelBox_->setCurrentText(level); }
void InspectionPage::setStandard(bool aws) { standardBox_->setCurrentIndex(aws ? 1 : 0); }
void InspectionPage::setSliceStep(double mm) { stepSpin_->setValue(mm); }
void InspectionPage::setNominalThroat(double mm) { throatSpin_->setValue(mm); }
void InspectionPage::setNominalLeg(double mm) { legSpin_->setValue(mm); }
bool InspectionPage::awsSelected() const { return standardBox_->currentData().toString() == QLatin1String("aws"); }
std::string InspectionPage::requiredLevel() const { return levelBox_->currentText().toStdString(); }
QString InspectionPage::statusText() const { return statusLabel_->text(); }
std::vector<ChartLimit> InspectionPage::chartLimits() const { return chart_->limits(); }

void InspectionPage::setStatus(const QString& text, bool error) {
  setMessage(statusLabel_, text, error ? MessageTone::Error : MessageTone::Plain);
}

void InspectionPage::setScan(CloudPtr cloud, const QString& name) {
  if (jobs_.isBusy()) return;  // the page keeps the scan it is measuring
  cloud_ = std::move(cloud);
  scanName_ = name;
  view_->setCloud(cloud_);
  clearResult();
  if (!cloud_) {
    scanLabel_->setText(tr("(no scan)"));
    return;
  }
  scanLabel_->setText(tr("%1 — %2 points").arg(name).arg(cloud_->size()));
  if (guessUnit(computeBounds(*cloud_)) == "m")
    setStatus(
        tr("%1: the scan is under 5 units across, probably in metres; the inspection expects millimetres.").arg(name),
        true);
  else
    setStatus(tr("Press Run to inspect %1.").arg(name), false);
}

QString InspectionPage::proposedReportPath(const QString& extension) const {
  return proposedSavePath(cloud_ ? QString::fromStdString(cloud_->source) : QString(),
                          QStringLiteral("report.") + extension);
}

void InspectionPage::browseScan() {
  QStringList patterns;
  for (const std::string& e : knownCloudExtensions()) patterns << QStringLiteral("*") + QString::fromStdString(e);
  const QString path = QFileDialog::getOpenFileName(this, tr("Open a T-joint scan"), QString(),
                                                    tr("Point clouds (%1)").arg(patterns.join(' ')));
  if (!path.isEmpty()) openScan(path);
}

void InspectionPage::openScan(const QString& path) {
  if (jobs_.isBusy() || loader_.isBusy()) return;
  const std::string file = path.toStdString();
  openButton_->setEnabled(false);
  runButton_->setEnabled(false);
  setStatus(tr("Reading %1…").arg(path), false);
  loader_.start(path, [this, file, path](Progress&) -> JobRunner::Finish {
    std::shared_ptr<const Cloud> cloud;
    QString error;
    try {
      auto c = readCloud(file);
      if (c->empty()) throwInput(file, "the cloud has no finite points");
      cloud = c;
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    return [this, cloud, error, path] {
      openButton_->setEnabled(true);
      runButton_->setEnabled(true);
      if (!cloud) {
        // The scan shown before stays.
        setStatus(error, true);
        emit scanLoaded(false);
        return;
      }
      setScan(cloud, QFileInfo(path).fileName());
      emit scanLoaded(true);
    };
  });
}

// ---- Running --------------------------------------------------------------------------

void InspectionPage::run() {
  if (jobs_.isBusy() || loader_.isBusy()) return;
  runClock_.start();  // the time the status line gives: from Run to the result shown
  if (!cloud_) {
    setStatus(tr("No scan: open a scan of a T-joint first."), true);
    emit finished(false);
    return;
  }
  const bool paper = isPaperMethod(methodBox_->currentData().toString().toStdString());
  nlohmann::json params;
  try {
    if (paper)
      params = validateParams(tjointPaperDecl(), {{tjoint_params::paperSliceStep().key, stepSpin_->value()}},
                              "inspection page");
    else
      params = validateParams(tjointDecl(), {{tjoint_params::sliceStep().key, stepSpin_->value()}}, "inspection page");
  } catch (const std::exception& e) {
    setStatus(QString::fromStdString(e.what()), true);
    emit finished(false);
    return;
  }
  CloudPtr cloud = cloud_;
  // Messages name the scan the user opened.
  std::string source = scanName_.toStdString();
  progress_->setValue(0);
  jobs_.start(tr("Inspecting %1…").arg(scanName_),
              [this, cloud, params, paper, source](Progress& progress) -> JobRunner::Finish {
                std::shared_ptr<TJointResult> result;
                std::shared_ptr<Cloud> named;
                const Cloud* input = cloud.get();
                if (cloud->source != source && !source.empty()) {
                  // The library names cloud.source in its messages; a loaded cloud
                  // carries its full path already, a handed-over one may not.
                  if (cloud->source.empty()) {
                    named = std::make_shared<Cloud>(*cloud);
                    named->source = source;
                    input = named.get();
                  }
                }
                result = std::make_shared<TJointResult>(paper ? inspectTJointPaper(*input, params, progress)
                                                              : inspectTJoint(*input, params, progress));
                return [this, result] { onFinished(result, QString()); };
              });
}

void InspectionPage::cancel() { jobs_.cancel(); }

void InspectionPage::showRunning(bool running) {
  runButton_->setEnabled(!running);
  openButton_->setEnabled(!running);
  cancelButton_->setEnabled(running);
  if (running) setStatus(tr("Inspecting %1…").arg(scanName_), false);
}

void InspectionPage::onFinished(std::shared_ptr<TJointResult> result, QString error, bool cancelled) {
  // The outcome first, then the controls and the status line, in this one turn of the event loop.
  progress_->setValue(result ? 1000 : 0);
  if (!result) {
    if (!cancelled) clearResult();  // no numbers for a scan that could not be measured
    showRunning(false);
    setStatus(cancelled ? tr("Cancelled; the last result stays.") : tr("Not measured: %1").arg(error), !cancelled);
    emit finished(false);
    return;
  }
  result_ = std::move(result);
  showResult();
  int valid = 0;
  for (const auto& s : result_->slices) valid += s.valid;
  double inspection = 0;
  for (const auto& [step, ms] : result_->timing_ms)
    if (step == "total") inspection = ms;
  // The wait the user had, from Run to this result on the screen (the copy of
  // the scan, the thread's start, drawing the result), and the library's own share of it.
  const double wall = double(runClock_.nsecsElapsed()) / 1e6;
  showRunning(false);
  setStatus(tr("%1: %2 of %3 slices measured along %4 mm of weld in %5 ms (the inspection itself %6 ms).")
                .arg(scanName_)
                .arg(valid)
                .arg(result_->slices.size())
                .arg(fixedText(result_->weld_length_mm, 1))
                .arg(fixedText(std::ceil(wall), 0))
                .arg(fixedText(inspection, 0)),
            false);
  emit finished(true);
}

// ---- Showing ----------------------------------------------------------------------------

void InspectionPage::clearResult() {
  result_.reset();
  grades_.reset();
  sliceSlider_->blockSignals(true);
  sliceSlider_->setRange(0, 0);
  sliceSlider_->blockSignals(false);
  sliceSlider_->setEnabled(false);
  sliceSpin_->blockSignals(true);
  sliceSpin_->setRange(0, 0);
  sliceSpin_->blockSignals(false);
  sliceSpin_->setEnabled(false);
  sliceLabel_->clear();
  for (auto& [key, label] : values_) label->setText(QStringLiteral("–"));
  headlineBadge_->setText(tr("not graded"));
  headlineBadge_->setStyleSheet(badgeStyle("", false));
  headlineReason_->clear();
  for (auto& [badge, reason] : levelBadges_) {
    badge->hide();
    reason->hide();
  }
  angleLabel_->clear();
  notesLabel_->clear();
  warningsLabel_->clear();
  htmlButton_->setEnabled(false);
  pdfButton_->setEnabled(false);
  section_->setSlice(nullptr, -1);
  chart_->setData(nullptr, {}, QString(), -1);
  view_->clearOverlays();
}

void InspectionPage::regrade() {
  if (!result_) return;
  GradingOptions o;
  o.level = requiredLevel();
  o.nominal_throat_mm = throatSpin_->value();
  o.nominal_leg_mm = legSpin_->value();
  grades_ = std::make_shared<TJointGrades>(gradeTJoint(*result_, o));
  updateBadges();
  QString note;
  chart_->setData(result_,
                  sizeChartLimits(*grades_, awsSelected(), awsSelected() ? "statically loaded" : o.level, &note), note,
                  currentSlice());
  showSlice(currentSlice());
}

void InspectionPage::showResult() {
  const TJointResult& r = *result_;
  const int n = int(r.slices.size());
  // The middle measured slice first: the weld's ends are the least typical.
  int start = n / 2;
  for (int k = 0; k < n; ++k)
    if (r.slices[std::size_t((n / 2 + k) % n)].valid) {
      start = (n / 2 + k) % n;
      break;
    }
  sliceSlider_->blockSignals(true);
  sliceSlider_->setRange(0, std::max(0, n - 1));
  sliceSlider_->setPageStep(std::max(1, n / 10));
  sliceSlider_->setValue(start);
  sliceSlider_->blockSignals(false);
  sliceSlider_->setEnabled(n > 0);
  sliceSpin_->blockSignals(true);
  sliceSpin_->setRange(1, std::max(1, n));
  sliceSpin_->blockSignals(false);
  sliceSpin_->setEnabled(n > 0);
  // The seed 002 pipeline states no uncertainty of its angle.
  const QString angle = std::isfinite(r.angle_uncertainty_deg) && r.angle_uncertainty_deg > 0
                            ? tr("%1° ± %2°").arg(fixedText(r.angle_deg, 3), fixedText(r.angle_uncertainty_deg, 4))
                            : tr("%1°").arg(fixedText(r.angle_deg, 3));
  angleLabel_->setText(
      tr("Welding angle %1 (from the two plate planes). Mean h %2 mm, b %3 mm, throat %4 mm.")
          .arg(angle)
          .arg(r.summary.count("leg_height_mm") ? fixedText(r.summary.at("leg_height_mm").mean, 3) : "–")
          .arg(r.summary.count("leg_width_mm") ? fixedText(r.summary.at("leg_width_mm").mean, 3) : "–")
          .arg(r.summary.count("throat_mm") ? fixedText(r.summary.at("throat_mm").mean, 3) : "–"));
  QStringList warnings;
  for (const auto& w : r.warnings) warnings << QString::fromStdString(w);
  warningsLabel_->setText(warnings.join('\n'));
  htmlButton_->setEnabled(true);
  pdfButton_->setEnabled(true);
  regrade();  // badges, chart and the current slice
  updateOverlays();
}

void InspectionPage::updateBadges() {
  if (!grades_) return;
  const bool aws = awsSelected();
  const nlohmann::json& summary = aws ? grades_->aws.summary : grades_->iso.summary;
  const std::string required = aws ? "statically loaded" : requiredLevel();
  const nlohmann::json levels = summary.value("levels", nlohmann::json::object());
  const QString standard = QString::fromStdString(summary.value("standard", ""));
  std::string verdict = "not graded";
  QString reason;  // the required level's, as a tooltip
  if (levels.contains(required)) {
    verdict = levels[required].value("verdict", "not graded");
    QStringList rs;
    for (const auto& x : levels[required]["reasons"]) rs << standardReason(x.get<std::string>());
    reason = rs.join(QStringLiteral("; "));
  }
  headlineBadge_->setText(
      aws ? tr("%1: %2").arg(standard, standardWord(verdict).toUpper())
          : tr("Level %1 required: %2").arg(QString::fromStdString(required), standardWord(verdict).toUpper()));
  headlineBadge_->setStyleSheet(badgeStyle(verdict, false));
  // The reasons stand beside each level's badge below; here the table graded against.
  headlineReason_->setText(
      QStringLiteral("<span style=\"color:#555\">%1</span>")
          .arg(tr("%1, every level's verdict and its reasons below.").arg(standard).toHtmlEscaped()));
  headlineReason_->setToolTip(QString::fromStdString(summary.value("title", "")) + QStringLiteral("\n") + reason);
  // Notes every level shares (checks skipped for want of a nominal size,
  // unmeasured slices) are said once, under the badges.
  std::vector<std::string> shared;
  bool first = true;
  for (const auto& [lv, L] : levels.items()) {
    std::vector<std::string> notes;
    for (const auto& x : L["notes"]) notes.push_back(x.get<std::string>());
    if (first)
      shared = notes;
    else
      shared.erase(
          std::remove_if(shared.begin(), shared.end(),
                         [&](const std::string& n) { return std::find(notes.begin(), notes.end(), n) == notes.end(); }),
          shared.end());
    first = false;
  }
  std::size_t i = 0;
  for (const auto& [lv, L] : levels.items()) {
    if (i >= levelBadges_.size()) break;
    auto [badge, reasonLabel] = levelBadges_[i++];
    const std::string v = L.value("verdict", "");
    badge->setText(QStringLiteral("%1: %2").arg(standardWord(lv), standardWord(v)));
    badge->setStyleSheet(badgeStyle(v, lv == required));
    QStringList lines;
    for (const auto& x : L["reasons"]) lines << standardReason(x.get<std::string>()).toHtmlEscaped();
    for (const auto& x : L["notes"])
      if (std::find(shared.begin(), shared.end(), x.get<std::string>()) == shared.end())
        lines << QStringLiteral("<span style=\"color:#777\">%1</span>")
                     .arg(standardReason(x.get<std::string>()).toHtmlEscaped());
    reasonLabel->setText(lines.join(QStringLiteral("<br>")));
    badge->show();
    reasonLabel->show();
  }
  QStringList notes;
  for (const auto& n : shared) notes << QString::fromStdString(n).toHtmlEscaped();
  notesLabel_->setText(notes.join(QStringLiteral("<br>")));
  for (; i < levelBadges_.size(); ++i) {
    levelBadges_[i].first->hide();
    levelBadges_[i].second->hide();
  }
}

int InspectionPage::currentSlice() const { return result_ ? sliceSlider_->value() : -1; }

void InspectionPage::setCurrentSlice(int index) {
  if (result_) sliceSlider_->setValue(index);
}

void InspectionPage::showSlice(int index) {
  if (!result_ || index < 0 || index >= int(result_->slices.size())) return;
  const TJointResult& r = *result_;
  const TJointSlice& s = r.slices[std::size_t(index)];
  if (sliceSpin_->value() != index + 1) {
    sliceSpin_->blockSignals(true);
    sliceSpin_->setValue(index + 1);
    sliceSpin_->blockSignals(false);
  }
  sliceLabel_->setText(tr("s = %1 of %2 mm (slice %3 of %4)")
                           .arg(fixedText(s.s_mm, 1), fixedText(r.weld_length_mm, 1))
                           .arg(index + 1)
                           .arg(r.slices.size()));
  auto set = [&](const char* key, const QString& text) { values_[key]->setText(text); };
  set("s", tr("%1 mm").arg(fixedText(s.s_mm, 2)));
  set("points", QString::number(s.points));
  const QString dash = QStringLiteral("–");
  if (s.valid) {
    set("h", tr("%1 mm").arg(fixedText(s.leg_height_mm, 3)));
    set("b", tr("%1 mm").arg(fixedText(s.leg_width_mm, 3)));
    set("throat", tr("%1 mm").arg(fixedText(s.throat_mm, 3)));
    set("asymmetry", tr("%1 mm").arg(fixedText(s.asymmetry_mm, 3)));
    set("face", tr("%1 mm").arg(fixedText(s.face_width_mm, 3)));
    if (r.measures_face) {
      set("convexity", tr("%1 mm").arg(fixedText(s.convexity_mm, 3)));
      set("toes", tr("%1° / %2°").arg(fixedText(s.toe_angle_base_deg, 1), fixedText(s.toe_angle_rib_deg, 1)));
      set("area", tr("%1 mm²").arg(fixedText(s.area_mm2, 2)));
    } else {
      for (const char* k : {"convexity", "toes", "area"}) {
        set(k, tr("not measured"));
        values_[k]->setToolTip(tr("The seed 002 pipeline finds only the toes, not the weld face."));
      }
    }
  } else {
    for (const char* k : {"h", "b", "throat", "asymmetry", "face", "convexity", "toes", "area"}) set(k, dash);
  }
  // The slice's verdict at the required level (or AWS), with its reasons.
  QString verdict = s.valid ? dash : tr("not measured: %1").arg(QString::fromStdString(s.problem));
  if (grades_ && s.valid) {
    const bool aws = awsSelected();
    const Grade& g = aws ? grades_->aws : grades_->iso;
    const std::string lv = aws ? "statically loaded" : requiredLevel();
    if (std::size_t(index) < g.slices.size() && g.slices[std::size_t(index)].contains(lv)) {
      const auto& sj = g.slices[std::size_t(index)][lv];
      const std::string v = sj.value("verdict", "");
      QStringList rs;
      for (const auto& x : sj["reasons"]) rs << standardReason(x.get<std::string>());
      verdict =
          QStringLiteral("<b style=\"color:%1\">%2</b>").arg(verdictColour(v).name(), standardWord(v).toHtmlEscaped());
      if (!rs.isEmpty()) verdict += QStringLiteral(": ") + rs.join(QStringLiteral("; ")).toHtmlEscaped();
    }
  }
  values_["verdict"]->setText(verdict);
  section_->setSlice(result_, index);
  QString note;
  if (grades_)
    chart_->setData(
        result_, sizeChartLimits(*grades_, awsSelected(), awsSelected() ? "statically loaded" : requiredLevel(), &note),
        note, index);

  // The slice plane in 3D: a square across the joint at the slice's root.
  const Eigen::Vector3d nb = r.base_plane.head<3>().normalized();
  const Eigen::Vector3d d = r.joint_direction.normalized();
  const Eigen::Vector3d across = nb.cross(d).normalized();
  const Eigen::Vector3d root = s.valid ? s.root : r.joint_point + s.s_mm * d;
  const double size = 2.5 * std::max({s.leg_height_mm, s.leg_width_mm, 4.0});
  Overlay slice;
  Overlay::Patch patch;
  patch.colour = QColor(200, 60, 220);
  patch.opacity = 0.5;
  for (const auto& [u, v] : {std::pair{-1.0, -0.3}, std::pair{1.0, -0.3}, std::pair{1.0, 1.0}, std::pair{-1.0, 1.0}})
    patch.corners.push_back(root + size * (u * across + v * nb));
  slice.patches.push_back(patch);
  if (s.valid) {
    for (const auto& t : {s.toe_base, s.toe_rib}) {
      Overlay::Marker m;
      m.centre = t;
      m.radius_mm = 0.6;
      m.colour = QColor(178, 34, 34);
      slice.markers.push_back(m);
    }
  }
  view_->setOverlay(QStringLiteral("slice"), slice);
}

// The fitted planes as patches over the weld's extent, and the root line.
void InspectionPage::updateOverlays() {
  const TJointResult& r = *result_;
  const Eigen::Vector3d d = r.joint_direction.normalized();
  const Eigen::Vector3d nb = r.base_plane.head<3>().normalized(), nr = r.rib_plane.head<3>().normalized();
  // Along each plate, away from the root, on the weld side.
  const Eigen::Vector3d alongBase = (nr - nr.dot(nb) * nb).normalized();
  const Eigen::Vector3d alongRib = (nb - nb.dot(nr) * nr).normalized();
  const Eigen::Vector3d p0 = r.joint_point, p1 = r.joint_point + r.weld_length_mm * d;
  // The root lies under the bead: the line runs on past the weld's ends
  // (it is the planes' intersection) so that it shows there.
  const double runOut = std::max(5.0, 0.08 * r.weld_length_mm);
  double reach = 8;
  if (r.summary.count("leg_height_mm")) reach = std::max(reach, 2.5 * r.summary.at("leg_height_mm").max);
  if (r.summary.count("leg_width_mm")) reach = std::max(reach, 2.5 * r.summary.at("leg_width_mm").max);
  Overlay planes;
  Overlay::Patch base;
  base.colour = QColor(80, 160, 255);
  base.opacity = 0.45;
  base.corners = {p0, p1, p1 + reach * alongBase, p0 + reach * alongBase};
  Overlay::Patch rib = base;
  rib.colour = QColor(120, 220, 120);
  rib.corners = {p0, p1, p1 + reach * alongRib, p0 + reach * alongRib};
  planes.patches = {base, rib};
  Overlay::Polyline root;
  root.points = {p0 - runOut * d, p1 + runOut * d};
  root.colour = QColor(255, 230, 0);
  root.width_px = 4;
  planes.polylines.push_back(root);
  // The toe lines along the weld, where the bead meets each plate, lifted
  // off the plate a little so that its points do not hide them.
  const double lift = std::max(0.15, 3 * r.noise_mm);
  Overlay::Polyline toeBase, toeRib;
  toeBase.colour = toeRib.colour = QColor(220, 30, 30);
  toeBase.width_px = toeRib.width_px = 3;
  for (const auto& sl : r.slices)
    if (sl.valid) {
      toeBase.points.push_back(sl.toe_base + lift * nb);
      toeRib.points.push_back(sl.toe_rib + lift * nr);
    }
  if (toeBase.points.size() >= 2) planes.polylines.insert(planes.polylines.end(), {toeBase, toeRib});
  Overlay::Label rootLabel;
  rootLabel.position = p0 - runOut * d + 3.0 * (nb + nr).normalized();
  rootLabel.text = tr("root line");
  rootLabel.colour = QColor(255, 230, 0);
  rootLabel.font_px = 16;
  planes.labels.push_back(rootLabel);
  view_->setOverlay(QStringLiteral("planes"), planes);

  // The points by what they are: on the plates light grey, the bead in the
  // corner orange, the rest dark grey; the overlays stand out better than
  // over the height colours.
  const Cloud& cloud = *cloud_;
  if (view_->pointCount() == cloud.size()) {
    const double tol = std::max(0.2, 4 * r.noise_mm);
    std::vector<std::uint8_t> rgb(3 * cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const auto& q = (*cloud.points)[i];
      const Eigen::Vector3d x(q.x, q.y, q.z);
      const double db = r.base_plane.head<3>().dot(x) + r.base_plane[3];
      const double dr = r.rib_plane.head<3>().dot(x) + r.rib_plane[3];
      const double s = (x - p0).dot(d);
      std::uint8_t c[3] = {105, 105, 112};
      if (std::abs(db) < tol || std::abs(dr) < tol)
        c[0] = 185, c[1] = 185, c[2] = 190;
      else if (db > 0 && dr > 0 && db < reach && dr < reach && s > -2 && s < r.weld_length_mm + 2)
        c[0] = 240, c[1] = 140, c[2] = 30;
      std::copy(c, c + 3, rgb.begin() + std::ptrdiff_t(3 * i));
    }
    view_->setPointColours(rgb);
  }
  // The weld seen from its open side, a little along it.
  const Eigen::Vector3d bisector = (nb + nr).normalized();
  view_->lookAt(0.5 * (p0 + p1), 0.8 * bisector - 0.5 * d + 0.3 * nb, nb, std::max(0.3 * r.weld_length_mm, 15.0));
}

// ---- Reports ------------------------------------------------------------------------------

ReportInfo InspectionPage::reportInfo() const {
  ReportInfo info;
  info.scan_name = scanName_.toStdString();
  info.date = QDateTime::currentDateTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")).toStdString();
  return info;
}

void InspectionPage::exportHtml(const QString& path) const {
  if (!result_ || !grades_) throwInput(path.toStdString(), "nothing to export: run the inspection first");
  writeFileAtomically(path.toStdString(), tjointHtmlReport(*result_, *grades_, reportInfo()));
}

void InspectionPage::exportPdf(const QString& path) const {
  if (!result_ || !grades_) throwInput(path.toStdString(), "nothing to export: run the inspection first");
  writeTJointPdfReport(path, *result_, *grades_, reportInfo(), awsSelected());
}

QImage InspectionPage::renderToImage() {
  QImage image = grab().toImage();
  QPainter painter(&image);
  painter.drawImage(view_->mapTo(this, QPoint(0, 0)), view_->renderToImage());
  return image;
}

void InspectionPage::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    retranslateTexts(this);
    // The verdicts, reasons, slice values and the view's labels ("root line") again, in the new language and locale.
    if (result_) {
      regrade();
      updateOverlays();
    }
  }
  QWidget::changeEvent(event);
}

}  // namespace wb
