#include "model/document.h"

#include <gtest/gtest.h>

using namespace waymark;

namespace {

struct PropertyCase {
    ObjectKind kind;
    const char* id;
    Property property;
    QVariant value;
};

Project oneOfEach() {
    Project p;
    p.floors = {Floor{QStringLiteral("f"), QStringLiteral("Floor"), 0, 0, std::nullopt},
                Floor{QStringLiteral("f2"), QStringLiteral("Floor 2"), 1, 3, std::nullopt}};
    p.maps = {LocalMap{QStringLiteral("m"),
                       QStringLiteral("Map"),
                       QStringLiteral("f"),
                       QStringLiteral("m.yaml"),
                       nullptr,
                       {}},
              LocalMap{QStringLiteral("m2"),
                       QStringLiteral("Map 2"),
                       QString(),
                       QStringLiteral("m2.yaml"),
                       nullptr,
                       {}}};
    Poi poi;
    poi.id = QStringLiteral("p");
    poi.name = QStringLiteral("POI");
    poi.mapId = QStringLiteral("m");
    p.pois = {poi};
    p.switchingNodes = {SwitchingNode{QStringLiteral("s"), QStringLiteral("Node"), 1, {}}};
    p.connectors = {Connector{QStringLiteral("c"), QStringLiteral("Lift"), ConnectorKind::Elevator, {}, 10}};
    return p;
}

std::vector<PropertyCase> cases() {
    const auto s = [](const char* text) { return QVariant(QString::fromUtf8(text)); };
    return {
        {ObjectKind::Floor, "f", Property::Name, s("Ground")},
        {ObjectKind::Floor, "f", Property::Order, 1}, // above the other floor, which moves down
        {ObjectKind::Floor, "f", Property::ElevationM, 4.2},
        {ObjectKind::Floor, "f", Property::MeanPressureHpa, 1009.5},
        {ObjectKind::Map, "m", Property::Name, s("Røntgen wing")},
        {ObjectKind::Map, "m", Property::FloorId, s("")},
        {ObjectKind::Map, "m2", Property::FloorId, s("f")},
        {ObjectKind::Map, "m", Property::SourcePath, s("maps/other.yaml")},
        {ObjectKind::Map, "m", Property::FloorPlacement, QVariant::fromValue(Pose2D{10, 20, 0.3})},
        {ObjectKind::Poi, "p", Property::Name, s("Pharmacy")},
        {ObjectKind::Poi, "p", Property::Pose, QVariant::fromValue(Pose2D{1.5, -2, 1})},
        {ObjectKind::Poi, "p", Property::MapId, s("m2")},
        {ObjectKind::Poi, "p", Property::Category, s("charger")},
        {ObjectKind::Poi, "p", Property::Department, s("Radiology")},
        {ObjectKind::Poi, "p", Property::Room, s("1.014")},
        {ObjectKind::Poi, "p", Property::Phone, s("+45 1234")},
        {ObjectKind::Poi, "p", Property::Email, s("a@b.example")},
        {ObjectKind::Poi, "p", Property::Url, s("https://example.org")},
        {ObjectKind::Poi, "p", Property::Hours, s("8-16")},
        {ObjectKind::Poi, "p", Property::Description, s("Ring twice; then, wait.")},
        {ObjectKind::SwitchingNode, "s", Property::Name, s("Door A")},
        {ObjectKind::SwitchingNode, "s", Property::TagId, 42},
        {ObjectKind::Connector, "c", Property::Name, s("Stairs B")},
        {ObjectKind::Connector, "c", Property::ConnectorKind, s("stairs")},
        {ObjectKind::Connector, "c", Property::NodeIds, QStringList{QStringLiteral("s")}},
        {ObjectKind::Connector, "c", Property::TravelTimeS, 75.0},
    };
}

class PropertyUndoTest : public ::testing::TestWithParam<PropertyCase> {};

} // namespace

TEST_P(PropertyUndoTest, SetUndoRedo) {
    const PropertyCase& c = GetParam();
    Document doc(oneOfEach(), QString());
    const QString id = QString::fromLatin1(c.id);
    const QVariant old = *readProperty(doc.project(), c.kind, id, c.property);
    ASSERT_TRUE(doc.setProperty(c.kind, id, c.property, c.value)) << toString(c.property).toStdString();
    EXPECT_EQ(*readProperty(doc.project(), c.kind, id, c.property), c.value);
    ASSERT_EQ(doc.undoStack()->count(), 1);
    doc.undoStack()->undo();
    EXPECT_EQ(*readProperty(doc.project(), c.kind, id, c.property), old);
    doc.undoStack()->redo();
    EXPECT_EQ(*readProperty(doc.project(), c.kind, id, c.property), c.value);
}

INSTANTIATE_TEST_SUITE_P(EveryProperty, PropertyUndoTest, ::testing::ValuesIn(cases()), [](const auto& info) {
    QString name = toString(info.param.kind) + QLatin1Char('_') + toString(info.param.property) +
                   QLatin1Char('_') + QString::number(info.index);
    return name.replace(QLatin1Char(' '), QLatin1Char('_')).toStdString();
});

TEST(ObjectProperty, EveryListedPropertyIsReadable) {
    const Project p = oneOfEach();
    const std::pair<ObjectKind, const char*> objects[] = {{ObjectKind::Floor, "f"},
                                                          {ObjectKind::Map, "m"},
                                                          {ObjectKind::Poi, "p"},
                                                          {ObjectKind::SwitchingNode, "s"},
                                                          {ObjectKind::Connector, "c"}};
    for (const auto& [kind, id] : objects)
        for (Property prop : propertiesOf(kind)) {
            EXPECT_TRUE(readProperty(p, kind, QString::fromLatin1(id), prop)) << toString(prop).toStdString();
            EXPECT_FALSE(displayName(prop).isEmpty());
        }
}

TEST(ObjectProperty, UnsetOptionalsReadAsNull) {
    Project p = oneOfEach();
    EXPECT_TRUE(readProperty(p, ObjectKind::Floor, QStringLiteral("f"), Property::MeanPressureHpa)->isNull());
    ASSERT_TRUE(writeProperty(p, ObjectKind::Floor, QStringLiteral("f"), Property::MeanPressureHpa, 1000.0));
    ASSERT_TRUE(
        writeProperty(p, ObjectKind::Floor, QStringLiteral("f"), Property::MeanPressureHpa, QVariant()));
    EXPECT_FALSE(p.floors[0].meanPressureHpa);
    EXPECT_FALSE(writeProperty(p, ObjectKind::Floor, QStringLiteral("f"), Property::MeanPressureHpa, -5.0));
}
