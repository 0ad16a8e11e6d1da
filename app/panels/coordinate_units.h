// Coordinates are shown in degrees (rotations) and metres (translations);
// the model and the document work in radians. This is the UI boundary.
#pragma once

#include <QString>

#include "core/model/model_description.h"

namespace kinesim {

double toDisplayUnits(MotionType type, double value);
double fromDisplayUnits(MotionType type, double value);
QString getDisplayUnitName(MotionType type);  // "°", "m", or "" for coupled
int getDisplayDecimals(MotionType type);

}  // namespace kinesim
