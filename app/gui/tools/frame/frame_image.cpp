#include "app/gui/tools/frame/frame_image.h"

#include <opencv2/imgproc.hpp>

namespace wb {

QImage displayImage(const cv::Mat& image) {
  if (image.empty()) return QImage();
  cv::Mat shown;
  if (image.type() == CV_16UC1) {
    double lo = 0, hi = 0;
    cv::minMaxLoc(image, &lo, &hi);
    image.convertTo(shown, CV_8U, hi > lo ? 255.0 / (hi - lo) : 1.0, hi > lo ? -lo * 255.0 / (hi - lo) : 0.0);
  } else {
    shown = image;
  }
  if (shown.type() == CV_8UC3) {
    cv::Mat rgb;
    cv::cvtColor(shown, rgb, cv::COLOR_BGR2RGB);
    return QImage(rgb.data, rgb.cols, rgb.rows, int(rgb.step), QImage::Format_RGB888).copy();
  }
  return QImage(shown.data, shown.cols, shown.rows, int(shown.step), QImage::Format_Grayscale8).copy();
}

QImage maskImage(const cv::Mat& mask) {
  return QImage(mask.data, mask.cols, mask.rows, int(mask.step), QImage::Format_Grayscale8).copy();
}

QString legendSwatch(const QColor& colour) {
  return QStringLiteral("<span style=\"color:%1; font-size:large\">&#9632;</span>").arg(colour.name());
}

}  // namespace wb
