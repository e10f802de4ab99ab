#pragma once

#include "model/result.h"

#include <QByteArray>
#include <QString>

namespace waymark {

/// The whole content of a regular file of at most `maxBytes`, or an error naming the file: not a
/// regular file (a device, a pipe, a folder), cannot be opened, or larger than the limit. The limit is
/// checked while reading, not only against the size the file system reports.
/// `what` names the kind of file in the message ("a camera calibration").
Result<QByteArray> readBoundedFile(const QString& path, qint64 maxBytes, const QString& what);

} // namespace waymark
