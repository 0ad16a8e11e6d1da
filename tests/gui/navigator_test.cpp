// The Navigator lists the open model's components, shows the selected one's
// properties, and its check boxes show and hide items in the document.
#include <QTableWidget>
#include <QTreeWidget>

#include "app/document/model_document.h"
#include "app/panels/navigator_panel.h"
#include "app/viewer/model_view.h"
#include "gui/gui_test_support.h"

namespace kinesim::test {
namespace {

class NavigatorTest : public GuiTest {
 protected:
  void SetUp() override {
    window_ =
        makeWindow("navigator_" +
                   std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    ASSERT_TRUE(window_->getFiles().openModel(getLeg39ModelPath()));
    nav_ = window_->getNavigator();
  }

  QStringList getNames(const QString& kind) const {
    QStringList names;
    const QTreeWidgetItem* group = nav_->findGroup(kind);
    for (int i = 0; group && i < group->childCount(); ++i) names << group->child(i)->text(0);
    return names;
  }

  QString getProperty(const QString& name) const {
    const QTableWidget* t = nav_->getProperties();
    for (int r = 0; r < t->rowCount(); ++r)
      if (t->item(r, 0)->text() == name) return t->item(r, 1)->text();
    return "<missing>";
  }

  std::unique_ptr<MainWindow> window_;
  NavigatorPanel* nav_ = nullptr;
};

TEST_F(NavigatorTest, ListsLeg39sComponents) {
  EXPECT_EQ(nav_->getTree()->topLevelItem(0)->text(0), "leg39");
  EXPECT_EQ(nav_->getNumItems("body"), 7);
  EXPECT_EQ(nav_->getNumItems("joint"), 7);
  EXPECT_EQ(nav_->getNumItems("coordinate"), 14);
  EXPECT_EQ(nav_->getNumItems("marker"), 12);
  EXPECT_EQ(nav_->getNumItems("muscle"), 9);
  EXPECT_EQ(nav_->getNumItems("constraint"), 5);
  EXPECT_EQ(getNames("body"), QStringList({"pelvis", "femur_r", "tibia_r", "patella_r", "talus_r",
                                           "calcn_r", "toes_r"}));
  EXPECT_TRUE(getNames("coordinate").contains("knee_angle_r"));
  EXPECT_TRUE(getNames("marker").contains("R.Heel"));
  EXPECT_TRUE(getNames("muscle").contains("soleus_r"));
  EXPECT_EQ(nav_->findGroup("body")->text(0), "Bodies (7)");
  EXPECT_NE(nav_->findItem("body", "ground"), nullptr);  // listed on its own
}

TEST_F(NavigatorTest, ShowsPropertiesOfTheSelectedItem) {
  ASSERT_TRUE(nav_->selectItem("body", "femur_r"));
  EXPECT_EQ(getProperty("Mass"), "8.54927 kg");
  EXPECT_TRUE(getProperty("Joint").startsWith("hip_r"));

  ASSERT_TRUE(nav_->selectItem("coordinate", "pat_angle_r"));
  EXPECT_EQ(getProperty("Dependent"), "yes");
  EXPECT_EQ(getProperty("Motion type"), "rotational");

  ASSERT_TRUE(nav_->selectItem("coordinate", "pelvis_tilt"));
  EXPECT_EQ(getProperty("Locked"), "yes");

  ASSERT_TRUE(nav_->selectItem("muscle", "soleus_r"));
  EXPECT_EQ(getProperty("Max isometric force"), "5137 N");
  EXPECT_EQ(getProperty("Path points"), "2");

  ASSERT_TRUE(nav_->selectItem("constraint", "knee_tx_r"));
  EXPECT_EQ(getProperty("Dependent"), "tib_tx_r");
  EXPECT_EQ(getProperty("Independent"), "knee_angle_r");

  ASSERT_TRUE(nav_->selectItem("marker", "R.Heel"));
  EXPECT_EQ(getProperty("Body"), "calcn_r");
  // Read-only.
  EXPECT_EQ(nav_->getProperties()->editTriggers(), QAbstractItemView::NoEditTriggers);
}

TEST_F(NavigatorTest, CoordinatePropertiesFollowThePose) {
  ModelDocument& doc = window_->getDocument();
  const int knee = doc.getModel().getDescription().findCoordinate("knee_angle_r");
  ASSERT_TRUE(nav_->selectItem("coordinate", "knee_angle_r"));
  ASSERT_TRUE(doc.setCoordinateValue(knee, -SimTK::Pi / 4));
  EXPECT_EQ(getProperty("Value"), QString::fromUtf8("-45 \u00b0"));
}

TEST_F(NavigatorTest, CheckBoxesShowAndHideItems) {
  ModelDocument& doc = window_->getDocument();
  const int heel = doc.getModel().getDescription().findMarker("R.Heel");
  QTreeWidgetItem* item = nav_->findItem("marker", "R.Heel");
  ASSERT_NE(item, nullptr);
  EXPECT_EQ(item->checkState(0), Qt::Checked);
  EXPECT_TRUE(doc.isItemVisible("marker", heel));
  item->setCheckState(0, Qt::Unchecked);
  EXPECT_FALSE(doc.isItemVisible("marker", heel));
  EXPECT_EQ(nav_->findGroup("marker")->checkState(0), Qt::PartiallyChecked);

  // The group hides all its items at once.
  nav_->findGroup("muscle")->setCheckState(0, Qt::Unchecked);
  for (int m = 0; m < doc.getModel().getNumMuscles(); ++m)
    EXPECT_FALSE(doc.isItemVisible("muscle", m)) << m;

  // And the tree follows the document.
  const int tibia = doc.getModel().getDescription().findBody("tibia_r");
  doc.setItemVisible("body", tibia, false);
  EXPECT_EQ(nav_->findItem("body", "tibia_r")->checkState(0), Qt::Unchecked);
  doc.setItemVisible("body", 0, false);
  EXPECT_EQ(nav_->findItem("body", "ground")->checkState(0), Qt::Unchecked);
}

TEST_F(NavigatorTest, JointsCoordinatesAndConstraintsHaveNoCheckBox) {
  for (const char* kind : {"joint", "coordinate", "constraint"}) {
    const QTreeWidgetItem* group = nav_->findGroup(kind);
    ASSERT_NE(group, nullptr);
    EXPECT_FALSE(group->child(0)->data(0, Qt::CheckStateRole).isValid()) << kind;
    EXPECT_FALSE(group->child(0)->flags() & Qt::ItemIsUserCheckable) << kind;
    EXPECT_FALSE(group->data(0, Qt::CheckStateRole).isValid()) << kind;
  }
}

TEST_F(NavigatorTest, APickInTheViewSelectsTheItem) {
  emit window_->getModelView()->picked("muscle", "tib_ant_r");
  EXPECT_EQ(nav_->getTree()->currentItem(), nav_->findItem("muscle", "tib_ant_r"));
}

TEST_F(NavigatorTest, EmptiesWhenTheModelCloses) {
  window_->getDocument().closeModel();
  EXPECT_EQ(nav_->getTree()->topLevelItemCount(), 0);
  EXPECT_EQ(nav_->getProperties()->rowCount(), 0);
}

}  // namespace
}  // namespace kinesim::test
