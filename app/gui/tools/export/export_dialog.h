#pragma once
// The robot program export dialog (issue 8): pick a plan and a controller
// format, see the program text before saving, and see every warning the
// exporter gave or the reason it refused the plan. Options come from
// exportOptionsDecl() through a generated StagePanel, as on the CLI.
#include <QDialog>
#include <memory>

#include "algorithms/export/exporter.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QTabWidget;

namespace wb {

class StagePanel;

class ExportDialog : public QDialog {
  Q_OBJECT

 public:
  explicit ExportDialog(QWidget* parent = nullptr);

  // Loads a plan file (as Browse… does); a bad file shows its message and disables Save.
  void setPlanPath(const QString& path);
  // Shows a plan made in the program (the planning page's), named `name` in the plan field.
  void setPlan(const Plan& plan, const QString& name);
  void setFormat(const QString& format);  // "rapid", "krl", ...
  // Writes the shown program beside `mainFile` (its extension replaced per file). False and a message on error.
  bool saveTo(const QString& mainFile);

  // For tests and the window: what is shown.
  QString programText(int file = 0) const;
  int fileCount() const;
  QStringList warnings() const;
  QString statusText() const;
  bool canSave() const;

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void regenerate();
  void browse();
  void save();
  void retranslate();

  std::unique_ptr<Plan> plan_;
  ExportedProgram program_;
  bool haveProgram_ = false;
  QLabel* planLabel_ = nullptr;
  QLineEdit* planEdit_ = nullptr;
  QPushButton* browseButton_ = nullptr;
  QLabel* formatLabel_ = nullptr;
  QComboBox* formatCombo_ = nullptr;
  StagePanel* options_ = nullptr;
  QTabWidget* preview_ = nullptr;
  QLabel* warningsLabel_ = nullptr;
  QListWidget* warningList_ = nullptr;
  QLabel* status_ = nullptr;
  QPushButton* saveButton_ = nullptr;
  QPushButton* closeButton_ = nullptr;
};

}  // namespace wb
