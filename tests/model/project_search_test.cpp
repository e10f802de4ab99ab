// "Find anything": every word must be found somewhere; names beat other fields; case and accents do not
// matter.
#include "model/project_search.h"

#include <gtest/gtest.h>

using namespace waymark;

namespace {

Project hospital() {
    Project p;
    p.floors = {Floor{QStringLiteral("g"), QStringLiteral("Ground floor"), 0, 0.0, std::nullopt}};
    LocalMap map;
    map.id = QStringLiteral("ward7");
    map.name = QStringLiteral("Ward 7");
    map.floorId = QStringLiteral("g");
    p.maps.push_back(map);
    const auto poi = [](const char* id, const char* name, const char* department, const char* room) {
        Poi x;
        x.id = QString::fromUtf8(id);
        x.name = QString::fromUtf8(name);
        x.mapId = QStringLiteral("ward7");
        x.department = QString::fromUtf8(department);
        x.room = QString::fromUtf8(room);
        return x;
    };
    p.pois = {poi("poi-1", "Pharmacy", "Hospital Pharmacy", "0.12"),
              poi("poi-2", "Café Nord", "Service", "0.40"),
              poi("poi-3", "Pediatric Ward", "Pædiatri", "2.01")};
    SwitchingNode tag;
    tag.id = QStringLiteral("sn-1");
    tag.name = QStringLiteral("Corridor door");
    tag.tagId = 17;
    p.switchingNodes.push_back(tag);
    return p;
}

QStringList titles(const std::vector<SearchEntry>& hits) {
    QStringList out;
    for (const SearchEntry& e : hits)
        out << e.title;
    return out;
}

} // namespace

TEST(ProjectSearch, FindsByNameRoomDepartmentTagAndId) {
    const auto entries = searchEntries(hospital());
    EXPECT_EQ(titles(search(entries, QStringLiteral("pharm"))), QStringList{QStringLiteral("Pharmacy")});
    EXPECT_EQ(titles(search(entries, QStringLiteral("2.01"))), QStringList{QStringLiteral("Pediatric Ward")});
    EXPECT_EQ(titles(search(entries, QStringLiteral("pædiatri"))),
              QStringList{QStringLiteral("Pediatric Ward")});
    EXPECT_EQ(titles(search(entries, QStringLiteral("17"))), QStringList{QStringLiteral("Corridor door")});
    EXPECT_EQ(titles(search(entries, QStringLiteral("poi-2"))), QStringList{QStringLiteral("Café Nord")});
    EXPECT_EQ(titles(search(entries, QStringLiteral("cafe"))), QStringList{QStringLiteral("Café Nord")});
    EXPECT_TRUE(search(entries, QStringLiteral("pharmacy basement")).empty()); // every word must match
}

TEST(ProjectSearch, NamesRankAboveOtherFields) {
    const auto hits = search(searchEntries(hospital()), QStringLiteral("ward"));
    // "Ward 7" (a map: the name starts with it), "Pediatric Ward" (a word of the name), then the POIs
    // whose map is Ward 7 are not found by their map's name at all.
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_EQ(hits[0].title, QStringLiteral("Ward 7"));
    EXPECT_EQ(hits[0].kind, ObjectKind::Map);
    EXPECT_EQ(hits[1].title, QStringLiteral("Pediatric Ward"));
}
