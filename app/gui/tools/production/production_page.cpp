#include "app/gui/tools/production/production_page.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateTimeEdit>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QVBoxLayout>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/inspection/weld_standards.h"
#include "widgets/charts/control_chart.h"
#include "widgets/number_text.h"
#include "widgets/params/stage_panel.h"
#include "widgets/retranslate.h"
#include "widgets/save_path.h"

namespace wb {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

const char* const kDatabaseSetting = "productionPage/database";

QString isoUtc(const QDateTime& t) {
  return t.toUTC().toString(QStringLiteral("yyyy-MM-ddTHH:mm:ss.zzz")) + QLatin1Char('Z');
}

}  // namespace

ProductionPage::ProductionPage(QWidget* parent) : QWidget(parent) {
  buildUi();
  const QString last = QSettings().value(QLatin1String(kDatabaseSetting)).toString();
  if (!last.isEmpty()) databaseEdit_->setText(last);
}

ProductionPage::~ProductionPage() { jobs_.cancelAndWait(); }

void ProductionPage::buildUi() {
  auto* outer = new QVBoxLayout(this);

  auto* source = new QHBoxLayout;
  source->addWidget(new QLabel(tr("Database:")));
  databaseEdit_ = new QLineEdit;
  databaseEdit_->setObjectName(QStringLiteral("databaseEdit"));
  databaseEdit_->setPlaceholderText(tr("an SQLite file (records.sqlite) or postgresql://user@host/db"));
  source->addWidget(databaseEdit_, 1);
  auto* browse = new QPushButton(tr("Browse…"));
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a results database"), databaseEdit_->text(),
                                                      tr("SQLite databases (*.sqlite *.db);;All files (*)"));
    if (!path.isEmpty()) openDatabase(path);
  });
  source->addWidget(browse);
  auto* open = new QPushButton(tr("Open"));
  open->setObjectName(QStringLiteral("openDatabaseButton"));
  connect(open, &QPushButton::clicked, this, [this] { openDatabase(databaseEdit_->text().trimmed()); });
  connect(databaseEdit_, &QLineEdit::returnPressed, open, &QPushButton::click);
  source->addWidget(open);
  outer->addLayout(source);

  auto* filters = new QHBoxLayout;
  auto combo = [&](const char* name, const QString& label) {
    filters->addWidget(new QLabel(label));
    auto* c = new QComboBox;
    c->setObjectName(QLatin1String(name));
    c->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    filters->addWidget(c);
    return c;
  };
  partType_ = combo("partTypeBox", tr("Part type:"));
  quantity_ = combo("quantityBox", tr("Quantity:"));
  quantity_->setMinimumContentsLength(18);
  station_ = combo("stationBox", tr("Station:"));
  verdict_ = combo("verdictBox", tr("Verdict:"));
  verdict_->addItem(tr("All"), QString());
  verdict_->addItem(tr("Passed"), QStringLiteral("pass"));
  verdict_->addItem(tr("Failed"), QStringLiteral("fail"));
  verdict_->addItem(tr("Measured, not graded"), QStringLiteral("measured"));
  timeFilter_ = new QCheckBox(tr("From"));
  timeFilter_->setObjectName(QStringLiteral("timeFilter"));
  filters->addWidget(timeFilter_);
  from_ = new QDateTimeEdit(QDateTime::currentDateTimeUtc().addDays(-7));
  to_ = new QDateTimeEdit(QDateTime::currentDateTimeUtc().addDays(1));
  for (QDateTimeEdit* e : {from_, to_}) {
    e->setTimeSpec(Qt::UTC);
    e->setDisplayFormat(QStringLiteral("yyyy-MM-dd HH:mm"));
    e->setCalendarPopup(true);
    e->setEnabled(false);
  }
  filters->addWidget(from_);
  filters->addWidget(new QLabel(tr("to")));
  filters->addWidget(to_);
  filters->addStretch(1);
  connect(timeFilter_, &QCheckBox::toggled, this, [this](bool on) {
    from_->setEnabled(on);
    to_->setEnabled(on);
  });
  connect(partType_, &QComboBox::currentTextChanged, this, [this] { fillChoices(); });
  outer->addLayout(filters);

  auto* split = new QSplitter(Qt::Horizontal);
  auto* left = new QWidget;
  auto* leftBox = new QVBoxLayout(left);
  auto* chartGroup = new QGroupBox(tr("Chart"));
  auto* cg = new QVBoxLayout(chartGroup);
  spcParams_ = new StagePanel(production::spcDecl(), chartGroup, /*persist=*/true);
  cg->addWidget(spcParams_);
  leftBox->addWidget(chartGroup);
  auto* gradeGroup = new QGroupBox(tr("Specification from the standard"));
  auto* gg = new QVBoxLayout(gradeGroup);
  gradingParams_ = new StagePanel(gradingDecl(), gradeGroup, /*persist=*/true);
  gg->addWidget(gradingParams_);
  leftBox->addWidget(gradeGroup);
  auto* buttons = new QHBoxLayout;
  runButton_ = new QPushButton(tr("Chart"));
  runButton_->setObjectName(QStringLiteral("chartButton"));
  runButton_->setDefault(true);
  connect(runButton_, &QPushButton::clicked, this, &ProductionPage::run);
  buttons->addWidget(runButton_);
  exportButton_ = new QPushButton(tr("Export CSV…"));
  exportButton_->setObjectName(QStringLiteral("exportCsvButton"));
  exportButton_->setEnabled(false);
  connect(exportButton_, &QPushButton::clicked, this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export the chart's points"),
                                     proposedSavePath(database_, QStringLiteral("spc.csv")), tr("CSV (*.csv)"));
    if (!path.isEmpty()) exportCsv(path);
  });
  buttons->addWidget(exportButton_);
  leftBox->addLayout(buttons);
  progress_ = new QProgressBar;
  progress_->setRange(0, 100);
  progress_->setVisible(false);
  leftBox->addWidget(progress_);
  status_ = new QLabel;
  status_->setObjectName(QStringLiteral("statusLabel"));
  status_->setWordWrap(true);
  leftBox->addWidget(status_);
  leftBox->addStretch(1);
  auto* scroll = new QScrollArea;
  scroll->setWidget(left);
  scroll->setWidgetResizable(true);
  scroll->setMinimumWidth(360);
  split->addWidget(scroll);

  auto* right = new QWidget;
  auto* rightBox = new QVBoxLayout(right);
  chart_ = new ControlChart;
  chart_->setObjectName(QStringLiteral("controlChart"));
  chart_->setEmptyText(tr("Open a results database and choose what to chart"));
  spreadChart_ = new ControlChart;
  spreadChart_->setObjectName(QStringLiteral("spreadChart"));
  rightBox->addWidget(chart_, 3);
  rightBox->addWidget(spreadChart_, 2);
  summary_ = new QLabel;
  summary_->setObjectName(QStringLiteral("summaryLabel"));
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  summary_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  rightBox->addWidget(summary_);
  split->addWidget(right);
  split->setStretchFactor(1, 1);
  outer->addWidget(split, 1);
  connect(chart_, &ControlChart::pointActivated, this, &ProductionPage::openPoint);

  connect(&jobs_, &JobRunner::progressChanged, progress_, &QProgressBar::setValue);
  connect(&jobs_, &JobRunner::busyChanged, this, [this] {
    runButton_->setEnabled(!jobs_.isBusy());
    progress_->setVisible(jobs_.isBusy());
  });
  connect(&jobs_, &JobRunner::failed, this, [this](const QString& message) {
    setStatus(message, true);
    emit finished(false);
  });
  connect(&jobs_, &JobRunner::cancelled, this, [this] { emit finished(false); });
  for (StagePanel* panel : {spcParams_, gradingParams_})
    connect(panel, &StagePanel::paramsInvalid, this, [this](const QString& why) { setStatus(why, true); });
}

QString ProductionPage::database() const { return database_; }

bool ProductionPage::openDatabase(const QString& target) {
  if (target.isEmpty()) {
    setStatus(tr("Give a database: an SQLite file or a postgresql:// connection string."), true);
    return false;
  }
  const std::string t = target.toStdString();
  if (!production::isPostgresTarget(t) && !QFileInfo(target).isFile()) {
    setStatus(tr("%1: no such results database").arg(target), true);
    return false;
  }
  try {
    const auto store = production::openResultsStore(t);
    const std::vector<std::string> types = store->partTypes();
    database_ = target;
    databaseEdit_->setText(target);
    QSettings().setValue(QLatin1String(kDatabaseSetting), target);
    const QSignalBlocker block(partType_);
    partType_->clear();
    for (const auto& p : types) partType_->addItem(q(p));
  } catch (const std::exception& e) {
    setStatus(QString::fromUtf8(e.what()), true);
    return false;
  }
  fillChoices();
  setStatus(partType_->count() ? tr("%1: part types %2").arg(target).arg(partType_->count())
                               : tr("%1 holds no inspections yet").arg(target),
            false);
  return true;
}

void ProductionPage::fillChoices() {
  if (database_.isEmpty() || partType_->currentText().isEmpty()) return;
  try {
    const auto store = production::openResultsStore(database_.toStdString());
    const std::string part = partType_->currentText().toStdString();
    const QString keepQuantity = quantity_->currentText(), keepStation = station_->currentData().toString();
    quantity_->clear();
    for (const auto& name : store->quantities(part)) quantity_->addItem(q(name));
    // The throat is what a fillet weld's QA charts first.
    const int throat = quantity_->findText(QStringLiteral("throat_mm"));
    const int keep = quantity_->findText(keepQuantity);
    quantity_->setCurrentIndex(keep >= 0 ? keep : std::max(throat, 0));
    station_->clear();
    station_->addItem(tr("All stations"), QString());
    for (const auto& s : store->stationsOf(part)) station_->addItem(q(s), q(s));
    station_->setCurrentIndex(std::max(0, station_->findData(keepStation)));
  } catch (const std::exception& e) {
    setStatus(QString::fromUtf8(e.what()), true);
  }
}

void ProductionPage::setTimeRange(const QDateTime& from, const QDateTime& to) {
  from_->setDateTime(from);
  to_->setDateTime(to);
  timeFilter_->setChecked(true);
}

void ProductionPage::clearTimeRange() { timeFilter_->setChecked(false); }

production::SeriesQuery ProductionPage::query() const {
  production::SeriesQuery query;
  query.part_type = partType_->currentText().toStdString();
  query.quantity = quantity_->currentText().toStdString();
  if (!station_->currentData().toString().isEmpty()) query.station = station_->currentData().toString().toStdString();
  if (!verdict_->currentData().toString().isEmpty()) query.verdict = verdict_->currentData().toString().toStdString();
  if (timeFilter_->isChecked()) {
    query.from = isoUtc(from_->dateTime()).toStdString();
    query.to = isoUtc(to_->dateTime()).toStdString();
  }
  return query;
}

bool ProductionPage::isRunning() const { return jobs_.isBusy(); }

void ProductionPage::run() {
  if (jobs_.isBusy()) return;
  if (database_.isEmpty() || partType_->currentText().isEmpty() || quantity_->currentText().isEmpty()) {
    setStatus(tr("Open a results database and choose a part type and a quantity."), true);
    emit finished(false);
    return;
  }
  if (!spcParams_->isValid() || !gradingParams_->isValid()) {
    setStatus(tr("A chart parameter is not valid: see the red field."), true);
    emit finished(false);
    return;
  }
  production::SpcOptions options;
  try {
    options = production::spcOptionsFrom(spcParams_->params(), gradingParams_->params(),
                                         tr("Production records").toStdString());
  } catch (const InputError& e) {
    setStatus(QString::fromUtf8(e.what()), true);
    emit finished(false);
    return;
  }
  const std::string target = database_.toStdString();
  const production::SeriesQuery query = this->query();
  const std::string none = tr("no recorded values of %1 for part type %2 with these filters")
                               .arg(q(query.quantity), q(query.part_type))
                               .toStdString();
  setStatus(tr("Reading the records…"), false);
  jobs_.start(tr("Charting"), [=](Progress& progress) -> JobRunner::Finish {
    auto chart = std::make_shared<ProductionChart>();
    const auto store = production::openResultsStore(target);
    chart->database = q(store->describe());
    chart->query = query;
    chart->options = options;
    chart->series = store->series(query);
    progress.setProgress(0.6);
    progress.checkCancelled();
    if (chart->series.empty()) throw InputError(none);
    std::vector<double> values;
    values.reserve(chart->series.size());
    for (const auto& p : chart->series) values.push_back(p.value);
    chart->report = production::evaluateSpc(query.quantity, values, options);
    return [this, chart] { show(chart); };
  });
}

void ProductionPage::show(std::shared_ptr<ProductionChart> c) {
  shown_ = std::move(c);
  const production::SpcReport& r = shown_->report;
  const bool subgroups = shown_->options.chart == "xbar_r";
  const std::vector<std::string> rules = production::rulesPerPoint(r);
  ControlChartModel m;
  m.values = r.values;
  m.center = r.limits.center;
  m.lower = r.limits.lower;
  m.upper = r.limits.upper;
  m.lsl = r.spec.lower;
  m.usl = r.spec.upper;
  m.baseline_begin = r.baseline_begin;
  m.baseline_end = r.baseline_end;
  for (std::size_t i = 0; i < r.values.size(); ++i) {
    m.rules.push_back(q(rules[i]));
    const auto& p = shown_->series[production::lastValueOf(i, shown_->options, shown_->series.size())];
    m.tips.push_back(tr("part %1, %2, %3").arg(q(p.part_id), q(p.inspected_at), q(p.station)));
  }
  const QString quantity = q(r.quantity);
  m.title = subgroups ? tr("%1: subgroup means (X-bar)").arg(quantity) : tr("%1: individuals").arg(quantity);
  m.y_label = tr("inspections in time order; the baseline shaded");
  chart_->setModel(m);
  ControlChartModel s;
  // The moving range belongs between two points: the first point has none.
  s.values = r.spread;
  s.center = r.spread_limits.center;
  s.lower = r.spread_limits.lower;
  s.upper = r.spread_limits.upper;
  s.title = subgroups ? tr("%1: subgroup ranges (R)").arg(quantity) : tr("%1: moving range").arg(quantity);
  spreadChart_->setModel(s);
  exportButton_->setEnabled(true);

  QString text = tr("<b>%1 points</b> from %2").arg(r.values.size()).arg(shown_->database.toHtmlEscaped());
  text += QStringLiteral("<br>") + tr("Centre %1, control limits %2 … %3, sigma within %4")
                                       .arg(fixedText(r.limits.center, 4), fixedText(r.limits.lower, 4),
                                            fixedText(r.limits.upper, 4), fixedText(r.sigma_within, 4));
  text += QStringLiteral("<br>") + tr("Baseline: points %1 to %2").arg(r.baseline_begin + 1).arg(r.baseline_end);
  if (r.capability) {
    const auto& cap = *r.capability;
    auto opt = [](const std::optional<double>& v) { return v ? fixedText(*v, 2) : QStringLiteral("–"); };
    text += QStringLiteral("<br>") +
            tr("Specification %1 … %2: Cp %3, Cpk %4, Pp %5, Ppk %6")
                .arg(opt(r.spec.lower), opt(r.spec.upper), opt(cap.cp), opt(cap.cpk), opt(cap.pp), opt(cap.ppk));
  } else {
    text += QStringLiteral("<br>") + tr("No specification limit: give one, or choose a standard and its nominal.");
  }
  for (const auto& n : r.spec.notes) text += QStringLiteral("<br><i>") + q(n).toHtmlEscaped() + QStringLiteral("</i>");
  // Each rule broken, with its first point and how often.
  std::map<std::string, std::pair<std::size_t, std::size_t>> broken;  // name -> (first point, count)
  std::map<std::string, std::string> described;
  for (const auto& v : r.violations) {
    auto [it, fresh] = broken.emplace(v.name(), std::pair<std::size_t, std::size_t>{v.index, 0});
    ++it->second.second;
    described[v.name()] = v.description();
  }
  if (broken.empty()) {
    text += QStringLiteral("<br>") + tr("No run rule is broken: the process is in control.");
  } else {
    text += QStringLiteral("<br><b>") + tr("Out of control:") + QStringLiteral("</b>");
    for (const auto& [name, first] : broken) {
      const auto& p = shown_->series[production::lastValueOf(first.first, shown_->options, shown_->series.size())];
      text += QStringLiteral("<br>&nbsp;&nbsp;") + tr("%1 (%2): first at point %3 (part %4), points flagged %5")
                                                       .arg(q(name), q(described[name]).toHtmlEscaped())
                                                       .arg(first.first + 1)
                                                       .arg(q(p.part_id).toHtmlEscaped())
                                                       .arg(first.second);
    }
  }
  summary_->setText(text);
  setStatus(tr("Charted %1 of %2.").arg(quantity, q(shown_->query.part_type)), false);
  emit finished(true);
}

void ProductionPage::openPoint(int index) {
  if (!shown_ || index < 0) return;
  const auto& p = shown_->series[production::lastValueOf(std::size_t(index), shown_->options, shown_->series.size())];
  QString report;
  try {
    const auto store = production::openResultsStore(database_.toStdString());
    if (const auto rec = store->inspection(p.inspection_id)) report = q(rec->report_path);
  } catch (const std::exception& e) {
    setStatus(QString::fromUtf8(e.what()), true);
    return;
  }
  if (report.isEmpty() || !QFileInfo(report).isFile()) {
    setStatus(tr("Part %1 (%2) has no report file to open.").arg(q(p.part_id), q(p.inspected_at)), true);
    return;
  }
  emit reportRequested(report, q(p.inspection_id));
  setStatus(tr("Opening the report of part %1.").arg(q(p.part_id)), false);
}

bool ProductionPage::exportCsv(const QString& path) {
  if (!shown_) return false;
  try {
    writeFileAtomically(path.toStdString(), production::spcPointsCsv(shown_->report, shown_->series, shown_->options));
  } catch (const std::exception& e) {
    setStatus(QString::fromUtf8(e.what()), true);
    return false;
  }
  setStatus(tr("Wrote %1.").arg(path), false);
  return true;
}

QString ProductionPage::statusText() const { return status_->text(); }
QString ProductionPage::summaryText() const { return summary_->text(); }

void ProductionPage::setStatus(const QString& text, bool error) {
  status_->setText(text);
  status_->setStyleSheet(error ? QStringLiteral("color: #b22222;") : QString());
}

void ProductionPage::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateTexts(this);
  QWidget::changeEvent(event);
}

}  // namespace wb
