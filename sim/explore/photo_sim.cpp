#include "photo_sim.h"

#include "run_writer.h"
#include "sim_sensor.h"

#include "model/doorplate_payload.h"

#include <opencv2/imgcodecs.hpp>

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>
#include <numbers>
#include <random>

namespace waymark::explore {

namespace {

const char* const kNames[] = {
    "Intensive Care Station", "Ward 7",      "Radiology",     "Pharmacy",   "Linen Store",
    "Clinical Laboratory",    "Day Surgery", "Physiotherapy", "Staff Room", "Sterile Supply"};

QString randomPayload(std::mt19937_64& rng, int index) {
    DoorplatePayload p;
    p.name = QString::fromLatin1(kNames[std::size_t(rng() % std::size(kNames))]);
    p.organization = QStringLiteral("Bispebjerg Hospital");
    p.room = QStringLiteral("%1.%2").arg(int(rng() % 9) + 1).arg(int(rng() % 90) + 10);
    if (index % 2 == 0)
        p.phone = QStringLiteral("+45 3863 %1").arg(int(rng() % 9000) + 1000);
    if (index % 3 == 0)
        p.email = QStringLiteral("ward%1@regionh.dk").arg(int(rng() % 100));
    p.poiId = QStringLiteral("poi-%1").arg(int(rng() % 200) + 1);
    p.mapId = QStringLiteral("map-%1").arg(int(rng() % 20) + 1);
    p.widthMm = 30 + int(rng() % 5) * 10;
    return doorplatePayloadText(p);
}

/// A code printed flat or around a cylinder (axis along the code's y, bending away from the viewer).
struct PrintSurface {
    double radius = 0.0; // 0: flat

    Eigen::Vector3d point(double a, double b) const {
        if (radius <= 0)
            return {a, b, 0};
        const double phi = a / radius;
        return {radius * std::sin(phi), b, radius * std::cos(phi) - radius};
    }
    /// The surface coordinates (a, b) where the ray o + t r first meets the print; false if it misses.
    bool intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& r, double& a, double& b) const {
        if (radius <= 0) {
            if (r.z() >= 0)
                return false;
            const double t = -o.z() / r.z();
            a = o.x() + t * r.x();
            b = o.y() + t * r.y();
            return true;
        }
        const double oz = o.z() + radius;
        const double qa = r.x() * r.x() + r.z() * r.z();
        const double qb = 2 * (o.x() * r.x() + oz * r.z());
        const double qc = o.x() * o.x() + oz * oz - radius * radius;
        const double disc = qb * qb - 4 * qa * qc;
        if (disc < 0 || qa <= 0)
            return false;
        const double t = (-qb - std::sqrt(disc)) / (2 * qa);
        if (t <= 0)
            return false;
        a = radius * std::atan2(o.x() + t * r.x(), oz + t * r.z());
        b = o.y() + t * r.y();
        return true;
    }
};

} // namespace

Photo simulatePhoto(const SimCamera& camera, std::uint64_t seed, int index) {
    std::mt19937_64 rng(seed * 0x9e3779b97f4a7c15ULL + std::uint64_t(index) * 0xbf58476d1ce4e5b9ULL + 1);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Photo photo;
    PhotoSetup& s = photo.setup;
    s.text = randomPayload(rng, index);
    const SymbolMatrix symbol = encodeDataMatrix(s.text.toUtf8()).value();
    // Every photo has some of everything; each index stresses one effect hard.
    const int kind = index % 6;
    s.widthM = 0.03 + 0.05 * u(rng);
    s.viewAngleDeg = 10 + 30 * u(rng);
    s.blurSigmaPx = 0.5 + 0.7 * u(rng);
    s.noiseSigma = 1.0 + 3.0 * u(rng);
    s.lightGradient = 0.2 * u(rng);
    s.jpegQuality = 70 + int(25 * u(rng));
    s.inkAlbedo = 0.04 + 0.06 * u(rng);
    s.paperAlbedo = 0.7 + 0.2 * u(rng);
    switch (kind) {
    case 0:
        s.viewAngleDeg = 35 + 20 * u(rng);
        break; // strong perspective
    case 1:
        s.glareSpots = 1 + int(rng() % 2);
        s.glareStrength = 0.6 + 0.8 * u(rng);
        break;
    case 2:
        s.blurSigmaPx = 1.4 + 1.2 * u(rng);
        break; // out of focus
    case 3:
        s.curvatureRadiusM = s.widthM * (0.8 + 1.5 * u(rng));
        break; // a bottle, a pipe
    case 4:
        s.inkAlbedo = 0.35 + 0.15 * u(rng);
        s.paperAlbedo = 0.7 + 0.1 * u(rng);
        break; // faded print
    default:
        s.lightGradient = 0.5 + 0.3 * u(rng);
        s.jpegQuality = 35 + int(30 * u(rng));
        break;
    }
    const PrintSurface surface{s.curvatureRadiusM};

    // The camera: the code 4 to 8 pixels a module across, off its normal by the view angle, rolled at random.
    const double modulePx = 4.0 + 4.0 * u(rng);
    const double azimuth = 2 * std::numbers::pi * u(rng), tilt = s.viewAngleDeg * std::numbers::pi / 180.0;
    const Eigen::Vector3d aim(s.widthM * (u(rng) - 0.5), s.widthM * (u(rng) - 0.5), 0);
    const double roll = 2 * std::numbers::pi * u(rng);
    const double hw = s.widthM / 2, hh = s.widthM * symbol.rows / symbol.cols / 2;
    const double module = s.widthM / symbol.cols;
    const Eigen::Vector3d cornersCode[4] = {surface.point(-hw, hh), surface.point(hw, hh),
                                            surface.point(hw, -hh), surface.point(-hw, -hh)};
    Eigen::Isometry3d codeFromCamera = Eigen::Isometry3d::Identity();
    // Farther off until the whole code is in the picture, 20 px from its edges.
    for (double distance = camera.fx * module / modulePx;; distance *= 1.2) {
        const Eigen::Vector3d eye =
            distance * Eigen::Vector3d(std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth),
                                       std::cos(tilt));
        const Eigen::Vector3d z = (aim - eye).normalized();
        const Eigen::Vector3d helper =
            std::abs(z.y()) < 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
        const Eigen::Vector3d x = Eigen::AngleAxisd(roll, z) * helper.cross(z).normalized();
        codeFromCamera.linear().col(0) = x;
        codeFromCamera.linear().col(1) = z.cross(x);
        codeFromCamera.linear().col(2) = z;
        codeFromCamera.translation() = eye;
        bool inside = true;
        for (int k = 0; k < 4; ++k) {
            const auto p = camera.project(codeFromCamera.inverse() * cornersCode[k]);
            inside = inside && p && p->x() > 20 && p->y() > 20 && p->x() < camera.width - 21 &&
                     p->y() < camera.height - 21;
            photo.corners[std::size_t(k)] = p.value_or(Eigen::Vector2d(-1, -1));
        }
        if (inside)
            break;
    }

    // Radiance: a desk of uneven albedo, the label (paper 3 code widths wide), the code; 4 × 4 samples a
    // pixel.
    const double sheet = 1.5 * s.widthM;
    const double desk = 0.15 + 0.3 * u(rng);
    const double deskPhase = 10 * u(rng);
    cv::Mat radiance(camera.height, camera.width, CV_32F);
    const Eigen::Matrix3d rot = codeFromCamera.linear();
    const Eigen::Vector3d o = codeFromCamera.translation();
    std::vector<Eigen::Vector2d> row0(std::size_t(camera.width + 1)), row1(std::size_t(camera.width + 1));
    for (int i = 0; i <= camera.width; ++i)
        row1[std::size_t(i)] = camera.undistort({i - 0.5, -0.5});
    constexpr int kSamples = 4;
    for (int v = 0; v < camera.height; ++v) {
        std::swap(row0, row1);
        for (int i = 0; i <= camera.width; ++i)
            row1[std::size_t(i)] = camera.undistort({i - 0.5, v + 0.5});
        float* out = radiance.ptr<float>(v);
        for (int uu = 0; uu < camera.width; ++uu) {
            const double background =
                desk * (1.0 + 0.25 * std::sin(uu * 0.011 + deskPhase) * std::cos(v * 0.017 - deskPhase));
            double sum = 0.0;
            for (int sy = 0; sy < kSamples; ++sy)
                for (int sx = 0; sx < kSamples; ++sx) {
                    const double fx = (sx + 0.5) / kSamples, fy = (sy + 0.5) / kSamples;
                    const Eigen::Vector2d n =
                        (1 - fy) * ((1 - fx) * row0[std::size_t(uu)] + fx * row0[std::size_t(uu + 1)]) +
                        fy * ((1 - fx) * row1[std::size_t(uu)] + fx * row1[std::size_t(uu + 1)]);
                    double a = 0, b = 0;
                    double value = background;
                    if (surface.intersect(o, rot * Eigen::Vector3d(n.x(), n.y(), 1.0), a, b) &&
                        std::abs(a) < sheet && std::abs(b) < sheet) {
                        const int c = int(std::floor((a + hw) / module)),
                                  r = int(std::floor((hh - b) / module));
                        const bool dark =
                            c >= 0 && r >= 0 && c < symbol.cols && r < symbol.rows && symbol.dark(r, c);
                        value = dark ? s.inkAlbedo : s.paperAlbedo;
                    }
                    sum += value;
                }
            out[uu] = float(sum / (kSamples * kSamples));
        }
    }
    // Glare: specular spots near the code, added light that saturates.
    for (int g = 0; g < s.glareSpots; ++g) {
        const Eigen::Vector2d c = photo.corners[std::size_t(rng() % 4)] * (0.5 + 0.3 * u(rng)) +
                                  photo.corners[std::size_t(rng() % 4)] * (0.5 - 0.3 * u(rng));
        const double sigma = modulePx * symbol.cols * (0.06 + 0.1 * u(rng));
        for (int v = 0; v < camera.height; ++v) {
            float* out = radiance.ptr<float>(v);
            for (int uu = 0; uu < camera.width; ++uu) {
                const double d2 = (uu - c.x()) * (uu - c.x()) + (v - c.y()) * (v - c.y());
                if (d2 < 16 * sigma * sigma)
                    out[uu] += float(s.glareStrength * std::exp(-d2 / (2 * sigma * sigma)));
            }
        }
    }
    SensorOptions sensor;
    sensor.blurSigmaPx = s.blurSigmaPx;
    sensor.noiseSigma = s.noiseSigma;
    FrameLight light;
    light.gain = 1.0;
    light.gradientX = s.lightGradient * std::cos(azimuth);
    light.gradientY = s.lightGradient * std::sin(azimuth);
    light.vignetting = 0.3;
    photo.image = applySensor(radiance, sensor, light, {0, 0}, seed * 7919 + std::uint64_t(index));
    return photo;
}

Status writePhotoSet(const QString& dir, int count, std::uint64_t seed) {
    if (!QDir().mkpath(dir))
        return Error::io(dir, QStringLiteral("cannot create the folder"));
    const SimCamera camera = *SimCamera::forResolution(1280, 800);
    QJsonArray photos;
    for (int i = 0; i < count; ++i) {
        const Photo p = simulatePhoto(camera, seed, i);
        const QString name = QStringLiteral("photo-%1.jpg").arg(i, 3, 10, QLatin1Char('0'));
        std::vector<uchar> bytes;
        cv::imencode(".jpg", p.image, bytes, {cv::IMWRITE_JPEG_QUALITY, p.setup.jpegQuality});
        if (auto e = writeFileAtomically(
                dir + QLatin1Char('/') + name,
                QByteArray(reinterpret_cast<const char*>(bytes.data()), qsizetype(bytes.size()))))
            return e;
        QJsonArray corners;
        for (const Eigen::Vector2d& c : p.corners)
            corners.append(QJsonArray{c.x(), c.y()});
        const PhotoSetup& s = p.setup;
        photos.append(QJsonObject{
            {QStringLiteral("image"), name},
            {QStringLiteral("text"), s.text},
            {QStringLiteral("corners"), corners},
            {QStringLiteral("width_mm"), s.widthM * 1000},
            {QStringLiteral("curvature_radius_m"), s.curvatureRadiusM},
            {QStringLiteral("view_angle_deg"), s.viewAngleDeg},
            {QStringLiteral("contrast"), (s.paperAlbedo - s.inkAlbedo) / (s.paperAlbedo + s.inkAlbedo)},
            {QStringLiteral("glare_spots"), s.glareSpots},
            {QStringLiteral("blur_px"), s.blurSigmaPx},
            {QStringLiteral("noise"), s.noiseSigma},
            {QStringLiteral("jpeg_quality"), s.jpegQuality}});
    }
    return writeFileAtomically(
        dir + QStringLiteral("/truth.json"),
        QJsonDocument(
            QJsonObject{{QStringLiteral("camera"), QJsonObject{{QStringLiteral("width"), camera.width},
                                                               {QStringLiteral("height"), camera.height},
                                                               {QStringLiteral("fx"), camera.fx},
                                                               {QStringLiteral("fy"), camera.fy},
                                                               {QStringLiteral("cx"), camera.cx},
                                                               {QStringLiteral("cy"), camera.cy}}},
                        {QStringLiteral("photos"), photos}})
            .toJson(QJsonDocument::Indented));
}

} // namespace waymark::explore
