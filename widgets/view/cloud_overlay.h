#pragma once
// Geometry drawn over a cloud in CloudView: fitted models (plane patches,
// lines, cylinders, cones), marked points, coordinate frames, paths and 3D
// labels. One plain description shared by every page that draws results
// (UCS cones, the inspection's planes and root line, planned paths), so that
// there is one way of drawing them. Coordinates are in the cloud's frame, mm.
// No VTK here: CloudView turns an Overlay into actors.
#include <Eigen/Geometry>
#include <QColor>
#include <QString>
#include <vector>

namespace wb {

struct Overlay {
  struct Polyline {
    std::vector<Eigen::Vector3d> points;
    QColor colour{255, 220, 0};
    float width_px = 2.0f;
    bool closed = false;
    // Drawn over everything, never hidden by the points or surfaces in front
    // (a weld path runs in the gap under the bars it joins).
    bool on_top = false;
  };
  struct Marker {  // a small sphere
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double radius_mm = 1.0;
    QColor colour{255, 60, 60};
  };
  struct Frame {  // x red, y green, z blue, from pose's origin
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    double length_mm = 20.0;
    QString label;  // drawn at the origin when not empty
    float width_px = 3.0f;
  };
  struct Patch {  // a planar polygon (e.g. a fitted plane's extent)
    std::vector<Eigen::Vector3d> corners;
    QColor colour{80, 160, 255};
    double opacity = 0.35;
  };
  struct Cone {  // apex, opening along +axis, cut at height_mm along the axis
    Eigen::Vector3d apex = Eigen::Vector3d::Zero();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    double half_angle_deg = 45.0;
    double height_mm = 10.0;
    QColor colour{255, 160, 40};
    double opacity = 0.35;
  };
  struct Cylinder {  // axis from p0 to p1
    Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), p1 = Eigen::Vector3d::UnitZ();
    double radius_mm = 1.0;
    QColor colour{120, 220, 120};
    double opacity = 0.35;
  };
  struct Points {  // dots of a fixed size on screen, each its own colour (a value per point as colour)
    std::vector<Eigen::Vector3d> points;
    std::vector<QColor> colours;  // one per point; empty: all in `colour`
    QColor colour{255, 255, 255};
    float size_px = 6.0f;
  };
  struct Label {  // text that always faces the camera
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    QString text;
    QColor colour{255, 255, 255};
    int font_px = 14;
  };

  std::vector<Polyline> polylines;
  std::vector<Marker> markers;
  std::vector<Frame> frames;
  std::vector<Patch> patches;
  std::vector<Cone> cones;
  std::vector<Cylinder> cylinders;
  std::vector<Label> labels;
  std::vector<Points> points;
  // Drawn over the points (in a layer of its own, still depth-sorted within
  // itself): for markers and frames that lie inside a scanned surface, such
  // as a cone's apex under its wall.
  bool on_top = false;

  bool empty() const {
    return polylines.empty() && markers.empty() && frames.empty() && patches.empty() && cones.empty() &&
           cylinders.empty() && labels.empty() && points.empty();
  }
};

}  // namespace wb
