#include "demo_hospital.h"

#include "bispebjerg_plan.h"

#include "io/project_file.h"
#include "io/ros_map.h"
#include "model/map_alignment.h"

#include <QDir>

#include <cmath>
#include <numbers>
#include <vector>

namespace waymark::demo {

namespace {

constexpr double kPi = std::numbers::pi;

/// A local map: the part of a storey a robot mapped in one go, in the frame SLAM gave it (the pose of
/// that frame in the building), at its own resolution. Local maps are deliberately not aligned.
struct MapSpec {
    const char* id;
    const char* name;
    const char* floorId;
    std::vector<Rect> region; ///< building frame; outside it the robot saw nothing
    Pose2D frameInBuilding;
    double resolution;
};

struct PoiSpec {
    const char* name;
    const char* mapId;
    Pose2D poseInBuilding;
    PoiCategory category;
    const char* department;
    const char* room;
    const char* phone;
    const char* email;
    const char* hours;
};

struct NodeSpec {
    const char* id;
    const char* name;
    int tagId;
    Pose2D poseInBuilding;
    std::vector<const char*> mapIds;
};

const std::vector<MapSpec>& mapSpecs() {
    static const std::vector<MapSpec> specs{
        {"icu", "Intensive Care Unit", "first", {{0, 0, 31, 40}}, {12.0, 20.0, 0.0}, 0.1},
        {"waiting", "Waiting Room", "first", {{25, 0, 57, 29}}, {40.0, 20.0, 0.3}, 0.1},
        {"offices", "Offices", "first", {{51, 0, 85, 21.5}, {53, 21.5, 85, 40}}, {68.0, 20.0, -0.08}, 0.05},
        {"ama", "Acute Medical Attention", "first", {{79, 0, 112.6, 40}}, {96.0, 20.0, kPi / 2}, 0.1},
        {"mammography", "Mammography", "first", {{33, 23, 53.2, 40}}, {43.0, 33.0, -0.5}, 0.05},
        // The supply tunnel runs behind the south rooms of the ground floor (y 3.3..5.7): the Entrance Hall
        // and the Service Corridor see only its ends, where their switching nodes are.
        {"entrance", "Entrance Hall", "ground", {{0, 9.3, 60, 40}, {0, 0, 56, 9.3}}, {30.0, 15.0, 0.12}, 0.1},
        {"service",
         "Service Corridor",
         "ground",
         {{54, 9.3, 112, 40}, {84, 0, 112, 9.3}},
         {83.0, 20.0, -1.2},
         0.1},
        {"tunnel", "Supply Tunnel", "ground", {{52, 2.4, 86.5, 6.6}}, {69.0, 4.5, 0.06}, 0.05},
    };
    return specs;
}

const std::vector<PoiSpec>& poiSpecs() {
    static const std::vector<PoiSpec> specs{
        {"Intensive Care Station",
         "icu",
         {14.0, 24.3, kPi / 2},
         PoiCategory::Ward,
         "Intensive Care Unit",
         "60.1.14",
         "+45 3863 5014",
         "icu.station@bispebjerg-demo.example",
         "24/7"},
        {"AMA Entrance",
         "ama",
         {110.0, 20.0, 0.0},
         PoiCategory::Entrance,
         "Acute Medical Attention",
         "60.1.01",
         "+45 3863 5001",
         "ama@bispebjerg-demo.example",
         "24/7"},
        {"AMA Reception",
         "ama",
         {92.0, 23.6, kPi / 2},
         PoiCategory::Reception,
         "Acute Medical Attention",
         "60.1.05",
         "+45 3863 5005",
         "ama.reception@bispebjerg-demo.example",
         "24/7"},
        {"Waiting Room",
         "waiting",
         {39.0, 16.8, -kPi / 2},
         PoiCategory::WaitingArea,
         "Outpatients",
         "60.1.30",
         "+45 3863 5030",
         "",
         "07:00-20:00"},
        {"Medical Secretariat",
         "offices",
         {63.5, 25.0, kPi / 2},
         PoiCategory::Office,
         "Administration",
         "60.1.62",
         "+45 3863 5062",
         "secretariat@bispebjerg-demo.example",
         "Mon-Fri 08:00-15:30"},
        {"Clinical Laboratory",
         "offices",
         {73.5, 14.0, -kPi / 2},
         PoiCategory::Lab,
         "Clinical Biochemistry",
         "60.1.73",
         "+45 3863 5073",
         "lab@bispebjerg-demo.example",
         "Mon-Fri 07:30-18:00"},
        {"Mammography Reception",
         "mammography",
         {46.5, 37.8, kPi / 2},
         PoiCategory::Reception,
         "Radiology",
         "60.1.46",
         "+45 3863 5046",
         "mammography@bispebjerg-demo.example",
         "Mon-Fri 08:00-16:00"},
        {"Main Entrance",
         "entrance",
         {40.0, 1.5, -kPi / 2},
         PoiCategory::Entrance,
         "Building 60",
         "60.0.01",
         "",
         "",
         "06:00-22:00"},
        {"Information Desk",
         "entrance",
         {45.5, 8.6, -kPi / 2},
         PoiCategory::Reception,
         "Building 60",
         "60.0.02",
         "+45 3863 5000",
         "info@bispebjerg-demo.example",
         "07:00-20:00"},
        {"Hospital Pharmacy",
         "service",
         {62.3, 17.3, -kPi / 2},
         PoiCategory::Storage,
         "Pharmacy",
         "60.0.62",
         "+45 3863 5162",
         "pharmacy@bispebjerg-demo.example",
         "Mon-Fri 08:00-16:00"},
        {"Central Storage",
         "service",
         {77.0, 17.2, -kPi / 2},
         PoiCategory::Storage,
         "Logistics",
         "60.0.77",
         "+45 3863 5177",
         "logistics@bispebjerg-demo.example",
         "Mon-Sun 06:00-22:00"},
        {"Kitchen",
         "service",
         {84.0, 24.0, kPi / 2},
         PoiCategory::Other,
         "Catering",
         "60.0.84",
         "+45 3863 5184",
         "",
         "05:30-19:00"},
        {"Robot Charging Station",
         "service",
         {99.7, 22.7, kPi / 2},
         PoiCategory::Charger,
         "Logistics",
         "60.0.99",
         "",
         "",
         "24/7"},
        {"Goods Reception",
         "service",
         {87.0, 5.0, -kPi / 2},
         PoiCategory::Storage,
         "Logistics",
         "60.0.87",
         "+45 3863 5187",
         "goods@bispebjerg-demo.example",
         "Mon-Fri 06:00-14:00"},
    };
    return specs;
}

const std::vector<NodeSpec>& nodeSpecs() {
    static const std::vector<NodeSpec> specs{
        {"sn-1", "ICU / Waiting Room", 1, {28.0, 20.0, 0.0}, {"icu", "waiting"}},
        {"sn-2", "Waiting Room / Offices", 2, {54.5, 20.0, 0.0}, {"waiting", "offices"}},
        {"sn-3", "Offices / AMA", 3, {82.5, 20.0, 0.0}, {"offices", "ama"}},
        {"sn-4", "Elevator lobby, 1st floor", 4, {46.5, 24.5, kPi / 2}, {"waiting", "mammography"}},
        {"sn-11", "Elevator lobby, ground floor", 11, {46.5, 24.5, kPi / 2}, {"entrance"}},
        {"sn-12", "Entrance Hall / Service Corridor", 12, {57.0, 20.0, 0.0}, {"entrance", "service"}},
        {"sn-13", "Entrance Hall / Supply Tunnel", 13, {54.6, 4.5, 0.0}, {"entrance", "tunnel"}},
        {"sn-14", "Supply Tunnel / Goods Reception", 14, {85.2, 4.5, kPi}, {"tunnel", "service"}},
    };
    return specs;
}

std::uint64_t mix(std::uint64_t x) {
    // splitmix64: a fixed hash, so the "scan noise" is the same on every run.
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

OccupancyGrid rasterize(const MapSpec& spec, const FloorPlan& plan) {
    // The image covers the region's bounding box in the map's own frame, with a metre to spare.
    const Pose2D buildingToMap = inverse(spec.frameInBuilding);
    double minX = 1e9, minY = 1e9, maxX = -1e9, maxY = -1e9;
    for (const Rect& r : spec.region)
        for (const Point2D corner :
             {Point2D{r.x0, r.y0}, Point2D{r.x1, r.y0}, Point2D{r.x0, r.y1}, Point2D{r.x1, r.y1}}) {
            const Point2D p = transformPoint(buildingToMap, corner);
            minX = std::min(minX, p.x), minY = std::min(minY, p.y), maxX = std::max(maxX, p.x),
            maxY = std::max(maxY, p.y);
        }
    const double res = spec.resolution;
    const Pose2D origin{std::floor(minX - 1.0), std::floor(minY - 1.0), 0.0};
    const int width = int(std::ceil((maxX + 1.0 - origin.x) / res));
    const int height = int(std::ceil((maxY + 1.0 - origin.y) / res));
    OccupancyGrid grid(width, height, res, origin, OccupancyGrid::Unknown);

    for (int row = 0; row < height; ++row)
        for (int col = 0; col < width; ++col) {
            const Point2D b = transformPoint(spec.frameInBuilding, grid.cellCenter(col, row));
            bool inside = false;
            for (const Rect& r : spec.region)
                inside = inside || r.contains(b.x, b.y);
            if (!inside)
                continue;
            switch (plan.at(b.x, b.y)) {
            case Surface::Free:
                grid.set(col, row, OccupancyGrid::Free);
                break;
            case Surface::Wall:
                grid.set(col, row, OccupancyGrid::Occupied);
                break;
            case Surface::Outside:
            case Surface::Hidden:
                break;
            }
        }

    // A laser sees a wall only from the free side: walls with no free space within 35 cm (the far side
    // of the outer walls, walls between closed rooms) stay unknown.
    OccupancyGrid seen = grid;
    const int reach = int(std::ceil(0.35 / res));
    for (int row = 0; row < height; ++row)
        for (int col = 0; col < width; ++col) {
            if (grid.at(col, row) != OccupancyGrid::Occupied)
                continue;
            bool visible = false;
            for (int dr = -reach; dr <= reach && !visible; ++dr)
                for (int dc = -reach; dc <= reach && !visible; ++dc)
                    visible = grid.contains(col + dc, row + dr) &&
                              grid.at(col + dc, row + dr) == OccupancyGrid::Free;
            if (!visible)
                seen.set(col, row, OccupancyGrid::Unknown);
        }

    // Laser maps have ragged walls: roughen free cells next to a wall, deterministically.
    OccupancyGrid rough = seen;
    const std::uint64_t seed = mix(std::uint64_t(width) * 131 + std::uint64_t(height));
    for (int row = 1; row + 1 < height; ++row)
        for (int col = 1; col + 1 < width; ++col) {
            if (seen.at(col, row) != OccupancyGrid::Free)
                continue;
            const bool nearWall = seen.at(col - 1, row) == OccupancyGrid::Occupied ||
                                  seen.at(col + 1, row) == OccupancyGrid::Occupied ||
                                  seen.at(col, row - 1) == OccupancyGrid::Occupied ||
                                  seen.at(col, row + 1) == OccupancyGrid::Occupied;
            if (nearWall && mix(seed ^ (std::uint64_t(row) << 32 | std::uint64_t(col))) % 100 < 7)
                rough.set(col, row, OccupancyGrid::Occupied);
        }
    return rough;
}

Pose2D inMapFrame(const MapSpec& spec, const Pose2D& poseInBuilding) {
    const Pose2D p = compose(inverse(spec.frameInBuilding), poseInBuilding);
    // Annotations are stored to the millimetre and milliradian, as a person would place them.
    return {std::round(p.x * 1000) / 1000, std::round(p.y * 1000) / 1000, std::round(p.theta * 1000) / 1000};
}

const MapSpec& specOf(const char* id) {
    for (const MapSpec& s : mapSpecs())
        if (QLatin1String(s.id) == QLatin1String(id))
            return s;
    return mapSpecs().front();
}

} // namespace

std::vector<std::pair<QString, Pose2D>> demoMapFrames() {
    std::vector<std::pair<QString, Pose2D>> frames;
    for (const MapSpec& s : mapSpecs())
        frames.emplace_back(QString::fromLatin1(s.id), s.frameInBuilding);
    return frames;
}

Status writeDemoHospital(const QString& dirPath) {
    const QDir dir(dirPath);
    if (!QDir().mkpath(dir.filePath(QStringLiteral("maps"))))
        return Error::io(dirPath, QStringLiteral("cannot create the folder"));

    Project project;
    project.name = QStringLiteral("Bispebjerg Hospital, building 60 (demo)");
    // The ground floor is the taller storey (4.2 m); 1 hPa is about 8.4 m near sea level.
    project.floors = {Floor{QStringLiteral("ground"), QStringLiteral("Ground floor"), 0, 0.0, 1009.80},
                      Floor{QStringLiteral("first"), QStringLiteral("1st floor"), 1, 4.2, 1009.30}};

    const FloorPlan first = firstFloorPlan();
    const FloorPlan ground = groundFloorPlan();
    for (const MapSpec& spec : mapSpecs()) {
        const bool onFirst = QLatin1String(spec.floorId) == QLatin1String("first");
        const OccupancyGrid grid = rasterize(spec, onFirst ? first : ground);
        const QString id = QString::fromLatin1(spec.id);
        if (Status s = saveRosMap(dir.filePath(QStringLiteral("maps/%1.yaml").arg(id)), grid,
                                  MapMode::Trinary, id + QStringLiteral(".pgm")))
            return s;
        LocalMap map;
        map.id = id;
        map.name = QString::fromUtf8(spec.name);
        map.floorId = QString::fromLatin1(spec.floorId);
        map.sourcePath = QStringLiteral("maps/%1.yaml").arg(id);
        map.grid = std::make_shared<const OccupancyGrid>(grid);
        project.maps.push_back(std::move(map));
    }

    int n = 0;
    for (const PoiSpec& s : poiSpecs()) {
        Poi poi;
        poi.id = QStringLiteral("poi-%1").arg(++n);
        poi.name = QString::fromUtf8(s.name);
        poi.mapId = QString::fromLatin1(s.mapId);
        poi.pose = inMapFrame(specOf(s.mapId), s.poseInBuilding);
        poi.category = s.category;
        poi.department = QString::fromUtf8(s.department);
        poi.room = QString::fromUtf8(s.room);
        poi.phone = QString::fromUtf8(s.phone);
        poi.email = QString::fromUtf8(s.email);
        poi.hours = QString::fromUtf8(s.hours);
        project.pois.push_back(std::move(poi));
    }
    for (const NodeSpec& s : nodeSpecs()) {
        SwitchingNode node;
        node.id = QString::fromLatin1(s.id);
        node.name = QString::fromUtf8(s.name);
        node.tagId = s.tagId;
        for (const char* mapId : s.mapIds)
            node.placements.insert(QString::fromLatin1(mapId), inMapFrame(specOf(mapId), s.poseInBuilding));
        project.switchingNodes.push_back(std::move(node));
    }
    project.connectors = {Connector{QStringLiteral("elevator-a"),
                                    QStringLiteral("Elevator A"),
                                    ConnectorKind::Elevator,
                                    {QStringLiteral("sn-11"), QStringLiteral("sn-4")},
                                    40.0}};
    // The morning supply run fills the tunnel with carts: on weekdays from 9 to 10 a robot takes three
    // times as long through it, and goes round by the corridor instead.
    project.schedules = {EdgeCostSchedule{QStringLiteral("tunnel-rush"),
                                          QStringLiteral("Supply tunnel, morning supply run"),
                                          {ScheduleWindow{0x1f, 9 * 60, 10 * 60, 3.0}}}};
    project.maps[std::size_t(project.indexOf<LocalMap>(QStringLiteral("tunnel")))].scheduleId =
        QStringLiteral("tunnel-rush");

    // Each floor's maps placed in one frame from the tags they share, as "Align maps from shared tags"
    // does in the editor: the floor stack then shows the building as it is.
    for (const FloorAlignment& floor : alignMaps(project).floors)
        for (const AlignedMap& aligned : floor.maps) {
            const Pose2D p = aligned.placement;
            project.maps[std::size_t(project.indexOf<LocalMap>(aligned.mapId))].floorPlacement =
                Pose2D{std::round(p.x * 1000) / 1000, std::round(p.y * 1000) / 1000,
                       std::round(p.theta * 1e5) / 1e5};
        }
    return writeProjectFile(dir.filePath(QStringLiteral("bispebjerg.waymark")), project);
}

} // namespace waymark::demo
