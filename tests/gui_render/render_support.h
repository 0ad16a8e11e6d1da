// Shared by the rendering tests: one QApplication for the process, leg39
// opened in a document, where its bones are in ground, and the pixel
// classes of a captured frame (from the view's own style constants).
#pragma once

#include <QApplication>
#include <QColor>
#include <QImage>
#include <QPoint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <SimTKcommon.h>

#include "app/document/model_document.h"
#include "app/viewer/scene_style.h"
#include "core/geometry/mesh.h"
#include "support/test_paths.h"

namespace kinesim::test {

// gtest_main owns main(): the application is made on first use and kept
// for the whole process (never destroyed, so no GL teardown at exit).
inline QApplication& ensureApplication() {
  static int argc = 1;
  static char name[] = "render_tests";
  static char* argv[] = {name, nullptr};
  static QApplication* app = new QApplication(argc, argv);
  return *app;
}

inline std::string getLeg39Path() { return getSourcePath("models/leg39/leg39.osim"); }
inline std::string getLeg39MotionPath() {
  return getSharedPath("reference/leg39_ik/opensim_results/leg39_swing_ik.sto");
}
inline std::string getLeg39MarkersPath() { return getSourcePath("data/leg39/leg39_swing.trc"); }

inline std::unique_ptr<ModelDocument> openLeg39() {
  ensureApplication();
  auto document = std::make_unique<ModelDocument>();
  QString error;
  if (!document->openModel(QString::fromStdString(getLeg39Path()), &error))
    throw std::runtime_error(error.toStdString());
  return document;
}

// The vertices of one display mesh of a body, in ground at the document's
// state: what the view draws, computed independently of it.
inline std::vector<SimTK::Vec3> getMeshVerticesInGround(const ModelDocument& document,
                                                        const std::string& body,
                                                        const std::string& meshFile) {
  const Model& model = document.getModel();
  const int b = model.getDescription().findBody(body);
  std::vector<SimTK::Vec3> out;
  for (const GeometryDescription& g : model.getDescription().bodies[b].geometry) {
    if (g.meshFile != meshFile) continue;
    const SimTK::PolygonalMesh mesh = loadMesh(g.resolvedPath);
    const SimTK::Transform X_GF =
        model.getMobilizedBody(b).getBodyTransform(document.getState()) * g.frame.X_BF;
    for (int v = 0; v < mesh.getNumVertices(); ++v) {
      const SimTK::Vec3& p = mesh.getVertexPosition(v);
      out.push_back(X_GF * SimTK::Vec3(p[0] * g.scaleFactors[0], p[1] * g.scaleFactors[1],
                                       p[2] * g.scaleFactors[2]));
    }
  }
  return out;
}

// The centre of a long bone's shaft: the mean of the vertices in the middle
// tenth of its length (along ground y for a standing pose). The shaft is a
// tube around that point, so it projects inside the bone from any side.
inline SimTK::Vec3 getShaftCentre(const std::vector<SimTK::Vec3>& vertices) {
  double lo = SimTK::Infinity, hi = -SimTK::Infinity;
  for (const SimTK::Vec3& v : vertices) {
    lo = std::min(lo, v[1]);
    hi = std::max(hi, v[1]);
  }
  const double mid = (lo + hi) / 2, half = (hi - lo) / 20;
  SimTK::Vec3 sum(0);
  int n = 0;
  for (const SimTK::Vec3& v : vertices)
    if (std::fabs(v[1] - mid) <= half) {
      sum += v;
      ++n;
    }
  return sum / n;
}

// ---- Pixel classes --------------------------------------------------------

inline QRgb toRgb(const osg::Vec4& c) {
  return qRgb(qRound(c.r() * 255), qRound(c.g() * 255), qRound(c.b() * 255));
}

inline bool isBackground(QRgb p) {
  const QRgb b = toRgb(viewer::kBackgroundColor);
  return std::abs(qRed(p) - qRed(b)) <= 1 && std::abs(qGreen(p) - qGreen(b)) <= 1 &&
         std::abs(qBlue(p) - qBlue(b)) <= 1;
}

// leg39's bones are white: lit, they are neutral greys to white.
inline bool isBone(QRgb p) {
  const QColor c(p);
  return !isBackground(p) && c.hsvSaturation() < 40 && c.value() > 90;
}

inline bool hasHue(QRgb p, int lo, int hi, int minSaturation, int minValue = 60) {
  const QColor c(p);
  const int h = c.hsvHue();
  if (h < 0 || c.hsvSaturation() < minSaturation || c.value() < minValue) return false;
  return lo <= hi ? (h >= lo && h <= hi) : (h >= lo || h <= hi);
}

// Muscles: pure blue at activation 0, pure red at 1 (lit, with a little
// white specular).
inline bool isMuscleBlue(QRgb p) { return hasHue(p, 228, 252, 150); }
inline bool isMuscleRed(QRgb p) { return hasHue(p, 348, 12, 150); }
// Model markers are pink (hue 330), experimental ones cyan (hue 184).
inline bool isModelMarker(QRgb p) { return hasHue(p, 318, 342, 60); }
inline bool isExperimentalMarker(QRgb p) { return hasHue(p, 176, 192, 150); }

using PixelTest = std::function<bool(QRgb)>;

inline int countPixels(const QImage& image, const PixelTest& test) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) n += test(image.pixel(x, y)) ? 1 : 0;
  return n;
}

// At least `minimum` of the 3x3 pixels around p pass (the projection of a
// point may fall on an edge pixel of a thin shape).
inline bool nearPixel(const QImage& image, const QPoint& p, const PixelTest& test,
                      int minimum = 5) {
  int n = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const QPoint q(p.x() + dx, p.y() + dy);
      if (image.rect().contains(q) && test(image.pixel(q))) ++n;
    }
  return n >= minimum;
}

inline std::string describePixel(const QImage& image, const QPoint& p) {
  if (!image.rect().contains(p)) return "outside the image";
  const QColor c(image.pixel(p));
  return "rgb(" + std::to_string(c.red()) + "," + std::to_string(c.green()) + "," +
         std::to_string(c.blue()) + ") at (" + std::to_string(p.x()) + "," + std::to_string(p.y()) +
         ")";
}

}  // namespace kinesim::test
