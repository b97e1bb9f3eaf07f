#include "app/gui/tools/segment/segment_page.h"

#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>
#include <algorithm>
#include <stdexcept>

#include "algorithms/core/error.h"
#include "algorithms/vision/frame_io.h"
#include "app/gui/tools/frame/frame_file_rows.h"
#include "app/gui/tools/frame/frame_image.h"
#include "widgets/message_label.h"
#include "widgets/number_text.h"
#include "widgets/panel_scroll_area.h"
#include "widgets/params/stage_panel.h"
#include "widgets/retranslate.h"
#include "widgets/view/cloud_view.h"
#include "widgets/view/image_overlay_view.h"

namespace wb {

namespace {

// The mask in the image and its points in the 3-D view; the skeleton; the ROI.
const QColor kMaskColour(255, 40, 200), kSkeletonColour(40, 230, 255), kRoiColour(255, 210, 0);
// The frame's points in 3-D: outside the ROI, inside it.
const QColor kFramePointColour(105, 108, 118), kRoiPointColour(175, 178, 190);

// The frame's points: dark grey, those in the ROI lighter, those in the mask in the mask's colour.
std::vector<std::uint8_t> frameColours(const Cloud& cloud, const cv::Mat& mask, const cv::Rect& roi) {
  std::vector<std::uint8_t> rgb(3 * cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const int u = int(cloud.pixel[i] % cloud.width), v = int(cloud.pixel[i] / cloud.width);
    QColor c = kFramePointColour;
    if (roi.contains(cv::Point(u, v))) c = kRoiPointColour;
    if (v < mask.rows && u < mask.cols && mask.at<std::uint8_t>(v, u)) c = kMaskColour;
    rgb[3 * i] = std::uint8_t(c.red());
    rgb[3 * i + 1] = std::uint8_t(c.green());
    rgb[3 * i + 2] = std::uint8_t(c.blue());
  }
  return rgb;
}

}  // namespace

const char* const SegmentPage::kSeamOverlay = "segment_seam";

SegmentPage::SegmentPage(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("segmentPage"));
  buildUi();
  updateButtons();
  setStatus(tr("Choose an image (with its frame's cloud and intrinsics for the 3-D seam) and run the network."), false);
}

SegmentPage::~SegmentPage() {
  // The job reads nothing of the page, but its finish would.
  jobs_.cancelAndWait();
}

void SegmentPage::buildUi() {
  auto* inputs = new QGroupBox(tr("Image and network"), this);
  auto* inputsLayout = new QVBoxLayout(inputs);
  FrameFileRows::Texts texts;
  texts.imageTip =
      tr("The camera image the network looks at. PREFIX.pcd and PREFIX.yaml beside PREFIX.png are "
         "proposed as its frame.");
  texts.cloudPlaceholder = tr("optional: organised cloud (.pcd) or depth image");
  texts.cloudTip =
      tr("The frame's organised point map (the image's size) or its depth image: the seam's samples "
         "take their depth from it.");
  texts.intrinsicsPlaceholder = tr("optional: the camera's YAML");
  texts.intrinsicsTip = tr("The camera matrix that back-projects the samples to the camera frame (mm).");
  files_ = new FrameFileRows(QStringLiteral("segment"), texts, inputs);
  modelEdit_ =
      files_->addFileRow(QStringLiteral("Model"), tr("Network:"), tr("the shipped network"),
                         tr("An ONNX network of the same form as the shipped one; empty: the shipped network."),
                         tr("Open an ONNX network"), tr("ONNX networks (*.onnx);;All files (*)"));
  inputsLayout->addLayout(files_->form());

  // The parameters, each from its declaration, in one scroll area.
  segmenterParams_ = new StagePanel(vision::weldSegmenterDecl(), inputs, /*persist=*/true);
  segmenterParams_->setObjectName(QStringLiteral("segmenterParams"));
  skeletonParams_ = new StagePanel(vision::weldSkeletonDecl(), inputs, /*persist=*/true);
  skeletonParams_->setObjectName(QStringLiteral("skeletonParams"));
  auto* paramsBox = new QWidget(inputs);
  auto* paramsLayout = new QVBoxLayout(paramsBox);
  paramsLayout->setContentsMargins(0, 0, 0, 0);
  paramsLayout->addWidget(segmenterParams_);
  paramsLayout->addWidget(skeletonParams_);
  paramsLayout->addStretch(1);
  auto* paramsScroll = new PanelScrollArea(inputs);
  paramsScroll->setWidget(paramsBox);
  paramsScroll->setWidgetResizable(true);
  paramsScroll->setMinimumHeight(220);
  paramsScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  inputsLayout->addWidget(paramsScroll, 1);

  auto* runRow = new QHBoxLayout;
  runButton_ = new QPushButton(tr("Find the weld"), inputs);
  runButton_->setObjectName(QStringLiteral("segmentRunButton"));
  cancelButton_ = new QPushButton(tr("Cancel"), inputs);
  cancelButton_->setObjectName(QStringLiteral("segmentCancelButton"));
  progress_ = new QProgressBar(inputs);
  progress_->setObjectName(QStringLiteral("segmentProgress"));
  progress_->setRange(0, 1000);
  progress_->setTextVisible(false);
  runRow->addWidget(runButton_);
  runRow->addWidget(cancelButton_);
  runRow->addWidget(progress_, 1);
  inputsLayout->addLayout(runRow);

  // The result: its numbers under the inputs.
  auto* resultGroup = new QGroupBox(tr("Result"), this);
  auto* resultLayout = new QVBoxLayout(resultGroup);
  summary_ = new QLabel(resultGroup);
  summary_->setObjectName(QStringLiteral("segmentSummary"));
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  summary_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  summary_->setWordWrap(true);
  summary_->setText(tr("No result yet."));
  resultLayout->addWidget(summary_);
  mainViewButton_ = new QPushButton(tr("Show in the main window"), resultGroup);
  mainViewButton_->setObjectName(QStringLiteral("segmentMainViewButton"));
  mainViewButton_->setToolTip(
      tr("Opens the frame's cloud in the main window (unless it is shown there) and draws the seam's 3-D samples "
         "over it."));
  resultLayout->addWidget(mainViewButton_, 0, Qt::AlignLeft);

  auto* left = new QWidget(this);
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  leftLayout->addWidget(inputs, 1);
  leftLayout->addWidget(resultGroup);

  // The image with the mask, the skeleton and the ROI; the frame in 3-D beside it.
  imageView_ = new ImageOverlayView(this);
  imageView_->setObjectName(QStringLiteral("segmentImageView"));
  imageView_->setMinimumSize(360, 300);
  imageView_->setEmptyText(tr("Run the network to see the image with the weld it finds."));
  legend_ = new QLabel(this);
  legend_->setObjectName(QStringLiteral("segmentLegend"));
  legend_->setWordWrap(true);
  auto* imageBox = new QWidget(this);
  auto* imageLayout = new QVBoxLayout(imageBox);
  imageLayout->setContentsMargins(0, 0, 0, 0);
  imageLayout->addWidget(imageView_, 1);
  imageLayout->addWidget(legend_);

  viewBox_ = new QWidget(this);
  auto* viewLayout = new QVBoxLayout(viewBox_);
  viewLayout->setContentsMargins(0, 0, 0, 0);
  view_ = new CloudView(viewBox_);
  view_->setObjectName(QStringLiteral("segmentView"));
  view_->setMinimumSize(320, 300);
  viewLegend_ = new QLabel(viewBox_);
  viewLegend_->setObjectName(QStringLiteral("segmentViewLegend"));
  viewLegend_->setWordWrap(true);
  viewLayout->addWidget(view_, 1);
  viewLayout->addWidget(viewLegend_);
  viewBox_->hide();  // shown with a frame's result

  auto* views = new QSplitter(Qt::Horizontal, this);
  views->addWidget(imageBox);
  views->addWidget(viewBox_);
  views->setStretchFactor(0, 1);
  views->setStretchFactor(1, 1);

  status_ = makeMessageLabel(QStringLiteral("segmentStatus"), this);
  warnings_ = makeMessageLabel(QStringLiteral("segmentWarnings"), this, MessageTone::Warning);
  auto* right = new QWidget(this);
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->setContentsMargins(0, 0, 0, 0);
  rightLayout->addWidget(views, 1);
  rightLayout->addWidget(status_);
  rightLayout->addWidget(warnings_);

  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(left);
  split->addWidget(right);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 2);
  split->setSizes({420, 1000});
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(split);

  writeLegends();

  connect(runButton_, &QPushButton::clicked, this, &SegmentPage::run);
  connect(cancelButton_, &QPushButton::clicked, this, &SegmentPage::cancel);
  connect(mainViewButton_, &QPushButton::clicked, this, [this] {
    if (result_ && !seamOverlay().empty()) emit mainViewRequested(result_->cloudPath);
  });
  connect(&jobs_, &JobRunner::progressChanged, progress_, &QProgressBar::setValue);
  connect(&jobs_, &JobRunner::stepChanged, this,
          [this](const QString& step) { setStatus(tr("Finding the weld… %1").arg(step), false); });
  connect(&jobs_, &JobRunner::failed, this, [this](const QString& message) { onFinished(nullptr, message); });
  connect(&jobs_, &JobRunner::cancelled, this, [this] { onFinished(nullptr, QString()); });
  connect(&jobs_, &JobRunner::busyChanged, this, [this] { updateButtons(); });
  for (StagePanel* panel : {segmenterParams_, skeletonParams_}) {
    connect(panel, &StagePanel::paramsInvalid, this, [this](const QString& why) {
      setStatus(why, true);
      updateButtons();
    });
    connect(panel, &StagePanel::paramsChanged, this, [this] { updateButtons(); });
  }
  connect(files_, &FrameFileRows::changed, this, [this] { updateButtons(); });
}

// The legends are made with arg(): written again after a language change.
void SegmentPage::writeLegends() {
  legend_->setText(tr("%1 weld mask &nbsp; %2 skeleton samples &nbsp; %3 region of interest (dashed) &nbsp; wheel: "
                      "zoom, drag: pan, double click: fit")
                       .arg(legendSwatch(kMaskColour), legendSwatch(kSkeletonColour), legendSwatch(kRoiColour)));
  viewLegend_->setText(
      tr("the frame's points: %1 in the mask, %2 in the region of interest; %3 the seam's 3-D "
         "samples (camera frame, mm)")
          .arg(legendSwatch(kMaskColour), legendSwatch(kRoiPointColour), legendSwatch(kSkeletonColour)));
}

// ---- Inputs -------------------------------------------------------------------

void SegmentPage::setImageFile(const QString& path) { files_->setImageFile(path); }
void SegmentPage::setCloudFile(const QString& path) { files_->setCloudFile(path); }
void SegmentPage::setIntrinsicsFile(const QString& path) { files_->setIntrinsicsFile(path); }
void SegmentPage::setModelFile(const QString& path) { modelEdit_->setText(path); }
QString SegmentPage::imageFile() const { return files_->imageFile(); }
QString SegmentPage::cloudFile() const { return files_->cloudFile(); }
QString SegmentPage::intrinsicsFile() const { return files_->intrinsicsFile(); }
QString SegmentPage::modelFile() const { return modelEdit_->text().trimmed(); }

void SegmentPage::updateButtons() {
  const bool busy = jobs_.isBusy();
  runButton_->setEnabled(!busy && !imageFile().isEmpty() && segmenterParams_->isValid() && skeletonParams_->isValid());
  cancelButton_->setEnabled(busy);
  // The main window opens clouds, not depth images.
  mainViewButton_->setEnabled(!busy && result_ &&
                              result_->cloudPath.endsWith(QStringLiteral(".pcd"), Qt::CaseInsensitive) &&
                              !seamOverlay().empty());
  files_->setReadOnly(busy);
}

QString SegmentPage::statusText() const { return status_->text(); }
QString SegmentPage::summaryText() const { return summary_->text(); }

void SegmentPage::setStatus(const QString& text, bool error) {
  setMessage(status_, text, error ? MessageTone::Error : MessageTone::Plain);
}

bool SegmentPage::isRunning() const { return jobs_.isBusy(); }

void SegmentPage::cancel() { jobs_.cancel(); }

// ---- The run ------------------------------------------------------------------

void SegmentPage::run() {
  if (jobs_.isBusy() || imageFile().isEmpty() || !segmenterParams_->isValid() || !skeletonParams_->isValid()) return;
  const QString imagePath = imageFile(), cloudPath = cloudFile(), intrinsicsPath = intrinsicsFile(),
                modelPath = modelFile();
  if (cloudPath.isEmpty() != intrinsicsPath.isEmpty()) {
    setStatus(tr("The cloud (or depth image) and the intrinsics go together: give both or neither."), true);
    emit finished(false);
    return;
  }
  const bool withFrame = !cloudPath.isEmpty();
  const nlohmann::json segmenterValues = segmenterParams_->params(), skeletonValues = skeletonParams_->params();
  // Texts for the worker thread, translated here.
  const std::string reading = tr("reading the image").toStdString(), network = tr("the network").toStdString(),
                    skeleton = tr("the skeleton").toStdString(), lifting = tr("the 3-D points").toStdString();
  const std::string noWeld =
      tr("%1: the network found no weld (no pixel reaches the mask probability)").arg(imagePath).toStdString();
  const QString shipped = tr("the shipped network");
  progress_->setValue(0);
  setStatus(tr("Finding the weld…"), false);
  jobs_.start(tr("Finding the weld…"), [=](Progress& progress) -> JobRunner::Finish {
    auto r = std::make_shared<SegmentResult>();
    r->imagePath = imagePath;
    r->cloudPath = cloudPath;
    r->withFrame = withFrame;
    progress.setStep(reading);
    vision::Frame frame;
    if (withFrame)
      frame = vision::readFrame(imagePath.toStdString(), cloudPath.toStdString(), intrinsicsPath.toStdString());
    r->image = withFrame ? frame.image : vision::readImage(imagePath.toStdString());
    progress.setProgress(0.1);
    progress.checkCancelled();
    progress.setStep(network);
    const vision::WeldSegmenter net =
        modelPath.isEmpty() ? vision::WeldSegmenter() : vision::WeldSegmenter(modelPath.toStdString());
    r->model = modelPath.isEmpty() ? shipped : QString::fromStdString(net.source());
    progress.setProgress(0.2);
    progress.checkCancelled();
    r->segmentation = net.segment(r->image, vision::weldSegmenterOptionsFrom(segmenterValues));
    if (r->segmentation.mask_pixels == 0) throw std::runtime_error(noWeld);
    progress.setProgress(0.8);
    progress.checkCancelled();
    // As the CLI: without a skeleton the mask is still the result, with a warning.
    progress.setStep(skeleton);
    try {
      r->skeleton =
          vision::extractWeldSkeleton(r->segmentation.mask, withFrame ? &frame : nullptr,
                                      vision::weldSkeletonOptionsFrom(skeletonValues), imagePath.toStdString());
    } catch (const InputError& e) {
      r->skeletonError = QString::fromStdString(e.what());
    }
    progress.setProgress(0.9);
    std::shared_ptr<CloudGeometry> geometry;
    std::vector<std::uint8_t> colours;
    if (withFrame) {
      progress.setStep(lifting);
      auto cloud = vision::frameCloud(frame);
      r->roiPoints = vision::roiPointIndices(*cloud, r->segmentation.roi).size();
      colours = frameColours(*cloud, r->segmentation.mask, r->segmentation.roi);
      r->cloud = cloud;
      if (!cloud->empty()) geometry = CloudView::prepare(cloud);
    }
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

void SegmentPage::onFinished(std::shared_ptr<SegmentResult> result, const QString& error) {
  updateButtons();
  if (!result) {
    // Failed or cancelled: the shown result stays as it was.
    progress_->setValue(0);
    if (error.isEmpty())
      setStatus(tr("Cancelled; the shown result is unchanged."), false);
    else
      setStatus(error, true);
    emit finished(false);
    return;
  }
  result_ = std::move(result);
  progress_->setValue(1000);
  showResult();
  updateButtons();
  emit finished(true);
}

void SegmentPage::showResult() {
  const SegmentResult& r = *result_;
  const vision::WeldSegmentation& s = r.segmentation;
  imageView_->setImage(displayImage(r.image));
  imageView_->setMask(maskImage(s.mask), kMaskColour);
  QPolygonF samples;
  for (const cv::Point2d& q : r.skeleton.samples) samples << QPointF(q.x, q.y);
  imageView_->setPath(samples, kSkeletonColour);
  imageView_->setRectangle(QRect(s.roi.x, s.roi.y, s.roi.width, s.roi.height), kRoiColour);

  writeSummary();
  setStatus(tr("Found the weld in %1.").arg(QFileInfo(r.imagePath).fileName()), false);
  if (r.skeletonError.isEmpty())
    warnings_->clear();
  else
    setMessage(warnings_, tr("No skeleton: %1").arg(r.skeletonError), MessageTone::Warning);

  // The frame in 3-D, looked at as the camera sees it, with the seam's points over it.
  viewBox_->setVisible(r.withFrame);
  const Overlay seam = seamOverlay();
  if (seam.empty())
    view_->removeOverlay(QLatin1String(kSeamOverlay));
  else
    view_->setOverlay(QLatin1String(kSeamOverlay), seam);
  if (r.withFrame && r.cloud && !r.cloud->empty())
    view_->setViewFrom(Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0, -1, 0));  // from the camera, image up
}

Overlay SegmentPage::seamOverlay() const {
  Overlay o;
  if (!result_ || !result_->withFrame || result_->skeleton.points.size() < 2) return o;
  // Over the points: the seam lies on the surface the points show.
  Overlay::Polyline line;
  line.points = result_->skeleton.points;
  line.colour = kSkeletonColour;
  line.width_px = 3;
  line.on_top = true;
  o.polylines.push_back(line);
  Overlay::Points dots;
  dots.points = result_->skeleton.points;
  dots.colour = kSkeletonColour.lighter(130);
  dots.size_px = 7;
  o.points.push_back(dots);
  o.on_top = true;
  return o;
}

// The numbers, in the current language (again after a language change).
void SegmentPage::writeSummary() {
  if (!result_) return;
  const SegmentResult& r = *result_;
  const vision::WeldSegmentation& s = r.segmentation;
  const double imagePixels = double(r.image.total());
  double total = 0;
  QStringList steps;
  std::map<std::string, double> timing = s.timing_ms;
  for (const auto& [k, v] : r.skeleton.timing_ms) timing[k] = v;
  for (const auto& [k, v] : timing) {
    total += v;
    steps << QStringLiteral("%1 %2").arg(QString::fromStdString(k), fixedText(v, 1));
  }
  QStringList lines;
  lines << tr("Confidence: %1 (mean weld probability over the mask)").arg(fixedText(s.confidence, 3))
        << tr("Mask: %1 pixels (%2 % of the image)")
               .arg(s.mask_pixels)
               .arg(fixedText(imagePixels > 0 ? 100.0 * double(s.mask_pixels) / imagePixels : 0.0, 2))
        << tr("ROI: x %1, y %2, %3 × %4 px").arg(s.roi.x).arg(s.roi.y).arg(s.roi.width).arg(s.roi.height)
        << tr("Network input: %1 × %2 px (image %3 × %4)")
               .arg(s.network_input.width)
               .arg(s.network_input.height)
               .arg(r.image.cols)
               .arg(r.image.rows);
  if (r.skeletonError.isEmpty())
    lines << tr("Skeleton: %1 samples along %2 px of path (%3 skeleton pixels)")
                 .arg(r.skeleton.samples.size())
                 .arg(fixedText(r.skeleton.path_length_px, 1))
                 .arg(r.skeleton.skeleton_px);
  else
    lines << tr("Skeleton: none");
  if (r.withFrame)
    lines << tr("3-D seam: %1 points with a depth, %2 samples without; %3 frame points in the ROI")
                 .arg(r.skeleton.points.size())
                 .arg(r.skeleton.no_depth)
                 .arg(r.roiPoints);
  lines << tr("Time: %1 ms (%2)").arg(fixedText(total, 1), steps.join(QStringLiteral(", ")))
        << tr("Network: %1").arg(r.model);
  summary_->setText(lines.join(QLatin1Char('\n')));
}

QImage SegmentPage::renderToImage() { return grabWithViews(this); }

void SegmentPage::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    retranslateTexts(this);
    writeLegends();
    writeSummary();
  }
  QWidget::changeEvent(event);
}

}  // namespace wb
