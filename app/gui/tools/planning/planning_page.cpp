#include "app/gui/tools/planning/planning_page.h"

#include <QComboBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QStackedWidget>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "algorithms/core/error.h"
#include "algorithms/core/math_constants.h"
#include "algorithms/core/pose_convention.h"
#include "algorithms/io/cloud_io.h"
#include "app/gui/tools/export/export_dialog.h"
#include "calibration/plan_frame.h"
#include "calibration/pose/pose_csv.h"
#include "widgets/charts/colour_bar.h"
#include "widgets/charts/groove_section_view.h"
#include "widgets/charts/series_chart.h"
#include "widgets/message_label.h"
#include "widgets/number_text.h"
#include "widgets/params/stage_panel.h"
#include "widgets/retranslate.h"
#include "widgets/save_path.h"
#include "widgets/view/cloud_colours.h"
#include "widgets/view/cloud_view.h"

namespace wb {

namespace {

const QString kBarsOverlay = QStringLiteral("planning_bars");
const QString kPathOverlay = QStringLiteral("planning_path");
const QString kHighlightOverlay = QStringLiteral("planning_highlight");
const QString kSaddleOverlay = QStringLiteral("planning_saddle");
const QString kVGrooveOverlay = QStringLiteral("planning_vgroove");
const QString kGrooveSectionOverlay = QStringLiteral("planning_vgroove_section");
const QString kMatchOverlay = QStringLiteral("planning_match");
const QString kMatchPointsOverlay = QStringLiteral("planning_match_points");

// The saddle's colours: the fitted pipes, the model curve, the observed seam.
const QColor kMainPipeColour(110, 160, 235), kBranchPipeColour(120, 205, 140);
const QColor kModelCurveColour(90, 220, 255), kObservedSeamColour(255, 235, 80);
// The groove's centreline and its top edges (Pt1, Pt4) in the view.
const QColor kCentrelineColour(90, 220, 255), kGrooveEdgeColour(200, 200, 215);
// The match: the other candidates faint, the chosen model's curve bold; its
// row in the score table tinted.
const QColor kCandidateColour(150, 155, 175), kChosenCurveColour(90, 220, 255), kChosenRowColour(190, 240, 255);
// The match's tab in the tables.
constexpr int kMatchTab = 4;

// The scan in grey by height: the shape stays readable and the path's
// colours are the only colours in the view.
std::vector<std::uint8_t> greyByHeight(const Cloud& cloud) {
  const HeightRange range = robustHeightRange(cloud, {});
  std::vector<std::uint8_t> rgb(3 * cloud.size());
  const float span = range.hi - range.lo;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float t = std::clamp(((*cloud.points)[i].z - range.lo) / span, 0.0f, 1.0f);
    const auto g = static_cast<std::uint8_t>(std::lround(95 + 120 * t));
    rgb[3 * i] = g;
    rgb[3 * i + 1] = g;
    rgb[3 * i + 2] = static_cast<std::uint8_t>(std::min(255, g + 8));  // a touch of blue: steel
  }
  return rgb;
}

QString point(const Eigen::Vector3d& p) {
  return QStringLiteral("(%1, %2, %3)").arg(fixedText(p.x(), 2), fixedText(p.y(), 2), fixedText(p.z(), 2));
}

double weldLength(const PlanWeld& w) {
  double length = 0;
  for (std::size_t i = 1; i < w.poses.size(); ++i) length += (w.poses[i].p - w.poses[i - 1].p).norm();
  return length;
}

QTableWidgetItem* cell(const QString& text, Qt::Alignment align = Qt::AlignCenter) {
  auto* item = new QTableWidgetItem(text);
  item->setTextAlignment(align | Qt::AlignVCenter);
  return item;
}

QTableWidget* makeTable(const QStringList& headers, const char* name, QWidget* parent) {
  auto* t = new QTableWidget(0, headers.size(), parent);
  t->setObjectName(QString::fromLatin1(name));
  t->setHorizontalHeaderLabels(headers);
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  t->horizontalHeader()->setStretchLastSection(true);
  t->verticalHeader()->setVisible(false);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setSelectionBehavior(QAbstractItemView::SelectRows);
  t->setSelectionMode(QAbstractItemView::SingleSelection);
  return t;
}

// A circle of radius r about `centre` in the plane normal to `axis`.
std::vector<Eigen::Vector3d> ring(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double r) {
  const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.normalized().cross(u);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 32; ++i) {
    const double t = 2 * kPi * i / 32;
    pts.push_back(centre + r * (std::cos(t) * u + std::sin(t) * v));
  }
  return pts;
}

}  // namespace

PlanningPage::PlanningPage(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("planningPage"));
  buildUi();
  updateButtons();
  setStatus(tr("Plan a steel mesh, a pipe intersection or a V-groove from the scan, or open a plan file."), false);
}

PlanningPage::~PlanningPage() {
  // No job (the planner, scan jobs) may outlive the page.
  jobs_.cancelAndWait();
  scanJobs_.cancelAndWait();
}

void PlanningPage::buildUi() {
  // The mesh planner: scan, parameters (from the planner's declaration), run.
  auto* meshGroup = new QGroupBox(tr("Plan from the scan"), this);
  auto* meshLayout = new QVBoxLayout(meshGroup);
  plannerCombo_ = new QComboBox(meshGroup);
  plannerCombo_->setObjectName(QStringLiteral("plannerCombo"));
  plannerCombo_->addItem(tr("Steel mesh (crossings, spot and arc welds)"));
  plannerCombo_->addItem(tr("Pipe intersection (saddle seam round the branch)"));
  plannerCombo_->addItem(tr("Groove (V-groove multi-layer)"));
  plannerCombo_->addItem(tr("Match to CAD (observed seam to model seams)"));
  meshLayout->addWidget(plannerCombo_);
  auto* scanRow = new QHBoxLayout;
  scanLabel_ = new QLabel(meshGroup);
  scanLabel_->setObjectName(QStringLiteral("scanLabel"));
  scanLabel_->setWordWrap(true);
  openScanButton_ = new QPushButton(tr("Open scan…"), meshGroup);
  openScanButton_->setObjectName(QStringLiteral("openScanButton"));
  scanRow->addWidget(scanLabel_, 1);
  scanRow->addWidget(openScanButton_);
  meshLayout->addLayout(scanRow);
  params_ = new StagePanel(meshPlannerDecl(), meshGroup, /*persist=*/true);
  saddleParams_ = new StagePanel(saddlePlannerDecl(), meshGroup, /*persist=*/true);
  saddleParams_->setObjectName(QStringLiteral("saddleParams"));
  vgrooveParams_ = new StagePanel(vgroovePlannerDecl(), meshGroup, /*persist=*/true);
  vgrooveParams_->setObjectName(QStringLiteral("vgrooveParams"));
  // The matcher's two files, above its parameters and outside their scroll
  // area (which is narrower than a parameter panel): shown for the matcher.
  matchFilesBox_ = new QWidget(meshGroup);
  matchFilesBox_->setObjectName(QStringLiteral("matchFilesBox"));
  auto* matchFiles = new QFormLayout(matchFilesBox_);
  matchFiles->setContentsMargins(0, 0, 0, 0);
  const auto matchFileRow = [this](QLineEdit*& edit, const char* name, const QString& placeholder) {
    edit = new QLineEdit(matchFilesBox_);
    edit->setObjectName(QString::fromLatin1(name));
    edit->setPlaceholderText(placeholder);
    edit->setMinimumWidth(80);
    auto* row = new QHBoxLayout;
    row->addWidget(edit, 1);
    return row;
  };
  auto* observedRow = matchFileRow(matchObservedEdit_, "matchObservedEdit", tr("x,y,z points along the seam (CSV)"));
  auto* observedBrowse = new QPushButton(tr("Browse…"), matchFilesBox_);
  observedBrowse->setObjectName(QStringLiteral("matchObservedBrowseButton"));
  observedRow->addWidget(observedBrowse);
  matchObservedEdit_->setToolTip(
      tr("The observed seam: its points in order along it, in mm in the camera frame of the scan."));
  auto* libraryRow = matchFileRow(matchLibraryEdit_, "matchLibraryEdit", tr("a JSON library or a folder of them"));
  auto* libraryFile = new QPushButton(tr("File…"), matchFilesBox_);
  libraryFile->setObjectName(QStringLiteral("matchLibraryFileButton"));
  auto* libraryFolder = new QPushButton(tr("Folder…"), matchFilesBox_);
  libraryFolder->setObjectName(QStringLiteral("matchLibraryFolderButton"));
  libraryRow->addWidget(libraryFile);
  libraryRow->addWidget(libraryFolder);
  matchLibraryEdit_->setToolTip(tr("The CAD model seams: a JSON library file, or a folder whose JSON files are read."));
  matchFiles->addRow(tr("Observed seam:"), observedRow);
  matchFiles->addRow(tr("Model library:"), libraryRow);
  meshLayout->addWidget(matchFilesBox_);
  matchParams_ = new StagePanel(seamMatcherDecl(), meshGroup, /*persist=*/true);
  matchParams_->setObjectName(QStringLiteral("matchParams"));
  // One scroll area per planner: a stack inside one area would be as wide as the widest panel.
  paramStack_ = new QStackedWidget(meshGroup);
  for (StagePanel* panel : {params_, saddleParams_, vgrooveParams_, matchParams_}) {
    auto* paramsScroll = new QScrollArea(paramStack_);
    paramsScroll->setWidget(panel);
    paramsScroll->setWidgetResizable(true);
    paramsScroll->setMinimumHeight(220);
    paramStack_->addWidget(paramsScroll);
  }
  meshLayout->addWidget(paramStack_, 1);
  seedPresetButton_ = new QPushButton(tr("Li et al. 2025 values"), meshGroup);
  seedPresetButton_->setObjectName(QStringLiteral("seedPresetButton"));
  seedPresetButton_->setToolTip(
      tr("Seed 003's values: its method, 13.0 mm² beads at 6.0 mm/s, 3 layers of 1, 2 and 3 beads, torch angle 10°, "
         "sections every 2 mm, openings 40-50° and depths 8-12 mm."));
  meshLayout->addWidget(seedPresetButton_, 0, Qt::AlignLeft);
  auto* runRow = new QHBoxLayout;
  runButton_ = new QPushButton(tr("Plan"), meshGroup);
  runButton_->setObjectName(QStringLiteral("planButton"));
  cancelButton_ = new QPushButton(tr("Cancel"), meshGroup);
  cancelButton_->setObjectName(QStringLiteral("cancelButton"));
  progress_ = new QProgressBar(meshGroup);
  progress_->setRange(0, 1000);
  progress_->setTextVisible(false);
  runRow->addWidget(runButton_);
  runRow->addWidget(cancelButton_);
  runRow->addWidget(progress_, 1);
  meshLayout->addLayout(runRow);

  // The robot frame: which calibration places the plan (issue 21).
  frameGroup_ = new QGroupBox(tr("Robot frame"), this);
  frameGroup_->setObjectName(QStringLiteral("frameGroup"));
  auto* frameLayout = new QVBoxLayout(frameGroup_);
  frameCombo_ = new QComboBox(frameGroup_);
  frameCombo_->setObjectName(QStringLiteral("frameCombo"));
  frameCombo_->addItem(tr("Camera (no calibration)"), QStringLiteral("camera"));
  frameCombo_->addItem(tr("Hand-eye result + shooting pose"), QStringLiteral("handeye"));
  frameCombo_->addItem(tr("UCS result (user frame)"), QStringLiteral("ucs"));
  frameLayout->addWidget(frameCombo_);

  handEyeBox_ = new QWidget(frameGroup_);
  auto* handEyeForm = new QFormLayout(handEyeBox_);
  handEyeForm->setContentsMargins(0, 0, 0, 0);
  auto* handEyeRow = new QHBoxLayout;
  handEyeEdit_ = new QLineEdit(handEyeBox_);
  handEyeEdit_->setObjectName(QStringLiteral("handEyeEdit"));
  handEyeEdit_->setPlaceholderText(tr("a hand-eye result (JSON)"));
  handEyeBrowse_ = new QPushButton(tr("Browse…"), handEyeBox_);
  handEyeBrowse_->setObjectName(QStringLiteral("handEyeBrowseButton"));
  handEyeRow->addWidget(handEyeEdit_, 1);
  handEyeRow->addWidget(handEyeBrowse_);
  handEyeForm->addRow(tr("Hand-eye:"), handEyeRow);
  auto* poseRow = new QHBoxLayout;
  poseEdit_ = new QLineEdit(handEyeBox_);
  poseEdit_->setObjectName(QStringLiteral("poseEdit"));
  poseEdit_->setPlaceholderText(QStringLiteral("x,y,z,a,b,c"));
  poseEdit_->setToolTip(
      tr("The shooting pose base_T_gripper: the flange in the robot base when the scan was taken, "
         "comma-separated values of the convention beside (eye-in-hand only)."));
  conventionCombo_ = new QComboBox(handEyeBox_);
  conventionCombo_->setObjectName(QStringLiteral("conventionCombo"));
  // The core's list of conventions, as --convention takes them.
  for (const QString& c : QString::fromStdString(knownPoseConventionNames()).split(QStringLiteral(", ")))
    conventionCombo_->addItem(c);
  conventionCombo_->setToolTip(tr("The pose convention of the shooting pose (see README: pose conventions)."));
  poseRow->addWidget(poseEdit_, 1);
  poseRow->addWidget(conventionCombo_);
  handEyeForm->addRow(tr("Shooting pose:"), poseRow);
  frameLayout->addWidget(handEyeBox_);

  ucsBox_ = new QWidget(frameGroup_);
  auto* ucsForm = new QFormLayout(ucsBox_);
  ucsForm->setContentsMargins(0, 0, 0, 0);
  auto* ucsRow = new QHBoxLayout;
  ucsEdit_ = new QLineEdit(ucsBox_);
  ucsEdit_->setObjectName(QStringLiteral("ucsEdit"));
  ucsEdit_->setPlaceholderText(tr("a UCS result with taught points (JSON)"));
  ucsBrowse_ = new QPushButton(tr("Browse…"), ucsBox_);
  ucsBrowse_->setObjectName(QStringLiteral("ucsBrowseButton"));
  ucsRow->addWidget(ucsEdit_, 1);
  ucsRow->addWidget(ucsBrowse_);
  ucsForm->addRow(tr("UCS:"), ucsRow);
  frameLayout->addWidget(ucsBox_);
  frameLabel_ = makeMessageLabel(QStringLiteral("planFrameLabel"), frameGroup_);
  frameLayout->addWidget(frameLabel_);

  // A plan file, drawn over the scan.
  auto* fileGroup = new QGroupBox(tr("Plan file"), this);
  auto* fileRow = new QHBoxLayout(fileGroup);
  openPlanButton_ = new QPushButton(tr("Open plan…"), fileGroup);
  openPlanButton_->setObjectName(QStringLiteral("openPlanButton"));
  planFileLabel_ = new QLabel(fileGroup);
  planFileLabel_->setObjectName(QStringLiteral("planFileLabel"));
  planFileLabel_->setWordWrap(true);
  fileRow->addWidget(openPlanButton_);
  fileRow->addWidget(planFileLabel_, 1);

  auto* outputRow = new QHBoxLayout;
  savePlanButton_ = new QPushButton(tr("Save plan…"), this);
  savePlanButton_->setObjectName(QStringLiteral("savePlanButton"));
  exportButton_ = new QPushButton(tr("Export program…"), this);
  exportButton_->setObjectName(QStringLiteral("exportProgramButton"));
  outputRow->addWidget(savePlanButton_);
  outputRow->addWidget(exportButton_);
  outputRow->addStretch(1);

  status_ = makeMessageLabel(QStringLiteral("planningStatus"), this);
  warnings_ = makeMessageLabel(QStringLiteral("planningWarnings"), this, MessageTone::Warning);

  auto* left = new QWidget(this);
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  leftLayout->addWidget(meshGroup, 1);
  leftLayout->addWidget(frameGroup_);
  leftLayout->addWidget(fileGroup);
  leftLayout->addLayout(outputRow);

  // The view with its legend, and the tables below.
  view_ = new CloudView(this);
  view_->setObjectName(QStringLiteral("planningView"));
  view_->setMinimumSize(480, 360);
  legend_ = new QLabel(this);
  legend_->setObjectName(QStringLiteral("planningLegend"));
  legend_->setWordWrap(true);
  auto* viewBox = new QWidget(this);
  auto* viewLayout = new QVBoxLayout(viewBox);
  viewLayout->setContentsMargins(0, 0, 0, 0);
  viewLayout->addWidget(view_, 1);
  residualBar_ = new ColourBar(viewBox);
  residualBar_->setObjectName(QStringLiteral("matchResidualBar"));
  residualBar_->setTitle(tr("Observed point's distance to the chosen model"));
  residualBar_->hide();  // shown with a match only
  viewLayout->addWidget(residualBar_);
  viewLayout->addWidget(legend_);
  // The status under the view, full width: a library message can be long.
  viewLayout->addWidget(status_);
  viewLayout->addWidget(warnings_);

  weldTable_ = makeTable({tr("#"), tr("Weld"), tr("Process"), tr("Poses"), tr("Length (mm)"), tr("Speed (mm/s)")},
                         "weldTable", this);
  crossingTable_ =
      makeTable({tr("#"), tr("Upper bar"), tr("Lower bar"), tr("Gap (mm)"), tr("Process"), tr("Passes"), tr("P (mm)")},
                "crossingTable", this);
  tables_ = new QTabWidget(this);
  tables_->setObjectName(QStringLiteral("planningTables"));
  tables_->addTab(crossingTable_, tr("Crossings"));
  tables_->addTab(weldTable_, tr("Welds"));
  saddleTab_ = new QWidget(this);
  saddleTab_->setObjectName(QStringLiteral("saddleTab"));
  auto* saddleLayout = new QHBoxLayout(saddleTab_);
  auto* saddleText = new QVBoxLayout;
  saddleKind_ = new QLabel(saddleTab_);
  saddleKind_->setObjectName(QStringLiteral("saddleKindLabel"));
  QFont kindFont = saddleKind_->font();
  kindFont.setBold(true);
  kindFont.setPointSizeF(kindFont.pointSizeF() * 1.2);
  saddleKind_->setFont(kindFont);
  saddleSummary_ = new QLabel(saddleTab_);
  saddleSummary_->setObjectName(QStringLiteral("saddleSummaryLabel"));
  saddleSummary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  saddleSummary_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  saddleSummary_->setWordWrap(true);  // the charts beside need the width
  saddleText->addWidget(saddleKind_);
  saddleText->addWidget(saddleSummary_, 1);
  auto* charts = new QVBoxLayout;
  torchChart_ = new SeriesChart(saddleTab_);
  torchChart_->setObjectName(QStringLiteral("torchChart"));
  torchChart_->setLabels(tr("Torch tilt from the main pipe's normal"), tr("angle round the branch (deg)"),
                         tr("tilt (deg)"));
  torchChart_->setEmptyText(tr("Plan a pipe intersection to see the torch along the saddle."));
  seamChart_ = new SeriesChart(saddleTab_);
  seamChart_->setObjectName(QStringLiteral("seamChart"));
  seamChart_->setLabels(tr("Observed seam's distance to the model curve"), tr("angle round the branch (deg)"),
                        tr("distance (mm)"));
  seamChart_->setEmptyText(tr("Where the camera saw the seam, its distance to the fitted pipes' curve."));
  charts->addWidget(torchChart_, 1);
  charts->addWidget(seamChart_, 1);
  saddleLayout->addLayout(saddleText, 1);
  saddleLayout->addLayout(charts, 1);
  tables_->addTab(saddleTab_, tr("Pipe intersection"));

  // The groove: the section at the slider, its numbers, the charts along the seam.
  grooveTab_ = new QWidget(this);
  grooveTab_->setObjectName(QStringLiteral("grooveTab"));
  auto* grooveLayout = new QHBoxLayout(grooveTab_);
  auto* sectionBox = new QVBoxLayout;
  sectionView_ = new GrooveSectionView(grooveTab_);
  sectionView_->setObjectName(QStringLiteral("grooveSectionView"));
  sectionView_->setEmptyText(
      tr("Plan a V-groove to see its sections: the profile, the fitted lines, Pt1-Pt4 and "
         "the beads."));
  auto* sliderRow = new QHBoxLayout;
  sectionSlider_ = new QSlider(Qt::Horizontal, grooveTab_);
  sectionSlider_->setObjectName(QStringLiteral("sectionSlider"));
  sectionSlider_->setRange(1, 1);
  sectionSlider_->setToolTip(tr("The section shown, along the seam"));
  sectionSpin_ = new QSpinBox(grooveTab_);
  sectionSpin_->setObjectName(QStringLiteral("sectionSpin"));
  sectionSpin_->setRange(1, 1);
  sectionSpin_->setAccelerated(true);
  sliderRow->addWidget(new QLabel(tr("Section:"), grooveTab_));
  sliderRow->addWidget(sectionSlider_, 1);
  sliderRow->addWidget(sectionSpin_);
  sectionLabel_ = new QLabel(grooveTab_);
  sectionLabel_->setObjectName(QStringLiteral("sectionLabel"));
  sectionLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  sectionLabel_->setWordWrap(true);  // a rejected section's reason can be long
  sectionBox->addWidget(sectionView_, 1);
  sectionBox->addLayout(sliderRow);
  sectionBox->addWidget(sectionLabel_);
  auto* grooveRight = new QVBoxLayout;
  grooveSummary_ = new QLabel(grooveTab_);
  grooveSummary_->setObjectName(QStringLiteral("grooveSummaryLabel"));
  grooveSummary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  grooveSummary_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  grooveSummary_->setWordWrap(true);
  auto* grooveCharts = new QGridLayout;
  const auto makeChart = [this](const char* name, const QString& title, const QString& y) {
    auto* chart = new SeriesChart(grooveTab_);
    chart->setObjectName(QString::fromLatin1(name));
    chart->setLabels(title, tr("s (mm)"), y);
    chart->setEmptyText(tr("Plan a V-groove to see it along the seam."));
    chart->setMinimumSize(200, 110);
    return chart;
  };
  widthChart_ = makeChart("grooveWidthChart", tr("Top width (Pt1 to Pt4)"), tr("width (mm)"));
  depthChart_ = makeChart("grooveDepthChart", tr("Depth"), tr("depth (mm)"));
  areaChart_ = makeChart("grooveAreaChart", tr("Section area"), tr("area (mm²)"));
  speedChart_ = makeChart("grooveSpeedChart", tr("Planned travel speed"), tr("speed (mm/s)"));
  grooveCharts->addWidget(widthChart_, 0, 0);
  grooveCharts->addWidget(depthChart_, 0, 1);
  grooveCharts->addWidget(areaChart_, 1, 0);
  grooveCharts->addWidget(speedChart_, 1, 1);
  grooveRight->addWidget(grooveSummary_);
  grooveRight->addLayout(grooveCharts, 1);
  grooveLayout->addLayout(sectionBox, 1);
  grooveLayout->addLayout(grooveRight, 1);
  tables_->addTab(grooveTab_, tr("Groove"));

  // The match: the chosen model, its numbers, the score of every model.
  matchTab_ = new QWidget(this);
  matchTab_->setObjectName(QStringLiteral("matchTab"));
  auto* matchTabLayout = new QHBoxLayout(matchTab_);
  auto* matchText = new QVBoxLayout;
  matchModel_ = new QLabel(matchTab_);
  matchModel_->setObjectName(QStringLiteral("matchModelLabel"));
  matchModel_->setFont(kindFont);
  matchModel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  matchSummary_ = new QLabel(matchTab_);
  matchSummary_->setObjectName(QStringLiteral("matchSummaryLabel"));
  matchSummary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  matchSummary_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  matchSummary_->setWordWrap(true);
  matchText->addWidget(matchModel_);
  matchText->addWidget(matchSummary_, 1);
  scoreTable_ =
      makeTable({tr("Model"), tr("Score (mm²)"), tr("RMS (mm)"), tr("Inliers (%)"), tr("Coverage (%)"), tr("Refined")},
                "matchScoreTable", matchTab_);
  scoreTable_->setToolTip(
      tr("Every model of the library where it fits best: the lowest score (the mean squared distance, misses "
         "counted at the inlier distance) is chosen. Refined: placed on every observed point; no: far from the "
         "best, placed on a subsample only."));
  matchTabLayout->addLayout(matchText, 2);
  matchTabLayout->addWidget(scoreTable_, 3);
  tables_->addTab(matchTab_, tr("Match to CAD"));

  auto* right = new QSplitter(Qt::Vertical, this);
  rightSplit_ = right;
  right->addWidget(viewBox);
  right->addWidget(tables_);
  right->setStretchFactor(0, 3);
  right->setStretchFactor(1, 2);
  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(left);
  split->addWidget(right);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 2);
  split->setSizes({420, 900});
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(split);

  connect(openScanButton_, &QPushButton::clicked, this, &PlanningPage::browseScan);
  connect(runButton_, &QPushButton::clicked, this, &PlanningPage::run);
  connect(cancelButton_, &QPushButton::clicked, this, &PlanningPage::cancel);
  connect(&jobs_, &JobRunner::progressChanged, progress_, &QProgressBar::setValue);
  connect(&jobs_, &JobRunner::stepChanged, this,
          [this](const QString& step) { status_->setText(tr("Planning… %1").arg(step)); });
  // The matcher reads its own files: a new scan does not make its result stale.
  const auto scanChanged = [this] { return running_ != Planner::Match && planGeneration_ != scanGeneration_; };
  connect(&jobs_, &JobRunner::failed, this, [this, scanChanged](const QString& message) {
    onPlanned({}, scanChanged() ? tr("The scan changed while planning: plan it again.") : message, false);
  });
  connect(&jobs_, &JobRunner::cancelled, this, [this, scanChanged] {
    if (scanChanged())
      onPlanned({}, tr("The scan changed while planning: plan it again."), false);
    else
      onPlanned({}, QString(), true);
  });
  connect(openPlanButton_, &QPushButton::clicked, this, &PlanningPage::browsePlan);
  connect(savePlanButton_, &QPushButton::clicked, this, &PlanningPage::browseSave);
  connect(exportButton_, &QPushButton::clicked, this, &PlanningPage::showExportDialog);
  // Any change of the calibration places the shown plan again, as typed.
  connect(frameCombo_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, &PlanningPage::updateFrame);
  connect(conventionCombo_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, &PlanningPage::updateFrame);
  for (QLineEdit* e : {handEyeEdit_, poseEdit_, ucsEdit_})
    connect(e, &QLineEdit::textChanged, this, &PlanningPage::updateFrame);
  connect(handEyeBrowse_, &QPushButton::clicked, this,
          [this] { browseCalibration(handEyeEdit_, tr("Open a hand-eye result")); });
  connect(ucsBrowse_, &QPushButton::clicked, this, [this] { browseCalibration(ucsEdit_, tr("Open a UCS result")); });
  connect(params_, &StagePanel::paramsInvalid, this, [this](const QString& why) {
    setStatus(why, true);
    updateButtons();
  });
  connect(params_, &StagePanel::paramsChanged, this, [this] { updateButtons(); });
  connect(saddleParams_, &StagePanel::paramsInvalid, this, [this](const QString& why) {
    setStatus(why, true);
    updateButtons();
  });
  connect(saddleParams_, &StagePanel::paramsChanged, this, [this] { updateButtons(); });
  connect(vgrooveParams_, &StagePanel::paramsInvalid, this, [this](const QString& why) {
    setStatus(why, true);
    updateButtons();
  });
  connect(vgrooveParams_, &StagePanel::paramsChanged, this, [this] { updateButtons(); });
  connect(matchParams_, &StagePanel::paramsInvalid, this, [this](const QString& why) {
    setStatus(why, true);
    updateButtons();
  });
  connect(matchParams_, &StagePanel::paramsChanged, this, [this] { updateButtons(); });
  for (QLineEdit* e : {matchObservedEdit_, matchLibraryEdit_})
    connect(e, &QLineEdit::textChanged, this, [this] { updateButtons(); });
  connect(observedBrowse, &QPushButton::clicked, this, &PlanningPage::browseMatchObserved);
  connect(libraryFile, &QPushButton::clicked, this, [this] { browseMatchLibrary(false); });
  connect(libraryFolder, &QPushButton::clicked, this, [this] { browseMatchLibrary(true); });
  connect(seedPresetButton_, &QPushButton::clicked, this, &PlanningPage::applyVGroovePaperPreset);
  // The slider and the spin box move together; either shows its section.
  connect(sectionSlider_, &QSlider::valueChanged, this, [this](int k) {
    sectionSpin_->setValue(k);
    showGrooveSection();
  });
  connect(sectionSpin_, QOverload<int>::of(&QSpinBox::valueChanged), sectionSlider_, &QSlider::setValue);
  connect(plannerCombo_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this](int index) {
    paramStack_->setCurrentIndex(index);
    showLegend();
    updateButtons();
  });
  // A crossing is weld k of the mesh plan: both tables select the same weld.
  connect(weldTable_, &QTableWidget::itemSelectionChanged, this, [this] {
    const auto rows = weldTable_->selectionModel()->selectedRows();
    highlightWeld(rows.isEmpty() ? -1 : rows.first().row());
  });
  connect(crossingTable_, &QTableWidget::itemSelectionChanged, this, [this] {
    const auto rows = crossingTable_->selectionModel()->selectedRows();
    highlightWeld(rows.isEmpty() ? -1 : rows.first().row());
  });
  scanLabel_->setText(tr("No scan: open one, or load one in the main window."));
  planFileLabel_->setText(tr("(none)"));
  showLegend();
  updateFrame();
}

void PlanningPage::setPlanner(Planner planner) {
  plannerCombo_->setCurrentIndex(planner == Planner::Match     ? 3
                                 : planner == Planner::VGroove ? 2
                                 : planner == Planner::Saddle  ? 1
                                                               : 0);
}

PlanningPage::Planner PlanningPage::planner() const {
  switch (plannerCombo_->currentIndex()) {
    case 1:
      return Planner::Saddle;
    case 2:
      return Planner::VGroove;
    case 3:
      return Planner::Match;
    default:
      return Planner::Mesh;
  }
}

StagePanel* PlanningPage::activeParams() const {
  switch (planner()) {
    case Planner::Saddle:
      return saddleParams_;
    case Planner::VGroove:
      return vgrooveParams_;
    case Planner::Match:
      return matchParams_;
    case Planner::Mesh:
      break;
  }
  return params_;
}

void PlanningPage::applyVGroovePaperPreset() {
  vgrooveParams_->setParams(vgroovePaperPreset());
  setStatus(tr("Li et al. 2025's values in the groove planner's parameters: plan to use them."), false);
}

void PlanningPage::showLegend() {
  const auto swatch = [](const QColor& c) {
    return QStringLiteral("<span style=\"color:%1; font-size:large\">&#9632;</span>").arg(c.name());
  };
  QStringList layers;
  for (int l = 1; l <= 4; ++l) layers << swatch(GrooveSectionView::layerColour(l)) + QString::number(l);
  if (planner() == Planner::Match)
    legend_->setText(tr("observed points coloured by their distance to the chosen model (bar above) &nbsp; %1 the "
                        "chosen model moved onto them &nbsp; %2 path &nbsp; %3 the other models, each where it fits "
                        "best &nbsp; torch frames: x red, y green, z blue (towards the work); cone: the torch at the "
                        "start")
                         .arg(swatch(kChosenCurveColour), swatch(arcColour()), swatch(kCandidateColour)));
  else if (planner() == Planner::VGroove)
    legend_->setText(
        tr("beads' torch paths by layer: %1 … &nbsp; %2 centreline &nbsp; %3 top edges (Pt1, Pt4) "
           "&nbsp; torch frames: x red, y green, z blue (towards the work); cone: the torch at each "
           "bead's start")
            .arg(layers.join(QStringLiteral(" &nbsp; ")), swatch(kCentrelineColour), swatch(kGrooveEdgeColour)));
  else if (planner() == Planner::Saddle)
    legend_->setText(tr("%1 arc weld (path) &nbsp; %2 main pipe &nbsp; %3 branch pipe &nbsp; %4 model curve &nbsp; "
                        "%5 observed seam &nbsp; torch frames: x red, y green, z blue (towards the work); cone: the "
                        "torch at the start")
                         .arg(swatch(arcColour()), swatch(kMainPipeColour), swatch(kBranchPipeColour),
                              swatch(kModelCurveColour), swatch(kObservedSeamColour)));
  else
    legend_->setText(tr("%1 spot weld &nbsp; %2 arc weld (path) &nbsp; %3 upper bar &nbsp; %4 lower bar &nbsp; "
                        "torch frame at each pose: x red, y green, z blue (towards the work); cone: the torch at "
                        "the start; numbers: weld order")
                         .arg(swatch(spotColour()), swatch(arcColour()), swatch(QColor(110, 160, 235)),
                              swatch(QColor(120, 205, 140))));
}

QString PlanningPage::statusText() const { return status_->text(); }

void PlanningPage::setStatus(const QString& text, bool error) {
  statusIsError_ = error;
  setMessage(status_, text, error ? MessageTone::Error : MessageTone::Plain);
  // The splitter above does not pass height-for-width on: reserve the wrapped lines.
  status_->setMinimumHeight(status_->heightForWidth(std::max(status_->width(), 400)));
}

void PlanningPage::updateButtons() {
  const bool busy = jobs_.isBusy();
  const bool match = planner() == Planner::Match;
  const bool input =
      match ? !matchObservedEdit_->text().trimmed().isEmpty() && !matchLibraryEdit_->text().trimmed().isEmpty()
            : scan_ != nullptr;
  runButton_->setEnabled(!busy && input && activeParams()->isValid());
  runButton_->setText(match ? tr("Match") : tr("Plan"));
  plannerCombo_->setEnabled(!busy);
  seedPresetButton_->setVisible(planner() == Planner::VGroove);
  matchFilesBox_->setVisible(match);
  seedPresetButton_->setEnabled(!busy);
  cancelButton_->setEnabled(busy);
  openScanButton_->setEnabled(!busy);
  openPlanButton_->setEnabled(!busy);
  savePlanButton_->setEnabled(!busy && plan_ != nullptr);
  exportButton_->setEnabled(!busy && plan_ != nullptr);
}

// ---- The scan ---------------------------------------------------------------

void PlanningPage::setScan(CloudPtr cloud) { startScanJob(QString(), std::move(cloud)); }

void PlanningPage::openScanFile(const QString& path) { startScanJob(path, nullptr); }

// Reads (when `path` is given) and prepares the scan's geometry off the GUI
// thread; a newer scan makes an older job's result stale.
void PlanningPage::startScanJob(const QString& path, CloudPtr cloud) {
  const int generation = ++scanGeneration_;
  observedSeam_.clear();  // it was found for the previous scan
  if (!cloud && path.isEmpty()) {
    scan_.reset();
    view_->setCloud(nullptr);
    scanLabel_->setText(tr("No scan: open one, or load one in the main window."));
    if (source_ == Source::Mesh || source_ == Source::Saddle || source_ == Source::VGroove) clearPlan();
    updateButtons();
    return;
  }
  if (!path.isEmpty()) scanLabel_->setText(tr("Reading %1…").arg(path));
  scanJobs_.start(path, [this, path, cloud, generation](Progress&) -> JobRunner::Finish {
    CloudPtr scan = cloud;
    std::shared_ptr<CloudGeometry> geometry;
    std::vector<std::uint8_t> greys;
    QString error;
    try {
      if (!scan) {
        auto read = readCloud(path.toStdString());
        if (read->empty()) throwInput(path.toStdString(), "the cloud has no finite points");
        scan = std::move(read);
      }
      geometry = CloudView::prepare(scan);
      greys = greyByHeight(*scan);
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    return [this, scan, geometry, greys, error, generation, path] {
      if (generation != scanGeneration_) return;
      if (!error.isEmpty()) {
        setStatus(error, true);  // the shown scan and plan stay
        scanLabel_->setText(scan_ ? QString::fromStdString(scan_->source) : tr("No scan."));
        emit scanLoaded(false);
        return;
      }
      scan_ = scan;
      const QString name = scan->source.empty() ? tr("(unnamed)") : QString::fromStdString(scan->source);
      scanLabel_->setText(tr("Scan: %1 (%2 points)").arg(QFileInfo(name).fileName()).arg(scan->size()));
      scanLabel_->setToolTip(name);
      view_->setGeometry(geometry);
      view_->setPointColours(greys);
      // A plan of the mesh belongs to the scan it was planned on; a plan file stays.
      if (source_ == Source::Mesh || source_ == Source::Saddle || source_ == Source::VGroove) {
        clearPlan();
        setStatus(tr("New scan: plan it again."), false);
      } else {
        drawPlan();
      }
      updateButtons();
      if (!path.isEmpty()) emit scanLoaded(true);
    };
  });
}

void PlanningPage::browseScan() {
  const QString filter = tr("Clouds (%1);;All files (*)").arg(QString::fromStdString(knownCloudExtensionList()));
  const QString path = QFileDialog::getOpenFileName(this, tr("Open a scan of the mesh"), QString(), filter);
  if (!path.isEmpty()) openScanFile(path);
}

// ---- The mesh planner ---------------------------------------------------------

void PlanningPage::run() {
  if (jobs_.isBusy() || !activeParams()->isValid()) return;
  if (planner() == Planner::Match) {
    runMatch();
    return;
  }
  if (!scan_) return;
  running_ = planner();
  const nlohmann::json params = activeParams()->params();
  const CloudPtr cloud = scan_;
  const int generation = scanGeneration_;
  planGeneration_ = generation;
  progress_->setValue(0);
  setStatus(tr("Planning…"), false);
  warnings_->clear();
  if (planner() == Planner::VGroove) {
    jobs_.start(tr("Planning…"), [this, params, cloud, generation](Progress& progress) -> JobRunner::Finish {
      progress.checkCancelled();
      const std::string source = cloud->source.empty() ? "scan" : cloud->source;
      // The profiles kept: the groove tab draws each section's points.
      auto vgroove = std::make_shared<VGrooveResult>(planVGroove(*cloud, params, source, progress, true));
      // The plan in the scan's (camera) frame; placeShownPlan() puts it into the chosen frame.
      auto plan = std::make_shared<Plan>(vgroovePlan(*vgroove, params, PlanFrame()));
      return [this, vgroove, plan, generation] {
        if (generation != scanGeneration_)
          onPlanned({}, tr("The scan changed while planning: plan it again."), false);
        else
          onPlanned({nullptr, nullptr, vgroove, plan}, QString(), false);
      };
    });
    updateButtons();
    return;
  }
  if (planner() == Planner::Saddle) {
    const std::vector<Eigen::Vector3d> seam = observedSeam_;
    jobs_.start(tr("Planning…"), [this, params, cloud, seam, generation](Progress& progress) -> JobRunner::Finish {
      progress.checkCancelled();
      const std::string source = cloud->source.empty() ? "scan" : cloud->source;
      auto saddle = std::make_shared<SaddleResult>(planSaddle(*cloud, params, seam, source, progress));
      // The plan in the scan's (camera) frame; placeShownPlan() puts it into the chosen frame.
      auto plan = std::make_shared<Plan>(saddlePlan(*saddle, params, PlanFrame()));
      return [this, saddle, plan, generation] {
        if (generation != scanGeneration_)
          onPlanned({}, tr("The scan changed while planning: plan it again."), false);
        else
          onPlanned({nullptr, saddle, nullptr, plan}, QString(), false);
      };
    });
    updateButtons();
    return;
  }
  jobs_.start(tr("Planning…"), [this, params, cloud, generation](Progress& progress) -> JobRunner::Finish {
    progress.checkCancelled();
    auto mesh = std::make_shared<MeshResult>(planMesh(*cloud, params, progress));
    // The plan in the scan's (camera) frame; placeShownPlan() puts it into the chosen frame.
    auto plan = std::make_shared<Plan>(meshPlan(*mesh, params));
    return [this, mesh, plan, generation] {
      if (generation != scanGeneration_)
        onPlanned({}, tr("The scan changed while planning: plan it again."), false);
      else
        onPlanned({mesh, nullptr, nullptr, plan}, QString(), false);
    };
  });
  updateButtons();
}

void PlanningPage::cancel() { jobs_.cancel(); }

void PlanningPage::setObservedSeam(std::vector<Eigen::Vector3d> seam, const QString& name) {
  observedSeam_ = std::move(seam);
  if (!observedSeam_.empty())
    setStatus(tr("The pipe-intersection planner will use the seam found in %1 (%2 points) as the observed seam: "
                 "Plan runs it.")
                  .arg(name)
                  .arg(observedSeam_.size()),
              false);
}

void PlanningPage::onPlanned(Planned planned, QString error, bool cancelled) {
  const bool made = planned.mesh || planned.saddle || planned.vgroove || planned.match;
  progress_->setValue(made ? 1000 : 0);
  if (cancelled) {
    // Nothing changes: the shown plan (if any) is still the one of this scan.
    setStatus(plan_ ? tr("Cancelled: the plan shown is the previous one.") : tr("Cancelled."), false);
    updateButtons();
    emit finished(false);
    return;
  }
  if (!made || !planned.plan) {
    if (running_ == Planner::Match) {
      // A file that cannot be read, a library with an error, an observation
      // the matcher refuses: the message, and what was shown stays.
      setStatus(
          plan_ ? tr("No match: %1 (the result shown is the previous one)").arg(error) : tr("No match: %1").arg(error),
          true);
      updateButtons();
      emit finished(false);
      return;
    }
    if (running_ == Planner::VGroove && planGeneration_ == scanGeneration_) {
      // The groove planner's refusal (not a groove, no section within the
      // rules) changes nothing: the message, and the shown plan stays.
      setStatus(plan_ ? tr("No groove plan: %1 (the plan shown is the previous one)").arg(error)
                      : tr("No groove plan: %1").arg(error),
                true);
      updateButtons();
      emit finished(false);
      return;
    }
    // No numbers beside the message: what the tables showed belongs to another run.
    clearPlan();
    setStatus(tr("No plan: %1").arg(error), true);
    updateButtons();
    emit finished(false);
    return;
  }
  mesh_ = std::move(planned.mesh);
  saddle_ = std::move(planned.saddle);
  vgroove_ = std::move(planned.vgroove);
  match_ = std::move(planned.match);
  matchLibrary_ = std::move(planned.library);
  matchObserved_ = std::move(planned.observed);
  scanPlan_ = std::move(planned.plan);
  source_ = saddle_ ? Source::Saddle : vgroove_ ? Source::VGroove : match_ ? Source::Match : Source::Mesh;
  planFile_.clear();
  planFileLabel_->setText(tr("(none)"));
  placeShownPlan();
  showPlan();
  std::vector<std::string> libraryWarnings;
  if (saddle_) {
    setStatus(tr("Pipe intersection: %1, %2 poses round the saddle, the torch turning by at most %3° between "
                 "neighbours.")
                  .arg(saddleKindText())
                  .arg(saddle_->poses.size())
                  .arg(fixedText(saddle_->max_step_deg, 3)),
              false);
    libraryWarnings = saddle_->warnings;
  } else if (vgroove_) {
    std::size_t poses = 0;
    for (const auto& b : vgroove_->beads) poses += b.poses.size();
    setStatus(tr("V-groove: %1 mm along the seam, %2 sections (%3 rejected), %4 beads in %5 layers, %6 poses.")
                  .arg(fixedText(vgroove_->length_mm, 1))
                  .arg(vgroove_->sections.size())
                  .arg(vgroove_->rejected)
                  .arg(vgroove_->beads.size())
                  .arg(vgroove_->beads_per_layer.size())
                  .arg(poses),
              false);
    libraryWarnings = vgroove_->warnings;
  } else if (match_) {
    const SeamModelScore& best = match_->scores[std::size_t(match_->chosen)];
    setStatus(tr("Matched to %1: score %2 mm², %3 mm RMS, %4 of %5 observed points within the inlier distance; the "
                 "model's path of %6 poses moved onto the part.")
                  .arg(QString::fromStdString(match_->model), fixedText(best.score, 4), fixedText(match_->rms_mm, 3))
                  .arg(match_->inliers)
                  .arg(match_->observed_points)
                  .arg(match_->path.size()),
              false);
    libraryWarnings = match_->warnings;
  } else {
    int spot = 0;
    for (const auto& c : mesh_->crossings) spot += c.process == WeldProcess::Spot;
    setStatus(tr("%1 bars (%2 upper), %3 crossings: %4 spot, %5 arc welds (gap limit %6 mm).")
                  .arg(mesh_->bars.size())
                  .arg(std::count_if(mesh_->bars.begin(), mesh_->bars.end(),
                                     [](const MeshBar& b) { return b.layer == "upper"; }))
                  .arg(mesh_->crossings.size())
                  .arg(spot)
                  .arg(int(mesh_->crossings.size()) - spot)
                  .arg(fixedText(meshWeldOptions(params_->params()).spot_max_gap_mm, 1)),
              false);
    libraryWarnings = mesh_->warnings;
  }
  QStringList warnings;
  for (const auto& w : libraryWarnings) warnings << QString::fromStdString(w);
  warnings_->setText(warnings.join(QLatin1Char('\n')));
  fitViewAndTables();
  updateButtons();
  emit finished(true);
}

// The view keeps the height its legend and messages need (the splitter does
// not pass the wrapped labels' height-for-width on); the groove tab's
// section view needs height too: it gets up to half the first time.
void PlanningPage::fitViewAndTables() {
  const QList<int> sizes = rightSplit_->sizes();
  const int total = sizes.value(0) + sizes.value(1);
  if (total <= 0) return;
  const int w = std::max(view_->width(), 400);
  const int viewNeed = view_->minimumHeight() + legend_->heightForWidth(w) + status_->heightForWidth(w) +
                       (warnings_->text().isEmpty() ? 0 : warnings_->heightForWidth(w)) + 30;
  int tables = sizes.value(1);
  if (vgroove_ && !grooveSized_) {
    grooveSized_ = true;
    tables = std::max(tables, total / 2);
  }
  tables = std::max(0, std::min(tables, total - viewNeed));
  if (tables != sizes.value(1)) rightSplit_->setSizes({total - tables, tables});
}

// ---- A plan file ----------------------------------------------------------------

bool PlanningPage::openPlanFile(const QString& path) {
  std::shared_ptr<Plan> plan;
  try {
    plan = std::make_shared<Plan>(loadPlan(path.toStdString()));
  } catch (const std::exception& e) {
    setStatus(tr("Plan not opened: %1").arg(QString::fromStdString(e.what())), true);
    return false;
  }
  // A file in the camera frame is placed like a planned scan; one in its own frame stays as it is.
  if (isCameraFrame(*plan)) {
    scanPlan_ = plan;
  } else {
    scanPlan_.reset();
    plan_ = plan;
  }
  mesh_.reset();
  saddle_.reset();
  vgroove_.reset();
  match_.reset();
  matchLibrary_.reset();
  matchObserved_.clear();
  source_ = Source::PlanFile;
  planFile_ = path;
  planFileLabel_->setText(QFileInfo(path).fileName());
  planFileLabel_->setToolTip(path);
  warnings_->clear();
  placeShownPlan();
  showPlan();
  setStatus(tr("%1: %2 welds in the frame \"%3\", drawn in the scan's coordinates.")
                .arg(QFileInfo(path).fileName())
                .arg(plan->welds.size())
                .arg(QString::fromStdString(plan->frame_name)),
            false);
  updateButtons();
  return true;
}

void PlanningPage::browsePlan() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Open plan"), planFile_, tr("Plans (*.json);;All files (*)"));
  if (!path.isEmpty()) openPlanFile(path);
}

bool PlanningPage::savePlanTo(const QString& path) {
  if (!plan_) {
    setStatus(tr("Nothing to save: plan the mesh or open a plan first."), true);
    return false;
  }
  try {
    savePlan(*plan_, path.toStdString());  // atomic: a temporary file, then rename
  } catch (const std::exception& e) {
    setStatus(tr("Plan not saved: %1").arg(QString::fromStdString(e.what())), true);
    return false;
  }
  planFile_ = path;
  setStatus(tr("Plan saved to %1.").arg(path), false);
  return true;
}

void PlanningPage::browseSave() {
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Save plan"),
      // The plan's own file, else "<scan>_plan.json" beside the scan.
      !planFile_.isEmpty()
          ? planFile_
          : proposedSavePath(scan_ ? QString::fromStdString(scan_->source) : QString(), QStringLiteral("plan.json")),
      tr("Plans (*.json);;All files (*)"));
  if (!path.isEmpty()) savePlanTo(path);
}

// The name the export dialog shows for the plan: its file, or what was planned.
QString PlanningPage::plannedName() const {
  if (!planFile_.isEmpty()) return planFile_;
  if (saddle_) return tr("(the planned pipe intersection)");
  if (vgroove_) return tr("(the planned V-groove)");
  if (match_) return tr("(the path of %1 matched to the observed seam)").arg(QString::fromStdString(match_->model));
  return tr("(the planned mesh)");
}

ExportDialog* PlanningPage::showExportDialog() {
  if (!plan_) return nullptr;
  if (!exportDialog_) exportDialog_ = new ExportDialog(this);
  exportDialog_->setPlan(*plan_, plannedName());
  exportDialog_->show();
  exportDialog_->raise();
  return exportDialog_;
}

// ---- The robot frame -------------------------------------------------------------

void PlanningPage::browseCalibration(QLineEdit* edit, const QString& title) {
  const QString path = QFileDialog::getOpenFileName(this, title, edit->text(), tr("Results (*.json);;All files (*)"));
  if (!path.isEmpty()) edit->setText(path);  // textChanged places the plan
}

void PlanningPage::updateFrame() {
  const QString choice = frameCombo_->currentData().toString();
  handEyeBox_->setVisible(choice == QLatin1String("handeye"));
  ucsBox_->setVisible(choice == QLatin1String("ucs"));
  frame_ = PlanFrame();
  frameDescription_.clear();
  frameError_.clear();
  try {
    if (choice == QLatin1String("handeye")) {
      const QString path = handEyeEdit_->text().trimmed();
      if (path.isEmpty()) {
        frameError_ = tr("choose a hand-eye result file.");
      } else {
        const calib::HandEyeTransform he = calib::readHandEyeJson(path.toStdString());
        const bool inHand = he.setup == calib::HandEyeSetup::kEyeInHand;
        // Eye-to-hand: the camera is fixed in the base, a shooting pose does not apply.
        poseEdit_->setEnabled(inHand);
        conventionCombo_->setEnabled(inHand);
        std::optional<Eigen::Isometry3d> base_T_gripper;
        const QString pose = poseEdit_->text().trimmed();
        if (inHand && pose.isEmpty())
          frameError_ = tr("type the shooting pose (the flange in the robot base when the scan was taken).");
        else if (inHand)
          base_T_gripper = poseFromText(
              pose.toStdString(), parsePoseConvention(conventionCombo_->currentText().toStdString(), "convention"),
              "shooting pose");
        if (frameError_.isEmpty()) {
          frame_ = calib::handEyePlanFrame(he, base_T_gripper, path.toStdString());
          const QString file = QFileInfo(path).fileName();
          frameDescription_ = inHand ? tr("hand-eye %1 (eye-in-hand) at the shooting pose %2 (%3)")
                                           .arg(file, pose, conventionCombo_->currentText())
                                     : tr("hand-eye %1 (eye-to-hand)").arg(file);
        }
      }
    } else if (choice == QLatin1String("ucs")) {
      const QString path = ucsEdit_->text().trimmed();
      if (path.isEmpty()) {
        frameError_ = tr("choose a UCS result file.");
      } else {
        frame_ = calib::readUcsPlanFrame(path.toStdString());
        frameDescription_ = tr("the user frame taught in %1").arg(QFileInfo(path).fileName());
      }
    }
  } catch (const std::exception& e) {
    frame_ = PlanFrame();  // never half a calibration: the camera, and the reason shown
    frameDescription_.clear();
    frameError_ = QString::fromStdString(e.what());
  }
  placeShownPlan();
}

// The shown plan from its camera-frame original into frame_; a plan file in
// its own frame is not touched.
void PlanningPage::placeShownPlan() {
  if (scanPlan_) {
    plan_ = std::make_shared<Plan>(wb::placePlan(*scanPlan_, frame_));
    if (exportDialog_ && exportDialog_->isVisible()) exportDialog_->setPlan(*plan_, plannedName());
  }
  showFrameText();
}

void PlanningPage::showFrameText() {
  QString text;
  MessageTone tone = MessageTone::Plain;
  if (plan_ && !scanPlan_) {
    text = tr("The plan file is in its own frame \"%1\": the calibration above does not apply to it.")
               .arg(QString::fromStdString(plan_->frame_name));
  } else if (frame_.name == kCameraFrameName) {
    text = plan_ ? tr("The plan is in the camera frame: not calibrated, a robot program would send the robot to the "
                      "wrong place.")
                 : tr("Plans will be in the camera frame (not calibrated).");
    tone = plan_ ? MessageTone::Warning : MessageTone::Plain;
  } else {
    text = (plan_ ? tr("The plan is in the frame \"%1\": %2.") : tr("Plans will be in the frame \"%1\": %2."))
               .arg(QString::fromStdString(frame_.name), frameDescription_);
  }
  if (!frameError_.isEmpty()) {
    text = tr("Calibration not used: %1").arg(frameError_) + QLatin1Char('\n') + text;
    tone = MessageTone::Error;
  }
  setMessage(frameLabel_, text, tone);
}

QString PlanningPage::planFrameText() const { return frameLabel_->text(); }

// ---- Showing a plan --------------------------------------------------------------

void PlanningPage::clearPlan() {
  plan_.reset();
  scanPlan_.reset();
  mesh_.reset();
  saddle_.reset();
  vgroove_.reset();
  match_.reset();
  matchLibrary_.reset();
  matchObserved_.clear();
  source_ = Source::None;
  planFile_.clear();
  planFileLabel_->setText(tr("(none)"));
  planFileLabel_->setToolTip(QString());
  showFrameText();
  highlighted_ = -1;
  weldTable_->setRowCount(0);
  crossingTable_->setRowCount(0);
  warnings_->clear();
  view_->removeOverlay(kBarsOverlay);
  view_->removeOverlay(kPathOverlay);
  view_->removeOverlay(kHighlightOverlay);
  view_->removeOverlay(kSaddleOverlay);
  view_->removeOverlay(kVGrooveOverlay);
  view_->removeOverlay(kGrooveSectionOverlay);
  view_->removeOverlay(kMatchOverlay);
  view_->removeOverlay(kMatchPointsOverlay);
  fillSaddle();
  fillVGroove();
  fillMatch();
}

void PlanningPage::showPlan() {
  highlighted_ = -1;
  view_->removeOverlay(kHighlightOverlay);
  fillTables();
  fillSaddle();
  fillVGroove();
  fillMatch();
  drawPlan();
  frameView();
  tables_->setTabEnabled(0, mesh_ != nullptr);
  tables_->setTabEnabled(2, saddle_ != nullptr);
  tables_->setTabEnabled(3, vgroove_ != nullptr);
  tables_->setTabEnabled(kMatchTab, match_ != nullptr);
  tables_->setCurrentIndex(mesh_ ? 0 : saddle_ ? 2 : vgroove_ ? 3 : match_ ? kMatchTab : 1);
}

void PlanningPage::fillTables() {
  const QColor spotTint = spotColour().lighter(170), arcTint = arcColour().lighter(160);
  weldTable_->blockSignals(true);
  weldTable_->clearContents();
  weldTable_->setRowCount(plan_ ? int(plan_->welds.size()) : 0);
  for (int k = 0; plan_ && k < int(plan_->welds.size()); ++k) {
    const PlanWeld& w = plan_->welds[std::size_t(k)];
    const bool spot = w.process == WeldProcess::Spot;
    weldTable_->setItem(k, 0, cell(QString::number(k + 1)));
    weldTable_->setItem(k, 1, cell(QString::fromStdString(w.id), Qt::AlignLeft));
    auto* process = cell(spot ? tr("spot") : tr("arc"));
    process->setBackground(spot ? spotTint : arcTint);
    process->setForeground(Qt::black);
    weldTable_->setItem(k, 2, process);
    weldTable_->setItem(k, 3, cell(QString::number(w.poses.size())));
    weldTable_->setItem(k, 4, cell(fixedText(weldLength(w), 1)));
    weldTable_->setItem(k, 5, cell(w.speed_mm_s > 0 ? fixedText(w.speed_mm_s, 1) : tr("—")));
  }
  weldTable_->blockSignals(false);

  crossingTable_->blockSignals(true);
  crossingTable_->clearContents();
  crossingTable_->setRowCount(mesh_ ? int(mesh_->crossings.size()) : 0);
  for (int k = 0; mesh_ && k < int(mesh_->crossings.size()); ++k) {
    const MeshCrossing& c = mesh_->crossings[std::size_t(k)];
    const bool spot = c.process == WeldProcess::Spot;
    crossingTable_->setItem(k, 0, cell(QString::number(k + 1)));
    crossingTable_->setItem(k, 1, cell(QString::number(c.upper)));
    crossingTable_->setItem(k, 2, cell(QString::number(c.lower)));
    crossingTable_->setItem(k, 3, cell(fixedText(c.gap_mm, 2)));
    auto* process = cell(spot ? tr("spot") : tr("arc"));
    process->setBackground(spot ? spotTint : arcTint);
    process->setForeground(Qt::black);
    crossingTable_->setItem(k, 4, process);
    crossingTable_->setItem(k, 5, cell(spot ? tr("—") : QString::number(c.passes)));
    crossingTable_->setItem(k, 6, cell(point(c.P)));
  }
  crossingTable_->blockSignals(false);
}

// The size of the torch glyphs: a bar's diameter for the mesh, else a
// twentieth of the path's extent (the plan may be in any frame).
double PlanningPage::glyphSizeMm() const {
  if (mesh_ && !mesh_->bars.empty()) {
    double sum = 0;
    for (const auto& b : mesh_->bars) sum += b.diameter_mm;
    return std::max(3.0, sum / double(mesh_->bars.size()));
  }
  Eigen::AlignedBox3d box;
  if (drawnPlan())
    for (const auto& w : drawnPlan()->welds)
      for (const auto& p : w.poses) box.extend(p.p);
  if (saddle_) return std::clamp(saddle_->branch.pipe.radius_mm / 5, 3.0, 40.0);
  // A groove's beads lie a few mm apart: glyphs about a section's top width.
  if (vgroove_ && !vgroove_->sections.empty())
    return std::clamp(0.2 * vgroove_->sections[vgroove_->sections.size() / 2].top_width_mm, 1.5, 20.0);
  if (box.isEmpty() || box.diagonal().norm() <= 0) return 10.0;
  return std::clamp(box.diagonal().norm() / 20.0, 3.0, 40.0);
}

void PlanningPage::drawPlan() {
  view_->removeOverlay(kBarsOverlay);
  view_->removeOverlay(kPathOverlay);
  view_->removeOverlay(kSaddleOverlay);
  view_->removeOverlay(kVGrooveOverlay);
  view_->removeOverlay(kMatchOverlay);
  view_->removeOverlay(kMatchPointsOverlay);
  if (!plan_) return;
  const double s = glyphSizeMm();
  if (mesh_) {
    Overlay bars;
    for (const auto& b : mesh_->bars) {
      Overlay::Cylinder c;
      c.p0 = b.point - 0.5 * b.length_mm * b.direction;
      c.p1 = b.point + 0.5 * b.length_mm * b.direction;
      c.radius_mm = 0.5 * b.diameter_mm;
      c.colour = b.layer == "upper" ? QColor(110, 160, 235) : QColor(120, 205, 140);
      c.opacity = 0.22;
      bars.cylinders.push_back(c);
      Overlay::Label l;
      l.position = c.p1 + 0.5 * b.diameter_mm * mesh_->up;
      l.text = tr("bar %1").arg(b.id);
      l.colour = QColor(205, 215, 230);
      l.font_px = 13;
      bars.labels.push_back(l);
    }
    view_->setOverlay(kBarsOverlay, bars);
  }
  drawSaddle();
  drawVGroove();
  drawMatch();
  Overlay path;
  const Plan& drawn = *drawnPlan();
  for (std::size_t k = 0; k < drawn.welds.size(); ++k) {
    const PlanWeld& w = drawn.welds[k];
    const QColor colour = weldColour(w);
    const Eigen::Vector3d toolZ = w.poses.front().q * Eigen::Vector3d::UnitZ();
    if (w.poses.size() >= 2) {
      Overlay::Polyline line;
      for (const auto& p : w.poses) line.points.push_back(p.p);
      line.colour = colour;
      line.width_px = vgroove_ ? 3 : 4;
      line.on_top = true;  // the path runs in the gap, under the upper bar's edge
      path.polylines.push_back(line);
    } else {
      // A spot weld is one pose: a ring about the torch axis marks it.
      Overlay::Polyline circle;
      circle.points = ring(w.poses.front().p, toolZ, 0.3 * s);
      circle.closed = true;
      circle.colour = colour;
      circle.width_px = 4;
      circle.on_top = true;
      path.polylines.push_back(circle);
    }
    Overlay::Marker start;
    start.centre = w.poses.front().p;
    start.radius_mm = 0.08 * s;
    start.colour = colour;
    path.markers.push_back(start);
    // A frame at every pose, or at 72 of them round a long path (a saddle
    // has thousands); a groove's beads lie side by side: 12 frames a bead;
    // a matched path runs over its observed points: 36, which leave them readable.
    const std::size_t frame_step = std::max<std::size_t>(1, w.poses.size() / (vgroove_ ? 12 : match_ ? 36 : 72));
    for (std::size_t i = 0; i < w.poses.size(); i += frame_step) {
      const PlanPose& p = w.poses[i];
      Overlay::Frame f;
      f.pose = p.frame_T_tcp();
      f.length_mm = 0.9 * s;  // long enough to show beside the bars
      f.width_px = 2;
      path.frames.push_back(f);
    }
    // The torch at the start: a cone from the wire tip up along the torch.
    Overlay::Cone torch;
    torch.apex = w.poses.front().p;
    torch.axis = -toolZ;
    torch.half_angle_deg = 14;
    torch.height_mm = 1.6 * s;
    torch.colour = QColor(215, 215, 225);
    torch.opacity = 0.3;
    path.cones.push_back(torch);
    if (vgroove_) continue;  // the beads' numbers are in the section view: here they would overlap
    Overlay::Label number;
    number.position = w.poses.front().p - 2.2 * s * toolZ;  // above the torch cone
    number.text = QString::number(k + 1);
    number.colour = colour;
    number.font_px = 16;
    path.labels.push_back(number);
  }
  view_->setOverlay(kPathOverlay, path);
}

// A weld's colour: its process, or its layer for a groove's beads.
QColor PlanningPage::weldColour(const PlanWeld& w) const {
  if (vgroove_) return GrooveSectionView::layerColour(w.layer);
  return w.process == WeldProcess::Spot ? spotColour() : arcColour();
}

// Frames the bars and the path, not the whole scan with its table: the
// crossings are what the programmer checks.
void PlanningPage::frameView() {
  Eigen::AlignedBox3d box;
  if (mesh_)
    for (const auto& b : mesh_->bars) {
      const Eigen::Vector3d r = Eigen::Vector3d::Constant(0.5 * b.diameter_mm);
      for (double t : {-0.5, 0.5}) {
        box.extend(b.point + t * b.length_mm * b.direction + r);
        box.extend(b.point + t * b.length_mm * b.direction - r);
      }
    }
  if (drawnPlan())
    for (const auto& w : drawnPlan()->welds)
      for (const auto& p : w.poses) box.extend(p.p);
  if (match_)
    for (const auto& p : matchObserved_)
      if (p.allFinite()) box.extend(p);
  if (box.isEmpty()) return;
  if (match_ && match_->path.size() >= 2) {
    // From the torch's side, the seam across the view: the S (or whatever
    // the model is) as the CAD drawing shows it, the residual colours on top.
    Eigen::Vector3d toolZ = Eigen::Vector3d::Zero();
    for (const PlanPose& q : match_->path) toolZ += q.q * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d chord = match_->path.back().p - match_->path.front().p;
    const Eigen::Vector3d up = chord.cross(-toolZ);
    if (toolZ.norm() > 0 && up.norm() > 1e-9 * chord.norm() * toolZ.norm()) {
      view_->lookAt(box.center(), -toolZ, up.normalized(), 0.22 * box.diagonal().norm());
      return;
    }
  }
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(glyphSizeMm());
  Bounds b;
  b.min = (box.min() - margin).cast<float>();
  b.max = (box.max() + margin).cast<float>();
  view_->fitViewTo(b);
}

void PlanningPage::highlightWeld(int index) {
  if (!plan_ || index < 0 || index >= int(plan_->welds.size())) index = -1;
  highlighted_ = index;
  // Both tables show the same weld selected (crossing k is weld k).
  for (QTableWidget* t : {weldTable_, crossingTable_}) {
    const QSignalBlocker block(t);
    if (index >= 0 && index < t->rowCount())
      t->selectRow(index);
    else
      t->clearSelection();
  }
  view_->removeOverlay(kHighlightOverlay);
  if (index < 0) return;
  const double s = glyphSizeMm();
  const PlanWeld& w = drawnPlan()->welds[std::size_t(index)];
  // A pale halo under the weld's own line, both over everything.
  Overlay glow;
  Overlay::Polyline halo;
  if (w.poses.size() >= 2) {
    for (const auto& p : w.poses) halo.points.push_back(p.p);
  } else {
    halo.points = ring(w.poses.front().p, w.poses.front().q * Eigen::Vector3d::UnitZ(), 0.3 * s);
    halo.closed = true;
  }
  halo.on_top = true;
  Overlay::Polyline line = halo;
  halo.colour = QColor(255, 255, 190);
  halo.width_px = 11;
  line.colour = weldColour(w);
  line.width_px = 4;
  // A white circle around the whole weld, which a few pixels of line alone do not make obvious.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : w.poses) centre += p.p;
  centre /= double(w.poses.size());
  double reach = 0;
  for (const auto& p : w.poses) reach = std::max(reach, (p.p - centre).norm());
  Overlay::Polyline circle;
  circle.points = ring(centre, w.poses.front().q * Eigen::Vector3d::UnitZ(), std::max(0.8 * s, reach + 0.4 * s));
  circle.closed = true;
  circle.colour = QColor(255, 255, 255);
  circle.width_px = 2;
  circle.on_top = true;
  glow.polylines = {halo, line, circle};
  for (const auto& p : w.poses) {
    Overlay::Marker m;
    m.centre = p.p;
    m.radius_mm = 0.12 * s;
    m.colour = QColor(255, 255, 255);
    glow.markers.push_back(m);
  }
  // Above the torch, where no bar hides it.
  const Eigen::Vector3d toolZ = w.poses.front().q * Eigen::Vector3d::UnitZ();
  Overlay::Label l;
  l.position = w.poses.front().p - 2.9 * s * toolZ;
  l.text = tr("weld %1 (%2)").arg(index + 1).arg(w.process == WeldProcess::Spot ? tr("spot") : tr("arc"));
  l.colour = QColor(255, 255, 255);
  l.font_px = 15;
  glow.labels.push_back(l);
  view_->setOverlay(kHighlightOverlay, glow);
}

// ---- The pipe intersection -------------------------------------------------------

QString PlanningPage::saddleKindText() const {
  if (!saddle_) return QString();
  switch (saddle_->kind) {
    case PipeKind::Orthogonal:
      return tr("orthogonal");
    case PipeKind::Oblique:
      return tr("oblique");
    case PipeKind::Offset:
      return tr("offset");
    case PipeKind::ObliqueOffset:
      return tr("oblique and offset");
  }
  return QString();
}

QString PlanningPage::saddleSummaryText() const { return saddleSummary_->text(); }

void PlanningPage::fillSaddle() {
  if (!saddle_) {
    saddleKind_->clear();
    saddleSummary_->clear();
    torchChart_->clear();
    seamChart_->clear();
    return;
  }
  const SaddleResult& r = *saddle_;
  saddleKind_->setText(tr("Kind: %1").arg(saddleKindText()));
  QStringList lines;
  lines << tr("Main pipe: radius %1 mm (%2 points, %3 mm RMS)")
               .arg(fixedText(r.main.pipe.radius_mm, 3))
               .arg(r.main.inliers)
               .arg(fixedText(r.main.rms_mm, 3))
        << tr("Branch pipe: radius %1 mm (%2 points, %3 mm RMS)")
               .arg(fixedText(r.branch.pipe.radius_mm, 3))
               .arg(r.branch.inliers)
               .arg(fixedText(r.branch.rms_mm, 3))
        << tr("Axis angle: %1°   offset: %2 mm")
               .arg(fixedText(r.curve.axisAngleDeg(), 3), fixedText(r.curve.offsetMm(), 3))
        << tr("Seam length: %1 mm").arg(fixedText(r.length_mm, 1))
        << tr("Seam to the model: %1 mm RMS (seen on %2 % of the curve)")
               .arg(fixedText(r.seam_rms_mm, 4), fixedText(100 * r.seen_fraction, 0))
        << tr("Poses: %1 (%2 key frames), largest torch step %3°")
               .arg(r.poses.size())
               .arg(std::count_if(r.poses.begin(), r.poses.end(), [](const SaddlePose& p) { return p.key; }))
               .arg(fixedText(r.max_step_deg, 3))
        << tr("Against the model (seed 001 Eqs. 15-16): position %1 mm RMS, attitude %2 rad RMS, %3 rad max")
               .arg(fixedText(r.position_rms_mm, 4), fixedText(r.attitude_rms_rad, 4), fixedText(r.attitude_max_rad, 4))
        << tr("Method: %1").arg(QString::fromStdString(r.method));
  saddleSummary_->setText(lines.join(QLatin1Char('\n')));
  // Along the saddle, from its start: the torch's tilt from the main pipe's
  // surface normal, and where the camera saw the seam, its distance to the model.
  std::vector<QPointF> tilt, seam;
  const std::size_t loop = std::min(r.poses.size(), r.loop_poses);
  const double phi0 = r.poses.empty() ? 0 : r.poses.front().phi;
  for (std::size_t i = 0; i < loop; ++i) {
    const SaddlePose& p = r.poses[i];
    double a = (p.phi - phi0) * kRadToDeg;
    if (a < 0) a += 360;
    const Eigen::Vector3d n = r.curve.mainNormal(p.phi);
    tilt.emplace_back(a, std::atan2(n.cross(p.axis).norm(), n.dot(p.axis)) * kRadToDeg);
  }
  std::sort(tilt.begin(), tilt.end(), [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); });
  for (std::size_t i = 0; i < r.model_samples.size(); ++i) {
    if (!r.seen[i]) continue;
    double a = (r.sample_angles[i] - phi0) * kRadToDeg;
    if (a < 0) a += 360;
    seam.emplace_back(a, (r.observed[i] - r.model_samples[i]).norm());
  }
  std::sort(seam.begin(), seam.end(), [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); });
  torchChart_->setSeries(std::move(tilt), arcColour());
  seamChart_->setSeries(std::move(seam), kObservedSeamColour.darker(130), 5.0);
}

void PlanningPage::drawSaddle() {
  view_->removeOverlay(kSaddleOverlay);
  if (!saddle_) return;
  const SaddleResult& r = *saddle_;
  Overlay o;
  const double R = r.main.pipe.radius_mm, rb = r.branch.pipe.radius_mm;
  Overlay::Cylinder main;
  main.p0 = r.main.pipe.point - (R + rb + 40) * r.main.pipe.axis;
  main.p1 = r.main.pipe.point + (R + rb + 40) * r.main.pipe.axis;
  main.radius_mm = R;
  main.colour = kMainPipeColour;
  main.opacity = 0.15;
  Overlay::Cylinder branch;
  branch.p0 = r.branch.pipe.point;
  branch.p1 = r.branch.pipe.point + (R + 60) * r.branch.pipe.axis;
  branch.radius_mm = rb;
  branch.colour = kBranchPipeColour;
  branch.opacity = 0.15;
  o.cylinders = {main, branch};
  Overlay::Polyline model;
  model.points = r.model_samples;
  model.closed = true;
  model.colour = kModelCurveColour;
  model.width_px = 2;
  model.on_top = true;
  o.polylines.push_back(model);
  // The observed seam: its seen stretches, each its own line.
  Overlay::Polyline run;
  run.colour = kObservedSeamColour;
  run.width_px = 3;
  run.on_top = true;
  for (std::size_t i = 0; i <= r.observed.size(); ++i) {
    if (i < r.observed.size() && r.seen[i]) {
      run.points.push_back(r.observed[i]);
      continue;
    }
    if (run.points.size() >= 2) o.polylines.push_back(run);
    run.points.clear();
  }
  Overlay::Label kind;
  kind.position = r.branch.pipe.point + (R + 70) * r.branch.pipe.axis;
  kind.text = saddleKindText();
  kind.colour = QColor(230, 235, 245);
  kind.font_px = 15;
  o.labels.push_back(kind);
  view_->setOverlay(kSaddleOverlay, o);
}

// ---- The V-groove ---------------------------------------------------------------

int PlanningPage::grooveSection() const { return vgroove_ ? sectionSlider_->value() - 1 : -1; }

void PlanningPage::setGrooveSection(int index) { sectionSlider_->setValue(index + 1); }

QString PlanningPage::grooveSectionText() const { return sectionLabel_->text(); }

QString PlanningPage::grooveSummaryText() const { return grooveSummary_->text(); }

void PlanningPage::fillVGroove() {
  const bool has = vgroove_ && !vgroove_->sections.empty();
  sectionSlider_->setEnabled(has);
  sectionSpin_->setEnabled(has);
  if (!has) {
    {
      const QSignalBlocker blockSlider(sectionSlider_), blockSpin(sectionSpin_);
      sectionSlider_->setRange(1, 1);
      sectionSpin_->setRange(1, 1);
    }
    sectionView_->clear();
    sectionLabel_->clear();
    grooveSummary_->clear();
    for (SeriesChart* c : {widthChart_, depthChart_, areaChart_, speedChart_}) c->clear();
    view_->removeOverlay(kGrooveSectionOverlay);
    return;
  }
  const VGrooveResult& r = *vgroove_;
  const int n = int(r.sections.size());
  {
    // The middle section first: the one the layout is most like.
    const QSignalBlocker blockSlider(sectionSlider_), blockSpin(sectionSpin_);
    sectionSlider_->setRange(1, n);
    sectionSlider_->setPageStep(std::max(1, n / 10));
    sectionSpin_->setRange(1, n);
    sectionSlider_->setValue(n / 2 + 1);
    sectionSpin_->setValue(n / 2 + 1);
  }
  showGrooveSection();

  std::vector<QPointF> width, depth, area, speed;
  double areaLo = r.sections.front().area_mm2, areaHi = areaLo;
  double speedLo = r.sections.front().speed_mm_s, speedHi = speedLo;
  for (const GrooveSection& g : r.sections) {
    width.emplace_back(g.s_mm, g.top_width_mm);
    depth.emplace_back(g.s_mm, g.depth_mm);
    area.emplace_back(g.s_mm, g.area_mm2);
    speed.emplace_back(g.s_mm, g.speed_mm_s);
    areaLo = std::min(areaLo, g.area_mm2), areaHi = std::max(areaHi, g.area_mm2);
    speedLo = std::min(speedLo, g.speed_mm_s), speedHi = std::max(speedHi, g.speed_mm_s);
  }
  widthChart_->setSeries(std::move(width), QColor(60, 120, 200));
  depthChart_->setSeries(std::move(depth), QColor(200, 80, 50));
  areaChart_->setSeries(std::move(area), QColor(95, 160, 90));
  speedChart_->setSeries(std::move(speed), arcColour());

  QStringList counts;
  for (int c : r.beads_per_layer) counts << QString::number(c);
  std::size_t poses = 0;
  for (const auto& b : r.beads) poses += b.poses.size();
  QStringList lines;
  lines << tr("Beads per layer (root first): %1, %2 beads in %3 layers")
               .arg(counts.join(QStringLiteral(", ")))
               .arg(r.beads.size())
               .arg(r.beads_per_layer.size())
        << tr("Poses: %1 (%2 a bead, one a section)").arg(poses).arg(r.beads.empty() ? 0 : r.beads.front().poses.size())
        << tr("Sections: %1 over %2 mm, %3 rejected (filled from their neighbours)")
               .arg(n)
               .arg(fixedText(r.length_mm, 1))
               .arg(r.rejected)
        << tr("Section area: %1-%2 mm²; travel speed %3-%4 mm/s")
               .arg(fixedText(areaLo, 1), fixedText(areaHi, 1), fixedText(speedLo, 2), fixedText(speedHi, 2))
        << tr("Method: %1 (%2 groove points)").arg(QString::fromStdString(r.method)).arg(r.groove_points);
  // The warnings themselves are listed under the view (and in the tooltip): the charts need the room.
  QStringList warnings;
  for (const auto& w : r.warnings) warnings << QStringLiteral("• ") + QString::fromStdString(w);
  lines << (r.warnings.empty() ? tr("Warnings: none")
                               : tr("Warnings: %1 (listed under the view)").arg(r.warnings.size()));
  grooveSummary_->setText(lines.join(QLatin1Char('\n')));
  grooveSummary_->setToolTip(warnings.join(QLatin1Char('\n')));
}

void PlanningPage::showGrooveSection() {
  if (!vgroove_ || vgroove_->sections.empty()) return;
  const VGrooveResult& r = *vgroove_;
  const int n = int(r.sections.size());
  const int k = std::clamp(sectionSlider_->value() - 1, 0, n - 1);
  const GrooveSection& g = r.sections[std::size_t(k)];
  // Its own layout (layoutBeads on its Pt1..Pt4), as the default method plans every section.
  sectionView_->setSection(g, r.beads_per_layer);
  QString text = tr("section %1 of %2, s = %3 mm, area %4 mm², %5 beads")
                     .arg(k + 1)
                     .arg(n)
                     .arg(fixedText(g.s_mm, 1))
                     .arg(fixedText(g.area_mm2, 2))
                     .arg(sectionView_->layout().beads.size());
  if (g.status == SectionStatus::Filled) text += tr(" (rejected: %1)").arg(QString::fromStdString(g.reason));
  sectionLabel_->setText(text);
  for (SeriesChart* c : {widthChart_, depthChart_, areaChart_, speedChart_}) c->setMarker(g.s_mm);
  // The section in the 3-D view: its Pt1..Pt4 outline, over everything.
  Overlay o;
  Overlay::Polyline outline;
  outline.points.assign(g.pt.begin(), g.pt.end());
  outline.closed = true;
  outline.colour = QColor(255, 255, 255);
  outline.width_px = 3;
  outline.on_top = true;
  o.polylines.push_back(outline);
  view_->setOverlay(kGrooveSectionOverlay, o);
}

// The centreline and the top edges (Pt1, Pt4) along the seam; the beads'
// paths are the plan's welds (drawPlan), coloured by layer.
void PlanningPage::drawVGroove() {
  view_->removeOverlay(kVGrooveOverlay);
  if (!vgroove_) return;
  const VGrooveResult& r = *vgroove_;
  Overlay o;
  Overlay::Polyline centre;
  centre.points = r.centreline;
  centre.colour = kCentrelineColour;
  centre.width_px = 2;
  centre.on_top = true;
  o.polylines.push_back(centre);
  for (int f : {0, 3}) {
    Overlay::Polyline edge;
    for (const GrooveSection& g : r.sections) edge.points.push_back(g.pt[std::size_t(f)]);
    edge.colour = kGrooveEdgeColour;
    edge.width_px = 1.5f;
    edge.on_top = true;
    o.polylines.push_back(edge);
  }
  view_->setOverlay(kVGrooveOverlay, o);
}

// ---- Match to CAD ----------------------------------------------------------------

void PlanningPage::setMatchFiles(const QString& observedCsv, const QString& library) {
  matchObservedEdit_->setText(observedCsv);
  matchLibraryEdit_->setText(library);
}

QString PlanningPage::matchObservedFile() const { return matchObservedEdit_->text().trimmed(); }

QString PlanningPage::matchLibraryFile() const { return matchLibraryEdit_->text().trimmed(); }

QString PlanningPage::matchModelText() const { return matchModel_->text(); }

QString PlanningPage::matchSummaryText() const { return matchSummary_->text(); }

void PlanningPage::browseMatchObserved() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open an observed seam"), matchObservedFile(),
                                                    tr("Points (*.csv *.txt);;All files (*)"));
  if (!path.isEmpty()) matchObservedEdit_->setText(path);
}

void PlanningPage::browseMatchLibrary(bool folder) {
  const QString path =
      folder ? QFileDialog::getExistingDirectory(this, tr("Choose a folder of model seams"), matchLibraryFile())
             : QFileDialog::getOpenFileName(this, tr("Open a model library"), matchLibraryFile(),
                                            tr("Libraries (*.json);;All files (*)"));
  if (!path.isEmpty()) matchLibraryEdit_->setText(path);
}

// Reads both files and matches on the worker thread: a file that cannot be
// read fails the job with the library's message, which names the file.
void PlanningPage::runMatch() {
  const QString observedPath = matchObservedFile(), libraryPath = matchLibraryFile();
  if (observedPath.isEmpty() || libraryPath.isEmpty()) {
    setStatus(tr("Choose the observed seam (CSV) and the model library (a JSON file or a folder)."), true);
    return;
  }
  running_ = Planner::Match;
  const nlohmann::json params = matchParams_->params();
  progress_->setValue(0);
  setStatus(tr("Matching…"), false);
  jobs_.start(tr("Matching…"), [this, params, observedPath, libraryPath](Progress& progress) -> JobRunner::Finish {
    progress.checkCancelled();
    const std::string source = observedPath.toStdString();
    std::vector<Eigen::Vector3d> observed = calib::readPointsCsv(source);
    auto library = std::make_shared<SeamModelLibrary>(loadSeamModelLibrary(libraryPath.toStdString()));
    progress.checkCancelled();
    auto match = std::make_shared<SeamMatchResult>(matchSeam(observed, *library, params, source, progress));
    // The path in the observed (camera) frame; placeShownPlan() puts it into the chosen frame.
    auto plan = std::make_shared<Plan>(seamMatchPlan(*match, *library, PlanFrame()));
    return [this, match, library, plan, observed = std::move(observed)]() mutable {
      Planned planned;
      planned.match = match;
      planned.library = library;
      planned.plan = plan;
      planned.observed = std::move(observed);
      onPlanned(std::move(planned), QString(), false);
    };
  });
  updateButtons();
}

void PlanningPage::fillMatch() {
  scoreTable_->clearContents();
  scoreTable_->setRowCount(0);
  residualBar_->setVisible(match_ != nullptr);
  if (!match_) {
    matchModel_->clear();
    matchSummary_->clear();
    return;
  }
  const SeamMatchResult& r = *match_;
  scoreTable_->setRowCount(int(r.scores.size()));
  for (int k = 0; k < int(r.scores.size()); ++k) {
    const SeamModelScore& m = r.scores[std::size_t(k)];
    const QString cells[] = {QString::fromStdString(m.name), fixedText(m.score, 4),
                             fixedText(m.rms_mm, 3),         fixedText(100 * m.inlier_fraction, 1),
                             fixedText(100 * m.coverage, 1), m.refined ? tr("yes") : tr("no (subsample)")};
    for (int c = 0; c < 6; ++c) {
      auto* item = cell(cells[c], c == 0 ? Qt::AlignLeft : Qt::AlignCenter);
      if (k == r.chosen) {
        QFont bold = item->font();
        bold.setBold(true);
        item->setFont(bold);
        item->setBackground(kChosenRowColour);
        item->setForeground(Qt::black);
      }
      scoreTable_->setItem(k, c, item);
    }
  }
  if (r.chosen >= 0) scoreTable_->scrollToItem(scoreTable_->item(r.chosen, 0));

  const SeamModelScore& best = r.scores[std::size_t(r.chosen)];
  matchModel_->setText(tr("Model: %1").arg(QString::fromStdString(r.model)));
  const Eigen::Isometry3d observed_T_model = r.model_T_observed.inverse();
  const Eigen::AngleAxisd turn(observed_T_model.linear());
  QStringList lines;
  lines << tr("Score: %1 mm² (the mean squared distance, misses counted at the inlier distance)")
               .arg(fixedText(best.score, 4))
        << tr("Inliers: %1 of %2 observed points (%3 %), %4 mm RMS; %5 outliers removed before matching")
               .arg(r.inliers)
               .arg(r.observed_points)
               .arg(fixedText(100 * best.inlier_fraction, 1), fixedText(r.rms_mm, 3))
               .arg(r.outliers_removed)
        << tr("Seen: %1 % of the model's length").arg(fixedText(100 * best.coverage, 1))
        << tr("The part (observed_T_model): moved by %1 mm, turned %2° about %3")
               .arg(point(observed_T_model.translation()), fixedText(turn.angle() * kRadToDeg, 3), point(turn.axis()))
        << tr("Path: %1 poses of the model's, in the observed frame").arg(r.path.size())
        << tr("Method: %1, %2 iterations, %3 ms")
               .arg(QString::fromStdString(r.method))
               .arg(r.iterations)
               .arg(fixedText(r.timing_ms, 0));
  lines << (r.warnings.empty() ? tr("Warnings: none")
                               : tr("Warnings: %1 (listed under the view)").arg(r.warnings.size()));
  matchSummary_->setText(lines.join(QLatin1Char('\n')));

  // The residual colours from 0 to nearly the largest (a few far points do not squeeze the others).
  std::vector<double> finite;
  for (double d : r.residuals_mm)
    if (std::isfinite(d)) finite.push_back(d);
  double hi = 0;
  if (!finite.empty()) {
    const std::size_t k = std::min(finite.size() - 1, std::size_t(0.98 * double(finite.size())));
    std::nth_element(finite.begin(), finite.begin() + std::ptrdiff_t(k), finite.end());
    hi = finite[k];
  }
  residualBar_->setRange(0, std::max(hi, 0.01), tr("mm"));
}

// Every candidate where it fits best (faint), the chosen model's curve
// (bold; its path is the plan's weld, drawn by drawPlan), the observed points
// by their residual over everything.
void PlanningPage::drawMatch() {
  view_->removeOverlay(kMatchOverlay);
  view_->removeOverlay(kMatchPointsOverlay);
  if (!match_ || !matchLibrary_) return;
  const SeamMatchResult& r = *match_;
  Overlay o;
  for (std::size_t k = 0; k < r.scores.size() && k < matchLibrary_->models.size(); ++k) {
    if (int(k) == r.chosen) continue;
    const SeamModel& m = matchLibrary_->models[k];
    const Eigen::Isometry3d observed_T_model = r.scores[k].model_T_observed.inverse();
    Overlay::Polyline line;
    for (const auto& p : m.points) line.points.push_back(observed_T_model * p);
    line.closed = m.closed;
    line.colour = kCandidateColour;
    line.width_px = 1.5f;
    if (line.points.empty()) continue;
    Overlay::Label name;
    name.position = line.points[line.points.size() / 4];  // not at the end, where the chosen one's name is
    name.text = QString::fromStdString(m.name);
    name.colour = kCandidateColour;
    name.font_px = 12;
    o.labels.push_back(name);
    o.polylines.push_back(std::move(line));
  }
  if (!r.model_curve.empty()) {
    Overlay::Polyline chosen;
    chosen.points = r.model_curve;
    chosen.closed = matchLibrary_->models[std::size_t(r.chosen)].closed;
    chosen.colour = kChosenCurveColour;
    chosen.width_px = 9;  // under the path's line: a rim on either side of it
    chosen.on_top = true;
    o.polylines.push_back(chosen);
    Overlay::Label name;
    name.position = r.model_curve.back();
    name.text = QString::fromStdString(r.model);
    name.colour = QColor(255, 255, 255);
    name.font_px = 16;
    o.labels.push_back(name);
  }
  view_->setOverlay(kMatchOverlay, o);

  Overlay dots;
  dots.on_top = true;  // over the path that runs through them
  Overlay::Points observed;
  observed.size_px = 8;
  const double lo = residualBar_->lo(), span = std::max(residualBar_->hi() - lo, 1e-9);
  for (std::size_t i = 0; i < matchObserved_.size() && i < r.residuals_mm.size(); ++i) {
    if (!std::isfinite(r.residuals_mm[i]) || !matchObserved_[i].allFinite()) continue;
    const Rgb8 c = heightColour(float((r.residuals_mm[i] - lo) / span));
    observed.points.push_back(matchObserved_[i]);
    observed.colours.emplace_back(c.r, c.g, c.b);
  }
  dots.points.push_back(std::move(observed));
  view_->setOverlay(kMatchPointsOverlay, dots);
}

QImage PlanningPage::renderToImage() {
  QImage image = grab().toImage();
  QPainter painter(&image);
  painter.drawImage(view_->mapTo(this, QPoint(0, 0)), view_->renderToImage());
  return image;
}

void PlanningPage::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateTexts(this);
  QWidget::changeEvent(event);
}

}  // namespace wb
