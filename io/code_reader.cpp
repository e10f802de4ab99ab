#include "code_reader.h"

#include <ZXing/ReadBarcode.h>
#include <dmtx.h>

#include <memory>

namespace waymark {

QString toString(CodeReader reader) {
    return reader == CodeReader::Zxing ? QStringLiteral("zxing") : QStringLiteral("libdmtx");
}

std::optional<CodeReader> codeReaderFromString(const QString& text) {
    for (CodeReader r : {CodeReader::Zxing, CodeReader::Libdmtx})
        if (text.compare(toString(r), Qt::CaseInsensitive) == 0)
            return r;
    return std::nullopt;
}

std::optional<QByteArray> readWithZxing(const QImage& image, Symbology symbology) {
    if (image.isNull() || symbology == Symbology::Aruco)
        return std::nullopt;
    const QImage grey = image.format() == QImage::Format_Grayscale8
                            ? image
                            : image.convertToFormat(QImage::Format_Grayscale8);
    ZXing::DecodeHints hints;
    hints.setFormats(symbology == Symbology::Qr ? ZXing::BarcodeFormat::QRCode
                                                : ZXing::BarcodeFormat::DataMatrix);
    hints.setTryHarder(true);
    hints.setTryRotate(false);
    const ZXing::ImageView view(grey.constBits(), grey.width(), grey.height(), ZXing::ImageFormat::Lum,
                                int(grey.bytesPerLine()));
    const ZXing::Result result = ZXing::ReadBarcode(view, hints);
    if (!result.isValid())
        return std::nullopt;
    const ZXing::ByteArray& bytes = result.bytes();
    return QByteArray(reinterpret_cast<const char*>(bytes.data()), qsizetype(bytes.size()));
}

std::optional<QByteArray> readWithLibdmtx(const QImage& image, int timeoutMs) {
    if (image.isNull())
        return std::nullopt;
    QImage grey = image.convertToFormat(QImage::Format_Grayscale8);
    std::unique_ptr<DmtxImage, void (*)(DmtxImage*)> img(
        dmtxImageCreate(grey.bits(), grey.width(), grey.height(), DmtxPack8bppK),
        [](DmtxImage* p) { dmtxImageDestroy(&p); });
    if (!img)
        return std::nullopt;
    dmtxImageSetProp(img.get(), DmtxPropRowPadBytes, int(grey.bytesPerLine()) - grey.width());
    std::unique_ptr<DmtxDecode, void (*)(DmtxDecode*)> dec(dmtxDecodeCreate(img.get(), 1),
                                                           [](DmtxDecode* p) { dmtxDecodeDestroy(&p); });
    if (!dec)
        return std::nullopt;
    DmtxTime timeout = dmtxTimeAdd(dmtxTimeNow(), timeoutMs);
    // Regions that look like a code but do not decode are skipped until one does or time runs out.
    while (DmtxRegion* region = dmtxRegionFindNext(dec.get(), &timeout)) {
        DmtxMessage* message = dmtxDecodeMatrixRegion(dec.get(), region, DmtxUndefined);
        dmtxRegionDestroy(&region);
        if (message) {
            QByteArray bytes(reinterpret_cast<const char*>(message->output), message->outputIdx);
            dmtxMessageDestroy(&message);
            return bytes;
        }
    }
    return std::nullopt;
}

std::optional<QByteArray> readCode(const QImage& image, Symbology symbology, CodeReader reader) {
    if (reader == CodeReader::Libdmtx && symbology == Symbology::DataMatrix)
        return readWithLibdmtx(image);
    return readWithZxing(image, symbology);
}

} // namespace waymark
