#include "bounded_file.h"

#include <QFileInfo>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace waymark {

namespace {

/// Up to `maxBytes` of the file, read in chunks: QIODevice::read(n) allocates n bytes before reading,
/// so one call with a reader's limit (256 MiB for an image list) cost that much for every small file.
QByteArray readAtMost(QFile& file, qint64 maxBytes) {
    QByteArray data;
    char chunk[64 * 1024];
    while (data.size() < maxBytes) {
        const qint64 n = file.read(chunk, std::min<qint64>(qint64(sizeof chunk), maxBytes - data.size()));
        if (n <= 0)
            break;
        data.append(chunk, qsizetype(n));
    }
    return data;
}

} // namespace

Status openRegularFile(QFile& file, const QString& path, const QString& what) {
    const QFileInfo info(path);
    if (!info.exists())
        return Error::io(path, QStringLiteral("does not exist"));
    // O_NONBLOCK: a FIFO opens at once instead of waiting for a writer; the descriptor is then checked.
    const int fd = ::open(QFile::encodeName(path).constData(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        return Error::io(path,
                         QStringLiteral("cannot open: %1").arg(QString::fromLocal8Bit(std::strerror(errno))));
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        return Error::io(path, QStringLiteral("is not a regular file; expected %1").arg(what));
    }
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags >= 0)
        ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    if (!file.open(fd, QIODevice::ReadOnly, QFileDevice::AutoCloseHandle)) {
        ::close(fd);
        return Error::io(path, QStringLiteral("cannot open: %1").arg(file.errorString()));
    }
    return std::nullopt;
}

Result<QByteArray> readBoundedFile(const QString& path, qint64 maxBytes, const QString& what) {
    QFile file;
    if (Status s = openRegularFile(file, path, what))
        return *s;
    QByteArray data = readAtMost(file, maxBytes + 1);
    if (data.size() > maxBytes) {
        const QString limit = maxBytes % (qint64(1) << 20) == 0
                                  ? QStringLiteral("%1 MiB").arg(maxBytes >> 20)
                                  : QStringLiteral("%1 KiB").arg(maxBytes / 1024);
        return Error{path, {}, QStringLiteral("is larger than %1; not %2").arg(limit, what), {}};
    }
    if (file.error() != QFile::NoError)
        return Error::io(path, QStringLiteral("cannot read: %1").arg(file.errorString()));
    return data;
}

} // namespace waymark
