#include "bounded_file.h"

#include <QFile>
#include <QFileInfo>

namespace waymark {

Result<QByteArray> readBoundedFile(const QString& path, qint64 maxBytes, const QString& what) {
    const QFileInfo info(path);
    if (!info.exists())
        return Error::io(path, QStringLiteral("does not exist"));
    if (!info.isFile())
        return Error::io(path, QStringLiteral("is not a regular file; expected %1").arg(what));
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return Error::io(path, QStringLiteral("cannot open: %1").arg(file.errorString()));
    QByteArray data = file.read(maxBytes + 1);
    if (data.size() > maxBytes)
        return Error{
            path, {}, QStringLiteral("is larger than %1 KiB; not %2").arg(maxBytes / 1024).arg(what), {}};
    if (file.error() != QFile::NoError)
        return Error::io(path, QStringLiteral("cannot read: %1").arg(file.errorString()));
    return data;
}

} // namespace waymark
