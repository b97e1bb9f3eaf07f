#pragma once
// Where a point of the cloud appears in a picture of the view, for GUI tests
// that click on a point or sample its pixel colour.
#include <Eigen/Core>
#include <QPointF>
#include <cmath>

#include "widgets/view/cloud_view.h"

namespace wb::test {

// The position of `p` (cloud frame, mm) in a w x h picture of `view` (its
// widget, or renderToImage()), by the pinhole model from the camera's
// position, focal point, view-up and vertical view angle (or parallel scale).
inline QPointF projectToView(const wb::CloudView& view, const Eigen::Vector3d& p, double w, double h) {
  const wb::CameraState c = view.camera();
  const Eigen::Vector3d pos(c.position[0], c.position[1], c.position[2]);
  const Eigen::Vector3d focal(c.focalPoint[0], c.focalPoint[1], c.focalPoint[2]);
  const Eigen::Vector3d dir = (focal - pos).normalized();
  Eigen::Vector3d up(c.viewUp[0], c.viewUp[1], c.viewUp[2]);
  up = (up - up.dot(dir) * dir).normalized();
  const Eigen::Vector3d right = dir.cross(up), r = p - pos;
  const double halfHeight = c.parallel ? c.parallelScale : r.dot(dir) * std::tan(c.viewAngleDeg * M_PI / 360);
  const double ndcX = r.dot(right) / (halfHeight * w / h), ndcY = r.dot(up) / halfHeight;
  return QPointF((ndcX + 1) / 2 * w, (1 - ndcY) / 2 * h);
}

}  // namespace wb::test
