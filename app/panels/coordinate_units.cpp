#include "app/panels/coordinate_units.h"

#include <SimTKcommon.h>

namespace kinesim {

double toDisplayUnits(MotionType type, double value) {
  return type == MotionType::Rotational ? value * SimTK_RADIAN_TO_DEGREE : value;
}

double fromDisplayUnits(MotionType type, double value) {
  return type == MotionType::Rotational ? value * SimTK_DEGREE_TO_RADIAN : value;
}

QString getDisplayUnitName(MotionType type) {
  switch (type) {
    case MotionType::Rotational:
      return QStringLiteral("\u00b0");
    case MotionType::Translational:
      return QStringLiteral("m");
    case MotionType::Coupled:
      return QString();
  }
  return QString();
}

int getDisplayDecimals(MotionType type) {
  // 0.001 degree and 0.01 mm: finer than a slider step, coarse enough to read.
  return type == MotionType::Translational ? 5 : 3;
}

}  // namespace kinesim
