#pragma once
// Internal to widgets: the VTK actors for an Overlay (cloud_overlay.h).
#include <vtkProp.h>
#include <vtkSmartPointer.h>

#include <vector>

#include "widgets/view/cloud_overlay.h"

namespace wb {

std::vector<vtkSmartPointer<vtkProp>> makeOverlayProps(const Overlay& overlay);

}  // namespace wb
