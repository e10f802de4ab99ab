// Editing edge-cost schedules through the document: one undo step each, merged while a value is dragged,
// and a removed schedule leaves no map or connector pointing at it.
#include "model/document.h"

#include <QSignalSpy>

#include <gtest/gtest.h>

using namespace waymark;

namespace {

EdgeCostSchedule rushHour(double multiplier = 3) {
    EdgeCostSchedule s;
    s.id = QStringLiteral("rush");
    s.name = QStringLiteral("Rush hour");
    s.windows = {ScheduleWindow{0x1f, 9 * 60, 10 * 60, multiplier}};
    return s;
}

Document tunnel() {
    Project p;
    LocalMap map;
    map.id = QStringLiteral("tunnel");
    map.name = QStringLiteral("Supply tunnel");
    p.maps.push_back(map);
    return Document(std::move(p), QString());
}

} // namespace

TEST(ScheduleEdit, AddEditRemoveAreUndoable) {
    Document doc(Project{}, QString());
    QSignalSpy changes(&doc, &Document::changed);
    ASSERT_TRUE(doc.setSchedule(QStringLiteral("rush"), rushHour()));
    ASSERT_EQ(doc.project().schedules.size(), 1u);
    EXPECT_EQ(changes.last().at(0).value<Change>().type, Change::Type::ScheduleChanged);
    // A multiplier stepped 3 -> 3.5 -> 4 is one step.
    ASSERT_TRUE(doc.setSchedule(QStringLiteral("rush"), rushHour(3.5), QStringLiteral("multiplier")));
    ASSERT_TRUE(doc.setSchedule(QStringLiteral("rush"), rushHour(4), QStringLiteral("multiplier")));
    EXPECT_EQ(doc.undoStack()->count(), 2);
    EXPECT_EQ(doc.project().schedules[0].windows[0].multiplier, 4.0);
    doc.undoStack()->undo();
    EXPECT_EQ(doc.project().schedules[0].windows[0].multiplier, 3.0);
    doc.undoStack()->undo();
    EXPECT_TRUE(doc.project().schedules.empty());
    doc.undoStack()->redo();
    doc.undoStack()->redo();
    EXPECT_EQ(doc.project().schedules[0], rushHour(4));
}

TEST(ScheduleEdit, RefusesABrokenScheduleAndUnassignsARemovedOne) {
    Document doc = tunnel();
    EdgeCostSchedule broken = rushHour();
    broken.windows[0].endMinute = 8 * 60; // ends before it starts
    EXPECT_FALSE(doc.setSchedule(QStringLiteral("rush"), broken));
    EXPECT_FALSE(doc.setSchedule(QStringLiteral("nothing"), std::nullopt));
    EXPECT_EQ(doc.undoStack()->count(), 0);
    ASSERT_TRUE(doc.setSchedule(QStringLiteral("rush"), rushHour()));
    ASSERT_TRUE(doc.setProperty(ObjectKind::Map, QStringLiteral("tunnel"), Property::Schedule,
                                QStringLiteral("rush")));
    ASSERT_TRUE(doc.setSchedule(QStringLiteral("rush"), std::nullopt));
    EXPECT_TRUE(doc.project().schedules.empty());
    EXPECT_EQ(doc.project().find<LocalMap>(QStringLiteral("tunnel"))->scheduleId, QString());
    doc.undoStack()->undo(); // one step: the schedule and its assignment come back together
    EXPECT_EQ(doc.project().find<LocalMap>(QStringLiteral("tunnel"))->scheduleId, QStringLiteral("rush"));
    EXPECT_EQ(doc.project().schedules.size(), 1u);
}
