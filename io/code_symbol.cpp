#include "code_symbol.h"

#include <dmtx.h>
#include <qrencode.h>

#include <memory>

namespace waymark {

namespace {

struct DmtxEncodeDeleter {
    void operator()(DmtxEncode* e) const { dmtxEncodeDestroy(&e); }
};

int dmtxSizeRequest(const DataMatrixSize& size) {
    switch (size.mode) {
    case DataMatrixSize::Mode::SmallestSquare:
        return DmtxSymbolSquareAuto;
    case DataMatrixSize::Mode::SmallestRectangle:
        return DmtxSymbolRectAuto;
    case DataMatrixSize::Mode::Fixed:
        return getSizeIdxFromSymbolDimension(size.rows, size.cols);
    }
    return DmtxSymbolSquareAuto;
}

int dataCodewords(int sizeIdx) {
    return dmtxGetSymbolAttribute(DmtxSymAttribSymbolDataWords, sizeIdx);
}

// libdmtx's "best" encodation (a mix of ASCII, C40, Text, X12, EDIFACT and Base 256 chosen to minimise
// the codewords) first; plain ASCII when it fails, which it does on a few inputs at the end of a
// symbol. Either way the result is decoded again before anything is printed.
std::unique_ptr<DmtxEncode, DmtxEncodeDeleter> encodeWith(int scheme, int sizeRequest,
                                                          const QByteArray& data) {
    std::unique_ptr<DmtxEncode, DmtxEncodeDeleter> enc(dmtxEncodeCreate());
    dmtxEncodeSetProp(enc.get(), DmtxPropScheme, scheme);
    dmtxEncodeSetProp(enc.get(), DmtxPropSizeRequest, sizeRequest);
    dmtxEncodeSetProp(enc.get(), DmtxPropModuleSize, 1);
    dmtxEncodeSetProp(enc.get(), DmtxPropMarginSize, 0);
    QByteArray copy = data; // libdmtx takes a non-const pointer
    if (dmtxEncodeDataMatrix(enc.get(), int(copy.size()), reinterpret_cast<unsigned char*>(copy.data())) ==
        DmtxFail)
        return nullptr;
    return enc;
}

} // namespace

Result<SymbolMatrix> encodeDataMatrix(const QByteArray& data, const DataMatrixSize& size) {
    const int request = dmtxSizeRequest(size);
    if (request == DmtxUndefined)
        return Error{{}, {}, QStringLiteral("%1 is not a Data Matrix ECC 200 size").arg(size.toString()), {}};
    auto enc = encodeWith(DmtxSchemeAutoBest, request, data);
    if (!enc)
        enc = encodeWith(DmtxSchemeAscii, request, data);
    if (!enc) {
        if (size.mode == DataMatrixSize::Mode::Fixed) {
            QString hint;
            if (auto square = encodeWith(DmtxSchemeAutoBest, DmtxSymbolSquareAuto, data))
                hint = QStringLiteral("; the smallest square symbol that holds them is %1×%2")
                           .arg(square->region.symbolRows)
                           .arg(square->region.symbolCols);
            return Error{{},
                         {},
                         QStringLiteral("%1 bytes do not fit a %2×%3 Data Matrix (%4 data codewords)%5")
                             .arg(data.size())
                             .arg(size.rows)
                             .arg(size.cols)
                             .arg(dataCodewords(request))
                             .arg(hint),
                         {}};
        }
        return Error{{},
                     {},
                     QStringLiteral("%1 bytes do not fit the largest %2")
                         .arg(data.size())
                         .arg(largestSymbolLimit(Symbology::DataMatrix, size, QrErrorCorrection::Medium)),
                     {}};
    }
    const DmtxRegion& region = enc->region;
    SymbolMatrix m;
    m.rows = region.symbolRows;
    m.cols = region.symbolCols;
    m.modules.resize(std::size_t(m.rows) * std::size_t(m.cols));
    // libdmtx counts symbol rows from the bottom (row 0 holds the solid finder edge).
    for (int r = 0; r < m.rows; ++r)
        for (int c = 0; c < m.cols; ++c)
            m.modules[std::size_t(r) * std::size_t(m.cols) + c] =
                (dmtxSymbolModuleStatus(enc->message, region.sizeIdx, m.rows - 1 - r, c) & DmtxModuleOnRGB)
                    ? 1
                    : 0;
    m.description = QStringLiteral("Data Matrix %1×%2").arg(m.rows).arg(m.cols);
    return m;
}

Result<SymbolMatrix> encodeQr(const QByteArray& data, QrErrorCorrection level) {
    static constexpr QRecLevel levels[] = {QR_ECLEVEL_L, QR_ECLEVEL_M, QR_ECLEVEL_Q, QR_ECLEVEL_H};
    QRcode* code = QRcode_encodeData(
        int(data.size()), reinterpret_cast<const unsigned char*>(data.constData()), 0, levels[int(level)]);
    if (!code)
        return Error{{},
                     {},
                     QStringLiteral("%1 bytes do not fit the largest %2")
                         .arg(data.size())
                         .arg(largestSymbolLimit(Symbology::Qr, {}, level)),
                     {}};
    SymbolMatrix m;
    m.rows = m.cols = code->width;
    m.modules.resize(std::size_t(code->width) * std::size_t(code->width));
    for (std::size_t i = 0; i < m.modules.size(); ++i)
        m.modules[i] = code->data[i] & 1; // bit 0: dark module
    m.description = QStringLiteral("QR %1-%2").arg(code->version).arg(toString(level));
    QRcode_free(code);
    return m;
}

QString largestSymbolLimit(Symbology symbology, const DataMatrixSize& size, QrErrorCorrection level) {
    if (symbology == Symbology::Qr) {
        static constexpr int bytes[] = {2953, 2331, 1663, 1273}; // version 40, 8-bit mode, L M Q H
        return QStringLiteral("QR Code, version 40-%1 (at most %2 bytes)")
            .arg(toString(level))
            .arg(bytes[int(level)]);
    }
    if (size.mode == DataMatrixSize::Mode::SmallestRectangle)
        return QStringLiteral("rectangular Data Matrix, 16×48 (%1 data codewords, at most %2 bytes)")
            .arg(dataCodewords(DmtxSymbol16x48))
            .arg(dataCodewords(DmtxSymbol16x48) - 2);
    // Binary data go in Base 256, which takes a latch and a length codeword (checked in the tests).
    return QStringLiteral("Data Matrix, 144×144 (%1 data codewords, at most %2 bytes)")
        .arg(dataCodewords(DmtxSymbol144x144))
        .arg(dataCodewords(DmtxSymbol144x144) - 2);
}

} // namespace waymark
