// Issue 15, fault 5: YAML that yaml-cpp reads without complaint but that is not one unambiguous mapping
// (a key given twice, several documents) is refused with its line, by the map and calibration readers.
#include "io/camera_calibration.h"
#include "io/ros_map_yaml.h"

#include "support/test_files.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace waymark;

namespace {

const QByteArray kMap = "image: m.pgm\nresolution: 0.05\norigin: [-10.0, -10.0, 0.0]\n"
                        "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n";

class YamlDocumentTest : public ::testing::Test {
protected:
    QString write(const QByteArray& content) {
        const QString path = dir.filePath(QStringLiteral("m.yaml"));
        waymark::test::writeFile(path, content);
        return path;
    }
    QTemporaryDir dir;
};

} // namespace

TEST_F(YamlDocumentTest, AMapKeyGivenTwiceIsRefusedWithItsLine) {
    auto r = readMapYaml(write(kMap + "resolution: 5\n"));
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().location, QStringLiteral("line 7"));
    EXPECT_TRUE(r.error().message.contains(QStringLiteral("'resolution' appears twice")))
        << r.error().toString().toStdString();
}

TEST_F(YamlDocumentTest, ADuplicateKeyInANestedMappingIsRefused) {
    auto r = readCameraCalibration(write("image_width: 640\nimage_height: 480\ncamera_matrix:\n"
                                         "  rows: 3\n  cols: 3\n  rows: 4\n  data: [1, 0, 320, 0, 1, 240, "
                                         "0, 0, 1]\n"));
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().location, QStringLiteral("line 6"));
    EXPECT_TRUE(r.error().message.contains(QStringLiteral("'rows' appears twice")))
        << r.error().toString().toStdString();
}

TEST_F(YamlDocumentTest, SeveralDocumentsAreRefused) {
    auto r = readMapYaml(write(kMap + "---\n" + kMap));
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.error().message.contains(QStringLiteral("2 YAML documents")))
        << r.error().toString().toStdString();
    // One document with its explicit start and end markers is one document.
    auto one = readMapYaml(write("---\n" + kMap + "...\n"));
    EXPECT_TRUE(one) << one.error().toString().toStdString();
}

TEST_F(YamlDocumentTest, TheSameKeyInTwoMappingsIsFine) {
    auto r = readMapYaml(write(kMap + "extra:\n  a: {x: 1}\n  b: {x: 2}\n"));
    EXPECT_TRUE(r) << r.error().toString().toStdString();
}

TEST_F(YamlDocumentTest, AControlCharacterIsRefusedWithItsLineNotLoopedOn) {
    // yaml-cpp 0.7's LoadAll never returned on these (found by the camera_calibration and camera_rig
    // fuzz targets); YAML 1.2 allows no C0 control character but tab, LF and CR.
    auto nul = readCameraCalibration(write(QByteArray(",:e\0\xd9\0 d", 8)));
    ASSERT_FALSE(nul);
    EXPECT_EQ(nul.error().location, QStringLiteral("line 1"));
    EXPECT_TRUE(nul.error().message.contains(QStringLiteral("control character 0x00")));
    auto etb = readMapYaml(write(kMap + "note: on \x17\x17\n"));
    ASSERT_FALSE(etb);
    EXPECT_EQ(etb.error().location, QStringLiteral("line 7"));
    // Tabs and CRLF are text.
    EXPECT_TRUE(readMapYaml(write(QByteArray(kMap).replace("\n", "\r\n").replace(": ", ":\t"))));
}
