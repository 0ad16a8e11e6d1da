// What Kinesim remembers between runs: recent files, last folders, window
// layout, view and playback options.
#include <QDockWidget>
#include <QFileInfo>

#include "app/panels/motion_player.h"
#include "app/shell/settings.h"
#include "gui/gui_test_support.h"

namespace kinesim::test {
namespace {

class SettingsTest : public GuiTest {};

QString makeIniPath(const std::string& name) {
  return QString::fromStdString(makeOutputDir("gui/" + name) + "/settings.ini");
}

TEST_F(SettingsTest, RecentFilesAreNewestFirstUniqueAndCapped) {
  AppSettings s(makeIniPath("settings_recent"));
  EXPECT_TRUE(s.getRecentFiles().isEmpty());
  s.addRecentFile("/data/a.osim");
  s.addRecentFile("/data/b.mot");
  s.addRecentFile("/data/a.osim");
  EXPECT_EQ(s.getRecentFiles(), QStringList({"/data/a.osim", "/data/b.mot"}));
  for (int i = 0; i < 20; ++i) s.addRecentFile(QString("/data/m%1.osim").arg(i));
  EXPECT_EQ(s.getRecentFiles().size(), AppSettings::kMaxRecentFiles);
  EXPECT_EQ(s.getRecentFiles().front(), "/data/m19.osim");
  s.removeRecentFile("/data/m19.osim");
  EXPECT_EQ(s.getRecentFiles().front(), "/data/m18.osim");
  s.clearRecentFiles();
  EXPECT_TRUE(s.getRecentFiles().isEmpty());
}

TEST_F(SettingsTest, RelativePathsAreStoredAbsolute) {
  AppSettings s(makeIniPath("settings_relative"));
  s.addRecentFile("model.osim");
  EXPECT_EQ(s.getRecentFiles().front(), QFileInfo("model.osim").absoluteFilePath());
}

TEST_F(SettingsTest, ValuesSurviveANewSettingsObject) {
  const QString ini = makeIniPath("settings_reload");
  {
    AppSettings s(ini);
    s.addRecentFile("/data/a.osim");
    s.setLastFolder("models", "/data");
    s.setFlag("x", true);
    s.setNumber("y", 2.5);
    s.sync();
  }
  AppSettings s(ini);
  EXPECT_EQ(s.getRecentFiles(), QStringList({"/data/a.osim"}));
  EXPECT_EQ(s.getLastFolder("models"), "/data");
  EXPECT_EQ(s.getLastFolder("motions"), "");
  EXPECT_TRUE(s.getFlag("x", false));
  EXPECT_FALSE(s.getFlag("absent", false));
  EXPECT_DOUBLE_EQ(s.getNumber("y", 0), 2.5);
  EXPECT_DOUBLE_EQ(s.getNumber("absent", 7), 7);
}

TEST_F(SettingsTest, WindowLayoutAndOptionsPersistBetweenRuns) {
  const std::string dir = makeOutputDir("gui/settings_window");
  const QString ini = QString::fromStdString(dir + "/settings.ini");
  {
    MainWindow w(ini);
    w.show();
    w.resize(1000, 700);
    ASSERT_TRUE(w.getFiles().openModel(getLeg39ModelPath()));
    w.findChild<QDockWidget*>("messagesDock")->hide();
    w.getActions().showMarkers->setChecked(false);
    w.getActions().showBodyFrames->setChecked(true);
    w.getPlayer()->setSpeed(0.25);
    w.getPlayer()->setLooping(true);
    w.close();  // saves
  }
  MainWindow w(ini);
  w.show();
  EXPECT_EQ(w.size(), QSize(1000, 700));
  EXPECT_FALSE(w.findChild<QDockWidget*>("messagesDock")->isVisible());
  EXPECT_TRUE(w.findChild<QDockWidget*>("navigatorDock")->isVisible());
  EXPECT_FALSE(w.getActions().showMarkers->isChecked());
  EXPECT_TRUE(w.getActions().showBodyFrames->isChecked());
  EXPECT_TRUE(w.getActions().showMuscles->isChecked());
  EXPECT_DOUBLE_EQ(w.getPlayer()->getSpeed(), 0.25);
  EXPECT_TRUE(w.getPlayer()->isLooping());
  ASSERT_FALSE(w.getSettings().getRecentFiles().isEmpty());
  EXPECT_EQ(w.getSettings().getRecentFiles().front(),
            QFileInfo(getLeg39ModelPath()).absoluteFilePath());
  EXPECT_EQ(w.getSettings().getLastFolder("models"), QFileInfo(getLeg39ModelPath()).absolutePath());
}

}  // namespace
}  // namespace kinesim::test
