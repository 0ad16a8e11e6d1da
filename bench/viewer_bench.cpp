// Speed of the 3D view (app/viewer) on leg39, as a user meets it:
//   1. launch to first frame: process start (and main()) to the first frame
//      of leg39 with its meshes on screen;
//   2. frame time while playing the IK motion at 1280x1024;
//   3. a slider move (a coordinate set on the document) to the redrawn frame.
// Frames count when Qt has composed and swapped them (frameSwapped). Needs
// an X display with OpenGL: run under
//   xvfb-run -a -s "-screen 0 1280x1024x24" env QT_QPA_PLATFORM=xcb ./viewer_bench
#include <unistd.h>
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QTimer>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <string>
#include <vector>

#include "app/document/model_document.h"
#include "app/viewer/model_scene.h"
#include "app/viewer/model_view.h"
#include "app/viewer/osg_model_view.h"
#include "app/viewer/osg_window.h"

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Seconds since this process was started by the kernel (10 ms resolution:
// /proc counts clock ticks), so the figure includes loading the program.
double getProcessAgeSeconds() {
  std::ifstream statFile("/proc/self/stat");
  std::string stat((std::istreambuf_iterator<char>(statFile)), std::istreambuf_iterator<char>());
  // Field 22 (starttime) counts from the closing parenthesis of field 2.
  std::size_t pos = stat.rfind(')');
  for (int field = 2; field < 22 && pos != std::string::npos; ++field)
    pos = stat.find(' ', pos + 1);
  const double startTicks = std::stod(stat.substr(pos + 1));
  std::ifstream uptimeFile("/proc/uptime");
  double uptime = 0;
  uptimeFile >> uptime;
  return uptime - startTicks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// Runs the event loop until the GL window has presented one more frame.
bool waitForFrame(kinesim::viewer::OsgWindow* window, int timeoutMs = 5000) {
  QEventLoop loop;
  QObject::connect(window, &QOpenGLWindow::frameSwapped, &loop, &QEventLoop::quit);
  QTimer::singleShot(timeoutMs, &loop, [&loop] { loop.exit(1); });
  return loop.exec() == 0;
}

struct Stats {
  double mean, median, p95, max;
};

Stats summarize(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  return {mean, v[v.size() / 2], v[std::min(v.size() - 1, v.size() * 95 / 100)], v.back()};
}

void print(const char* what, const Stats& s) {
  std::printf("%-44s mean %6.2f ms  median %6.2f  p95 %6.2f  max %6.2f\n", what, s.mean, s.median,
              s.p95, s.max);
}

}  // namespace

int main(int argc, char** argv) {
  const Clock::time_point mainStart = Clock::now();
  const double ageAtMain = getProcessAgeSeconds();
  QApplication app(argc, argv);
  const std::string root = KINESIM_SOURCE_DIR;
  const std::string shared = KINESIM_SHARED_DIR;

  // 1. Launch to first frame.
  kinesim::ModelDocument document;
  QString error;
  Clock::time_point t = Clock::now();
  if (!document.openModel(QString::fromStdString(root + "/models/leg39/leg39.osim"), &error)) {
    std::fprintf(stderr, "%s\n", error.toStdString().c_str());
    return 1;
  }
  const double openMs = msSince(t);
  std::unique_ptr<kinesim::ModelView> view(kinesim::createModelView(document, nullptr));
  auto* glView = dynamic_cast<kinesim::OsgModelView*>(view.get());
  if (!glView) {
    std::fprintf(stderr, "no OpenGL view (run under xvfb-run with QT_QPA_PLATFORM=xcb)\n");
    return 1;
  }
  kinesim::viewer::OsgWindow* window = glView->getGLWindow();
  view->resize(1280, 1024);
  t = Clock::now();
  view->show();
  if (!waitForFrame(window)) return 1;
  const double firstFrameMs = msSince(t);
  const double mainToFrameMs = msSince(mainStart);
  window->makeCurrent();
  const auto* renderer = window->context()->functions()->glGetString(GL_RENDERER);
  std::printf("leg39 at %dx%d, renderer %s\n", window->width(), window->height(),
              renderer ? reinterpret_cast<const char*>(renderer) : "?");
  window->doneCurrent();
  std::printf(
      "launch to first frame: %.0f ms from process start (%.0f ms to main), %.0f ms "
      "from main\n",
      ageAtMain * 1000 + mainToFrameMs, ageAtMain * 1000, mainToFrameMs);
  std::printf(
      "  open model (read .osim, build system): %.0f ms; show to first frame (meshes, "
      "scene, GL setup, draw): %.0f ms\n",
      openMs, firstFrameMs);

  // 2. Playing the IK motion: each frame is setTime + redraw, as fast as the
  // view can present them, over the motion several times.
  const std::string motion = shared + "/reference/leg39_ik/opensim_results/leg39_swing_ik.sto";
  if (!document.loadMotion(QString::fromStdString(motion), &error) ||
      !document.loadMarkers(QString::fromStdString(root + "/data/leg39/leg39_swing.trc"), &error)) {
    std::fprintf(stderr, "%s\n", error.toStdString().c_str());
    return 1;
  }
  waitForFrame(window);
  const int numRows = document.getMotion()->getNumRows();
  const double t0 = document.getStartTime(), t1 = document.getEndTime();
  std::vector<double> frameMs, poseMs;
  const int numFrames = 300;
  for (int i = 0; i < numFrames; ++i) {
    const double time = t0 + (t1 - t0) * (i % 60) / 59.0;
    t = Clock::now();
    document.setTime(time);
    poseMs.push_back(msSince(t));
    if (!waitForFrame(window)) return 1;
    frameMs.push_back(msSince(t));
  }
  std::printf("IK motion: %d rows, %.3f s; %d frames with markers and muscles\n", numRows, t1 - t0,
              numFrames);
  print("  setTime to presented frame", summarize(frameMs));
  print("  of which setTime (posing from the motion)", summarize(poseMs));

  // What each layer costs: the same frames with one layer hidden.
  auto playFrames = [&](int n) {
    std::vector<double> ms;
    for (int i = 0; i < n; ++i) {
      t = Clock::now();
      document.setTime(t0 + (t1 - t0) * (i % 60) / 59.0);
      if (!waitForFrame(window)) break;
      ms.push_back(msSince(t));
    }
    return summarize(ms);
  };
  view->setShowFloor(false);
  print("  without the floor", playFrames(60));
  view->setShowFloor(true);
  view->setShowMarkers(false);
  print("  without markers", playFrames(60));
  view->setShowMarkers(true);
  view->setShowMuscles(false);
  print("  without muscles", playFrames(60));
  view->setShowMuscles(true);

  // The same motion driven by a 60 Hz timer, as the shell plays it: how
  // many of the ticks become frames.
  int presented = 0;
  QObject::connect(window, &QOpenGLWindow::frameSwapped, [&presented] { ++presented; });
  QTimer timer;
  timer.setTimerType(Qt::PreciseTimer);
  int tick = 0;
  QObject::connect(&timer, &QTimer::timeout, [&] {
    document.setTime(t0 + (t1 - t0) * (tick % 60) / 59.0);
    ++tick;
  });
  QElapsedTimer wall;
  wall.start();
  timer.start(1000 / 60);
  QEventLoop playLoop;
  QTimer::singleShot(3000, &playLoop, &QEventLoop::quit);
  playLoop.exec();
  timer.stop();
  const double seconds = wall.elapsed() / 1000.0;
  std::printf("  played by a 60 Hz timer for %.1f s: %d ticks, %d frames presented (%.1f fps)\n",
              seconds, tick, presented, presented / seconds);

  // The scene update alone (bodies, 9 muscle paths, 41 experimental markers).
  {
    kinesim::viewer::ModelScene scene;
    scene.rebuild(document);
    std::vector<double> updateUs;
    for (int i = 0; i < 2000; ++i) {
      document.setTime(t0 + (t1 - t0) * (i % 60) / 59.0);
      t = Clock::now();
      scene.update(document);
      updateUs.push_back(msSince(t) * 1000);
    }
    const Stats s = summarize(updateUs);
    std::printf("  scene update per frame (no drawing): mean %.1f us, median %.1f us\n", s.mean,
                s.median);
  }

  // 3. Slider move to redrawn frame (no motion: the user poses the model).
  document.clearMotion();
  waitForFrame(window);
  const int knee = document.getModel().getDescription().findCoordinate("knee_angle_r");
  std::vector<double> sliderMs;
  for (int i = 0; i < 100; ++i) {
    t = Clock::now();
    document.setCoordinateValue(knee, -1.5 * (i % 50) / 49.0);
    if (!waitForFrame(window)) return 1;
    sliderMs.push_back(msSince(t));
  }
  print("slider move to redrawn frame", summarize(sliderMs));
  return 0;
}
