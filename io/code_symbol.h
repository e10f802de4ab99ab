#pragma once

#include "model/doorplate_template.h"
#include "model/result.h"

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <vector>

namespace waymark {

/// A 2D code as a matrix of modules, row 0 at the top, without quiet zone: what every output draws.
struct SymbolMatrix {
    int rows = 0;
    int cols = 0;
    std::vector<std::uint8_t> modules; ///< rows × cols, row-major; 1 = dark
    QString description;               ///< "Data Matrix 52×52", "QR 9-M", "ArUco 4x4_50 #12"

    bool dark(int row, int col) const { return modules[std::size_t(row) * std::size_t(cols) + col] != 0; }
    bool isNull() const { return rows == 0 || cols == 0; }
};

/// Data Matrix ECC 200 through libdmtx: the smallest square or rectangular symbol the data fits in, or
/// the fixed size asked for. The data are encoded as they are (a UTF-8 payload stays UTF-8). Fails with
/// the limit when the data do not fit.
Result<SymbolMatrix> encodeDataMatrix(const QByteArray& data, const DataMatrixSize& size = {});

/// QR Code through libqrencode, 8-bit mode, the smallest version (1-40) that fits at this level.
Result<SymbolMatrix> encodeQr(const QByteArray& data, QrErrorCorrection level = QrErrorCorrection::Medium);

/// "Data Matrix 144×144 (1558 data codewords, at most 1556 bytes)": the largest symbol of a mode.
QString largestSymbolLimit(Symbology symbology, const DataMatrixSize& size, QrErrorCorrection level);

} // namespace waymark
