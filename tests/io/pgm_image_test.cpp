#include "io/pgm_image.h"

#include "support/test_files.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace waymark;
using waymark::test::writeFile;

namespace {

GreyImage gradient(int w, int h, int maxval) {
    GreyImage img{w, h, maxval, {}};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            img.pixels.push_back(std::uint16_t((x * 37 + y * 101) % (maxval + 1)));
    return img;
}

class PgmTest : public ::testing::Test {
protected:
    QTemporaryDir dir;
    QString path(const char* name) const { return dir.filePath(QString::fromLatin1(name)); }

    /// The error message for a file with this content, or "" if it reads.
    std::string errorFor(const QByteArray& content) {
        writeFile(path("bad.pgm"), content);
        auto r = readPgmImage(path("bad.pgm"));
        return r ? std::string() : r.error().toString().toStdString();
    }
};

} // namespace

TEST_F(PgmTest, RoundTripsAllFourVariants) {
    for (int maxval : {255, 65535, 1000})
        for (PgmEncoding enc : {PgmEncoding::Binary, PgmEncoding::Ascii}) {
            const GreyImage img = gradient(37, 23, maxval);
            ASSERT_FALSE(writePgm(path("x.pgm"), img, enc));
            auto back = readPgmImage(path("x.pgm"));
            ASSERT_TRUE(back) << back.error().toString().toStdString();
            EXPECT_EQ(back.value(), img) << "maxval " << maxval;
        }
}

TEST_F(PgmTest, SixteenBitIsBigEndian) {
    writeFile(path("w.pgm"), QByteArray("P5 2 1 65535\n\x01\x02\xff\x00", 17));
    auto img = readPgmImage(path("w.pgm"));
    ASSERT_TRUE(img) << img.error().toString().toStdString();
    EXPECT_EQ(img.value().at(0, 0), 0x0102);
    EXPECT_EQ(img.value().at(1, 0), 0xff00);
}

TEST_F(PgmTest, HeaderCommentsAndOddWhitespace) {
    writeFile(path("c.pgm"), "P2\n# made by hand\n3 # width\n 2\n# max\n9\n0 1 2\n3\t4\n5\n");
    auto img = readPgmImage(path("c.pgm"));
    ASSERT_TRUE(img) << img.error().toString().toStdString();
    EXPECT_EQ(img.value().maxval, 9);
    EXPECT_EQ(img.value().at(2, 1), 5);
}

TEST_F(PgmTest, TruncatedBinaryIsRefusedBeforeDecoding) {
    const std::string e = errorFor(QByteArray("P5\n4 4\n255\n") + QByteArray(10, 'x'));
    EXPECT_NE(e.find("truncated"), std::string::npos) << e;
    EXPECT_NE(e.find("16 bytes"), std::string::npos) << e;
}

TEST_F(PgmTest, HeaderThatLiesAboutItsSize) {
    EXPECT_NE(errorFor("P5\n100000 100000\n255\n\x01\x02").find("larger than the limit"), std::string::npos);
    EXPECT_NE(errorFor("P5\n30000 30000\n255\n\x01\x02").find("truncated"), std::string::npos);
    EXPECT_NE(errorFor("P5\n9999999999 2\n255\n").find("too large"), std::string::npos);
}

TEST_F(PgmTest, TheMagicNumberIsFollowedByWhiteSpace) {
    // "P55 1 65535": not a 5-pixel-wide 16-bit P5 (netpbm needs white space after the magic number).
    const std::string e = errorFor(QByteArray("P55 1\n65535\n") + QByteArray(10, 'x'));
    EXPECT_NE(e.find("white space after the magic number P5"), std::string::npos) << e;
    EXPECT_NE(errorFor("P22 1\n9\n1 2\n").find("white space after the magic number P2"), std::string::npos);
    // A comment right after the magic number, as libnetpbm reads it.
    writeFile(path("c.pgm"), QByteArray("P5# made by hand\n2 1\n255\n") + QByteArray(2, '\x07'));
    auto img = readPgmImage(path("c.pgm"));
    ASSERT_TRUE(img) << img.error().toString().toStdString();
    EXPECT_EQ(img.value().at(1, 0), 7);
}

TEST_F(PgmTest, BadHeaders) {
    EXPECT_NE(errorFor("").find("not a PGM"), std::string::npos);
    EXPECT_NE(errorFor("GIF89a").find("not a PGM"), std::string::npos);
    EXPECT_NE(errorFor("P6\n1 1\n255\n...").find("P6"), std::string::npos);
    EXPECT_NE(errorFor("P5\n0 4\n255\n").find("positive width"), std::string::npos);
    EXPECT_NE(errorFor("P5\n4 -4\n255\n").find("positive height"), std::string::npos);
    EXPECT_NE(errorFor("P5\n1 1\n70000\n").find("exceeds 65535"), std::string::npos);
    EXPECT_NE(errorFor("P5\n1 1\n255").find("white space"), std::string::npos);
}

TEST_F(PgmTest, AsciiErrorsNameTheLine) {
    const std::string big = errorFor("P2\n2 2\n10\n1 2\n3 11\n");
    EXPECT_NE(big.find("line 5"), std::string::npos) << big;
    EXPECT_NE(big.find("pixel (1, 1)"), std::string::npos) << big;
    EXPECT_NE(big.find("value 11, above the maximum grey value 10"), std::string::npos) << big;
    const std::string junk = errorFor("P2\n2 2\n10\n1 2\nx 4 5\n");
    EXPECT_NE(junk.find("line 5"), std::string::npos) << junk;
    const std::string shortFile = errorFor("P2\n3 3\n10\n1 2 3 4 5 6 7 8        \n");
    EXPECT_NE(shortFile.find("ends after 8 of 9"), std::string::npos) << shortFile;
}

TEST_F(PgmTest, SamplesAboveTheMaximumAreRefusedOnBothPaths) {
    // The audit's file: 64 x 1, maxval 300, every sample 0xFFF0 (16-bit binary).
    QByteArray wide("P5\n64 1\n300\n");
    for (int i = 0; i < 64; ++i)
        wide += QByteArray("\xff\xf0", 2);
    const std::string w = errorFor(wide);
    EXPECT_NE(w.find("bad.pgm"), std::string::npos) << w;
    EXPECT_NE(w.find("pixel (0, 0)"), std::string::npos) << w;
    EXPECT_NE(w.find("value 65520, above the maximum grey value 300"), std::string::npos) << w;

    // The first offending pixel is named, with its byte offset: header 11 bytes, then row 1, sample 3.
    QByteArray later("P5\n4 2\n300\n");
    for (int v : {0, 1, 2, 300, 300, 299, 1, 301})
        later += char(v >> 8), later += char(v & 0xff);
    const std::string l = errorFor(later);
    EXPECT_NE(l.find("byte 25"), std::string::npos) << l;
    EXPECT_NE(l.find("pixel (3, 1)"), std::string::npos) << l;

    // 8-bit samples above a maxval below 255.
    const std::string narrow =
        errorFor(QByteArray("P5\n3 2\n100\n") + QByteArray("\x00\x64\x10\x20\x65\xff", 6));
    EXPECT_NE(narrow.find("byte 15"), std::string::npos) << narrow;
    EXPECT_NE(narrow.find("pixel (1, 1)"), std::string::npos) << narrow;
    EXPECT_NE(narrow.find("value 101, above the maximum grey value 100"), std::string::npos) << narrow;

    // The same data in ASCII.
    QByteArray ascii("P2\n64 1\n300\n");
    for (int i = 0; i < 64; ++i)
        ascii += "65520 ";
    const std::string a = errorFor(ascii);
    EXPECT_NE(a.find("pixel (0, 0)"), std::string::npos) << a;
    EXPECT_NE(a.find("value 65520, above the maximum grey value 300"), std::string::npos) << a;

    // Samples equal to maxval are fine.
    EXPECT_EQ(errorFor(QByteArray("P5\n2 1\n100\n\x64\x00", 14)), "");
}

TEST_F(PgmTest, MissingFileIsAnIoError) {
    auto r = readPgmImage(path("nope.pgm"));
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.error().ioFailure);
}

TEST_F(PgmTest, WriteRefusesInconsistentImages) {
    GreyImage img{3, 3, 255, {1, 2}};
    EXPECT_TRUE(writePgm(path("x.pgm"), img));
}
