#pragma once
// The weld path planning page (issue 7 item 4): a plan from a planner run on
// a scan — the steel-mesh planner or the pipe-saddle planner (issue 16:
// both pipes drawn, the model curve and the observed seam, the kind and the
// numbers, charts of the torch and the seam along the saddle), on a worker
// thread with progress and cancel, the parameters from each planner's
// declaration; or the V-groove multi-layer planner (issue 17 item 9: the
// section at a slider's position with its profile, fitted lines, Pt1..Pt4
// and bead layout, charts of width, depth, area and speed along the seam,
// the centreline and the beads' torch paths coloured by layer in the view)
// — or the seam matcher (issue 18 item 6: an observed seam CSV against a
// library of CAD model seams; the observed points coloured by their residual
// with a colour bar, every candidate faintly where it fits best, the chosen
// model's curve and its path bold over the scan, the score table) — or a
// plan file, drawn over the scan in a
// CloudView (the path of every weld in its process colour, a torch frame at
// each pose and a torch cone at each weld's start, the weld numbers, the bars
// as cylinders), a table of the welds and, for the mesh, of the crossings;
// selecting a row highlights its weld. The plan is saved atomically or handed
// to the ExportDialog. Self-contained: the main window gives it the loaded scan.
//
// The robot frame (issue 21): the plan is made in the camera frame of the
// scan and placed by the chosen calibration (a hand-eye result with the
// shooting pose, or a UCS result; calib::handEyePlanFrame / ucsPlanFrame, as
// `mesh --hand-eye --pose` and `mesh --ucs` do); a label always says which
// frame the plan is in, and a new choice places the shown plan again. The
// view draws the plan in the scan's coordinates whatever its frame.
#include <QColor>
#include <QImage>
#include <QPointer>
#include <QWidget>
#include <memory>

#include "algorithms/core/cloud.h"
#include "algorithms/planning/mesh_planner.h"
#include "algorithms/planning/plan.h"
#include "algorithms/planning/saddle_planner.h"
#include "algorithms/planning/seam_matcher.h"
#include "algorithms/planning/vgroove_planner.h"
#include "widgets/job_runner.h"

class QComboBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QStackedWidget;
class QPushButton;
class QSlider;
class QSpinBox;
class QSplitter;
class QTabWidget;
class QTableWidget;

namespace wb {

class CloudView;
class ColourBar;
class SeriesChart;
class GrooveSectionView;
class ExportDialog;
class StagePanel;
struct CloudGeometry;

class PlanningPage : public QWidget {
  Q_OBJECT

 public:
  // Where the shown plan came from.
  enum class Source { None, Mesh, Saddle, VGroove, Match, PlanFile };
  // The planner run on the scan (Match: on an observed seam file, no scan needed).
  enum class Planner { Mesh, Saddle, VGroove, Match };

  explicit PlanningPage(QWidget* parent = nullptr);
  ~PlanningPage() override;

  // The scan the mesh planner runs on and the plan is drawn over (e.g. the
  // main window's loaded scan). A plan planned on the previous scan is
  // cleared; an opened plan file stays and is drawn over the new scan.
  void setScan(CloudPtr cloud);
  CloudPtr scan() const { return scan_; }
  // Reads a scan file on the worker thread (as "Open scan…" does); scanLoaded follows.
  void openScanFile(const QString& path);
  // Reads a plan file (as "Open plan…" does) and shows it. A bad file shows
  // the library's message and changes nothing; returns false then.
  bool openPlanFile(const QString& path);

  // The seam found in the camera images (the seam page's "Make plan…", camera frame of the scan, mm): the
  // pipe-intersection planner compares the model curve with it instead of the seam observed in the cloud, as
  // `saddle SCAN --seam SEAM.csv` does. A new scan drops it; empty: the cloud's own.
  void setObservedSeam(std::vector<Eigen::Vector3d> seam, const QString& name);
  const std::vector<Eigen::Vector3d>& observedSeam() const { return observedSeam_; }

  // Chooses the planner (the combo box at the top); the shown plan stays.
  void setPlanner(Planner planner);
  Planner planner() const;

  // Runs the chosen planner on the scan, on a worker thread; finished() follows.
  // A refusal clears the shown plan, except the groove planner's (a scan that
  // is not a groove, rules no section meets) and the matcher's (a file that
  // cannot be read, a library with an error): its one-line message is shown
  // and the shown plan stays.
  void run();
  void cancel();
  bool isRunning() const { return jobs_.isBusy(); }

  Source source() const { return source_; }
  // The shown plan / mesh result (null when there is none).
  const Plan* plan() const { return plan_.get(); }
  const MeshResult* meshResult() const { return mesh_.get(); }
  const SaddleResult* saddleResult() const { return saddle_.get(); }
  const VGrooveResult* vgrooveResult() const { return vgroove_.get(); }
  // The matcher's files (the observed seam CSV; the library, a JSON file or
  // a folder of them), as the choosers beside its parameters hold them.
  void setMatchFiles(const QString& observedCsv, const QString& library);
  QString matchObservedFile() const;
  QString matchLibraryFile() const;
  // The shown match: its result, the library and the observed points it was
  // made from (null / empty without one).
  const SeamMatchResult* matchResult() const { return match_.get(); }
  const SeamModelLibrary* matchLibrary() const { return matchLibrary_.get(); }
  const std::vector<Eigen::Vector3d>& matchObserved() const { return matchObserved_; }
  // The chosen model as the match tab names it ("Model: NAME"), and its summary.
  QString matchModelText() const;
  QString matchSummaryText() const;
  QTableWidget* matchScoreTable() const { return scoreTable_; }
  ColourBar* residualBar() const { return residualBar_; }
  // The saddle's kind and numbers as the page shows them.
  QString saddleKindText() const;
  QString saddleSummaryText() const;
  // The groove tab: the section shown (from 0; -1 without a groove plan),
  // its line ("section k of n, s = … mm, area … mm², … beads") and the summary.
  int grooveSection() const;
  void setGrooveSection(int index);
  QString grooveSectionText() const;
  QString grooveSummaryText() const;
  // The status line: what is shown, or the last error.
  QString statusText() const;
  // The frame a plan from the scan is placed in (the camera when the chosen
  // calibration is missing or refused), and the label saying which frame the
  // shown plan is in.
  const PlanFrame& planFrame() const { return frame_; }
  QString planFrameText() const;
  // The weld highlighted in the view (index into plan()->welds), -1 for none.
  int highlightedWeld() const { return highlighted_; }

  // Writes the plan atomically; false and the message in the status line on error.
  bool savePlanTo(const QString& path);
  // Opens the export dialog (created once) on the shown plan.
  ExportDialog* showExportDialog();

  StagePanel* parameters() const { return params_; }  // the mesh planner's
  StagePanel* saddleParameters() const { return saddleParams_; }
  StagePanel* vgrooveParameters() const { return vgrooveParams_; }
  StagePanel* matchParameters() const { return matchParams_; }
  // Seed 003's values (vgroovePaperPreset) into the groove planner's panel.
  void applyVGroovePaperPreset();
  GrooveSectionView* sectionView() const { return sectionView_; }
  SeriesChart* widthChart() const { return widthChart_; }
  SeriesChart* depthChart() const { return depthChart_; }
  SeriesChart* areaChart() const { return areaChart_; }
  SeriesChart* speedChart() const { return speedChart_; }
  SeriesChart* torchChart() const { return torchChart_; }
  SeriesChart* seamChart() const { return seamChart_; }
  CloudView* view() const { return view_; }
  // The page as shown, with the 3D view's OpenGL content (QWidget::grab misses it).
  QImage renderToImage();

  // The colours of the welds' paths in the view (and the legend).
  static QColor spotColour() { return QColor(235, 60, 235); }
  static QColor arcColour() { return QColor(255, 150, 20); }

 signals:
  // A planning run ended (ok: its plan is shown).
  void finished(bool ok);
  // A scan from openScanFile is shown (ok) or was refused (its message in the status line).
  void scanLoaded(bool ok);

 protected:
  // A language change re-translates the texts set once in the constructor (retranslateTexts).
  void changeEvent(QEvent* event) override;

 private:
  void buildUi();
  void showScanGeometry(std::shared_ptr<CloudGeometry> geometry, std::vector<std::uint8_t> greys);
  void startScanJob(const QString& path, CloudPtr cloud);
  // What a planning run made: one of the results and its plan (all null on failure).
  struct Planned {
    std::shared_ptr<MeshResult> mesh;
    std::shared_ptr<SaddleResult> saddle;
    std::shared_ptr<VGrooveResult> vgroove;
    std::shared_ptr<Plan> plan;
    std::shared_ptr<SeamMatchResult> match;
    std::shared_ptr<SeamModelLibrary> library;  // the match's
    std::vector<Eigen::Vector3d> observed;      // the match's
  };
  void onPlanned(Planned planned, QString error, bool cancelled);
  void fillSaddle();
  void drawSaddle();
  void fillVGroove();
  void fitViewAndTables();
  void showGrooveSection();
  void drawVGroove();
  void runMatch();
  void fillMatch();
  void drawMatch();
  void browseMatchObserved();
  void browseMatchLibrary(bool folder);
  QString plannedName() const;
  void showLegend();
  StagePanel* activeParams() const;
  void showPlan();
  void clearPlan();
  void fillTables();
  void drawPlan();
  void frameView();
  void highlightWeld(int index);
  void setStatus(const QString& text, bool error);
  void updateButtons();
  void browseScan();
  void browsePlan();
  void browseSave();
  void browseCalibration(QLineEdit* edit, const QString& title);
  // Reads the chosen calibration into frame_ and places the shown plan again.
  void updateFrame();
  void placeShownPlan();
  void showFrameText();
  // The plan drawn over the scan: in the scan's coordinates when there is one.
  const Plan* drawnPlan() const { return scanPlan_ ? scanPlan_.get() : plan_.get(); }
  double glyphSizeMm() const;
  QColor weldColour(const PlanWeld& w) const;

  // Widgets.
  QLabel* scanLabel_ = nullptr;
  QPushButton* openScanButton_ = nullptr;
  QComboBox* plannerCombo_ = nullptr;
  QStackedWidget* paramStack_ = nullptr;
  StagePanel* params_ = nullptr;
  StagePanel* saddleParams_ = nullptr;
  StagePanel* vgrooveParams_ = nullptr;
  StagePanel* matchParams_ = nullptr;
  QWidget* matchFilesBox_ = nullptr;
  QLineEdit* matchObservedEdit_ = nullptr;
  QLineEdit* matchLibraryEdit_ = nullptr;
  QPushButton* seedPresetButton_ = nullptr;
  QPushButton* runButton_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QGroupBox* frameGroup_ = nullptr;
  QComboBox* frameCombo_ = nullptr;
  QWidget* handEyeBox_ = nullptr;
  QLineEdit* handEyeEdit_ = nullptr;
  QPushButton* handEyeBrowse_ = nullptr;
  QLineEdit* poseEdit_ = nullptr;
  QComboBox* conventionCombo_ = nullptr;
  QWidget* ucsBox_ = nullptr;
  QLineEdit* ucsEdit_ = nullptr;
  QPushButton* ucsBrowse_ = nullptr;
  QLabel* frameLabel_ = nullptr;
  QLabel* planFileLabel_ = nullptr;
  QPushButton* openPlanButton_ = nullptr;
  QPushButton* savePlanButton_ = nullptr;
  QPushButton* exportButton_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* warnings_ = nullptr;
  CloudView* view_ = nullptr;
  QLabel* legend_ = nullptr;
  QTabWidget* tables_ = nullptr;
  QSplitter* rightSplit_ = nullptr;  // the view above the tables
  bool grooveSized_ = false;         // the splitter was opened for the groove tab once
  QTableWidget* weldTable_ = nullptr;
  QTableWidget* crossingTable_ = nullptr;
  QWidget* saddleTab_ = nullptr;
  QLabel* saddleKind_ = nullptr;
  QLabel* saddleSummary_ = nullptr;
  SeriesChart* torchChart_ = nullptr;
  SeriesChart* seamChart_ = nullptr;
  QWidget* grooveTab_ = nullptr;
  GrooveSectionView* sectionView_ = nullptr;
  QSlider* sectionSlider_ = nullptr;
  QSpinBox* sectionSpin_ = nullptr;
  QLabel* sectionLabel_ = nullptr;
  QLabel* grooveSummary_ = nullptr;
  SeriesChart* widthChart_ = nullptr;
  SeriesChart* depthChart_ = nullptr;
  SeriesChart* areaChart_ = nullptr;
  SeriesChart* speedChart_ = nullptr;
  QWidget* matchTab_ = nullptr;
  QLabel* matchModel_ = nullptr;
  QLabel* matchSummary_ = nullptr;
  QTableWidget* scoreTable_ = nullptr;
  ColourBar* residualBar_ = nullptr;
  QPointer<ExportDialog> exportDialog_;

  // State.
  CloudPtr scan_;
  Source source_ = Source::None;
  std::shared_ptr<const MeshResult> mesh_;
  std::shared_ptr<const SaddleResult> saddle_;
  std::shared_ptr<const VGrooveResult> vgroove_;
  std::shared_ptr<const SeamMatchResult> match_;
  std::shared_ptr<const SeamModelLibrary> matchLibrary_;
  std::vector<Eigen::Vector3d> matchObserved_;
  std::vector<Eigen::Vector3d> observedSeam_;  // setObservedSeam's (the saddle planner's --seam)
  std::shared_ptr<const Plan> plan_;           // as saved and exported: in the plan's frame
  std::shared_ptr<const Plan> scanPlan_;  // the same in the camera frame of the scan (null: a plan file in its own)
  PlanFrame frame_;
  QString frameDescription_;  // how frame_ was made (file, setup, pose)
  QString frameError_;        // why the chosen calibration is not used
  QString planFile_;          // the file the shown plan was read from or saved to
  int highlighted_ = -1;
  bool statusIsError_ = false;
  JobRunner jobs_;                   // the mesh planner
  JobRunner scanJobs_;               // reading and preparing a scan; a newer one supersedes an older one
  int scanGeneration_ = 0;           // a scan prepared for an older setScan is dropped
  int planGeneration_ = 0;           // the scan generation the running plan was started on
  Planner running_ = Planner::Mesh;  // the planner of the running (or last) job
};

}  // namespace wb
