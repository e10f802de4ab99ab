// Floors from a segmented log in a project: one undoable step, and the pressure reference in the file.
#include "io/project_file.h"
#include "model/document.h"
#include "model/floor_import.h"
#include "sim/pressure_simulator.h"

#include "support/test_files.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>

#include <gtest/gtest.h>

using namespace waymark;

namespace {

Segmentation steinman() {
    sim::PressureSimOptions o;
    o.seed = 5;
    auto r = segmentPressure(sim::simulateSteinmanHall(o).log);
    EXPECT_TRUE(r);
    return r ? r.value() : Segmentation{};
}

} // namespace

TEST(FloorImport, CreatesTheFloorsAsOneUndoableStep) {
    Document doc;
    const Segmentation s = steinman();
    ASSERT_EQ(s.floors.size(), 6u);
    const PressureReference ref{QStringLiteral("Plant room"), 1013.6, QStringLiteral("2026-03-02T08:00:00Z")};
    const FloorImport plan = planFloorImport(doc.project(), s, ref);
    ASSERT_EQ(plan.floors.size(), 6u);
    EXPECT_EQ(plan.floors[0].name, QStringLiteral("Level 0"));
    QSignalSpy changes(&doc, &Document::changed);
    ASSERT_TRUE(applyFloorImport(doc, plan));
    EXPECT_EQ(doc.undoStack()->count(), 1);
    EXPECT_EQ(changes.count(), 7); // six floors added, the reference set
    const auto floors = doc.project().floorsByOrder();
    ASSERT_EQ(floors.size(), 6u);
    for (std::size_t i = 0; i < floors.size(); ++i) {
        EXPECT_EQ(floors[i]->order, int(i));
        EXPECT_DOUBLE_EQ(floors[i]->elevationM, s.floors[i].elevationM);
        ASSERT_TRUE(floors[i]->meanPressureHpa);
        EXPECT_DOUBLE_EQ(*floors[i]->meanPressureHpa, s.floors[i].meanHpa);
    }
    EXPECT_EQ(doc.project().pressureReference, ref);

    doc.undoStack()->undo();
    EXPECT_TRUE(doc.project().floors.empty());
    EXPECT_FALSE(doc.project().pressureReference);
    doc.undoStack()->redo();
    EXPECT_EQ(doc.project().floors.size(), 6u);
    EXPECT_EQ(doc.project().pressureReference, ref);
}

TEST(FloorImport, UpdatesTheFloorsAProjectAlreadyHas) {
    auto project = readProjectFile(test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark")));
    ASSERT_TRUE(project);
    Document doc(std::move(project).value(), QString());
    const Project before = doc.project();
    Segmentation s;
    s.floors = {DetectedFloor{0, 1012.0, 0.01, 0.0, 300, {{0, 300}}},
                DetectedFloor{1, 1011.5, 0.01, 4.1, 300, {{340, 640}}}};
    const FloorImport plan = planFloorImport(doc.project(), s);
    ASSERT_EQ(plan.floors.size(), 2u);
    EXPECT_EQ(plan.floors[0].existingFloorId, QStringLiteral("ground"));
    EXPECT_EQ(plan.floors[1].existingFloorId, QStringLiteral("first"));
    ASSERT_TRUE(applyFloorImport(doc, plan));
    EXPECT_EQ(doc.project().floors.size(), 2u);
    const Floor* first = doc.project().find<Floor>(QStringLiteral("first"));
    EXPECT_EQ(first->name, QStringLiteral("1st floor"));
    EXPECT_DOUBLE_EQ(first->elevationM, 4.1);
    EXPECT_DOUBLE_EQ(*first->meanPressureHpa, 1011.5);
    EXPECT_EQ(doc.project().mapsOnFloor(QStringLiteral("first")).size(), 5u); // maps stay where they were
    EXPECT_EQ(doc.undoStack()->count(), 1);
    doc.undoStack()->undo();
    EXPECT_TRUE(doc.project().floors == before.floors);
}

TEST(FloorImport, RefusesAPlanNamingUnknownOrRepeatedFloors) {
    Document doc;
    FloorImport plan;
    plan.floors = {{QStringLiteral("nope"), QStringLiteral("X"), 0, 1000, 0}};
    EXPECT_FALSE(applyFloorImport(doc, plan));
    EXPECT_EQ(doc.undoStack()->count(), 0);
}

TEST(PressureReferenceFile, RoundTripsAndStaysOptional) {
    Project p;
    p.name = QStringLiteral("x");
    const QByteArray without = projectToJson(p);
    EXPECT_FALSE(QJsonDocument::fromJson(without).object().contains(QStringLiteral("pressure_reference")));
    p.pressureReference =
        PressureReference{QStringLiteral("Basement"), 1009.87, QStringLiteral("2026-03-02T08:00:00Z")};
    const QByteArray with = projectToJson(p);
    auto back = projectFromJson(with, QStringLiteral("p.waymark"));
    ASSERT_TRUE(back) << back.error().toString().toStdString();
    EXPECT_EQ(back.value().pressureReference, p.pressureReference);
    auto none = projectFromJson(without, QStringLiteral("p.waymark"));
    ASSERT_TRUE(none);
    EXPECT_FALSE(none.value().pressureReference);
}

TEST(PressureReferenceFile, ABadReferenceNamesItsField) {
    auto bad = projectFromJson(R"({"format": "waymark-project", "version": 1,
                                   "pressure_reference": {"baseline_hpa": "high"}})",
                               QStringLiteral("p.waymark"));
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().location, QStringLiteral("field pressure_reference.baseline_hpa"));
    auto implausible = projectFromJson(R"({"format": "waymark-project", "version": 1,
                                           "pressure_reference": {"baseline_hpa": 5}})",
                                       QStringLiteral("p.waymark"));
    ASSERT_FALSE(implausible);
    EXPECT_TRUE(implausible.error().message.contains(QStringLiteral("not an air pressure")));
    auto notObject =
        projectFromJson(R"({"format": "waymark-project", "version": 1, "pressure_reference": 3})",
                        QStringLiteral("p.waymark"));
    ASSERT_FALSE(notObject);
}

TEST(PressureReferenceDocument, SettingItIsUndoable) {
    Document doc;
    QSignalSpy changes(&doc, &Document::changed);
    doc.setPressureReference(PressureReference{QStringLiteral("R"), 1000.0, {}});
    ASSERT_EQ(changes.count(), 1);
    EXPECT_EQ(changes.at(0).at(0).value<Change>().type, Change::Type::PressureReferenceChanged);
    doc.setPressureReference(PressureReference{QStringLiteral("R"), 1000.0, {}}); // same: nothing pushed
    EXPECT_EQ(doc.undoStack()->count(), 1);
    doc.undoStack()->undo();
    EXPECT_FALSE(doc.project().pressureReference);
}
