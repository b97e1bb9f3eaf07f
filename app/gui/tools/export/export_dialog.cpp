#include "app/gui/tools/export/export_dialog.h"

#include <QComboBox>
#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QTabWidget>
#include <QVBoxLayout>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "widgets/message_label.h"
#include "widgets/params/stage_panel.h"
#include "widgets/save_path.h"

namespace wb {

ExportDialog::ExportDialog(QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("exportDialog"));
  resize(1100, 720);

  planLabel_ = new QLabel(this);
  planEdit_ = new QLineEdit(this);
  planEdit_->setObjectName(QStringLiteral("planEdit"));
  browseButton_ = new QPushButton(this);
  formatLabel_ = new QLabel(this);
  formatCombo_ = new QComboBox(this);
  formatCombo_->setObjectName(QStringLiteral("formatCombo"));
  for (const Exporter* e : exporters()) formatCombo_->addItem(QString::fromUtf8(e->label()), QString(e->format()));

  auto* top = new QFormLayout;
  auto* planRow = new QHBoxLayout;
  planRow->addWidget(planEdit_, 1);
  planRow->addWidget(browseButton_);
  top->addRow(planLabel_, planRow);
  top->addRow(formatLabel_, formatCombo_);

  options_ = new StagePanel(exportOptionsDecl(), this, /*persist=*/true);
  auto* optionsScroll = new QScrollArea(this);
  optionsScroll->setWidget(options_);
  optionsScroll->setWidgetResizable(true);
  optionsScroll->setMinimumWidth(360);

  preview_ = new QTabWidget(this);
  preview_->setObjectName(QStringLiteral("programPreview"));
  warningsLabel_ = new QLabel(this);
  warningList_ = new QListWidget(this);
  warningList_->setObjectName(QStringLiteral("warningList"));
  warningList_->setMaximumHeight(110);
  auto* right = new QWidget(this);
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->setContentsMargins(0, 0, 0, 0);
  rightLayout->addWidget(preview_, 1);
  rightLayout->addWidget(warningsLabel_);
  rightLayout->addWidget(warningList_);

  auto* split = new QSplitter(this);
  split->addWidget(optionsScroll);
  split->addWidget(right);
  split->setStretchFactor(1, 1);

  status_ = makeMessageLabel(QStringLiteral("exportStatus"), this);
  saveButton_ = new QPushButton(this);
  saveButton_->setObjectName(QStringLiteral("saveProgramButton"));
  closeButton_ = new QPushButton(this);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(status_, 1);
  buttons->addWidget(saveButton_);
  buttons->addWidget(closeButton_);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(split, 1);
  layout->addLayout(buttons);

  connect(browseButton_, &QPushButton::clicked, this, &ExportDialog::browse);
  // Only an edited field is read again: a plan given by setPlan has no file.
  connect(planEdit_, &QLineEdit::editingFinished, this, [this] {
    if (planEdit_->isModified()) setPlanPath(planEdit_->text());
  });
  connect(formatCombo_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, &ExportDialog::regenerate);
  connect(options_, &StagePanel::paramsChanged, this, &ExportDialog::regenerate);
  connect(options_, &StagePanel::paramsInvalid, this, [this](const QString& why) {
    setMessage(status_, why, MessageTone::Error);
    saveButton_->setEnabled(false);
  });
  connect(saveButton_, &QPushButton::clicked, this, &ExportDialog::save);
  connect(closeButton_, &QPushButton::clicked, this, &QDialog::close);
  retranslate();
  regenerate();
}

void ExportDialog::retranslate() {
  setWindowTitle(tr("Export robot program"));
  planLabel_->setText(tr("Plan:"));
  browseButton_->setText(tr("Browse…"));
  formatLabel_->setText(tr("Controller:"));
  warningsLabel_->setText(tr("Warnings:"));
  saveButton_->setText(tr("Save program…"));
  closeButton_->setText(tr("Close"));
  planEdit_->setPlaceholderText(tr("a plan JSON file (from mesh --plan, a seam planner or by hand)"));
}

void ExportDialog::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    retranslate();
    regenerate();
  }
  QDialog::changeEvent(event);
}

void ExportDialog::setPlanPath(const QString& path) {
  planEdit_->setText(path);
  plan_.reset();
  if (!path.isEmpty()) {
    try {
      plan_ = std::make_unique<Plan>(loadPlan(path.toStdString()));
    } catch (const InputError& e) {
      setMessage(status_, QString::fromUtf8(e.what()), MessageTone::Error);
    }
  }
  regenerate();
}

void ExportDialog::setPlan(const Plan& plan, const QString& name) {
  planEdit_->setText(name);
  plan_ = std::make_unique<Plan>(plan);
  regenerate();
}

void ExportDialog::setFormat(const QString& format) {
  const int i = formatCombo_->findData(format);
  if (i >= 0) formatCombo_->setCurrentIndex(i);
}

void ExportDialog::regenerate() {
  haveProgram_ = false;
  preview_->clear();
  warningList_->clear();
  if (!plan_) {
    if (planEdit_->text().isEmpty()) setMessage(status_, tr("Choose a plan to see its program."), MessageTone::Plain);
    // else: the load error stays shown
    saveButton_->setEnabled(false);
    return;
  }
  if (!options_->isValid()) {
    saveButton_->setEnabled(false);
    return;
  }
  try {
    const Exporter& exporter = findExporter(formatCombo_->currentData().toString().toStdString(), "export");
    program_ = exporter.write(*plan_, exportOptionsFromJson(options_->params()));
    haveProgram_ = true;
  } catch (const InputError& e) {
    setMessage(status_, tr("Refused: %1").arg(QString::fromUtf8(e.what())), MessageTone::Error);
    saveButton_->setEnabled(false);
    return;
  }
  const QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
  for (const auto& f : program_.files) {
    auto* text = new QPlainTextEdit(preview_);
    text->setReadOnly(true);
    text->setFont(mono);
    text->setLineWrapMode(QPlainTextEdit::NoWrap);
    text->setPlainText(QString::fromStdString(f.text));
    preview_->addTab(text, QString::fromStdString(program_.name + f.extension));
  }
  for (const auto& w : program_.warnings) warningList_->addItem(QString::fromStdString(w));
  setMessage(status_,
             tr("%1: %2 moves in %3 file(s), %4 warning(s).")
                 .arg(QString::fromStdString(program_.name))
                 .arg(program_.moves)
                 .arg(program_.files.size())
                 .arg(program_.warnings.size()),
             MessageTone::Plain);
  saveButton_->setEnabled(true);
}

void ExportDialog::browse() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Open plan"), planEdit_->text(), tr("Plans (*.json);;All files (*)"));
  if (!path.isEmpty()) setPlanPath(path);
}

bool ExportDialog::saveTo(const QString& mainFile) {
  if (!haveProgram_) return false;
  const QFileInfo info(mainFile);
  const QString base = info.dir().filePath(info.completeBaseName());
  const Exporter& exporter = findExporter(formatCombo_->currentData().toString().toStdString(), "export");
  if (exporter.fileNameIsProgramName() &&
      info.completeBaseName().compare(QString::fromStdString(program_.name), Qt::CaseInsensitive) != 0) {
    // KRL loads a program only from a file of its own name.
    setMessage(status_,
               tr("%1: the file name must be the program name %2 for this controller")
                   .arg(mainFile, QString::fromStdString(program_.name)),
               MessageTone::Error);
    return false;
  }
  try {
    for (const auto& f : program_.files)
      writeFileAtomically((base + QString::fromStdString(f.extension)).toStdString(), f.text);
  } catch (const InputError& e) {
    setMessage(status_, QString::fromUtf8(e.what()), MessageTone::Error);
    return false;
  }
  // Every file written (KRL's .src and its .dat).
  QStringList written;
  for (const auto& f : program_.files) written << base + QString::fromStdString(f.extension);
  setMessage(status_, tr("Saved %1.").arg(written.join(QStringLiteral(", "))), MessageTone::Plain);
  return true;
}

void ExportDialog::save() {
  if (!haveProgram_) return;
  // A plan nobody placed in the robot's frames: written only when the user says so (default No), and
  // then the program's header carries the warning (Exporter::write).
  if (plan_ && isCameraFrame(*plan_)) {
    QMessageBox box(QMessageBox::Warning, tr("Plan in the camera frame"),
                    tr("The plan is in the camera frame, not in the robot base or a user frame: the program "
                       "would send the robot to the wrong place.\n\nPlan with a hand-eye result and the "
                       "shooting pose, or a UCS result (Robot frame on the planning page).\n\nSave it anyway, "
                       "with the warning in its header?"),
                    QMessageBox::Yes | QMessageBox::No, this);
    box.setObjectName(QStringLiteral("cameraFrameConfirm"));
    box.setDefaultButton(QMessageBox::No);
    if (box.exec() != QMessageBox::Yes) {
      setMessage(status_, tr("Not saved: the plan is in the camera frame."), MessageTone::Warning);
      return;
    }
  }
  const QString ext = QString::fromStdString(program_.files.front().extension);
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Save program"),
      QDir(proposedSaveFolder(planEdit_->text())).filePath(QString::fromStdString(program_.name) + ext),
      tr("Program (*%1)").arg(ext));
  if (!path.isEmpty()) saveTo(path);
}

QString ExportDialog::programText(int file) const {
  if (!haveProgram_ || file < 0 || file >= int(program_.files.size())) return {};
  return QString::fromStdString(program_.files[std::size_t(file)].text);
}
int ExportDialog::fileCount() const { return haveProgram_ ? int(program_.files.size()) : 0; }
QStringList ExportDialog::warnings() const {
  QStringList l;
  for (int i = 0; i < warningList_->count(); ++i) l << warningList_->item(i)->text();
  return l;
}
QString ExportDialog::statusText() const { return status_->text(); }
bool ExportDialog::canSave() const { return saveButton_->isEnabled(); }

}  // namespace wb
