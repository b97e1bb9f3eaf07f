#pragma once
// A view's camera as the cloud view sets it and a session file stores it
// (mm, degrees; plain data: the core stays free of VTK and Qt).

namespace wb {

struct CameraState {
  double position[3] = {0, 0, 1};
  double focalPoint[3] = {0, 0, 0};
  double viewUp[3] = {0, 1, 0};
  double viewAngleDeg = 30;
  bool parallel = false;
  double parallelScale = 1;
};

}  // namespace wb
