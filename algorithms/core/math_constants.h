#pragma once
// The one copy of pi in the core libraries (and whoever includes them).
namespace wb {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;

}  // namespace wb
