#include "widgets/view/cloud_overlay_vtk.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCoordinate.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <QFileInfo>

#include <cmath>

#include "algorithms/core/math_constants.h"

namespace wb {
namespace {

constexpr int kSegments = 48;  // around a cone or cylinder

vtkSmartPointer<vtkActor> actorFor(vtkSmartPointer<vtkPolyData> poly, const QColor& colour, double opacity, bool lit) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour.redF(), colour.greenF(), colour.blueF());
  actor->GetProperty()->SetOpacity(opacity);
  if (!lit) actor->GetProperty()->LightingOff();
  // Translucent surfaces must not hide the points behind them from picking or view.
  actor->PickableOff();
  return actor;
}

// Two unit vectors perpendicular to `axis` and to each other.
void perpendiculars(const Eigen::Vector3d& axis, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  const Eigen::Vector3d a = axis.normalized();
  u = (std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).cross(a).normalized();
  v = a.cross(u);
}

// The side of a truncated cone between two circles (radius r0 at c0, r1 at
// c1) as a triangle strip; a cone is r0 = 0, a cylinder r0 = r1.
vtkSmartPointer<vtkPolyData> sideSurface(const Eigen::Vector3d& c0, double r0, const Eigen::Vector3d& c1, double r1) {
  Eigen::Vector3d u, v;
  perpendiculars(c1 - c0, u, v);
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> strip;
  strip->InsertNextCell(2 * (kSegments + 1));
  for (int i = 0; i <= kSegments; ++i) {
    const double t = 2 * kPi * i / kSegments;
    const Eigen::Vector3d dir = std::cos(t) * u + std::sin(t) * v;
    const Eigen::Vector3d p0 = c0 + r0 * dir, p1 = c1 + r1 * dir;
    strip->InsertCellPoint(points->InsertNextPoint(p0.data()));
    strip->InsertCellPoint(points->InsertNextPoint(p1.data()));
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetStrips(strip);
  return poly;
}

vtkSmartPointer<vtkPolyData> polylineData(const std::vector<Eigen::Vector3d>& pts, bool closed) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(vtkIdType(pts.size() + (closed ? 1 : 0)));
  for (const auto& p : pts) lines->InsertCellPoint(points->InsertNextPoint(p.data()));
  if (closed) lines->InsertCellPoint(0);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  return poly;
}

bool isLatin(const QString& text) {
  for (const QChar c : text)
    if (c.unicode() > 0x24f && !(c.unicode() >= 0x2000 && c.unicode() < 0x2400)) return false;  // punctuation, ±, ×
  return true;
}

}  // namespace

QString cjkFontFile() {
  static const QString file = [] {
    for (const char* path :
         {"/usr/share/fonts/truetype/wqy/wqy-microhei.ttc", "/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc",
          "/usr/share/fonts/truetype/droid/DroidSansFallbackFull.ttf"})
      if (QFileInfo::exists(QString::fromLatin1(path))) return QString::fromLatin1(path);
    return QString();
  }();
  return file;
}

void setTextFont(vtkTextProperty* property, const QString& text) {
  const QString file = isLatin(text) ? QString() : cjkFontFile();
  if (file.isEmpty()) {
    property->SetFontFamilyToArial();
  } else {
    property->SetFontFamily(VTK_FONT_FILE);
    property->SetFontFile(file.toLocal8Bit().constData());
  }
}

namespace {

vtkSmartPointer<vtkBillboardTextActor3D> textActor(const Eigen::Vector3d& at, const QString& text, const QColor& colour,
                                                   int font_px) {
  auto actor = vtkSmartPointer<vtkBillboardTextActor3D>::New();
  actor->SetInput(text.toUtf8().constData());
  actor->SetPosition(at.x(), at.y(), at.z());
  actor->GetTextProperty()->SetColor(colour.redF(), colour.greenF(), colour.blueF());
  actor->GetTextProperty()->SetFontSize(font_px);
  setTextFont(actor->GetTextProperty(), text);
  actor->GetTextProperty()->ShadowOn();
  actor->GetTextProperty()->SetJustificationToLeft();
  actor->SetDisplayOffset(4, 4);  // beside the point it names, not on it
  actor->PickableOff();
  return actor;
}

}  // namespace

std::vector<vtkSmartPointer<vtkProp>> makeOverlayProps(const Overlay& o) {
  std::vector<vtkSmartPointer<vtkProp>> props;
  for (const auto& line : o.polylines) {
    if (line.points.size() < 2) continue;
    if (line.on_top) {
      // A 2D actor whose points are given in world coordinates: projected
      // with the camera like the 3D actors, drawn after them without a depth test.
      vtkNew<vtkCoordinate> world;
      world->SetCoordinateSystemToWorld();
      vtkNew<vtkPolyDataMapper2D> mapper;
      mapper->SetInputData(polylineData(line.points, line.closed));
      mapper->SetTransformCoordinate(world);
      auto actor = vtkSmartPointer<vtkActor2D>::New();
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(line.colour.redF(), line.colour.greenF(), line.colour.blueF());
      actor->GetProperty()->SetLineWidth(line.width_px);
      actor->PickableOff();
      props.push_back(actor);
      continue;
    }
    auto actor = actorFor(polylineData(line.points, line.closed), line.colour, 1.0, false);
    actor->GetProperty()->SetLineWidth(line.width_px);
    props.push_back(actor);
  }
  for (const auto& m : o.markers) {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(m.centre.data());
    sphere->SetRadius(m.radius_mm);
    sphere->SetThetaResolution(20);
    sphere->SetPhiResolution(14);
    sphere->Update();
    props.push_back(actorFor(sphere->GetOutput(), m.colour, 1.0, true));
  }
  for (const auto& f : o.frames) {
    // Three coloured lines, not vtkAxesActor: its bounds and captions would
    // take part in fitting the camera and do not scale with the scene.
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetNumberOfComponents(3);
    const Eigen::Vector3d origin = f.pose.translation();
    const unsigned char rgb[3][3] = {{230, 40, 40}, {40, 200, 40}, {50, 90, 255}};
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d tip = origin + f.length_mm * f.pose.linear().col(k);
      lines->InsertNextCell(2);
      lines->InsertCellPoint(points->InsertNextPoint(origin.data()));
      lines->InsertCellPoint(points->InsertNextPoint(tip.data()));
      colours->InsertNextTypedTuple(rgb[k]);
    }
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetLines(lines);
    poly->GetCellData()->SetScalars(colours);
    auto actor = actorFor(poly, Qt::white, 1.0, false);
    actor->GetProperty()->SetLineWidth(f.width_px);
    props.push_back(actor);
    if (!f.label.isEmpty()) props.push_back(textActor(origin, f.label, QColor(240, 240, 240), 14));
  }
  for (const auto& p : o.patches) {
    if (p.corners.size() < 3) continue;
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> polys;
    polys->InsertNextCell(vtkIdType(p.corners.size()));
    for (const auto& c : p.corners) polys->InsertCellPoint(points->InsertNextPoint(c.data()));
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetPolys(polys);
    props.push_back(actorFor(poly, p.colour, p.opacity, false));
    // The outline keeps the patch's extent readable when it is seen edge-on.
    props.push_back(actorFor(polylineData(p.corners, true), p.colour.lighter(130), 1.0, false));
  }
  for (const auto& c : o.cones) {
    const Eigen::Vector3d axis = c.axis.normalized();
    const double r = c.height_mm * std::tan(c.half_angle_deg * kPi / 180.0);
    props.push_back(actorFor(sideSurface(c.apex, 0.0, c.apex + c.height_mm * axis, r), c.colour, c.opacity, true));
  }
  for (const auto& c : o.cylinders) {
    if ((c.p1 - c.p0).norm() <= 0) continue;
    props.push_back(actorFor(sideSurface(c.p0, c.radius_mm, c.p1, c.radius_mm), c.colour, c.opacity, true));
  }
  for (const auto& set : o.points) {
    if (set.points.empty()) continue;
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> verts;
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetNumberOfComponents(3);
    const bool each = set.colours.size() == set.points.size();
    for (std::size_t i = 0; i < set.points.size(); ++i) {
      verts->InsertNextCell(1);
      verts->InsertCellPoint(points->InsertNextPoint(set.points[i].data()));
      const QColor& c = each ? set.colours[i] : set.colour;
      const unsigned char rgb[3] = {static_cast<unsigned char>(c.red()), static_cast<unsigned char>(c.green()),
                                    static_cast<unsigned char>(c.blue())};
      colours->InsertNextTypedTuple(rgb);
    }
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetVerts(verts);
    poly->GetPointData()->SetScalars(colours);
    auto actor = actorFor(poly, Qt::white, 1.0, false);
    actor->GetProperty()->SetPointSize(set.size_px);
    actor->GetProperty()->RenderPointsAsSpheresOn();
    props.push_back(actor);
  }
  for (const auto& l : o.labels) props.push_back(textActor(l.position, l.text, l.colour, l.font_px));
  return props;
}

}  // namespace wb
