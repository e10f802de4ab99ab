// The Route panel on the demo hospital: choosing POIs and a departure, the legs it lists, clicking a leg,
// following edits of the document.
#include "widgets/map_editor/route_panel.h"

#include "io/project_file.h"

#include "support/test_files.h"

#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QSignalSpy>
#include <QTest>
#include <QTimeEdit>
#include <QTreeWidget>

#include <gtest/gtest.h>

using namespace waymark;

namespace {

Project loadDemo() {
    const QString path = test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark"));
    auto project = readProjectFile(path);
    EXPECT_TRUE(project);
    Project p = project ? std::move(project).value() : Project{};
    EXPECT_TRUE(loadProjectMaps(p, path).empty());
    return p;
}

struct Fixture {
    Document doc{loadDemo(), QString()};
    LiveTopology live{&doc};
    RoutePanel panel{&doc, &live};

    QString poi(const char* name) const { return doc.project().poiByName(QString::fromUtf8(name))->id; }
    QTreeWidget* legs() const { return panel.findChild<QTreeWidget*>(); }
    QStringList column(int c) const {
        QStringList out;
        for (int i = 0; i < legs()->topLevelItemCount(); ++i)
            out << legs()->topLevelItem(i)->text(c);
        return out;
    }
};

// Saved where the developer can look at it (WAYMARK_SCREENSHOT_DIR), else nowhere.
void screenshot(QWidget& w, const char* name) {
    const QString dir = qEnvironmentVariable("WAYMARK_SCREENSHOT_DIR");
    if (!dir.isEmpty()) {
        EXPECT_TRUE(w.grab().save(QDir(dir).filePath(QString::fromLatin1(name))));
    }
}

} // namespace

TEST(RoutePanel, ListsTheLegsOfTheRoute) {
    Fixture f;
    f.panel.resize(560, 360);
    f.panel.show();
    EXPECT_EQ(f.legs()->topLevelItemCount(), 0);
    f.panel.setDeparture(weekTime(1, 14, 0));
    f.panel.setStart(f.poi("Intensive Care Station"));
    f.panel.setGoal(f.poi("AMA Entrance"));
    ASSERT_TRUE(f.panel.route()) << f.panel.failureReason().toStdString();
    EXPECT_EQ(f.column(1),
              (QStringList{"Intensive Care Unit", "Waiting Room", "Offices", "Acute Medical Attention"}));
    EXPECT_EQ(f.column(2).first(), QStringLiteral("Intensive Care Station → ICU / Waiting Room"));
    EXPECT_TRUE(f.column(3).first().endsWith(QStringLiteral(" m")));
    const auto* summary = f.panel.findChild<QLabel*>(QStringLiteral("summary"));
    EXPECT_TRUE(summary->text().contains(QStringLiteral("3 switching nodes, 4 maps")))
        << summary->text().toStdString();
    QTest::qWait(50);
    screenshot(f.panel, "route_panel_ics_ama.png");

    // The combo boxes list POIs by name, and choosing there routes too.
    auto* from = f.panel.findChildren<QComboBox*>().at(0);
    from->setCurrentIndex(from->findText(QStringLiteral("Kitchen")));
    EXPECT_EQ(f.panel.start(), f.poi("Kitchen"));
    ASSERT_TRUE(f.panel.route());
    EXPECT_TRUE(f.column(1).contains(QStringLiteral("Elevator A")));
    EXPECT_EQ(f.column(3).at(f.column(1).indexOf(QStringLiteral("Elevator A"))), QStringLiteral("—"));
}

TEST(RoutePanel, ClickingALegAsksForItsMapWithThePath) {
    Fixture f;
    f.panel.show();
    f.panel.setStart(f.poi("Intensive Care Station"));
    f.panel.setGoal(f.poi("AMA Entrance"));
    QSignalSpy spy(&f.panel, &RoutePanel::legActivated);
    QTreeWidget* legs = f.legs();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&f.panel));
    const QRect row = legs->visualItemRect(legs->topLevelItem(1));
    QTest::mouseClick(legs->viewport(), Qt::LeftButton, {}, row.center());
    ASSERT_EQ(spy.count(), 1);
    EXPECT_EQ(spy.at(0).at(0).toString(), QStringLiteral("waiting"));
    const auto path = spy.at(0).at(1).value<QVector<QPointF>>();
    const RouteLeg& leg = f.panel.route()->legs[1];
    ASSERT_EQ(path.size(), qsizetype(leg.path.size()));
    EXPECT_DOUBLE_EQ(path.front().x(), leg.path.front().x);
    EXPECT_DOUBLE_EQ(path.back().y(), leg.path.back().y);
}

TEST(RoutePanel, TheDepartureTimeChoosesBetweenTunnelAndCorridor) {
    Fixture f;
    f.panel.setStart(f.poi("Main Entrance"));
    f.panel.setGoal(f.poi("Goods Reception"));
    QSignalSpy changed(&f.panel, &RoutePanel::routeChanged);
    f.panel.setDeparture(weekTime(2, 9, 30));
    EXPECT_EQ(f.column(1), (QStringList{"Entrance Hall", "Service Corridor"}));
    f.panel.findChild<QTimeEdit*>()->setTime(QTime(14, 0));
    EXPECT_EQ(f.panel.departure(), weekTime(2, 14, 0));
    EXPECT_EQ(f.column(1), (QStringList{"Entrance Hall", "Supply Tunnel", "Service Corridor"}));
    EXPECT_EQ(changed.count(), 2);
}

TEST(RoutePanel, FollowsTheDocument) {
    Fixture f;
    f.panel.show();
    f.panel.setStart(f.poi("Intensive Care Station"));
    f.panel.setGoal(f.poi("AMA Entrance"));
    ASSERT_TRUE(f.panel.route());
    QSignalSpy changed(&f.panel, &RoutePanel::routeChanged);

    // Removing a placement the route needs: the panel says why there is no route now.
    ASSERT_TRUE(f.doc.setPlacement(QStringLiteral("sn-2"), QStringLiteral("offices"), std::nullopt));
    ASSERT_TRUE(changed.wait(5000));
    EXPECT_FALSE(f.panel.route());
    EXPECT_TRUE(f.panel.failureReason().contains(QStringLiteral("is placed on map “waiting” only")))
        << f.panel.failureReason().toStdString();
    EXPECT_EQ(f.legs()->topLevelItemCount(), 0);
    QTest::qWait(50);
    screenshot(f.panel, "route_panel_no_route.png");
    f.doc.undoStack()->undo();
    ASSERT_TRUE(changed.wait(5000));
    EXPECT_TRUE(f.panel.route());

    // Renaming the start keeps it chosen under its new name; removing it empties the choice.
    const QString ics = f.poi("Intensive Care Station");
    f.doc.setProperty(ObjectKind::Poi, ics, Property::Name, QStringLiteral("ICU Nurse Station"));
    auto* from = f.panel.findChildren<QComboBox*>().at(0);
    EXPECT_EQ(from->currentText(), QStringLiteral("ICU Nurse Station"));
    EXPECT_EQ(f.panel.start(), ics);
    ASSERT_TRUE(changed.wait(5000)); // the topology carries names: the legs are relabelled
    EXPECT_TRUE(f.column(2).first().startsWith(QStringLiteral("ICU Nurse Station → ")));
    f.doc.remove(ObjectKind::Poi, ics);
    EXPECT_TRUE(f.panel.start().isEmpty());
    EXPECT_FALSE(f.panel.route());
    EXPECT_EQ(from->count(), int(f.doc.project().pois.size()));
}
