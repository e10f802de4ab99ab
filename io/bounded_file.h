#pragma once

#include "model/result.h"

#include <QByteArray>
#include <QFile>
#include <QString>

namespace waymark {

/// Opens `file` (not yet open) for reading when `path` is a regular file; an error naming the file when it
/// is not (a device, a pipe, a socket, a folder), does not exist or cannot be opened. The check is made on
/// what was opened, without blocking: opening a FIFO for reading would wait for a writer forever, and a
/// file swapped for a device between a check and the open is still refused.
/// `what` names the kind of file in the message ("a camera calibration").
Status openRegularFile(QFile& file, const QString& path, const QString& what);

/// The whole content of a regular file of at most `maxBytes`, or an error naming the file: not a
/// regular file, cannot be opened, or larger than the limit. The limit is checked while reading, not
/// only against the size the file system reports.
Result<QByteArray> readBoundedFile(const QString& path, qint64 maxBytes, const QString& what);

} // namespace waymark
