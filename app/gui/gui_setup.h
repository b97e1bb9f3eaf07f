#pragma once
// Start-up helpers shared by the weldbench executable and the GUI tests.
#include <QString>
#include <QStringList>

namespace wb {

// Must run before the QApplication is made: the OpenGL surface format VTK
// needs (QVTKOpenGLNativeWidget::defaultFormat) and the application's names
// (QSettings uses them).
void initGuiApplication();

// Where the bundled sample scan may be, in order: beside the executable
// (samples/), an installed layout (../share/weldbench/samples/), then the
// source tree this was built from.
QStringList sampleScanCandidates();
// The first candidate that exists; empty when none does.
QString findSampleScan();

// Where the README (its quick start) may be: an installed layout
// (../share/doc/weldbench/), then the source tree this was built from.
QStringList readmeCandidates();
// The first candidate that exists; empty when none does.
QString findReadme();

}  // namespace wb
