// Symbols: every Data Matrix size, QR levels and ArUco markers, each drawn by the renderer and decoded.
#include "io/aruco_marker.h"
#include "io/code_reader.h"
#include "io/code_symbol.h"
#include "io/doorplate.h"
#include "io/doorplate_renderer.h"
#include "io/doorplate_verifier.h"

#include <QRandomGenerator>

#include <gtest/gtest.h>

using namespace waymark;

namespace {

/// Text (with non-ASCII letters, as payloads have) of `n` bytes of UTF-8.
QByteArray textOfBytes(int n, quint32 seed) {
    static const QString letters = QStringLiteral("abcdefghijklmnopqrstuvwxyz ABCDEFGHIJ0123456789,;:-øåæ");
    QRandomGenerator rng(seed);
    QByteArray out;
    while (out.size() < n) {
        const QByteArray c = QString(letters.at(int(rng.bounded(quint32(letters.size()))))).toUtf8();
        if (out.size() + c.size() > n)
            out += 'x';
        else
            out += c;
    }
    return out;
}

/// The most bytes of this kind of text a fixed Data Matrix size holds (binary search over encodings).
QByteArray fillSymbol(const DataMatrixSize& size, quint32 seed) {
    int lo = 1, hi = 1600;
    while (lo < hi) {
        const int mid = (lo + hi + 1) / 2;
        if (encodeDataMatrix(textOfBytes(mid, seed), size).ok())
            lo = mid;
        else
            hi = mid - 1;
    }
    return textOfBytes(lo, seed);
}

/// A code alone, `moduleMm` per module, drawn by the renderer at `dpi` and decoded.
Doorplate tagPlate(const QByteArray& data, const DataMatrixSize& size, int cols, double moduleMm) {
    DoorplateTemplate t;
    t.dataMatrixSize = size;
    return layoutTag(data, cols * moduleMm, t);
}

} // namespace

TEST(DataMatrixSymbols, EverySizeRoundTripsThroughRenderAndDecode) {
    quint32 seed = 1;
    for (const DataMatrixSize& size : DataMatrixSize::all()) {
        const QByteArray data = fillSymbol(size, seed++);
        const auto symbol = encodeDataMatrix(data, size);
        ASSERT_TRUE(symbol.ok()) << size.toString().toStdString();
        EXPECT_EQ(symbol.value().rows, size.rows);
        EXPECT_EQ(symbol.value().cols, size.cols);
        // The solid finder edges: the left column and the bottom row are all dark.
        for (int r = 0; r < size.rows; ++r)
            ASSERT_TRUE(symbol.value().dark(r, 0)) << size.toString().toStdString();
        for (int c = 0; c < size.cols; ++c)
            ASSERT_TRUE(symbol.value().dark(size.rows - 1, c)) << size.toString().toStdString();

        // 0.5 mm modules at 300 dpi: 5-6 px each, drawn by the renderer with its quiet zone.
        const Doorplate plate = tagPlate(data, size, size.cols, 0.5);
        ASSERT_TRUE(plate.printable()) << plate.errors.join(QLatin1Char(';')).toStdString();
        const QImage image = renderPlateImage(plate, 300).convertToFormat(QImage::Format_Grayscale8);
        const auto zxing = readWithZxing(image, Symbology::DataMatrix);
        if (size.rows == 144 && !zxing) {
            // zxing-cpp before 2.0 reads 144×144 symbols with the other interleaving of their blocks
            // (zxing-cpp issue #259): verification refuses them, and says why.
            Doorplate checked = plate;
            verifyPlate(checked);
            EXPECT_EQ(checked.verification.status, PlateVerification::Status::Failed);
            EXPECT_TRUE(checked.verification.message.contains(QStringLiteral("144×144")))
                << checked.verification.message.toStdString();
        } else {
            ASSERT_TRUE(zxing.has_value()) << "zxing-cpp cannot read " << size.toString().toStdString();
            EXPECT_EQ(*zxing, data) << size.toString().toStdString();
        }
        const auto dmtx = readWithLibdmtx(image);
        ASSERT_TRUE(dmtx.has_value()) << "libdmtx cannot read " << size.toString().toStdString();
        EXPECT_EQ(*dmtx, data) << size.toString().toStdString();
    }
}

TEST(DataMatrixSymbols, PicksTheSmallestSizeThatFits) {
    const auto& all = DataMatrixSize::all();
    for (int n : {1, 3, 6, 10, 20, 40, 80, 150, 300, 600, 1200}) {
        const QByteArray data = textOfBytes(n, quint32(n));
        for (const auto mode :
             {DataMatrixSize::Mode::SmallestSquare, DataMatrixSize::Mode::SmallestRectangle}) {
            const auto chosen = encodeDataMatrix(data, DataMatrixSize{mode, 0, 0});
            const bool square = mode == DataMatrixSize::Mode::SmallestSquare;
            if (!square && n > 40) {
                EXPECT_FALSE(chosen.ok()) << n;
                continue;
            }
            ASSERT_TRUE(chosen.ok()) << n << " " << chosen.error().message.toStdString();
            EXPECT_EQ(chosen.value().rows == chosen.value().cols, square) << n;
            // No smaller size of the same shape holds the data.
            for (const DataMatrixSize& s : all) {
                if ((s.rows == s.cols) == square &&
                    s.rows * s.cols < chosen.value().rows * chosen.value().cols) {
                    EXPECT_FALSE(encodeDataMatrix(data, s).ok())
                        << n << " fits " << s.toString().toStdString();
                }
            }
        }
    }
}

TEST(DataMatrixSymbols, TooLargeNamesTheLimit) {
    QByteArray binary(1556, '\0');
    QRandomGenerator rng(7);
    for (char& c : binary)
        c = char(128 + rng.bounded(128));
    const auto largest = encodeDataMatrix(binary);
    ASSERT_TRUE(largest.ok());
    EXPECT_EQ(largest.value().rows, 144);
    const auto tooLarge = encodeDataMatrix(binary + 'x');
    ASSERT_FALSE(tooLarge.ok());
    EXPECT_TRUE(tooLarge.error().message.contains(QStringLiteral("144×144")))
        << tooLarge.error().message.toStdString();
    EXPECT_TRUE(tooLarge.error().message.contains(QStringLiteral("at most 1556 bytes")));

    const auto rect =
        encodeDataMatrix(binary.left(48), DataMatrixSize{DataMatrixSize::Mode::SmallestRectangle, 0, 0});
    ASSERT_FALSE(rect.ok());
    EXPECT_TRUE(rect.error().message.contains(QStringLiteral("16×48 (49 data codewords, at most 47 bytes)")))
        << rect.error().message.toStdString();
    EXPECT_TRUE(
        encodeDataMatrix(binary.left(47), DataMatrixSize{DataMatrixSize::Mode::SmallestRectangle, 0, 0})
            .ok());

    const auto fixed =
        encodeDataMatrix(textOfBytes(200, 3), *DataMatrixSize::fromString(QStringLiteral("24x24")));
    ASSERT_FALSE(fixed.ok());
    EXPECT_TRUE(
        fixed.error().message.contains(QStringLiteral("do not fit a 24×24 Data Matrix (36 data codewords)")));
    EXPECT_TRUE(
        fixed.error().message.contains(QStringLiteral("the smallest square symbol that holds them is")));
}

TEST(QrSymbols, EveryLevelRoundTripsAndLevelsCostModules) {
    const QByteArray data = textOfBytes(300, 11);
    int previous = 0;
    for (QrErrorCorrection level : {QrErrorCorrection::Low, QrErrorCorrection::Medium,
                                    QrErrorCorrection::Quartile, QrErrorCorrection::High}) {
        const auto symbol = encodeQr(data, level);
        ASSERT_TRUE(symbol.ok());
        EXPECT_GT(symbol.value().cols, previous); // more error correction, more modules
        previous = symbol.value().cols;
        EXPECT_TRUE(symbol.value().description.endsWith(QLatin1Char('-') + toString(level)));
        DoorplateTemplate t;
        t.symbology = Symbology::Qr;
        t.qrErrorCorrection = level;
        t.quietZoneModules = 4;
        const Doorplate plate = layoutTag(data, symbol.value().cols * 0.5, t);
        const auto read = readWithZxing(renderPlateImage(plate, 300), Symbology::Qr);
        ASSERT_TRUE(read.has_value()) << toString(level).toStdString();
        EXPECT_EQ(*read, data);
    }
}

TEST(QrSymbols, TooLargeNamesTheLimit) {
    const QByteArray max(2953, '\xc3');
    const auto largest = encodeQr(max, QrErrorCorrection::Low);
    ASSERT_TRUE(largest.ok());
    EXPECT_EQ(largest.value().cols, 177); // version 40
    const auto tooLarge = encodeQr(max + 'x', QrErrorCorrection::Low);
    ASSERT_FALSE(tooLarge.ok());
    EXPECT_TRUE(tooLarge.error().message.contains(QStringLiteral("version 40-L (at most 2953 bytes)")));
    EXPECT_FALSE(encodeQr(max.left(1274), QrErrorCorrection::High).ok());
    EXPECT_TRUE(encodeQr(max.left(1273), QrErrorCorrection::High).ok());
}

TEST(ArucoMarkers, EveryIdOfTheDefaultDictionaryIsDetected) {
    for (int id = 0; id < 50; ++id) {
        const auto marker = encodeArucoMarker(QStringLiteral("4x4_50"), id);
        ASSERT_TRUE(marker.ok());
        ASSERT_EQ(marker.value().cols, 6);
        // The black border.
        for (int i = 0; i < 6; ++i)
            ASSERT_TRUE(marker.value().dark(0, i) && marker.value().dark(5, i) && marker.value().dark(i, 0) &&
                        marker.value().dark(i, 5));
        Doorplate plate;
        plate.symbology = Symbology::Aruco;
        plate.symbol = marker.value();
        plate.quietZoneModules = 1;
        plate.codeMm = QRectF(10, 10, 60, 60);
        plate.sizeMm = QSizeF(80, 80);
        const std::vector<int> ids =
            detectArucoMarkers(renderPlateImage(plate, 100), QStringLiteral("4x4_50"));
        ASSERT_EQ(ids.size(), 1u) << id;
        EXPECT_EQ(ids.front(), id);
    }
}

TEST(ArucoMarkers, EveryDictionaryDrawsItsLastId) {
    for (const ArucoDictionaryInfo& d : arucoDictionaries()) {
        const QString name = QLatin1String(d.name);
        const auto marker = encodeArucoMarker(name, d.markers - 1);
        ASSERT_TRUE(marker.ok()) << d.name;
        EXPECT_EQ(marker.value().cols, d.bits + 2) << d.name;
        Doorplate plate;
        plate.symbology = Symbology::Aruco;
        plate.symbol = marker.value();
        plate.codeMm = QRectF(10, 10, 80, 80);
        plate.sizeMm = QSizeF(100, 100);
        const std::vector<int> ids = detectArucoMarkers(renderPlateImage(plate, 100), name);
        ASSERT_EQ(ids.size(), 1u) << d.name;
        EXPECT_EQ(ids.front(), d.markers - 1) << d.name;
        const auto beyond = encodeArucoMarker(name, d.markers);
        ASSERT_FALSE(beyond.ok());
        EXPECT_TRUE(beyond.error().message.contains(QStringLiteral("ids 0 to %1").arg(d.markers - 1)));
    }
    EXPECT_FALSE(encodeArucoMarker(QStringLiteral("3x3_9"), 0).ok());
}
