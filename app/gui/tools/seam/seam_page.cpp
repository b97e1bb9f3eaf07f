#include "app/gui/tools/seam/seam_page.h"

#include <QComboBox>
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
#include <QSplitter>
#include <QStackedWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <opencv2/imgproc.hpp>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/vision/edge_chains.h"
#include "algorithms/vision/frame_io.h"
#include "app/gui/tools/frame/frame_file_rows.h"
#include "app/gui/tools/frame/frame_image.h"
#include "calibration/pose/pose_csv.h"
#include "widgets/charts/series_chart.h"
#include "widgets/message_label.h"
#include "widgets/number_text.h"
#include "widgets/panel_scroll_area.h"
#include "widgets/params/stage_panel.h"
#include "widgets/retranslate.h"
#include "widgets/save_path.h"
#include "widgets/view/cloud_view.h"
#include "widgets/view/image_overlay_view.h"

namespace wb {

namespace {

// The edge pixels, a rejected chain, the ROI; in 3-D the lifted points, the B-spline and the frame's points.
const QColor kEdgeColour(150, 255, 170), kRejectedColour(215, 218, 228), kRoiColour(255, 210, 0);
const QColor kLiftedColour(255, 150, 20), kCurveColour(40, 230, 255);
const QColor kFramePointColour(105, 108, 118), kRoiPointColour(175, 178, 190);
const char* const kSeamOverlay = "seam_from_images";

// A colour per chain, bright over a grey image and apart from the edges' green and the ROI's yellow.
QColor chainColour(int k) {
  static const QColor palette[] = {QColor(255, 60, 200),  QColor(60, 170, 255), QColor(255, 120, 30),
                                   QColor(170, 90, 255),  QColor(255, 70, 70),  QColor(40, 220, 220),
                                   QColor(255, 160, 200), QColor(140, 200, 60)};
  return palette[k % int(std::size(palette))];
}

QPolygonF chainPolygon(const vision::EdgeChain& chain) {
  QPolygonF p;
  p.reserve(int(chain.pixels.size()));
  for (const cv::Point& q : chain.pixels) p << QPointF(q.x, q.y);
  return p;
}

QRect toQRect(const cv::Rect& r) { return QRect(r.x, r.y, r.width, r.height); }
cv::Rect toCvRect(const QRect& r) { return cv::Rect(r.x(), r.y(), r.width(), r.height()); }

bool insideImage(const cv::Rect& roi, const cv::Size& size) {
  return (roi & cv::Rect(0, 0, size.width, size.height)) == roi;
}

// The grey-level rule's ROI (seed 004 §3.1.2) as seam --roi grey [--roi-image HIGH] finds it: on `image`, or on the
// image at high exposure `highPath` (of the same size; `sizeMessage` says otherwise, with %1 its size, %2 the
// image's path and %3 its size).
cv::Rect greyRuleRoi(const cv::Mat& image, const std::string& imagePath, const QString& highPath,
                     const QString& sizeMessage) {
  if (highPath.isEmpty())
    return vision::darkRegionRoi(image, vision::kDarkRoiThreshold, vision::kDarkRoiMarginPx, imagePath);
  const std::string high = highPath.toStdString();
  const cv::Mat bright = vision::readImage(high);
  if (bright.size() != image.size())
    throwInput(high,
               sizeMessage
                   .arg(QStringLiteral("%1 x %2").arg(bright.cols).arg(bright.rows), QString::fromStdString(imagePath),
                        QStringLiteral("%1 x %2").arg(image.cols).arg(image.rows))
                   .toStdString());
  return vision::darkRegionRoi(bright, vision::kDarkRoiThreshold, vision::kDarkRoiMarginPx, high);
}

// The arc length along `curve` (mm) at each parameter of `ts`: a table of 2000 chords, interpolated.
std::vector<double> arcLengthsAt(const traj::BSpline& curve, const std::vector<double>& ts) {
  constexpr int kSteps = 2000;
  std::vector<double> table(kSteps + 1, 0.0);
  Eigen::Vector3d previous = curve.eval(0);
  for (int k = 1; k <= kSteps; ++k) {
    const Eigen::Vector3d p = curve.eval(double(k) / kSteps);
    table[k] = table[k - 1] + (p - previous).norm();
    previous = p;
  }
  std::vector<double> out;
  out.reserve(ts.size());
  for (double t : ts) {
    const double u = std::clamp(t, 0.0, 1.0) * kSteps;
    const int k = std::min(kSteps - 1, int(u));
    out.push_back(table[k] + (u - k) * (table[k + 1] - table[k]));
  }
  return out;
}

// The frame's points: dark grey, those in the ROI lighter.
std::vector<std::uint8_t> frameColours(const Cloud& cloud, const cv::Rect& roi) {
  std::vector<std::uint8_t> rgb(3 * cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const int u = int(cloud.pixel[i] % cloud.width), v = int(cloud.pixel[i] / cloud.width);
    const QColor c = roi.empty() || roi.contains(cv::Point(u, v)) ? kRoiPointColour : kFramePointColour;
    rgb[3 * i] = std::uint8_t(c.red());
    rgb[3 * i + 1] = std::uint8_t(c.green());
    rgb[3 * i + 2] = std::uint8_t(c.blue());
  }
  return rgb;
}

}  // namespace

SeamPage::SeamPage(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("seamPage"));
  buildUi();
  updateButtons();
  setStatus(tr("Choose a frame (image, organised cloud and intrinsics), the region of interest and the parameters, "
               "then find the seam."),
            false);
}

SeamPage::~SeamPage() {
  // The jobs read nothing of the page, but their finishes would.
  jobs_.cancelAndWait();
  previewJobs_.cancelAndWait();
}

void SeamPage::buildUi() {
  auto* inputs = new QGroupBox(tr("Frame and region of interest"), this);
  auto* inputsLayout = new QVBoxLayout(inputs);
  FrameFileRows::Texts texts;
  texts.imageTip =
      tr("The camera image the edges are found in. PREFIX.pcd and PREFIX.yaml beside PREFIX.png are "
         "proposed as its frame.");
  texts.cloudPlaceholder = tr("organised cloud (.pcd) or depth image");
  texts.cloudTip =
      tr("The frame's organised point map (the image's size) or its depth image: each chain pixel is "
         "lifted to 3-D through it.");
  texts.intrinsicsPlaceholder = tr("the camera's YAML");
  texts.intrinsicsTip = tr("The camera matrix that back-projects the seam points to the camera frame (mm).");
  files_ = new FrameFileRows(QStringLiteral("seam"), texts, inputs);
  FrameFileRows::Texts pairTexts;
  pairTexts.imageTip =
      tr("The rectifiable pair's left image; the right image and stereo.yaml beside it are proposed. "
         "The region of interest is in this image.");
  pairTexts.cloudPlaceholder = tr("the right camera's image");
  pairTexts.cloudTip = tr("The pair's right image, of the left image's size.");
  pairTexts.intrinsicsPlaceholder = tr("stereo.yaml (K1 D1 K2 D2 R T)");
  pairTexts.intrinsicsTip = tr("The pair's calibration as cv::stereoCalibrate writes it (T in mm).");
  stereoFiles_ = new FrameFileRows(QStringLiteral("seam"), pairTexts, inputs, FrameFileRows::Kind::StereoPair);
  sourceCombo_ = new QComboBox(inputs);
  sourceCombo_->setObjectName(QStringLiteral("seamSourceCombo"));
  sourceCombo_->addItem(tr("One frame: image and organised cloud (mono + depth)"));
  sourceCombo_->addItem(tr("Stereo pair: left and right images"));
  sourceCombo_->setToolTip(
      tr("One frame: each chain pixel lifted through the organised cloud (seed 001; methods "
         "default and paper001). A stereo pair: the chains matched along the rectified rows "
         "and triangulated (seed 004; methods default and paper004)."));
  auto* sourceForm = new QFormLayout;
  sourceForm->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  sourceForm->addRow(tr("Seam from:"), sourceCombo_);
  inputsLayout->addLayout(sourceForm);
  fileStack_ = new QStackedWidget(inputs);
  for (FrameFileRows* rows : {files_, stereoFiles_}) {
    auto* page = new QWidget(fileStack_);
    rows->form()->setContentsMargins(0, 0, 0, 0);
    page->setLayout(rows->form());
    fileStack_->addWidget(page);
  }
  fileStack_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Maximum);
  inputsLayout->addWidget(fileStack_);
  auto* roiForm = new QFormLayout;
  roiForm->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  inputsLayout->addLayout(roiForm);

  // The region of interest, as the CLI's --roi: none, a rectangle, or the grey-level rule.
  roiCombo_ = new QComboBox(inputs);
  roiCombo_->setObjectName(QStringLiteral("seamRoiCombo"));
  roiCombo_->addItem(tr("Whole image"));
  roiCombo_->addItem(tr("Rectangle drawn on the image"));
  roiCombo_->addItem(tr("Grey-level rule (dark region, τ = 80)"));
  roiCombo_->setToolTip(
      tr("Where the seam is searched: the whole image; a rectangle drawn with the mouse (Draw, then drag over the "
         "image); or seed 004's grey-level rule: the image binarised below 80, the dark region spanning the longest "
         "distance, its box and 10 px round it."));
  drawButton_ = new QToolButton(inputs);
  drawButton_->setObjectName(QStringLiteral("seamDrawRoiButton"));
  drawButton_->setText(tr("Draw"));
  drawButton_->setCheckable(true);
  drawButton_->setToolTip(tr("Drag over the image to draw the region of interest; the view pans again afterwards."));
  roiLabel_ = new QLabel(inputs);
  roiLabel_->setObjectName(QStringLiteral("seamRoiLabel"));
  auto* roiRow = new QHBoxLayout;
  roiRow->addWidget(roiCombo_, 1);
  roiRow->addWidget(drawButton_);
  roiForm->addRow(tr("Region:"), roiRow);
  roiForm->addRow(QString(), roiLabel_);
  roiImageEdit_ = files_->addFileRow(
      QStringLiteral("RoiImage"), tr("High exposure:"), tr("optional: the image at high exposure, for the grey rule"),
      tr("With the grey-level rule: the same view taken at high exposure, where the plates saturate and the seam "
         "stays dark; the rule is applied to it instead of the frame's image (the CLI's --roi-image)."),
      tr("Open the image taken at high exposure"), tr("Images (*.png *.tif *.tiff *.jpg *.jpeg *.bmp);;All files (*)"),
      roiForm);

  // The parameters, each from its declaration, in one scroll area: the method is the seam's first.
  seamParams_ = new StagePanel(vision::monoSeamDecl(), inputs, /*persist=*/true);
  seamParams_->setObjectName(QStringLiteral("seamParams"));
  stereoParams_ = new StagePanel(vision::stereoSeamDecl(), inputs, /*persist=*/true);
  stereoParams_->setObjectName(QStringLiteral("seamStereoParams"));
  stereoParams_->hide();  // shown with the stereo form (hidden, it takes no room, unlike a stacked page)
  fitParams_ = new StagePanel(traj::bsplineFitDecl(), inputs, /*persist=*/true);
  fitParams_->setObjectName(QStringLiteral("seamFitParams"));
  auto* paramsBox = new QWidget(inputs);
  auto* paramsLayout = new QVBoxLayout(paramsBox);
  paramsLayout->setContentsMargins(0, 0, 0, 0);
  paramsLayout->addWidget(seamParams_);
  paramsLayout->addWidget(stereoParams_);
  paramsLayout->addWidget(fitParams_);
  paramsLayout->addStretch(1);
  auto* paramsScroll = new PanelScrollArea(inputs);
  paramsScroll->setWidget(paramsBox);
  paramsScroll->setWidgetResizable(true);
  paramsScroll->setMinimumHeight(220);
  paramsScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  inputsLayout->addWidget(paramsScroll, 1);

  auto* runRow = new QHBoxLayout;
  runButton_ = new QPushButton(tr("Find the seam"), inputs);
  runButton_->setObjectName(QStringLiteral("seamRunButton"));
  cancelButton_ = new QPushButton(tr("Cancel"), inputs);
  cancelButton_->setObjectName(QStringLiteral("seamCancelButton"));
  progress_ = new QProgressBar(inputs);
  progress_->setObjectName(QStringLiteral("seamProgress"));
  progress_->setRange(0, 1000);
  progress_->setTextVisible(false);
  runRow->addWidget(runButton_);
  runRow->addWidget(cancelButton_);
  runRow->addWidget(progress_, 1);
  inputsLayout->addLayout(runRow);

  auto* resultGroup = new QGroupBox(tr("Seam"), this);
  auto* resultLayout = new QVBoxLayout(resultGroup);
  summary_ = new QLabel(resultGroup);
  summary_->setObjectName(QStringLiteral("seamSummary"));
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  summary_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  summary_->setWordWrap(true);
  summary_->setText(tr("No seam yet."));
  resultLayout->addWidget(summary_);
  auto* buttons = new QHBoxLayout;
  saveButton_ = new QPushButton(tr("Save seam…"), resultGroup);
  saveButton_->setObjectName(QStringLiteral("seamSaveButton"));
  saveButton_->setToolTip(
      tr("Writes the seam's points, 1 point per output spacing along the curve, as CSV x,y,z "
         "(mm, camera frame), as weldbench-cli seam -o does."));
  planButton_ = new QPushButton(tr("Make plan…"), resultGroup);
  planButton_->setObjectName(QStringLiteral("seamPlanButton"));
  planButton_->setToolTip(
      tr("Opens the planning page's pipe-intersection planner on the frame's cloud with this "
         "seam as the observed seam (weldbench-cli saddle SCAN --seam SEAM.csv)."));
  buttons->addWidget(saveButton_);
  buttons->addWidget(planButton_);
  buttons->addStretch(1);
  resultLayout->addLayout(buttons);

  auto* left = new QWidget(this);
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  leftLayout->addWidget(inputs, 1);
  leftLayout->addWidget(resultGroup);

  // The image with the edges, the chains and the ROI; the frame in 3-D beside it; the residuals under both.
  imageView_ = new ImageOverlayView(this);
  imageView_->setObjectName(QStringLiteral("seamImageView"));
  imageView_->setMinimumSize(360, 300);
  imageView_->setEmptyText(tr("Choose a frame to see its image with the edges and chains found in it."));
  preview_ = makeMessageLabel(QStringLiteral("seamPreview"), this);
  legend_ = new QLabel(this);
  legend_->setObjectName(QStringLiteral("seamLegend"));
  legend_->setWordWrap(true);
  auto* imageBox = new QWidget(this);
  auto* imageLayout = new QVBoxLayout(imageBox);
  imageLayout->setContentsMargins(0, 0, 0, 0);
  imageLayout->addWidget(imageView_, 1);
  imageLayout->addWidget(preview_);
  imageLayout->addWidget(legend_);

  auto* viewBox = new QWidget(this);
  auto* viewLayout = new QVBoxLayout(viewBox);
  viewLayout->setContentsMargins(0, 0, 0, 0);
  view_ = new CloudView(viewBox);
  view_->setObjectName(QStringLiteral("seamView"));
  view_->setMinimumSize(320, 300);
  viewLegend_ = new QLabel(viewBox);
  viewLegend_->setObjectName(QStringLiteral("seamViewLegend"));
  viewLegend_->setWordWrap(true);
  viewLayout->addWidget(view_, 1);
  viewLayout->addWidget(viewLegend_);

  auto* views = new QSplitter(Qt::Horizontal, this);
  views->addWidget(imageBox);
  views->addWidget(viewBox);
  views->setStretchFactor(0, 1);
  views->setStretchFactor(1, 1);

  residualChart_ = new SeriesChart(this);
  residualChart_->setObjectName(QStringLiteral("seamResidualChart"));
  residualChart_->setEmptyText(tr("The fitted points' distances to the B-spline appear here."));
  auto* rightSplit = new QSplitter(Qt::Vertical, this);
  rightSplit->addWidget(views);
  rightSplit->addWidget(residualChart_);
  rightSplit->setStretchFactor(0, 4);
  rightSplit->setStretchFactor(1, 1);

  status_ = makeMessageLabel(QStringLiteral("seamStatus"), this);
  auto* right = new QWidget(this);
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->setContentsMargins(0, 0, 0, 0);
  rightLayout->addWidget(rightSplit, 1);
  rightLayout->addWidget(status_);

  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(left);
  split->addWidget(right);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 2);
  split->setSizes({440, 1000});
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(split);

  writeLegends();
  showRoi();
  roiImageEdit_->setEnabled(false);  // the grey rule's

  connect(runButton_, &QPushButton::clicked, this, &SeamPage::run);
  connect(cancelButton_, &QPushButton::clicked, this, &SeamPage::cancel);
  connect(saveButton_, &QPushButton::clicked, this, &SeamPage::browseSave);
  connect(planButton_, &QPushButton::clicked, this, [this] {
    if (result_ && !result_->seam.points.empty()) emit planRequested(result_->cloudPath, result_->seam.points);
  });
  connect(&jobs_, &JobRunner::progressChanged, progress_, &QProgressBar::setValue);
  connect(&jobs_, &JobRunner::stepChanged, this,
          [this](const QString& step) { setStatus(tr("Finding the seam… %1").arg(step), false); });
  connect(&jobs_, &JobRunner::failed, this, [this](const QString& message) { onFinished(nullptr, message); });
  connect(&jobs_, &JobRunner::cancelled, this, [this] { onFinished(nullptr, QString()); });
  connect(&jobs_, &JobRunner::busyChanged, this, [this] { updateButtons(); });
  // A failed preview (an image that cannot be read) says so under the image; the latest change still gets its turn.
  connect(&previewJobs_, &JobRunner::failed, this, [this](const QString& message) {
    setMessage(preview_, message, MessageTone::Error);
    if (previewPending_) startPreview();
  });
  connect(&previewJobs_, &JobRunner::cancelled, this, [this] {
    if (previewPending_) startPreview();
  });
  for (StagePanel* panel : {seamParams_, stereoParams_, fitParams_}) {
    connect(panel, &StagePanel::paramsInvalid, this, [this](const QString& why) {
      setStatus(why, true);
      updateButtons();
    });
    connect(panel, &StagePanel::paramsChanged, this, [this] { updateButtons(); });
  }
  // Only the edge and chain parameters change the preview; every change of the seam's panel schedules one
  // (the others cost a preview of the same edges, which is cheap and keeps the page free of key names).
  connect(seamParams_, &StagePanel::paramsChanged, this, [this] {
    if (source() == Source::Frame) schedulePreview();
  });
  connect(stereoParams_, &StagePanel::paramsChanged, this, [this] {
    if (source() == Source::StereoPair) schedulePreview();
  });
  for (FrameFileRows* rows : {files_, stereoFiles_})
    connect(rows, &FrameFileRows::changed, this, [this] {
      updateButtons();
      if (previewImageFile() != imagePath_) schedulePreview();
    });
  connect(sourceCombo_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int index) {
    fileStack_->setCurrentIndex(index);
    seamParams_->setVisible(index == int(Source::Frame));
    stereoParams_->setVisible(index == int(Source::StereoPair));
    updateButtons();
    schedulePreview();
  });
  connect(roiImageEdit_, &QLineEdit::textChanged, this, [this] {
    if (roiMode() == RoiMode::GreyRule) schedulePreview();
  });
  connect(roiCombo_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    roiImageEdit_->setEnabled(roiMode() == RoiMode::GreyRule);
    if (roiMode() != RoiMode::Drawn) drawButton_->setChecked(false);
    showRoi();
    schedulePreview();
  });
  connect(drawButton_, &QToolButton::toggled, this, [this](bool on) {
    imageView_->setRectangleDrawing(on);
    if (on && roiMode() != RoiMode::Drawn) roiCombo_->setCurrentIndex(int(RoiMode::Drawn));
  });
  connect(imageView_, &ImageOverlayView::rectangleDrawn, this, [this](const QRect& rect) {
    drawButton_->setChecked(false);
    setRoi(rect);
  });
}

// The legends are made with arg(): written again after a language change.
void SeamPage::writeLegends() {
  legend_->setText(tr("%1 edge pixels &nbsp; chains: a colour each (the seam's after a run), %2 rejected "
                      "(dashed; hover for the reason) &nbsp; %3 region of interest &nbsp; wheel: zoom, drag: pan, "
                      "double click: fit")
                       .arg(legendSwatch(kEdgeColour), legendSwatch(kRejectedColour), legendSwatch(kRoiColour)));
  viewLegend_->setText(
      tr("the frame's points (%1 in the region of interest); %2 lifted seam points; %3 the "
         "B-spline (camera frame, mm)")
          .arg(legendSwatch(kRoiPointColour), legendSwatch(kLiftedColour), legendSwatch(kCurveColour)));
  residualChart_->setLabels(tr("Fitted points' distance to the B-spline"), tr("along the seam (mm)"),
                            tr("residual (mm)"));
}

// ---- Inputs -------------------------------------------------------------------

void SeamPage::setImageFile(const QString& path) { files_->setImageFile(path); }
void SeamPage::setCloudFile(const QString& path) { files_->setCloudFile(path); }
void SeamPage::setIntrinsicsFile(const QString& path) { files_->setIntrinsicsFile(path); }
QString SeamPage::imageFile() const { return files_->imageFile(); }
QString SeamPage::cloudFile() const { return files_->cloudFile(); }
QString SeamPage::intrinsicsFile() const { return files_->intrinsicsFile(); }

void SeamPage::setSource(Source source) { sourceCombo_->setCurrentIndex(int(source)); }
SeamPage::Source SeamPage::source() const { return Source(std::max(0, sourceCombo_->currentIndex())); }
void SeamPage::setStereoFiles(const QString& left, const QString& right, const QString& stereo) {
  stereoFiles_->setImageFile(left);
  stereoFiles_->setCloudFile(right);
  stereoFiles_->setIntrinsicsFile(stereo);
}
QString SeamPage::previewImageFile() const {
  return source() == Source::StereoPair ? stereoFiles_->imageFile() : files_->imageFile();
}
StagePanel* SeamPage::activeParams() const { return source() == Source::StereoPair ? stereoParams_ : seamParams_; }

void SeamPage::setRoiImageFile(const QString& path) { roiImageEdit_->setText(path); }
QString SeamPage::roiImageFile() const { return roiImageEdit_->text().trimmed(); }

void SeamPage::setRoiMode(RoiMode mode) { roiCombo_->setCurrentIndex(int(mode)); }
SeamPage::RoiMode SeamPage::roiMode() const { return RoiMode(std::max(0, roiCombo_->currentIndex())); }

void SeamPage::setRoi(const QRect& pixels) {
  drawnRoi_ = pixels.normalized();
  if (roiMode() != RoiMode::Drawn)
    roiCombo_->setCurrentIndex(int(RoiMode::Drawn));  // shows and previews it
  else {
    showRoi();
    schedulePreview();
  }
}

QRect SeamPage::roi() const {
  switch (roiMode()) {
    case RoiMode::Drawn:
      return drawnRoi_;
    case RoiMode::GreyRule:
      return greyRoi_;
    case RoiMode::WholeImage:
      break;
  }
  return QRect();
}

void SeamPage::showRoi() {
  const QRect r = roi();
  if (roiMode() == RoiMode::Drawn && r.isEmpty())
    roiLabel_->setText(tr("Draw a rectangle on the image (Draw, then drag)."));
  else if (roiMode() == RoiMode::GreyRule && !greyError_.isEmpty())
    roiLabel_->setText(tr("No dark region: %1").arg(greyError_));
  else if (r.isEmpty())
    roiLabel_->setText(tr("The whole image."));
  else
    roiLabel_->setText(tr("x %1, y %2, %3 × %4 px").arg(r.x()).arg(r.y()).arg(r.width()).arg(r.height()));
  imageView_->setRectangle(r, kRoiColour);
}

bool SeamPage::roiFor(const cv::Size& size, cv::Rect& roi, QString& why) const {
  roi = cv::Rect();
  if (roiMode() != RoiMode::Drawn) return true;  // the grey rule is applied to the image the job reads
  if (drawnRoi_.isEmpty()) {
    why = tr("Draw the region of interest on the image first (Draw, then drag), or choose the whole image.");
    return false;
  }
  roi = toCvRect(drawnRoi_);
  if (!insideImage(roi, size)) {
    why = tr("The region of interest x %1, y %2, %3 × %4 px is not inside the %5 × %6 image; nothing was changed.")
              .arg(roi.x)
              .arg(roi.y)
              .arg(roi.width)
              .arg(roi.height)
              .arg(size.width)
              .arg(size.height);
    return false;
  }
  return true;
}

void SeamPage::updateButtons() {
  const bool busy = jobs_.isBusy();
  const FrameFileRows* rows = source() == Source::StereoPair ? stereoFiles_ : files_;
  const bool files = !rows->imageFile().isEmpty() && !rows->cloudFile().isEmpty() && !rows->intrinsicsFile().isEmpty();
  runButton_->setEnabled(!busy && files && activeParams()->isValid() && fitParams_->isValid());
  cancelButton_->setEnabled(busy);
  const bool seam = result_ && !result_->seam.points.empty();
  saveButton_->setEnabled(!busy && seam);
  planButton_->setEnabled(!busy && seam && result_->cloudPath.endsWith(QStringLiteral(".pcd"), Qt::CaseInsensitive));
  files_->setReadOnly(busy);
  stereoFiles_->setReadOnly(busy);
  sourceCombo_->setEnabled(!busy);
}

QString SeamPage::statusText() const { return status_->text(); }
QString SeamPage::summaryText() const { return summary_->text(); }
QString SeamPage::previewText() const { return preview_->text(); }

void SeamPage::setStatus(const QString& text, bool error) {
  setMessage(status_, text, error ? MessageTone::Error : MessageTone::Plain);
}

bool SeamPage::isRunning() const { return jobs_.isBusy(); }
bool SeamPage::isPreviewing() const { return previewJobs_.isBusy() || previewPending_; }
void SeamPage::cancel() { jobs_.cancel(); }

// ---- The live preview -----------------------------------------------------------

void SeamPage::schedulePreview() {
  // Latest value wins: while one preview runs, later changes only mark that another is due.
  if (previewJobs_.isBusy()) {
    previewPending_ = true;
    return;
  }
  startPreview();
}

void SeamPage::startPreview() {
  previewPending_ = false;
  const QString path = previewImageFile();
  if (!QFileInfo(path).isFile() || !activeParams()->isValid()) return;  // nothing to show yet (a path being typed)
  vision::EdgeOptions edges;
  vision::ChainOptions chains;
  vision::edgeChainOptionsFrom(activeParams()->params(), edges, chains);
  const std::shared_ptr<const cv::Mat> known = path == imagePath_ ? image_ : nullptr;
  const std::shared_ptr<const vision::SeamEdges> previous = known ? lastEdges_ : nullptr;
  const RoiMode mode = roiMode();
  const QRect drawn = drawnRoi_;
  const std::string source = path.toStdString();
  const QString notYet = tr("chain %1: %2 px, not yet tested against the depth map (Find the seam)");
  const QString highPath = roiImageFile();
  const QString sizeMessage = tr("is %1 but %2 is %3");
  previewJobs_.start(tr("Edges"), [=](Progress& progress) -> JobRunner::Finish {
    auto image = known ? known : std::make_shared<const cv::Mat>(vision::readImage(source));
    progress.checkCancelled();
    const QImage display = known ? QImage() : displayImage(*image);
    cv::Rect roi;
    QString greyError;
    bool outside = false;
    if (mode == RoiMode::GreyRule) {
      try {
        roi = greyRuleRoi(*image, source, highPath, sizeMessage);
      } catch (const InputError& e) {
        greyError = QString::fromStdString(e.what());
      }
    } else if (mode == RoiMode::Drawn && !drawn.isEmpty()) {
      roi = toCvRect(drawn);
      outside = !insideImage(roi, image->size());
    }
    auto shown = std::make_shared<vision::SeamEdges>();
    cv::Mat edgeMask(image->size(), CV_8U, cv::Scalar(0));
    const bool noRoi =
        (mode == RoiMode::GreyRule && !greyError.isEmpty()) || (mode == RoiMode::Drawn && drawn.isEmpty());
    if (!outside && !noRoi) {
      vision::ChainOptions inRoi = chains;
      inRoi.roi = roi;
      *shown = vision::findSeamEdges(*image, edges, inRoi, previous.get());
      if (!shown->crop.empty()) shown->map.edges.copyTo(edgeMask(shown->crop));
    }
    const QImage mask = maskImage(edgeMask);
    QVector<ImageChain> drawnChains;
    for (std::size_t k = 0; k < shown->chains.size(); ++k)
      drawnChains.push_back({chainPolygon(shown->chains[k]), chainColour(int(k)),
                             notYet.arg(k + 1).arg(shown->chains[k].length()), false});
    return [this, image, path, display, roi, greyError, outside, shown, edgeMask, mask, drawnChains, mode, drawn] {
      if (!display.isNull()) {
        image_ = image;
        imagePath_ = path;
        previewDisplay_ = display;
      }
      // The image as read (a stereo result shows the rectified left image instead).
      if (imageView_->image().cacheKey() != previewDisplay_.cacheKey()) imageView_->setImage(previewDisplay_);
      if (mode == RoiMode::GreyRule) {
        greyRoi_ = greyError.isEmpty() ? toQRect(roi) : QRect();
        greyError_ = greyError;
      }
      showRoi();
      lastEdges_ = shown->crop.empty() ? nullptr : shown;
      previewEdges_ = edgeMask;
      previewChains_ = shown->chains.size();
      imageView_->setMask(mask, kEdgeColour, 0.6);
      imageView_->setChains(drawnChains);
      const int edgePixels = cv::countNonZero(edgeMask);
      if (outside || (mode == RoiMode::Drawn && drawn.isEmpty())) {
        cv::Rect unused;
        QString why;
        roiFor(image->size(), unused, why);
        setMessage(preview_, why, MessageTone::Error);
      } else if (mode == RoiMode::GreyRule && !greyError.isEmpty()) {
        setMessage(preview_, tr("No dark region for the grey-level rule: %1").arg(greyError), MessageTone::Error);
      } else {
        setMessage(preview_,
                   tr("Preview: %1 edge pixels, %2 chains of at least the shortest chain's length; edges %3 "
                      "ms, chains %4 ms")
                       .arg(edgePixels)
                       .arg(shown->chains.size())
                       .arg(fixedText(shown->edges_ms, 1), fixedText(shown->chains_ms, 1)),
                   MessageTone::Plain);
      }
      ++previewsShown_;
      emit previewShown();
      if (previewPending_) startPreview();
    };
  });
}

// ---- The run ------------------------------------------------------------------

void SeamPage::run() {
  if (source() == Source::StereoPair) {
    runStereo();
    return;
  }
  if (jobs_.isBusy() || !seamParams_->isValid() || !fitParams_->isValid()) return;
  const QString imagePath = imageFile(), cloudPath = cloudFile(), intrinsicsPath = intrinsicsFile();
  if (imagePath.isEmpty() || cloudPath.isEmpty() || intrinsicsPath.isEmpty()) {
    setStatus(tr("The seam needs the frame's image, its organised cloud (or depth image) and its intrinsics."), true);
    emit finished(false);
    return;
  }
  // A drawn ROI is checked against the image before anything is read.
  if (roiMode() == RoiMode::Drawn) {
    cv::Rect roi;
    QString why;
    const cv::Size size = image_ && imagePath_ == imagePath ? image_->size() : cv::Size();
    if (drawnRoi_.isEmpty() || (!size.empty() && !roiFor(size, roi, why))) {
      if (why.isEmpty()) roiFor(size, roi, why);
      setStatus(why, true);
      emit finished(false);
      return;
    }
  }
  auto r = std::make_shared<SeamPageResult>();
  r->imagePath = imagePath;
  r->cloudPath = cloudPath;
  r->intrinsicsPath = intrinsicsPath;
  vision::SeamOptions options = vision::seamOptionsFrom(seamParams_->params(), fitParams_->params());
  r->method = options.method;
  r->methodText = options.method == vision::SeamMethod::Paper001
                      ? tr("deepest pixel of the depth profile (paper001)")
                      : tr("two lines fitted to the depth profile (default)");
  r->minSeamShare = options.min_seam_fraction;
  const RoiMode mode = roiMode();
  const cv::Rect drawn = toCvRect(drawnRoi_);
  // Texts for the worker thread, translated here.
  const std::string reading = tr("reading the frame").toStdString(), seam = tr("the seam").toStdString(),
                    preparing = tr("the 3-D view").toStdString();
  const QString outside = tr("the region of interest x %1, y %2, %3 × %4 px is not inside the %5 × %6 image");
  const QString highPath = roiImageFile();
  const QString sizeMessage = tr("is %1 but %2 is %3");
  progress_->setValue(0);
  setStatus(tr("Finding the seam…"), false);
  jobs_.start(tr("Finding the seam…"), [=](Progress& progress) mutable -> JobRunner::Finish {
    progress.setStep(reading);
    const vision::Frame frame =
        vision::readFrame(imagePath.toStdString(), cloudPath.toStdString(), intrinsicsPath.toStdString());
    progress.setProgress(0.1);
    progress.checkCancelled();
    if (mode == RoiMode::GreyRule)
      options.chains.roi = greyRuleRoi(frame.image, imagePath.toStdString(), highPath, sizeMessage);
    else if (mode == RoiMode::Drawn) {
      if (!insideImage(drawn, frame.image.size()))
        throwInput(imagePath.toStdString(), outside.arg(drawn.x)
                                                .arg(drawn.y)
                                                .arg(drawn.width)
                                                .arg(drawn.height)
                                                .arg(frame.image.cols)
                                                .arg(frame.image.rows)
                                                .toStdString());
      options.chains.roi = drawn;
    }
    r->roi = options.chains.roi;
    progress.setStep(seam);
    SubProgress sub(progress, 0.1, 0.85);
    r->seam = vision::findMonoSeam(frame, options, imagePath.toStdString(), sub);
    // Each fitted point's distance to the curve (the fit's own feet), against the distance along the points.
    const auto& fit = r->seam.fit;
    for (std::size_t i = 0; i < r->seam.fitted.size() && i < fit.parameters.size(); ++i)
      r->residualsMm.push_back((fit.curve.eval(fit.parameters[i]) - r->seam.fitted[i]).norm());
    progress.setStep(preparing);
    progress.checkCancelled();
    auto cloud = vision::frameCloud(frame);
    const std::vector<std::uint8_t> colours = frameColours(*cloud, r->roi);
    r->cloud = cloud;
    std::shared_ptr<CloudGeometry> geometry = cloud->empty() ? nullptr : CloudView::prepare(cloud);
    progress.setProgress(1.0);
    return [this, r, geometry, colours] {
      if (geometry) {
        view_->setGeometry(geometry);
        view_->setPointColours(colours);
      } else {
        view_->setCloud(nullptr);
      }
      onFinished(r, QString());
    };
  });
  updateButtons();
}

// The stereo form, as `seam --left --right --stereo`: findStereoSeam on the pair (rectification inside), the
// chains drawn over the rectified left image, the triangulated points and the curve in 3-D (no cloud).
void SeamPage::runStereo() {
  if (jobs_.isBusy() || !stereoParams_->isValid() || !fitParams_->isValid()) return;
  const QString left = stereoFiles_->imageFile(), right = stereoFiles_->cloudFile(),
                calibration = stereoFiles_->intrinsicsFile();
  if (left.isEmpty() || right.isEmpty() || calibration.isEmpty()) {
    setStatus(tr("The stereo seam needs the left image, the right image and the pair's calibration."), true);
    emit finished(false);
    return;
  }
  if (roiMode() == RoiMode::Drawn && drawnRoi_.isEmpty()) {
    cv::Rect roi;
    QString why;
    roiFor(cv::Size(), roi, why);
    setStatus(why, true);
    emit finished(false);
    return;
  }
  auto r = std::make_shared<SeamPageResult>();
  r->stereo = true;
  r->imagePath = left;
  r->intrinsicsPath = calibration;
  vision::StereoSeamOptions options = vision::stereoSeamOptionsFrom(stereoParams_->params(), fitParams_->params());
  r->methodText = options.method == vision::StereoSeamMethod::Paper004
                      ? tr("seed 004's matching rules, the edge pixel triangulated (paper004)")
                      : tr("matches along the chain's median disparity, the dark line's centre triangulated (default)");
  const RoiMode mode = roiMode();
  const cv::Rect drawn = toCvRect(drawnRoi_);
  const std::string reading = tr("reading the pair").toStdString(), seam = tr("the seam").toStdString();
  const QString outside = tr("the region of interest x %1, y %2, %3 × %4 px is not inside the %5 × %6 image");
  const QString highPath = roiImageFile();
  const QString sizeMessage = tr("is %1 but %2 is %3");
  progress_->setValue(0);
  setStatus(tr("Finding the seam…"), false);
  jobs_.start(tr("Finding the seam…"), [=](Progress& progress) mutable -> JobRunner::Finish {
    progress.setStep(reading);
    const vision::StereoPair pair =
        vision::readStereoPair(left.toStdString(), right.toStdString(), calibration.toStdString());
    progress.setProgress(0.1);
    progress.checkCancelled();
    if (mode == RoiMode::GreyRule)
      options.chains.roi = greyRuleRoi(pair.left, left.toStdString(), highPath, sizeMessage);
    else if (mode == RoiMode::Drawn) {
      if (!insideImage(drawn, pair.left.size()))
        throwInput(left.toStdString(), outside.arg(drawn.x)
                                           .arg(drawn.y)
                                           .arg(drawn.width)
                                           .arg(drawn.height)
                                           .arg(pair.left.cols)
                                           .arg(pair.left.rows)
                                           .toStdString());
      options.chains.roi = drawn;
    }
    r->roi = options.chains.roi;
    progress.setStep(seam);
    r->stereoSeam = vision::findStereoSeam(pair, options, left.toStdString(), calibration.toStdString());
    progress.setProgress(0.8);
    progress.checkCancelled();
    // The chains are in the rectified left image's pixels: that image is what they are drawn over.
    const vision::Rectification rect =
        vision::rectifyStereo(pair.calibration, pair.left.size(), calibration.toStdString());
    cv::Mat rectified;
    cv::remap(pair.left, rectified, rect.map1x, rect.map1y, cv::INTER_LINEAR);
    r->rectifiedLeft = displayImage(rectified);
    // The common view of a seam: chains, points before the fit, fit, output points.
    const vision::StereoSeam& st = r->stereoSeam;
    r->seam.chains = st.chains;
    r->seam.candidate_chains = st.candidate_chains;
    r->seam.lifted = st.triangulated;
    r->seam.rejected = st.rejected;
    r->seam.fit = st.fit;
    r->seam.fitted = st.fitted;
    r->seam.length_mm = st.length_mm;
    r->seam.points = st.points;
    r->seam.timing_ms = st.timing_ms;
    for (std::size_t i = 0; i < st.fitted.size() && i < st.fit.parameters.size(); ++i)
      r->residualsMm.push_back((st.fit.curve.eval(st.fit.parameters[i]) - st.fitted[i]).norm());
    progress.setProgress(1.0);
    return [this, r] {
      view_->setCloud(nullptr);
      onFinished(r, QString());
    };
  });
  updateButtons();
}

void SeamPage::onFinished(std::shared_ptr<SeamPageResult> result, const QString& error) {
  updateButtons();
  if (!result) {
    // Failed or cancelled: the shown seam stays as it was.
    progress_->setValue(0);
    if (error.isEmpty())
      setStatus(tr("Cancelled; the shown seam is unchanged."), false);
    else
      setStatus(tr("%1 (the shown seam is unchanged)").arg(error), true);
    emit finished(false);
    return;
  }
  result_ = std::move(result);
  progress_->setValue(1000);
  showResult();
  updateButtons();
  emit finished(true);
}

void SeamPage::showResult() {
  const SeamPageResult& r = *result_;
  const vision::MonoSeam& s = r.seam;
  // The chains as the seam judged them: the seam's in colour, the rejected grey with the reason.
  QVector<ImageChain> chains;
  const double share = r.minSeamShare;
  for (std::size_t k = 0; k < s.rejected_chains.size(); ++k) {
    const std::size_t n = s.rejected_chains[k].length(), groove = s.rejected_groove_px[k];
    chains.push_back(
        {chainPolygon(s.rejected_chains[k]), kRejectedColour,
         tr("rejected: only %1 of its %2 pixels (%3 %) lie on a groove of the depth map; a seam chain needs %4 %")
             .arg(groove)
             .arg(n)
             .arg(fixedText(n ? 100.0 * double(groove) / double(n) : 0.0, 1))
             .arg(fixedText(100.0 * share, 0)),
         true});
  }
  for (std::size_t k = 0; k < s.chains.size(); ++k)
    chains.push_back({chainPolygon(s.chains[k]), chainColour(int(k)),
                      (r.stereo ? tr("seam chain %1: %2 px beside the dark line, matched in the right image")
                                : tr("seam chain %1: %2 px, lifted to 3-D"))
                          .arg(k + 1)
                          .arg(s.chains[k].length()),
                      false});
  if (r.stereo) imageView_->setImage(r.rectifiedLeft);  // the chains' pixels are the rectified image's
  imageView_->setChains(chains);
  if (roiMode() == RoiMode::GreyRule) greyRoi_ = toQRect(r.roi), greyError_.clear();
  showRoi();
  if (r.stereo) imageView_->setRectangle(QRect());  // the ROI is in the left image as read, not the rectified one
  // The region searched as large as the view allows, with a quarter of it round it (a double click shows all).
  if (!r.roi.empty() && !r.stereo) {
    const QRectF region(r.roi.x, r.roi.y, r.roi.width, r.roi.height);
    imageView_->zoomTo(
        region.adjusted(-region.width() / 4, -region.height() / 4, region.width() / 4, region.height() / 4));
  }

  // The 3-D seam over the frame, looked at as the camera sees it.
  Overlay o;
  Overlay::Points lifted;
  lifted.points = s.lifted;
  lifted.colour = kLiftedColour;
  lifted.size_px = 6;
  o.points.push_back(lifted);
  Overlay::Polyline curve;
  curve.points = s.points;
  curve.colour = kCurveColour;
  curve.width_px = 2;
  curve.on_top = true;
  o.polylines.push_back(curve);
  o.on_top = true;
  view_->setOverlay(QLatin1String(kSeamOverlay), o);
  // From near the camera (a little to the side, so that the seam's depth shows), image up, framing the seam.
  if ((r.stereo || (r.cloud && !r.cloud->empty())) && !s.points.empty()) {
    Eigen::Vector3d lo = s.points.front(), hi = lo;
    for (const Eigen::Vector3d& p : s.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const Eigen::Vector3d centre = 0.5 * (lo + hi);
    const Eigen::Vector3d towardsCamera = -centre.normalized();
    view_->lookAt(centre, towardsCamera + Eigen::Vector3d(0.35, -0.35, 0), Eigen::Vector3d(0, -1, 0),
                  std::max(10.0, 0.9 * (hi - lo).norm()));
  }

  // The residuals along the seam: against the arc length of each point's foot on the curve (a gap in the points
  // is a gap in the line).
  std::vector<QPointF> series;
  const std::vector<double> along = arcLengthsAt(s.fit.curve, s.fit.parameters);
  for (std::size_t i = 0; i < r.residualsMm.size() && i < along.size(); ++i)
    series.emplace_back(along[i], r.residualsMm[i]);
  std::stable_sort(series.begin(), series.end(), [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); });
  residualChart_->setSeries(std::move(series), kLiftedColour.darker(120), 3.0);

  writeSummary();
  setStatus(tr("Found the seam in %1.").arg(QFileInfo(r.imagePath).fileName()), false);
}

QString SeamPage::chainCountText(std::size_t chains) { return QString::number(chains); }
QString SeamPage::rmsText(double rmsMm) { return fixedText(rmsMm, 4); }

// The numbers, in the current language (again after a language change).
void SeamPage::writeSummary() {
  if (!result_) return;
  const SeamPageResult& r = *result_;
  const vision::MonoSeam& s = r.seam;
  double total = 0;
  QStringList steps;
  for (const auto& [k, v] : s.timing_ms) {
    total += v;
    steps << QStringLiteral("%1 %2").arg(QString::fromStdString(k), fixedText(v, 1));
  }
  QStringList lines;
  lines << tr("Method: %1").arg(r.methodText)
        << (r.roi.empty()
                ? tr("Region: the whole image")
                : tr("Region: x %1, y %2, %3 × %4 px").arg(r.roi.x).arg(r.roi.y).arg(r.roi.width).arg(r.roi.height))
        << tr("Seam chains: %1 of %2 chains in the region (%3 rejected)")
               .arg(chainCountText(s.chains.size()))
               .arg(s.candidate_chains)
               .arg(s.rejected_chains.size())
        << (r.stereo ? tr("Matches: %1 of %2 chain pixels (disparities %3-%4 px); %5 triangulated, %6 dropped by the "
                          "filters; %7 fitted")
                           .arg(r.stereoSeam.matches)
                           .arg(r.stereoSeam.candidates)
                           .arg(r.stereoSeam.min_disparity_px)
                           .arg(r.stereoSeam.max_disparity_px)
                           .arg(s.lifted.size())
                           .arg(s.rejected)
                           .arg(s.fitted.size())
                     : tr("Lifted points: %1 (%2 interpolated along a chain), %3 dropped by the filters; %4 fitted")
                           .arg(s.lifted.size())
                           .arg(s.interpolated)
                           .arg(s.rejected)
                           .arg(s.fitted.size()))
        << tr("Fit RMS: %1 mm, largest %2 mm (%3 control points, degree %4)")
               .arg(rmsText(s.fit.rms_mm), fixedText(s.fit.max_mm, 4))
               .arg(s.fit.curve.control().size())
               .arg(s.fit.curve.degree())
        << tr("Length: %1 mm, %2 output points").arg(fixedText(s.length_mm, 1)).arg(s.points.size())
        << tr("Time: %1 ms (%2)").arg(fixedText(total, 1), steps.join(QStringLiteral(", ")));
  summary_->setText(lines.join(QLatin1Char('\n')));
}

// ---- Saving -------------------------------------------------------------------

void SeamPage::browseSave() {
  if (!result_) return;
  const QString path = QFileDialog::getSaveFileName(this, tr("Save the seam"),
                                                    proposedSavePath(result_->imagePath, QStringLiteral("seam.csv")),
                                                    tr("Seam points (*.csv);;All files (*)"));
  if (!path.isEmpty()) saveSeamTo(path);
}

bool SeamPage::saveSeamTo(const QString& path) {
  if (!result_ || result_->seam.points.empty()) return false;
  try {
    writeFileAtomically(path.toStdString(), calib::formatPointsCsv(result_->seam.points));
  } catch (const std::exception& e) {
    setStatus(QString::fromStdString(e.what()), true);
    return false;
  }
  setStatus(tr("Saved %1 seam points to %2.").arg(result_->seam.points.size()).arg(path), false);
  return true;
}

QImage SeamPage::renderToImage() { return grabWithViews(this); }

void SeamPage::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    retranslateTexts(this);
    writeLegends();
    writeSummary();
    showRoi();
  }
  QWidget::changeEvent(event);
}

}  // namespace wb
