#include "io/ros_map_yaml.h"

#include "support/test_files.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace waymark;
using waymark::test::writeFile;

namespace {

const QByteArray kValid = "image: m.pgm\nresolution: 0.05\norigin: [-10.0, -10.0, 0.0]\n"
                          "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n";

class MapYamlTest : public ::testing::Test {
protected:
    QTemporaryDir dir;
    QString yaml() const { return dir.filePath(QStringLiteral("m.yaml")); }

    std::string errorFor(const QByteArray& content) {
        writeFile(yaml(), content);
        auto r = readMapYaml(yaml());
        return r ? std::string() : r.error().toString().toStdString();
    }
    static QByteArray without(const char* key) {
        QByteArray out;
        for (const QByteArray& line : kValid.split('\n'))
            if (!line.startsWith(key) && !line.isEmpty())
                out += line + '\n';
        return out;
    }
    static QByteArray with(const char* key, const char* value) {
        return without(key) + key + ": " + value + '\n';
    }
};

} // namespace

TEST_F(MapYamlTest, ReadsAllFields) {
    writeFile(yaml(), kValid + "mode: scale\n");
    auto m = readMapYaml(yaml());
    ASSERT_TRUE(m) << m.error().toString().toStdString();
    EXPECT_EQ(m.value().image, QStringLiteral("m.pgm"));
    EXPECT_EQ(m.value().resolution, 0.05);
    EXPECT_EQ(m.value().origin, (Pose2D{-10, -10, 0}));
    EXPECT_EQ(m.value().occupiedThresh, 0.65);
    EXPECT_EQ(m.value().freeThresh, 0.196);
    EXPECT_FALSE(m.value().negate);
    EXPECT_EQ(m.value().mode, MapMode::Scale);
}

TEST_F(MapYamlTest, DefaultsForOptionalFields) {
    writeFile(yaml(), without("negate"));
    auto m = readMapYaml(yaml());
    ASSERT_TRUE(m);
    EXPECT_EQ(m.value().mode, MapMode::Trinary);
    EXPECT_FALSE(m.value().negate);
}

TEST_F(MapYamlTest, EachRequiredFieldIsNamedWhenMissing) {
    for (const char* key : {"image", "resolution", "origin", "occupied_thresh", "free_thresh"}) {
        const std::string e = errorFor(without(key));
        EXPECT_NE(e.find(std::string("field '") + key + "'"), std::string::npos) << e;
        EXPECT_NE(e.find("missing"), std::string::npos) << e;
    }
}

TEST_F(MapYamlTest, MistypedFieldsNameFieldAndLine) {
    const std::string res = errorFor(with("resolution", "fine"));
    EXPECT_NE(res.find("field 'resolution' (line 6)"), std::string::npos) << res;
    EXPECT_NE(errorFor(with("resolution", "-0.05")).find("positive"), std::string::npos);
    EXPECT_NE(errorFor(with("origin", "[1, 2]")).find("three numbers"), std::string::npos);
    EXPECT_NE(errorFor(with("origin", "[1, b, 3]")).find("element 2"), std::string::npos);
    EXPECT_NE(errorFor(with("origin", "{x: 1}")).find("three numbers"), std::string::npos);
    EXPECT_NE(errorFor(with("occupied_thresh", "1.5")).find("between 0 and 1"), std::string::npos);
    EXPECT_NE(errorFor(with("free_thresh", "0.9")).find("must be below"), std::string::npos);
    EXPECT_NE(errorFor(with("negate", "2")).find("0, 1, true or false"), std::string::npos);
    EXPECT_NE(errorFor(kValid + "mode: fancy\n").find("trinary, scale or raw"), std::string::npos);
    EXPECT_NE(errorFor(with("image", "[a, b]")).find("file name"), std::string::npos);
}

TEST_F(MapYamlTest, NotYamlOrNotAMapping) {
    EXPECT_NE(errorFor("image: [unclosed\n").find("not valid YAML"), std::string::npos);
    EXPECT_NE(errorFor("- just\n- a list\n").find("expected a mapping"), std::string::npos);
    EXPECT_NE(errorFor("").find("expected a mapping"), std::string::npos);
}

TEST_F(MapYamlTest, WriteThenReadIsIdentity) {
    MapMetadata m;
    m.image = QStringLiteral("x y.png");
    m.resolution = 0.025;
    m.origin = {-15.1, -25, 0.3};
    m.occupiedThresh = 0.7;
    m.freeThresh = 0.1;
    m.negate = true;
    m.mode = MapMode::Raw;
    ASSERT_FALSE(writeMapYaml(yaml(), m));
    auto back = readMapYaml(yaml());
    ASSERT_TRUE(back) << back.error().toString().toStdString();
    EXPECT_EQ(back.value(), m);
    EXPECT_TRUE(test::readFile(yaml()).contains("resolution: 0.025\n"));
}
