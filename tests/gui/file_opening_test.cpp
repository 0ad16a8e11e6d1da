// Opening files: a malformed model shows an error without blocking and
// leaves the previous model open; drag and drop; unknown files; recent
// files; Save Model As.
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMessageBox>
#include <QMimeData>
#include <QStatusBar>
#include <QUrl>

#include "app/document/model_document.h"
#include "app/panels/navigator_panel.h"
#include "app/shell/settings.h"
#include "gui/gui_test_support.h"

namespace kinesim::test {
namespace {

class FileOpeningTest : public GuiTest {};

TEST_F(FileOpeningTest, MalformedModelShowsAnErrorAndKeepsThePreviousModel) {
  auto w = makeWindow("open_malformed");
  ASSERT_TRUE(w->getFiles().openModel(getLeg39ModelPath()));
  const std::string dir = makeOutputDir("gui/open_malformed_files");
  const std::string bad = dir + "/broken.osim";
  writeFile(bad,
            "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\">\n<Model name=\"x\">\n"
            "<BodySet><objects><Body name=\"b\">\n");  // truncated

  EXPECT_FALSE(w->getFiles().openModel(QString::fromStdString(bad)));  // returns: not modal
  EXPECT_TRUE(w->getLastError().contains("broken.osim")) << w->getLastError().toStdString();
  // Shown in a non-modal box, the status bar and the Messages window.
  ASSERT_NE(w->getErrorBox(), nullptr);
  EXPECT_TRUE(w->getErrorBox()->isVisible());
  EXPECT_FALSE(w->getErrorBox()->isModal());
  EXPECT_TRUE(w->getErrorBox()->informativeText().contains("broken.osim"));
  EXPECT_TRUE(w->statusBar()->currentMessage().contains("broken.osim"));
  ASSERT_TRUE(waitFor([&] { return w->getMessages()->getText().contains("[error]"); }));
  EXPECT_TRUE(w->getMessages()->getText().contains("broken.osim"));
  // The previous model is still open and shown.
  ASSERT_TRUE(w->getDocument().hasModel());
  EXPECT_EQ(w->getDocument().getModel().getName(), "leg39");
  EXPECT_EQ(w->getNavigator()->getNumItems("body"), 7);
  EXPECT_TRUE(w->windowTitle().contains("leg39"));
  // Not added to the recent files.
  EXPECT_FALSE(w->getSettings().getRecentFiles().join("|").contains("broken.osim"));
}

TEST_F(FileOpeningTest, MissingModelIsReported) {
  auto w = makeWindow("open_missing");
  EXPECT_FALSE(w->getFiles().openModel("/nonexistent/model.osim"));
  EXPECT_TRUE(w->getLastError().contains("/nonexistent/model.osim"));
  EXPECT_FALSE(w->getDocument().hasModel());
}

TEST_F(FileOpeningTest, UnknownFileKindIsReported) {
  auto w = makeWindow("open_unknown");
  EXPECT_FALSE(w->getFiles().openFile("/tmp/picture.png"));
  EXPECT_TRUE(w->getLastError().contains(".osim"));
}

TEST_F(FileOpeningTest, MotionBeforeAModelIsReported) {
  auto w = makeWindow("open_motion_first");
  EXPECT_FALSE(w->getFiles().openMotion(getLeg39MotionPath()));
  EXPECT_TRUE(w->getLastError().contains("open a model")) << w->getLastError().toStdString();
  EXPECT_FALSE(w->getFiles().openMarkers(getLeg39MarkersPath()));
}

QMimeData* makeUrls(const QStringList& paths) {
  auto* mime = new QMimeData;
  QList<QUrl> urls;
  for (const QString& p : paths) urls << QUrl::fromLocalFile(p);
  mime->setUrls(urls);
  return mime;
}

TEST_F(FileOpeningTest, DroppingAModelAndAMotionOpensBoth) {
  auto w = makeWindow("drop");
  // The motion first: the window still opens the model before it.
  std::unique_ptr<QMimeData> mime(
      makeUrls({getLeg39MotionPath(), getLeg39ModelPath(), getLeg39MarkersPath()}));
  QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(w.get(), &enter);
  EXPECT_TRUE(enter.isAccepted());
  QDropEvent drop(QPointF(10, 10), Qt::CopyAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(w.get(), &drop);
  EXPECT_TRUE(drop.isAccepted());
  ASSERT_TRUE(w->getDocument().hasModel());
  EXPECT_TRUE(w->getDocument().hasMotion());
  EXPECT_NE(w->getDocument().getMarkers(), nullptr);
}

TEST_F(FileOpeningTest, DragOfOtherFilesIsRefused) {
  auto w = makeWindow("drop_refused");
  std::unique_ptr<QMimeData> mime(makeUrls({"/tmp/picture.png"}));
  QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
  enter.setAccepted(false);
  QCoreApplication::sendEvent(w.get(), &enter);
  EXPECT_FALSE(enter.isAccepted());
}

TEST_F(FileOpeningTest, OpenedFilesGoToOpenRecent) {
  auto w = makeWindow("recent");
  ASSERT_TRUE(w->getFiles().openModel(getLeg39ModelPath()));
  ASSERT_TRUE(w->getFiles().openMotion(getLeg39MotionPath()));
  const QStringList recent = w->getSettings().getRecentFiles();
  ASSERT_EQ(recent.size(), 2);
  EXPECT_TRUE(recent[0].endsWith("leg39_swing_ik.sto"));  // most recent first
  EXPECT_TRUE(recent[1].endsWith("leg39.osim"));
  QMenu* menu = w->getActions().recentMenu;
  QCoreApplication::processEvents();  // the menu is rebuilt after the open returns
  QStringList texts;
  for (QAction* a : menu->actions()) texts << a->text();
  EXPECT_EQ(texts[0], "&1 leg39_swing_ik.sto");
  EXPECT_EQ(texts[1], "&2 leg39.osim");

  // Choosing one opens it again.
  w->getDocument().closeModel();
  menu->actions()[1]->trigger();
  EXPECT_TRUE(w->getDocument().hasModel());
  QCoreApplication::processEvents();
  EXPECT_EQ(menu->actions()[0]->text(), "&1 leg39.osim");

  w->getActions().clearRecent->trigger();
  EXPECT_TRUE(w->getSettings().getRecentFiles().isEmpty());
}

TEST_F(FileOpeningTest, SaveModelAsWritesTheModel) {
  auto w = makeWindow("save_as");
  ASSERT_TRUE(w->getFiles().openModel(getLeg39ModelPath()));
  const std::string dir = makeOutputDir("gui/save_as_files");
  const std::string out = dir + "/copy.osim";
  ASSERT_TRUE(w->getFiles().saveModelAs(QString::fromStdString(out)));
  EXPECT_EQ(readFile(out), readFile(getLeg39ModelPath().toStdString()));
  // Under a file, which cannot be a folder.
  writeFile(dir + "/plain_file", "x");
  EXPECT_FALSE(w->getFiles().saveModelAs(QString::fromStdString(dir + "/plain_file/copy.osim")));
  EXPECT_FALSE(w->getLastError().isEmpty());
}

// The File menu's items ask for their files (answered in place of the file
// dialog, starting in the folder last used for that kind) and open them.
TEST_F(FileOpeningTest, FileMenuItemsAskForTheirFilesAndOpenThem) {
  auto w = makeWindow("file_menu");
  const MainActions& a = w->getActions();
  files_.choose(getLeg39ModelPath());
  a.openModel->trigger();
  ASSERT_EQ(files_.getAsked().size(), 1u);
  EXPECT_EQ(files_.getAsked()[0].title, "Open Model");
  EXPECT_TRUE(files_.getAsked()[0].filter.contains("*.osim"));
  ASSERT_TRUE(w->getDocument().hasModel());
  EXPECT_EQ(w->getDocument().getModel().getName(), "leg39");

  files_.choose(getLeg39MotionPath());
  a.loadMotion->trigger();
  ASSERT_EQ(files_.getAsked().size(), 2u);
  EXPECT_EQ(files_.getAsked()[1].kind, FileQuestion::OpenFiles);
  EXPECT_TRUE(w->getDocument().hasMotion());
  EXPECT_TRUE(w->getDocument().getMotionName().endsWith("leg39_swing_ik.sto"));

  files_.choose(getLeg39MarkersPath());
  a.loadMarkers->trigger();
  EXPECT_NE(w->getDocument().getMarkers(), nullptr);

  const std::string out = makeOutputDir("gui/file_menu_files") + "/copy.osim";
  files_.choose(QString::fromStdString(out));
  a.saveModelAs->trigger();
  ASSERT_EQ(files_.getAsked().size(), 4u);
  EXPECT_EQ(files_.getAsked()[3].kind, FileQuestion::SaveFile);
  // The model folder is remembered from the model opened above.
  EXPECT_TRUE(files_.getAsked()[3].start.endsWith("models/leg39"))
      << files_.getAsked()[3].start.toStdString();
  EXPECT_EQ(readFile(out), readFile(getLeg39ModelPath().toStdString()));

  // Cancel opens nothing and keeps the model.
  files_.cancel();
  a.openModel->trigger();
  EXPECT_EQ(w->getDocument().getModel().getName(), "leg39");
  EXPECT_TRUE(files_.allAnswered());
}

}  // namespace
}  // namespace kinesim::test
