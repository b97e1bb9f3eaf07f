// A parameter panel as a hand uses it (issue 21 item 4), under Xvfb: the
// mouse wheel over a spin box, a slider or a choice that does not have the
// focus scrolls the panel's scroll area and changes no value (scrolling the
// RANSAC panel had turned a seed from 1 to 28 and re-run the preview); once
// the editor is clicked (focused) the wheel changes it.
// Issue 21 item 8, the RANSAC threshold at sub-millimetre values: the spin box
// takes 0.035 mm typed (in English and in German), its arrow keys step by about
// a tenth of the value (0.06 -> 0.065, not 0.16), and the slider is logarithmic
// over 0.01 .. 100 mm, following the typed value without changing it.
// Issue 21 item 10, the crop box's corners and pose: a spin box per component
// (x, y, z; the pose as x, y, z and W, P, R in degrees) instead of a line of
// JSON, typed into as a hand does; a pose given exactly (from the view's box or
// a session) stays exact although the spin boxes round it.
#include <QtTest/qtestspontaneevent.h>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QWheelEvent>
#include <QtTest>
#include <cmath>

#include "algorithms/filters/crop_box_stage.h"
#include "algorithms/segmentation/ransac_shape_stage.h"
#include "app/gui/gui_setup.h"
#include "widgets/params/stage_panel.h"

namespace {

// One notch of the wheel (down) over the middle of `w`, as the window system delivers it: to the widget under the
// cursor (a spin box's line edit), marked spontaneous so that Qt passes it up the parents as it does a real one.
void wheelDown(QWidget* w) {
  QWidget* target = w->childAt(w->rect().center());
  if (!target) target = w;
  const QPoint local = target->rect().center();
  QWheelEvent wheel(QPointF(local), QPointF(target->mapToGlobal(local)), QPoint(), QPoint(0, -120), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QSpontaneKeyEvent::setSpontaneous(&wheel);
  qApp->notify(target, &wheel);  // as QTest sends keys: sendEvent would clear the spontaneous mark
}

// Types `text` into the spin box as a hand does: click, select all, the keys, Return.
void typeInto(QDoubleSpinBox* spin, const QString& text) {
  QTest::mouseClick(spin->childAt(spin->rect().center()) ? spin->childAt(spin->rect().center()) : spin, Qt::LeftButton);
  QTest::keyClick(spin, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(spin, text);
  QTest::keyClick(spin, Qt::Key_Return);
}

double threshold(const wb::StagePanel& panel) { return panel.params()["distance_mm"].get<double>(); }

}  // namespace

class StagePanelInputTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    static const wb::RansacShapeStage stage(wb::ShapeKind::Cylinder);
    panel_ = new wb::StagePanel(stage.decl(), nullptr, /*persist=*/false);
    area_.setWidget(panel_);
    area_.setWidgetResizable(true);
    area_.resize(380, 220);  // far shorter than the panel: it scrolls
    area_.show();
    QVERIFY(QTest::qWaitForWindowExposed(&area_));
    area_.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&area_));
    QVERIFY(area_.verticalScrollBar()->maximum() > 0);
  }

  void theWheelScrollsPastUnfocusedEditors() {
    auto* seed = panel_->findChild<QSpinBox*>(QStringLiteral("param_seed"));
    auto* slider = panel_->findChild<QSlider*>(QStringLiteral("slider_distance_mm"));
    auto* keep = panel_->findChild<QComboBox*>(QStringLiteral("param_keep"));
    QVERIFY(seed && slider && keep);
    const nlohmann::json before = panel_->params();
    QSignalSpy changed(panel_, &wb::StagePanel::paramsChanged);
    for (QWidget* w : std::initializer_list<QWidget*>{seed, slider, keep}) {
      area_.ensureWidgetVisible(w);
      QVERIFY(!w->hasFocus());
      const int scrolled = area_.verticalScrollBar()->value();
      wheelDown(w);
      QCOMPARE(panel_->params(), before);
      // The panel scrolled instead (unless it was already at its end).
      if (scrolled < area_.verticalScrollBar()->maximum())
        QVERIFY2(area_.verticalScrollBar()->value() > scrolled, qPrintable(w->objectName()));
    }
    QCOMPARE(changed.count(), 0);
  }

  void aClickedEditorTakesTheWheel() {
    auto* seed = panel_->findChild<QSpinBox*>(QStringLiteral("param_seed"));
    area_.ensureWidgetVisible(seed);
    const int value = seed->value();
    QTest::mouseClick(seed->childAt(seed->rect().center()) ? seed->childAt(seed->rect().center()) : seed,
                      Qt::LeftButton);
    QTRY_VERIFY(seed->hasFocus());
    seed->setValue(value + 5);  // away from the bottom of its range, so a notch down can change it
    wheelDown(seed);
    QCOMPARE(seed->value(), value + 4);
  }

  void aSubMillimetreThresholdIsTyped() {
    auto* spin = panel_->findChild<QDoubleSpinBox*>(QStringLiteral("param_distance_mm"));
    QVERIFY(spin);
    area_.ensureWidgetVisible(spin);
    typeInto(spin, QStringLiteral("0.035"));
    QCOMPARE(threshold(*panel_), 0.035);  // two decimals made it 0.04
    QCOMPARE(spin->text(), QStringLiteral("0.035 mm"));
    typeInto(spin, QStringLiteral("0.0035"));
    QCOMPARE(threshold(*panel_), 0.0035);
  }

  void theArrowKeysStepByATenthOfTheValue() {
    auto* spin = panel_->findChild<QDoubleSpinBox*>(QStringLiteral("param_distance_mm"));
    area_.ensureWidgetVisible(spin);
    typeInto(spin, QStringLiteral("0.06"));
    QCOMPARE(threshold(*panel_), 0.06);
    // A tenth of 0.06 is 0.006; the 1-2-5 step below it is 0.005.
    QTest::keyClick(spin, Qt::Key_Up);
    QCOMPARE(threshold(*panel_), 0.065);
    QTest::keyClick(spin, Qt::Key_Up);
    QCOMPARE(threshold(*panel_), 0.07);
    QTest::keyClick(spin, Qt::Key_Down);
    QTest::keyClick(spin, Qt::Key_Down);
    QTest::keyClick(spin, Qt::Key_Down);
    QCOMPARE(threshold(*panel_), 0.055);
    QCOMPARE(spin->text(), QStringLiteral("0.055 mm"));
    // Across a decade: 1 mm down takes the step below it (0.05), up takes 0.1.
    typeInto(spin, QStringLiteral("1"));
    QCOMPARE(spin->text(), QStringLiteral("1 mm"));
    QTest::keyClick(spin, Qt::Key_Down);
    QCOMPARE(threshold(*panel_), 0.95);
    QTest::keyClick(spin, Qt::Key_Up);
    QCOMPARE(threshold(*panel_), 1.0);
    QTest::keyClick(spin, Qt::Key_Up);
    QCOMPARE(threshold(*panel_), 1.1);
    // A typed value off the steps goes to the next multiple of the step: 0.063 -> 0.065.
    typeInto(spin, QStringLiteral("0.063"));
    QTest::keyClick(spin, Qt::Key_Up);
    QCOMPARE(threshold(*panel_), 0.065);
  }

  void theSliderIsLogarithmic() {
    auto* spin = panel_->findChild<QDoubleSpinBox*>(QStringLiteral("param_distance_mm"));
    auto* slider = panel_->findChild<QSlider*>(QStringLiteral("slider_distance_mm"));
    QVERIFY(spin && slider);
    QCOMPARE(slider->maximum(), 1000);
    area_.ensureWidgetVisible(spin);
    // 0.01 .. 100 mm is four decades over 1000 positions: 0.06 sits at 250 log10(6) = 194.5 -> 195,
    // 0.035 at 250 log10(3.5) = 136.0; the typed value stays as typed.
    typeInto(spin, QStringLiteral("0.06"));
    QCOMPARE(slider->value(), 195);
    QCOMPARE(threshold(*panel_), 0.06);
    typeInto(spin, QStringLiteral("0.035"));
    QCOMPARE(slider->value(), 136);
    QCOMPARE(threshold(*panel_), 0.035);
    QCOMPARE(spin->text(), QStringLiteral("0.035 mm"));
    // Keys on the slider: one press is 250 log10(1.1) = 10.3 -> 10 positions. From 195 (0.06):
    // 205 is 0.01 * 10^0.82 = 0.0661 -> 0.066 (two digits), back at 195 0.01 * 10^0.78 = 0.0603 -> 0.06.
    typeInto(spin, QStringLiteral("0.06"));
    area_.ensureWidgetVisible(slider);
    QTest::mouseClick(slider, Qt::LeftButton, Qt::NoModifier, handleCentre(slider));  // focus, without moving it
    QTRY_VERIFY(slider->hasFocus());
    QCOMPARE(slider->value(), 195);
    QTest::keyClick(slider, Qt::Key_Right);
    QCOMPARE(slider->value(), 205);
    QCOMPARE(threshold(*panel_), 0.066);
    QCOMPARE(spin->text(), QStringLiteral("0.066 mm"));
    QTest::keyClick(slider, Qt::Key_Left);
    QCOMPARE(slider->value(), 195);
    QCOMPARE(threshold(*panel_), 0.06);
    // Home is the low end, 0.01 mm; End the high end, 100 mm.
    QTest::keyClick(slider, Qt::Key_Home);
    QCOMPARE(threshold(*panel_), 0.01);
    QTest::keyClick(slider, Qt::Key_End);
    QCOMPARE(threshold(*panel_), 100.0);
    // The handle dragged with the mouse to the middle of the groove: 0.01 * 10^2 = 1 mm, within a few
    // positions (a factor of 10^(4/1000) each); the handle stays where it was let go.
    const QPoint from = handleCentre(slider);
    const QRect groove = grooveRect(slider);
    const QPoint to(groove.left() + groove.width() / 2, from.y());
    QTest::mousePress(slider, Qt::LeftButton, Qt::NoModifier, from);
    for (int k = 1; k <= 8; ++k) {
      QMouseEvent move(QEvent::MouseMove, QPointF(from.x() + (to.x() - from.x()) * k / 8, from.y()), Qt::LeftButton,
                       Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(slider, &move);
    }
    QTest::mouseRelease(slider, Qt::LeftButton, Qt::NoModifier, to);
    const int position = slider->value();
    QVERIFY2(std::abs(position - 500) <= 15, qPrintable(QString::number(position)));
    const double t = threshold(*panel_);
    QVERIFY2(t > 0.85 && t < 1.16, qPrintable(QString::number(t)));
    // Two digits of the position's value: hundredths below 1 mm, tenths from 1 mm.
    const double v = 0.01 * std::pow(10.0, position / 250.0);
    QCOMPARE(t, v < 1 ? std::round(100 * v) / 100 : std::round(10 * v) / 10);
    QCOMPARE(spin->value(), t);
  }

  void cropBoxCornersAndPoseAreNumbers() {
    static const wb::CropBoxStage stage;
    wb::StagePanel panel(stage.decl(), nullptr, /*persist=*/false);
    panel.resize(380, 600);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    panel.setParams({{"min", {0, 0, 0}}, {"max", {100, 50, 20}}});
    // The corners: three spin boxes each; y of the minimum typed.
    const auto minParts = panel.editor("min")->findChildren<QDoubleSpinBox*>();
    QCOMPARE(minParts.size(), 3);
    QCOMPARE(minParts[0]->prefix(), QStringLiteral("x "));
    typeInto(minParts[1], QStringLiteral("12.5"));
    QCOMPARE(panel.params()["min"], nlohmann::json({0.0, 12.5, 0.0}));
    QCOMPARE(panel.params()["max"], nlohmann::json({100.0, 50.0, 20.0}));
    // A minimum above the maximum: the status names the problem, the last valid box stays.
    typeInto(minParts[2], QStringLiteral("30"));
    QVERIFY(!panel.isValid());
    QCOMPARE(panel.params()["min"], nlohmann::json({0.0, 12.5, 0.0}));
    typeInto(minParts[2], QStringLiteral("5"));
    QVERIFY(panel.isValid());

    // The pose: x, y, z in mm and W, P, R in degrees; W = 90 typed is Rx(90°) (by hand: y -> z, z -> -y).
    const auto poseParts = panel.editor("pose")->findChildren<QDoubleSpinBox*>();
    QCOMPARE(poseParts.size(), 6);
    QCOMPARE(poseParts[3]->prefix(), QStringLiteral("W "));
    typeInto(poseParts[0], QStringLiteral("10"));
    typeInto(poseParts[3], QStringLiteral("90"));
    const nlohmann::json pose = panel.params()["pose"];
    const double expected[4][4] = {{1, 0, 0, 10}, {0, 0, -1, 0}, {0, 1, 0, 0}, {0, 0, 0, 1}};
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        QVERIFY2(std::fabs(pose[r][c].get<double>() - expected[r][c]) < 1e-12, pose.dump().c_str());

    // A pose given exactly (a rotation of 1/3 rad about z, a translation of 1/3 mm) is shown rounded, kept exact.
    const double a = 1.0 / 3.0, c = std::cos(a), sn = std::sin(a);
    const nlohmann::json exact = {{c, -sn, 0, a}, {sn, c, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    panel.setParams({{"pose", exact}});
    QCOMPARE(panel.params()["pose"], exact);
    QCOMPARE(poseParts[5]->value(), std::round(a * 180 / M_PI * 1000) / 1000);  // R, three decimals
    // Editing one component keeps the others' exact values: y typed, x still 1/3 mm and R still 1/3 rad.
    typeInto(poseParts[1], QStringLiteral("2"));
    const nlohmann::json edited = panel.params()["pose"];
    QVERIFY2(std::fabs(edited[0][3].get<double>() - a) < 1e-12 && edited[1][3].get<double>() == 2.0,
             edited.dump().c_str());
    QVERIFY2(std::fabs(edited[1][0].get<double>() - sn) < 1e-12, edited.dump().c_str());
  }

  void germanNumbersInAndOut() {
    static const wb::RansacShapeStage stage(wb::ShapeKind::Cylinder);
    wb::StagePanel panel(stage.decl(), nullptr, /*persist=*/false);
    panel.setLocale(QLocale(QLocale::German, QLocale::Germany));
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    auto* spin = panel.findChild<QDoubleSpinBox*>(QStringLiteral("param_distance_mm"));
    typeInto(spin, QStringLiteral("0,035"));
    QCOMPARE(threshold(panel), 0.035);
    QCOMPARE(spin->text(), QStringLiteral("0,035 mm"));
    QTest::keyClick(spin, Qt::Key_Up);  // a tenth of 0.035 is 0.0035: step 0.002, next multiple 0.036
    QCOMPARE(threshold(panel), 0.036);
    QCOMPARE(spin->text(), QStringLiteral("0,036 mm"));
  }

 private:
  static QStyleOptionSlider sliderOption(QSlider* slider) {
    QStyleOptionSlider option;
    option.initFrom(slider);
    option.orientation = slider->orientation();
    option.minimum = slider->minimum();
    option.maximum = slider->maximum();
    option.sliderPosition = slider->sliderPosition();
    option.sliderValue = slider->value();
    option.singleStep = slider->singleStep();
    option.pageStep = slider->pageStep();
    option.upsideDown = slider->invertedAppearance();
    option.subControls = QStyle::SC_All;
    return option;
  }
  static QPoint handleCentre(QSlider* slider) {
    const QStyleOptionSlider option = sliderOption(slider);
    return slider->style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, slider).center();
  }
  static QRect grooveRect(QSlider* slider) {
    const QStyleOptionSlider option = sliderOption(slider);
    return slider->style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderGroove, slider);
  }

  QScrollArea area_;
  wb::StagePanel* panel_ = nullptr;
};

int main(int argc, char** argv) {
  wb::initGuiApplication();
  QApplication app(argc, argv);
  StagePanelInputTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_stage_panel_input.moc"
