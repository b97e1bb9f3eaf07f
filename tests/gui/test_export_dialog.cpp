// The export dialog as a programmer uses it: open a plan, pick a controller,
// read the program before saving, see refusals, save.
#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include "app/gui/gui_setup.h"
#include "app/gui/main_window.h"
#include "app/gui/tools/export/export_dialog.h"

namespace {
const QString kData = QStringLiteral(WB_SOURCE_DIR "/tests/unit/export/data/");
QString readAll(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(f.readAll());
}
}  // namespace

class ExportDialogTest : public QObject {
  Q_OBJECT

 private slots:
  void opensFromTheFileMenu() {
    wb::MainWindow window;
    window.show();
    wb::ExportDialog* d = window.showExportDialog();
    QVERIFY(d != nullptr);
    QVERIFY(d->isVisible());
    QCOMPARE(window.showExportDialog(), d);  // one dialog, raised again
    QVERIFY(window.showHandEyePage()->isVisible());
  }

  void previewsTheProgramBeforeSaving() {
    wb::ExportDialog d;
    d.show();
    QVERIFY(!d.canSave());  // no plan yet
    d.setPlanPath(kData + "small_plan.json");
    d.setFormat("rapid");
    QVERIFY2(d.canSave(), qPrintable(d.statusText()));
    const QString mod = d.programText();
    QVERIFY(mod.contains("MODULE"));
    QVERIFY(mod.contains("ENDMODULE"));
    // The plan has one arc weld (3 poses) and one spot weld, which is an arc spot with the torch
    // (arc on, dwell, arc off): two ArcLStart ... ArcLEnd pairs.
    QCOMPARE(mod.count("ArcLStart"), 2);
    QCOMPARE(mod.count("ArcLEnd"), 2);

    d.setFormat("krl");
    QCOMPARE(d.fileCount(), 2);  // .src and .dat
    QVERIFY(d.programText(0).contains("DEF "));
    QVERIFY(d.programText(1).contains("DEFDAT "));

    QTemporaryDir dir;
    // KRL loads a program only from a file named like the program: another name is refused.
    QVERIFY(!d.saveTo(dir.filePath("OTHER.src")));
    QVERIFY(!QFile::exists(dir.filePath("OTHER.src")));
    QVERIFY2(d.statusText().contains("program name"), qPrintable(d.statusText()));
    QVERIFY(d.saveTo(dir.filePath("WELDBENCH.src")));
    QCOMPARE(readAll(dir.filePath("WELDBENCH.src")), d.programText(0));
    QCOMPARE(readAll(dir.filePath("WELDBENCH.dat")), d.programText(1));
    // The status names both files the controller needs.
    QVERIFY2(d.statusText().contains(dir.filePath("WELDBENCH.src")), qPrintable(d.statusText()));
    QVERIFY2(d.statusText().contains(dir.filePath("WELDBENCH.dat")), qPrintable(d.statusText()));
    d.grab().save(QStringLiteral(WB_GUI_SCREENSHOT_DIR "/export_dialog_krl.png"));
  }

  void refusesABadPlanWithItsReason() {
    wb::ExportDialog d;
    d.setPlanPath(kData + "small_plan.json");
    QVERIFY(d.canSave());
    d.setPlanPath(kData + "bad_plan_zero_quaternion.json");
    QVERIFY(!d.canSave());
    QVERIFY2(d.statusText().contains("zero quaternion"), qPrintable(d.statusText()));
    QVERIFY2(d.statusText().contains("bad_plan_zero_quaternion.json"), qPrintable(d.statusText()));
    QCOMPARE(d.fileCount(), 0);
    d.setPlanPath(kData + "no_such_plan.json");
    QVERIFY(!d.canSave());
    QVERIFY2(d.statusText().contains("no_such_plan.json"), qPrintable(d.statusText()));
  }
};

int main(int argc, char** argv) {
  wb::initGuiApplication();
  QApplication app(argc, argv);
  ExportDialogTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_export_dialog.moc"
