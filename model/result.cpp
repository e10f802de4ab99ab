#include "result.h"

namespace waymark {

Error Error::io(const QString& file, const QString& message) {
    Error e{file, {}, message, {}};
    e.ioFailure = true;
    return e;
}

QString Error::toString() const {
    QStringList parts;
    if (!file.isEmpty())
        parts << file;
    if (!location.isEmpty())
        parts << location;
    parts << message;
    QString text = parts.join(QStringLiteral(": "));
    for (const QString& d : details)
        text += QStringLiteral("\n  ") + d;
    return text;
}

} // namespace waymark
