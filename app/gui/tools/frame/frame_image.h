#pragma once
// Camera images for the screen: the one conversion of a frame's cv::Mat into
// the QImage an ImageOverlayView shows (the segment page and the frame view).
#include <QColor>
#include <QImage>
#include <QString>
#include <opencv2/core.hpp>

namespace wb {

// The image as 8-bit for the screen: grey stays grey, 16-bit is stretched
// over its own range, colour is BGR. Null for an empty image.
QImage displayImage(const cv::Mat& image);
// A CV_8UC1 mask as Format_Grayscale8 (non-zero = set).
QImage maskImage(const cv::Mat& mask);
// A square of `colour` for a legend written in rich text.
QString legendSwatch(const QColor& colour);

}  // namespace wb
