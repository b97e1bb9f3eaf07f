#pragma once
// Internal to widgets: the VTK actors for an Overlay (cloud_overlay.h).
#include <vtkProp.h>
#include <vtkSmartPointer.h>
#include <QString>

#include <vector>

#include "widgets/view/cloud_overlay.h"

class vtkTextProperty;

namespace wb {

// The font for a VTK text of `text`: Arial (VTK's own, Latin only) for Latin
// text; for text with other letters (Chinese) a font file that has them,
// since VTK's built-in fonts draw nothing for CJK (issue 21 item 2: "root
// line" vanished in Chinese). The file is the first found of WenQuanYi Micro
// Hei (fonts-wqy-microhei, .ci/packages.txt), Noto Sans CJK and Droid Sans
// Fallback; Arial again when none is installed.
void setTextFont(vtkTextProperty* property, const QString& text);
// The CJK font file setTextFont uses, empty when none is installed.
QString cjkFontFile();

std::vector<vtkSmartPointer<vtkProp>> makeOverlayProps(const Overlay& overlay);

}  // namespace wb
