// A parameter panel as a hand uses it (issue 21 item 4), under Xvfb: the
// mouse wheel over a spin box, a slider or a choice that does not have the
// focus scrolls the panel's scroll area and changes no value (scrolling the
// RANSAC panel had turned a seed from 1 to 28 and re-run the preview); once
// the editor is clicked (focused) the wheel changes it.
#include <QtTest/qtestspontaneevent.h>
#include <QApplication>
#include <QComboBox>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QWheelEvent>
#include <QtTest>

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

 private:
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
