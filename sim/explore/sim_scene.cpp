#include "sim_scene.h"

#include "io/aruco_marker.h"
#include "io/doorplate.h"
#include "io/doorplate_renderer.h"
#include "model/doorplate_payload.h"
#include "model/doorplate_template.h"

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

#include <QImage>

#include <cmath>
#include <numbers>

namespace waymark::explore {

namespace {

constexpr double kWallSearchM = 3.0;        // along the POI's heading
constexpr double kNearestWallSearchM = 6.0; // in any direction, when that finds none
constexpr double kFaceOffsetM = 0.01;
constexpr double kStandoffM = 0.6;

/// A wall near a point, as a line with its normal towards the room.
struct WallFit {
    Point2D point;  ///< on the wall's surface
    Point2D normal; ///< unit, into the room
};

struct BoundaryEdge {
    Point2D mid;
    Point2D normal; // out of the solid cell (map frame)
};

std::vector<BoundaryEdge> boundaryEdgesNear(const WallCaster& walls, const Point2D& p, double radius) {
    const OccupancyGrid& grid = walls.grid();
    std::vector<BoundaryEdge> edges;
    const Point2D g = grid.toGridCoordinates(p);
    const int r = int(std::ceil(radius / grid.resolution())) + 1;
    const double c = std::cos(grid.origin().theta), s = std::sin(grid.origin().theta);
    const int dirs[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (int row = int(g.y) - r; row <= int(g.y) + r; ++row)
        for (int col = int(g.x) - r; col <= int(g.x) + r; ++col) {
            if (!walls.solid(col, row) || col < 0 || row < 0 || col >= grid.width() || row >= grid.height())
                continue;
            for (const auto& d : dirs) {
                if (walls.solid(col + d[0], row + d[1]))
                    continue;
                const Point2D midGrid{col + 0.5 + 0.5 * d[0], row + 0.5 + 0.5 * d[1]};
                const Point2D mid = transformPoint(
                    grid.origin(), {midGrid.x * grid.resolution(), midGrid.y * grid.resolution()});
                if (distance(mid, p) > radius)
                    continue;
                edges.push_back({mid, {d[0] * c - d[1] * s, d[0] * s + d[1] * c}});
            }
        }
    return edges;
}

/// The wall's surface line through a hit, fitted to the free/solid cell edges around it (so a wall
/// drawn at an angle to the grid gets its true normal, not the normal of one stair step).
WallFit fitWall(const WallCaster& walls, const WallCaster::Hit& hit, const Point2D& towards) {
    WallFit fit{hit.point, hit.normal};
    const std::vector<BoundaryEdge> edges = boundaryEdgesNear(walls, hit.point, 0.5);
    const double cell = walls.grid().resolution();
    // The band around the line shrinks, so that a wall at an angle to the grid (a staircase of cells) is
    // fitted as a whole first, then to the steps in front.
    for (const double band : {2.5, 1.5, 0.8}) {
        Eigen::Vector2d mean(0, 0);
        std::vector<Eigen::Vector2d> used;
        for (const BoundaryEdge& e : edges) {
            const double along = e.normal.x * fit.normal.x + e.normal.y * fit.normal.y;
            const double off =
                (e.mid.x - fit.point.x) * fit.normal.x + (e.mid.y - fit.point.y) * fit.normal.y;
            if (along > 0.2 && std::abs(off) < band * cell) {
                used.emplace_back(e.mid.x, e.mid.y);
                mean += used.back();
            }
        }
        if (used.size() < 3)
            break;
        mean /= double(used.size());
        Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
        for (const Eigen::Vector2d& u : used)
            cov += (u - mean) * (u - mean).transpose();
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
        const Eigen::Vector2d dir = eig.eigenvectors().col(1); // the largest spread: along the wall
        Point2D n{-dir.y(), dir.x()};
        if (n.x * (towards.x - mean.x()) + n.y * (towards.y - mean.y()) < 0)
            n = {-n.x, -n.y};
        // The surface: in front of every stair step the plate spans, so that it never sinks into a cell.
        double front = -1e9;
        for (const Eigen::Vector2d& u : used)
            front = std::max(front, (u.x() - mean.x()) * n.x + (u.y() - mean.y()) * n.y);
        const double t = (hit.point.x - mean.x()) * dir.x() + (hit.point.y - mean.y()) * dir.y();
        fit.point = {mean.x() + t * dir.x() + front * n.x, mean.y() + t * dir.y() + front * n.y};
        fit.normal = n;
    }
    return fit;
}

bool solidAt(const WallCaster& walls, double x, double y) {
    const auto cell = walls.grid().cellAt({x, y});
    return !cell || walls.solid(cell->col, cell->row);
}

/// The nearest place along the wall (within 0.6 m) where a code of half-width `half` lies on the wall
/// all across: free space at its face, wall within 3 to 15 cm behind it (the steps of a wall at an
/// angle to the grid). Nullopt when there is none.
std::optional<Point2D> slideOntoWall(const WallCaster& walls, const Point2D& centre, double theta,
                                     double half) {
    const double nx = std::cos(theta), ny = std::sin(theta), tx = -ny, ty = nx;
    for (int i = 0; i <= 60; ++i) {
        const double offset = (i % 2 == 0 ? 1 : -1) * 0.02 * ((i + 1) / 2);
        const Point2D c{centre.x + offset * tx, centre.y + offset * ty};
        bool fits = true;
        for (double k = -half; k <= half + 1e-9 && fits; k += 0.01) {
            const double px = c.x + k * tx, py = c.y + k * ty;
            bool behind = false;
            for (double d = 0.03; d <= 0.15 + 1e-9 && !behind; d += 0.03)
                behind = solidAt(walls, px - d * nx, py - d * ny);
            fits = behind && !solidAt(walls, px, py);
        }
        if (fits)
            return c;
    }
    return std::nullopt;
}

std::optional<WallFit> wallFacedBy(const WallCaster& walls, const Pose2D& poi) {
    const Point2D from{poi.x, poi.y};
    WallCaster::Hit best = walls.cast(from, poi.theta, kWallSearchM);
    if (best.distance >= kWallSearchM) {
        best.distance = kNearestWallSearchM;
        for (int i = 0; i < 144; ++i) {
            const WallCaster::Hit h =
                walls.cast(from, poi.theta + i * 2.0 * std::numbers::pi / 144, kNearestWallSearchM);
            if (h.distance < best.distance)
                best = h;
        }
    }
    if (best.distance >= kNearestWallSearchM || best.distance <= 0.0)
        return std::nullopt;
    return fitWall(walls, best, from);
}

DoorplateTemplate scaledTemplate(double codeWidthMm) {
    DoorplateTemplate t = defaultDoorplateTemplate();
    const double s = codeWidthMm / t.codeWidthMm;
    for (double* v :
         {&t.widthMm, &t.heightMm, &t.marginLeftMm, &t.marginTopMm, &t.marginRightMm, &t.marginBottomMm,
          &t.headerHeightMm, &t.codeXMm, &t.codeYMm, &t.titlePt, &t.roomPt, &t.bodyPt, &t.logoHeightMm})
        *v *= s;
    t.codeWidthMm = codeWidthMm;
    return t;
}

/// The doorplate template's plate around the code as the code frame's texture; false when the plate
/// cannot be laid out with this code (then the code stays on a plain plate).
bool texturePlate(SimCode& code, const Project& project, const QString& projectPath, const Poi& poi,
                  double codeWidthMm, bool ownPayload) {
    const DoorplateTemplate t = scaledTemplate(codeWidthMm);
    const DoorplateBatch batch = layoutDoorplates(project, projectPath, t, {poi.id});
    if (batch.plates.size() != 1 || !batch.plates[0].printable())
        return false;
    const Doorplate& plate = batch.plates[0];
    // The code is drawn over the plate's by the renderer: the plate must leave it the same square.
    if ((!ownPayload && QString::fromUtf8(plate.payload) != code.text) ||
        plate.symbol.rows != plate.symbol.cols || code.symbol.rows != code.symbol.cols ||
        std::abs(plate.codeMm.width() - codeWidthMm) > 1e-9)
        return false;
    const double pxPerMm = 2.0;
    const QImage image = renderPlateImage(plate, pxPerMm * 25.4).convertToFormat(QImage::Format_Grayscale8);
    cv::Mat texture(image.height(), image.width(), CV_32F);
    for (int y = 0; y < image.height(); ++y) {
        const uchar* line = image.constScanLine(y);
        float* out = texture.ptr<float>(y);
        for (int x = 0; x < image.width(); ++x)
            out[x] = float(kInkAlbedo + (kPaperAlbedo - kInkAlbedo) * line[x] / 255.0);
    }
    const QPointF c = plate.codeMm.center();
    code.plateTexture = {texture};
    while (code.plateTexture.back().cols > 8 && code.plateTexture.back().rows > 8) {
        cv::Mat half;
        cv::pyrDown(code.plateTexture.back(), half);
        code.plateTexture.push_back(half);
    }
    code.texelsPerMetre = image.width() / (plate.sizeMm.width() / 1000.0);
    code.plateLeft = -c.x() / 1000.0;
    code.plateRight = (plate.sizeMm.width() - c.x()) / 1000.0;
    code.plateTop = c.y() / 1000.0;
    code.plateBottom = (c.y() - plate.sizeMm.height()) / 1000.0;
    return true;
}

} // namespace

std::array<Eigen::Vector3d, 4> SimCode::corners() const {
    const double hw = widthM / 2, hh = heightM() / 2;
    return {pose * Eigen::Vector3d(-hw, hh, 0), pose * Eigen::Vector3d(hw, hh, 0),
            pose * Eigen::Vector3d(hw, -hh, 0), pose * Eigen::Vector3d(-hw, -hh, 0)};
}

Eigen::Isometry3d wallCodePose(double x, double y, double z, double theta) {
    const Eigen::Vector3d zAxis(std::cos(theta), std::sin(theta), 0);
    const Eigen::Vector3d yAxis(0, 0, 1);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear().col(0) = yAxis.cross(zAxis);
    pose.linear().col(1) = yAxis;
    pose.linear().col(2) = zAxis;
    pose.translation() = Eigen::Vector3d(x, y, z);
    return pose;
}

Eigen::Isometry3d ceilingCodePose(double x, double y, double z, double theta) {
    const Eigen::Vector3d zAxis(0, 0, -1);
    const Eigen::Vector3d yAxis(std::cos(theta), std::sin(theta), 0);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear().col(0) = yAxis.cross(zAxis);
    pose.linear().col(1) = yAxis;
    pose.linear().col(2) = zAxis;
    pose.translation() = Eigen::Vector3d(x, y, z);
    return pose;
}

SimCode plainCode(const SymbolMatrix& symbol, double widthM, int quietZoneModules, double marginM,
                  const Eigen::Isometry3d& pose) {
    SimCode code;
    code.symbol = symbol;
    code.widthM = widthM;
    code.quietZoneModules = quietZoneModules;
    code.pose = pose;
    const double q = quietZoneModules * code.moduleM() + marginM;
    code.plateLeft = -widthM / 2 - q;
    code.plateRight = widthM / 2 + q;
    code.plateTop = code.heightM() / 2 + q;
    code.plateBottom = -code.heightM() / 2 - q;
    return code;
}

Result<Scene> buildScene(const Project& project, const QString& projectPath, const QString& mapId,
                         const SceneOptions& options) {
    const LocalMap* map = project.find<LocalMap>(mapId);
    if (!map)
        return Error{projectPath,
                     QStringLiteral("--map"),
                     QStringLiteral("the project has no map '%1'").arg(mapId),
                     {}};
    if (!map->grid)
        return Error{projectPath,
                     QStringLiteral("maps.%1").arg(mapId),
                     QStringLiteral("the map's grid could not be loaded"),
                     {}};
    if (!(options.codeWidthMm > 0) || !(options.markerWidthMm > 0))
        return Error{
            {}, QStringLiteral("--code-width-mm"), QStringLiteral("code widths must be positive"), {}};
    Scene scene;
    scene.mapId = mapId;
    scene.grid = map->grid;
    scene.walls = std::make_unique<WallCaster>(*scene.grid);

    for (const Poi* poi : project.poisOnMap(mapId)) {
        const std::optional<WallFit> wall = wallFacedBy(*scene.walls, poi->pose);
        if (!wall) {
            scene.warnings << QStringLiteral("POI '%1' has no wall within %2 m: no doorplate")
                                  .arg(poi->name)
                                  .arg(kNearestWallSearchM);
            continue;
        }
        // The payload `waymark doorplates` prints with the template's code payload set alike.
        const DoorplatePayload payload =
            payloadForPoi(project, *poi, options.codeWidthMm,
                          options.compactPayload ? CodePayload::Compact : CodePayload::Full);
        const QString text = doorplatePayloadText(payload);
        auto symbol = encodeDataMatrix(text.toUtf8());
        if (!symbol)
            return Error{projectPath, QStringLiteral("pois.%1").arg(poi->id), symbol.error().message, {}};
        const double theta = std::atan2(wall->normal.y, wall->normal.x);
        double x = wall->point.x + kFaceOffsetM * wall->normal.x;
        double y = wall->point.y + kFaceOffsetM * wall->normal.y;
        const double half = options.codeWidthMm / 2000.0 * (1.0 + 4.0 / symbol.value().cols);
        if (const auto slid = slideOntoWall(*scene.walls, {x, y}, theta, half)) {
            x = slid->x;
            y = slid->y;
        } else {
            scene.warnings
                << QStringLiteral("the doorplate of '%1' does not lie flat on its wall").arg(poi->name);
        }
        SimCode code = plainCode(symbol.value(), options.codeWidthMm / 1000.0, 2, 0.01,
                                 wallCodePose(x, y, kDoorplateHeightM, theta));
        code.kind = CodeKind::Doorplate;
        code.poiId = poi->id;
        code.poiName = poi->name;
        code.text = text;
        code.theta = theta;
        code.poiPose = {x + kStandoffM * std::cos(theta), y + kStandoffM * std::sin(theta),
                        normalizeAngle(theta + std::numbers::pi)};
        if (options.platesWithText &&
            !texturePlate(code, project, projectPath, *poi, options.codeWidthMm, options.compactPayload))
            scene.warnings << QStringLiteral("POI '%1': the doorplate template does not fit a %2 mm code; "
                                             "the code is on a plain plate")
                                  .arg(poi->name)
                                  .arg(options.codeWidthMm);
        scene.codes.push_back(std::move(code));
    }

    for (const SwitchingNode& node : project.switchingNodes) {
        const auto it = node.placements.find(mapId);
        if (it == node.placements.end())
            continue;
        auto symbol = encodeArucoMarker(options.markerDictionary, node.tagId);
        if (!symbol)
            return Error{
                projectPath, QStringLiteral("switching node %1").arg(node.id), symbol.error().message, {}};
        const Pose2D p = it.value();
        SimCode code = plainCode(symbol.value(), options.markerWidthMm / 1000.0, 1, 0.02,
                                 ceilingCodePose(p.x, p.y, kCeilingHeightM, p.theta));
        code.kind = CodeKind::Marker;
        code.tagId = node.tagId;
        code.dictionary = options.markerDictionary;
        code.theta = p.theta;
        scene.codes.push_back(std::move(code));
    }
    return scene;
}

} // namespace waymark::explore
