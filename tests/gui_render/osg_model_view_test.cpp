// The OpenGL view of app/viewer/osg_model_view.h drawing leg39 under Xvfb
// and Mesa: every assertion is on pixels of captured frames, at places
// computed from the model's state and the view's camera (never hard-coded
// pixel positions). Frames are saved as PNG under
// <build>/test_outputs/gui_render/osg_model_view/.
#include <gtest/gtest.h>
#include <QSignalSpy>
#include <QTest>
#include <cmath>

#include "app/viewer/osg_model_view.h"
#include "app/viewer/osg_window.h"
#include "core/kinematics/kinematics.h"
#include "core/muscles/geometry_path.h"
#include "gui_render/render_support.h"

namespace kinesim {
namespace {

using test::describePixel;
using test::nearPixel;

constexpr int kWidth = 640;
constexpr int kHeight = 800;

struct ImageBox {
  int left = 1 << 30, top = 1 << 30, right = -(1 << 30), bottom = -(1 << 30);
  void add(const QPoint& p) {
    left = std::min(left, p.x());
    right = std::max(right, p.x());
    top = std::min(top, p.y());
    bottom = std::max(bottom, p.y());
  }
  ImageBox grown(int margin) const {
    return ImageBox{left - margin, top - margin, right + margin, bottom + margin};
  }
  bool contains(int x, int y) const { return x >= left && x <= right && y >= top && y <= bottom; }
};

class OsgModelViewTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { outputDir_ = test::makeOutputDir("gui_render/osg_model_view"); }

  void SetUp() override {
    document_ = test::openLeg39();
    view_.reset(createModelView(*document_, nullptr));
    ASSERT_TRUE(view_->isRendering())
        << "no OpenGL view: run under xvfb-run with QT_QPA_PLATFORM=xcb";
    glView_ = dynamic_cast<OsgModelView*>(view_.get());
    ASSERT_NE(glView_, nullptr);
    view_->resize(kWidth, kHeight);
    view_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(view_.get()));
    ASSERT_TRUE(QTest::qWaitForWindowExposed(glView_->getGLWindow()));
  }

  QImage capture(const std::string& name) {
    QImage image = view_->grabFrame().convertToFormat(QImage::Format_RGB32);
    EXPECT_EQ(image.size(), QSize(kWidth, kHeight));
    image.save(QString::fromStdString(outputDir_ + "/" + name + ".png"));
    return image;
  }

  QPoint project(const SimTK::Vec3& pointInGround) {
    SimTK::Vec3 pixel;
    EXPECT_TRUE(glView_->projectToFrame(pointInGround, pixel));
    return QPoint(static_cast<int>(std::floor(pixel[0])), static_cast<int>(std::floor(pixel[1])));
  }

  ImageBox projectAll(const std::vector<SimTK::Vec3>& points) {
    ImageBox box;
    for (const SimTK::Vec3& p : points) box.add(project(p));
    return box;
  }

  std::vector<SimTK::Vec3> getAllBoneVertices() {
    std::vector<SimTK::Vec3> all;
    for (const BodyDescription& b : document_->getModel().getDescription().bodies)
      for (const GeometryDescription& g : b.geometry) {
        const auto v = test::getMeshVerticesInGround(*document_, b.name, g.meshFile);
        all.insert(all.end(), v.begin(), v.end());
      }
    return all;
  }

  SimTK::Vec3 getFemurShaft() {
    return test::getShaftCentre(
        test::getMeshVerticesInGround(*document_, "femur_r", "femur_r.vtp"));
  }
  SimTK::Vec3 getTibiaShaft() {
    return test::getShaftCentre(
        test::getMeshVerticesInGround(*document_, "tibia_r", "tibia_r.vtp"));
  }

  // The muscle's polyline at the current state, and the midpoint of its
  // longest segment (the easiest place to see it).
  SimTK::Vec3 getMuscleMidpoint(int muscle) {
    const Model& model = document_->getModel();
    PathWorkspace ws;
    calcActivePathPoints(model, document_->getState(), model.getDescription().muscles[muscle].path,
                         ws);
    std::vector<SimTK::Vec3> line;
    calcPathPolylineInGround(model, document_->getState(), ws, line);
    SimTK::Vec3 best(0);
    double longest = -1;
    for (size_t i = 0; i + 1 < line.size(); ++i) {
      const double l = (line[i + 1] - line[i]).norm();
      if (l > longest) {
        longest = l;
        best = (line[i] + line[i + 1]) / 2;
      }
    }
    return best;
  }

  void setAllActivations(double a) {
    for (int m = 0; m < document_->getModel().getNumMuscles(); ++m)
      document_->setMuscleActivation(m, a);
  }

  static std::string outputDir_;
  std::unique_ptr<ModelDocument> document_;
  std::unique_ptr<ModelView> view_;
  OsgModelView* glView_ = nullptr;
};

std::string OsgModelViewTest::outputDir_;

// Bone-coloured pixels at the femur's and the tibia's shafts; background
// everywhere outside the box the model's meshes project into.
TEST_F(OsgModelViewTest, Leg39BonesWhereFemurAndTibiaAreBackgroundElsewhere) {
  view_->setShowFloor(false);  // so that "not the model" is exactly the clear colour
  view_->setShowMarkers(false);
  view_->setShowMuscles(false);
  view_->setCameraPreset(CameraPreset::Front);
  const QImage frame = capture("leg39_front_bones");

  const QPoint femur = project(getFemurShaft());
  const QPoint tibia = project(getTibiaShaft());
  EXPECT_TRUE(nearPixel(frame, femur, test::isBone)) << "femur " << describePixel(frame, femur);
  EXPECT_TRUE(nearPixel(frame, tibia, test::isBone)) << "tibia " << describePixel(frame, tibia);
  EXPECT_GT(tibia.y(), femur.y() + 50) << "the tibia is drawn below the femur";

  const ImageBox model = projectAll(getAllBoneVertices()).grown(2);
  // The fit leaves the model most of the frame's height.
  EXPECT_GT(model.bottom - model.top, kHeight * 0.7);
  EXPECT_LE(model.bottom - model.top, kHeight);
  int outside = 0, outsideBackground = 0, insideBone = 0;
  for (int y = 0; y < frame.height(); ++y)
    for (int x = 0; x < frame.width(); ++x) {
      const QRgb p = frame.pixel(x, y);
      if (model.contains(x, y)) {
        insideBone += test::isBone(p) ? 1 : 0;
      } else {
        ++outside;
        outsideBackground += test::isBackground(p) ? 1 : 0;
      }
    }
  EXPECT_GT(outside, kWidth * kHeight / 4);
  EXPECT_EQ(outsideBackground, outside) << "pixels outside the model's box that are not background";
  EXPECT_GT(insideBone, 5000);
}

// Flexing the knee 60 degrees moves the shank and foot (side view) and
// leaves the pelvis (and everything above the knee) exactly as it was.
TEST_F(OsgModelViewTest, KneeFlexionChangesPixelsBelowKneeOnly) {
  view_->setShowMuscles(false);  // muscles crossing the knee run up to the pelvis
  view_->setCameraPreset(CameraPreset::Side);
  const QImage before = capture("leg39_side_knee_0");

  ImageBox pelvis;
  for (const char* mesh : {"pelvis.vtp", "sacrum.vtp", "l_pelvis.vtp"})
    for (const SimTK::Vec3& v : test::getMeshVerticesInGround(*document_, "pelvis", mesh))
      pelvis.add(project(v));
  const Model& model = document_->getModel();
  const int tibia = model.getDescription().findBody("tibia_r");
  // The knee line: the tibia's origin (the knee centre) raised by 8 cm to
  // take in the patella, which rides on the knee.
  const SimTK::Vec3 kneeCentre =
      model.getMobilizedBody(tibia).getBodyTransform(document_->getState()).p();
  const int kneeLine = project(kneeCentre + SimTK::Vec3(0, 0.08, 0)).y();
  ASSERT_GT(kneeLine, pelvis.bottom) << "the knee is drawn below the pelvis";

  const int knee = model.getDescription().findCoordinate("knee_angle_r");
  ASSERT_TRUE(document_->setCoordinateValue(knee, -60 * SimTK::Pi / 180));
  const QImage after = capture("leg39_side_knee_60");
  ASSERT_EQ(before.size(), after.size());

  int changedInPelvis = 0, changedAboveKnee = 0, changedBelowKnee = 0, pelvisPixels = 0;
  for (int y = 0; y < before.height(); ++y)
    for (int x = 0; x < before.width(); ++x) {
      const bool changed = before.pixel(x, y) != after.pixel(x, y);
      if (pelvis.contains(x, y)) {
        ++pelvisPixels;
        changedInPelvis += changed;
      }
      (y > kneeLine ? changedBelowKnee : changedAboveKnee) += changed;
    }
  EXPECT_GT(pelvisPixels, 2000);
  EXPECT_EQ(changedInPelvis, 0);
  EXPECT_EQ(changedAboveKnee, 0);
  EXPECT_GT(changedBelowKnee, 3000);
  // The shank is now where the flexed tibia projects.
  const QPoint shank = project(getTibiaShaft());
  EXPECT_TRUE(nearPixel(after, shank, test::isBone)) << describePixel(after, shank);
}

// Muscles are blue at activation 0 and red at 1, each by its own activation.
TEST_F(OsgModelViewTest, MuscleColourFollowsActivation) {
  view_->setShowMarkers(false);
  view_->setCameraPreset(CameraPreset::Side);
  setAllActivations(0);
  const QImage relaxed = capture("leg39_muscles_activation_0");
  setAllActivations(1);
  const QImage active = capture("leg39_muscles_activation_1");

  EXPECT_GT(test::countPixels(relaxed, test::isMuscleBlue), 500);
  EXPECT_EQ(test::countPixels(relaxed, test::isMuscleRed), 0);
  EXPECT_GT(test::countPixels(active, test::isMuscleRed), 500);
  EXPECT_EQ(test::countPixels(active, test::isMuscleBlue), 0);

  // Per muscle, where its path is visible (not behind a bone).
  const int numMuscles = document_->getModel().getNumMuscles();
  int visible = 0;
  for (int m = 0; m < numMuscles; ++m) {
    const QPoint p = project(getMuscleMidpoint(m));
    if (!nearPixel(relaxed, p, test::isMuscleBlue, 3)) continue;
    ++visible;
    EXPECT_TRUE(nearPixel(active, p, test::isMuscleRed, 3))
        << document_->getModel().getDescription().muscles[m].name << " "
        << describePixel(active, p);
  }
  EXPECT_GE(visible, numMuscles / 2);

  // One muscle's activation recolours that muscle only.
  setAllActivations(0);
  const int rectFem = document_->getModel().getDescription().findMuscle("rect_fem_r");
  document_->setMuscleActivation(rectFem, 1);
  const QImage one = capture("leg39_muscles_rect_fem_active");
  for (int m = 0; m < numMuscles; ++m) {
    const QPoint p = project(getMuscleMidpoint(m));
    if (!nearPixel(relaxed, p, test::isMuscleBlue, 3)) continue;
    const test::PixelTest expected =
        m == rectFem ? test::PixelTest(test::isMuscleRed) : test::PixelTest(test::isMuscleBlue);
    EXPECT_TRUE(nearPixel(one, p, expected, 3))
        << document_->getModel().getDescription().muscles[m].name << " " << describePixel(one, p);
  }
}

// Model markers (pink) always; experimental markers (cyan) once a .trc is
// loaded, where the file puts them.
TEST_F(OsgModelViewTest, ModelAndExperimentalMarkersBothAppearWithTrc) {
  view_->setShowMuscles(false);
  QString error;
  ASSERT_TRUE(document_->loadMotion(QString::fromStdString(test::getLeg39MotionPath()), &error))
      << error.toStdString();
  view_->setCameraPreset(CameraPreset::Front);
  const QImage withoutTrc = capture("leg39_markers_model_only");
  EXPECT_GT(test::countPixels(withoutTrc, test::isModelMarker), 300);
  EXPECT_EQ(test::countPixels(withoutTrc, test::isExperimentalMarker), 0);

  ASSERT_TRUE(document_->loadMarkers(QString::fromStdString(test::getLeg39MarkersPath()), &error))
      << error.toStdString();
  document_->setTime((document_->getStartTime() + document_->getEndTime()) / 2);
  const QImage withTrc = capture("leg39_markers_model_and_trc");
  EXPECT_GT(test::countPixels(withTrc, test::isModelMarker), 100);
  EXPECT_GT(test::countPixels(withTrc, test::isExperimentalMarker), 100);

  // Each experimental marker of the right leg's side facing the camera is
  // drawn where the file says (marker coloured: IK puts the model's marker
  // within a centimetre, so either colour may be in front).
  const std::vector<SimTK::Vec3> positions = document_->getExperimentalMarkers();
  auto isMarker = [](QRgb p) { return test::isModelMarker(p) || test::isExperimentalMarker(p); };
  int seen = 0, present = 0;
  for (const SimTK::Vec3& p : positions) {
    if (!std::isfinite(p[0])) continue;
    ++present;
    seen += nearPixel(withTrc, project(p), isMarker, 3) ? 1 : 0;
  }
  ASSERT_GT(present, 0);
  EXPECT_GE(seen, 6) << "of " << present << " experimental markers";
}

// Clicking a bone or a marker names it; a click on empty space names
// nothing.
TEST_F(OsgModelViewTest, ClickPicksBoneAndMarker) {
  view_->setShowMuscles(false);
  view_->setCameraPreset(CameraPreset::Front);
  const QImage frame = capture("leg39_pick");
  QSignalSpy spy(view_.get(), &ModelView::picked);
  QWindow* gl = glView_->getGLWindow();

  const QPoint femur = project(getFemurShaft());
  ASSERT_TRUE(test::isBone(frame.pixel(femur))) << describePixel(frame, femur);
  QTest::mouseClick(gl, Qt::LeftButton, {}, femur);
  ASSERT_EQ(spy.count(), 1);
  EXPECT_EQ(spy.at(0).at(0).toString(), "body");
  EXPECT_EQ(spy.at(0).at(1).toString(), "femur_r");

  const Model& model = document_->getModel();
  const int marker = model.getDescription().findMarker("R.Shank.Front");
  const QPoint m = project(calcMarkerLocationInGround(model, document_->getState(), marker));
  ASSERT_TRUE(test::isModelMarker(frame.pixel(m))) << describePixel(frame, m);
  QTest::mouseClick(gl, Qt::LeftButton, {}, m);
  ASSERT_EQ(spy.count(), 2);
  EXPECT_EQ(spy.at(1).at(0).toString(), "marker");
  EXPECT_EQ(spy.at(1).at(1).toString(), "R.Shank.Front");

  QTest::mouseClick(gl, Qt::LeftButton, {}, QPoint(2, 2));
  EXPECT_EQ(spy.count(), 2);

  // The picked item is highlighted: the marker is no longer pink.
  const QImage highlighted = capture("leg39_pick_highlight");
  EXPECT_FALSE(test::isModelMarker(highlighted.pixel(m))) << describePixel(highlighted, m);
}

// No busy loop: an idle view draws nothing; one change draws (at least) one
// frame and then the view is idle again.
TEST_F(OsgModelViewTest, DrawsOnlyWhenSomethingChanges) {
  QTest::qWait(200);  // let the first frames settle
  QSignalSpy frames(glView_->getGLWindow(), &viewer::OsgWindow::aboutToRenderFrame);
  QTest::qWait(300);
  EXPECT_EQ(frames.count(), 0);
  const int knee = document_->getModel().getDescription().findCoordinate("knee_angle_r");
  // Several changes before the next paint cost one frame.
  for (int i = 1; i <= 5; ++i) document_->setCoordinateValue(knee, -0.1 * i);
  EXPECT_TRUE(frames.wait(2000));
  QTest::qWait(300);
  EXPECT_EQ(frames.count(), 1);
}

TEST_F(OsgModelViewTest, PresetsLookFromFrontSideAndTop) {
  view_->setShowFloor(false);
  const Model& model = document_->getModel();
  const SimTK::State& s = document_->getState();
  const SimTK::Vec3 asisR =
      calcMarkerLocationInGround(model, s, model.getDescription().findMarker("R.ASIS"));
  const SimTK::Vec3 asisL =
      calcMarkerLocationInGround(model, s, model.getDescription().findMarker("L.ASIS"));
  const SimTK::Vec3 sacral =
      calcMarkerLocationInGround(model, s, model.getDescription().findMarker("V.Sacral"));
  SimTK::Vec3 r, l, v;
  // Front: the model's right is on the screen's left; the ASIS are nearer
  // than the sacrum.
  view_->setCameraPreset(CameraPreset::Front);
  ASSERT_TRUE(glView_->projectToFrame(asisR, r) && glView_->projectToFrame(asisL, l) &&
              glView_->projectToFrame(sacral, v));
  EXPECT_LT(r[0], l[0]);
  EXPECT_LT(r[2], v[2]);
  // Side (from the right): forward is the screen's right.
  view_->setCameraPreset(CameraPreset::Side);
  ASSERT_TRUE(glView_->projectToFrame(asisR, r) && glView_->projectToFrame(sacral, v));
  EXPECT_GT(r[0], v[0]);
  // Top: forward is up the screen, the right side to the screen's right.
  view_->setCameraPreset(CameraPreset::Top);
  ASSERT_TRUE(glView_->projectToFrame(asisR, r) && glView_->projectToFrame(asisL, l) &&
              glView_->projectToFrame(sacral, v));
  EXPECT_LT(r[1], v[1]);
  EXPECT_GT(r[0], l[0]);
  capture("leg39_top");
}

}  // namespace
}  // namespace kinesim
