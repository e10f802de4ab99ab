#include "model/geometry.h"

#include <gtest/gtest.h>

using namespace waymark;

TEST(Geometry, NormalizeAngleWrapsIntoHalfOpenRange) {
    EXPECT_NEAR(normalizeAngle(3 * std::numbers::pi), std::numbers::pi, 1e-12);
    EXPECT_NEAR(normalizeAngle(-std::numbers::pi), std::numbers::pi, 1e-12);
    EXPECT_NEAR(normalizeAngle(2 * std::numbers::pi + 0.25), 0.25, 1e-12);
    EXPECT_NEAR(normalizeAngle(-0.5), -0.5, 1e-12);
}

TEST(Geometry, ComposeWithInverseIsIdentity) {
    const Pose2D a{3.0, -2.0, 0.7};
    const Pose2D id = compose(a, inverse(a));
    EXPECT_NEAR(id.x, 0.0, 1e-12);
    EXPECT_NEAR(id.y, 0.0, 1e-12);
    EXPECT_NEAR(id.theta, 0.0, 1e-12);
}

TEST(Geometry, TransformPointRotatesThenTranslates) {
    const Point2D p = transformPoint({1.0, 2.0, std::numbers::pi / 2}, {1.0, 0.0});
    EXPECT_NEAR(p.x, 1.0, 1e-12);
    EXPECT_NEAR(p.y, 3.0, 1e-12);
}

TEST(Geometry, ComposeMatchesPointTransform) {
    const Pose2D a{0.5, 1.5, -1.1}, b{2.0, -0.3, 0.4};
    const Pose2D c = compose(a, b);
    const Point2D viaPoints = transformPoint(a, {b.x, b.y});
    EXPECT_NEAR(c.x, viaPoints.x, 1e-12);
    EXPECT_NEAR(c.y, viaPoints.y, 1e-12);
    EXPECT_NEAR(c.theta, -0.7, 1e-12);
}
