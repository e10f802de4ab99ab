#include "vcard.h"

#include <QRegularExpression>

#include <optional>

namespace waymark {

namespace {

const QString kCrLf = QStringLiteral("\r\n");

// RFC 2426 §3: these carry structured values whose components are separated by ';'.
bool isStructured(const QString& name) {
    return name == QLatin1String("N") || name == QLatin1String("ADR") || name == QLatin1String("ORG");
}

// Value type uri (RFC 2426 §5.8.3): written and read verbatim, not text-escaped.
bool isUri(const QString& name) {
    return name == QLatin1String("URL");
}

QString quoteParamValue(const QString& value) {
    if (value.contains(QLatin1Char(':')) || value.contains(QLatin1Char(';')) ||
        value.contains(QLatin1Char(',')))
        return QLatin1Char('"') + value + QLatin1Char('"');
    return value;
}

/// Splits at `separator` where it is not escaped by a backslash; the parts stay escaped.
QStringList splitUnescaped(const QString& text, QChar separator) {
    QStringList parts;
    QString current;
    for (qsizetype i = 0; i < text.size(); ++i) {
        const QChar c = text.at(i);
        if (c == QLatin1Char('\\') && i + 1 < text.size()) {
            current += c;
            current += text.at(++i);
        } else if (c == separator) {
            parts << current;
            current.clear();
        } else {
            current += c;
        }
    }
    parts << current;
    return parts;
}

/// Splits "NAME;P=a,b;Q="x:y"" into the name and its parameters; quoted values may contain : ; ,
std::optional<QString> parseNameAndParams(const QString& head, VCardProperty& property) {
    QStringList segments;
    QString current;
    bool quoted = false;
    for (const QChar c : head) {
        if (c == QLatin1Char('"'))
            quoted = !quoted;
        if (c == QLatin1Char(';') && !quoted) {
            segments << current;
            current.clear();
        } else {
            current += c;
        }
    }
    if (quoted)
        return QStringLiteral("unterminated quoted parameter value");
    segments << current;

    QString name = segments.takeFirst().trimmed().toUpper();
    if (const qsizetype dot = name.lastIndexOf(QLatin1Char('.')); dot >= 0)
        name = name.mid(dot + 1); // group prefix, as in "item1.TEL"
    if (name.isEmpty())
        return QStringLiteral("expected a property name before ':'");
    property.name = name;
    for (const QString& segment : segments) {
        const qsizetype eq = segment.indexOf(QLatin1Char('='));
        // vCard 2.1 style bare parameters ("TEL;WORK:") are read as TYPE values.
        const QString key = eq < 0 ? QStringLiteral("TYPE") : segment.left(eq).trimmed().toUpper();
        // RFC 2426 §4: a parameter name is letters, digits and '-'; anything else (a quote) could not be
        // written back readably.
        static const QRegularExpression kParamName(QStringLiteral("^[A-Z0-9-]+$"));
        if (!kParamName.match(key).hasMatch())
            return QStringLiteral("parameter name “%1” is not letters, digits and '-'").arg(key);
        QStringList values;
        QString value;
        quoted = false;
        for (const QChar c : eq < 0 ? segment : segment.mid(eq + 1)) {
            if (c == QLatin1Char('"'))
                quoted = !quoted;
            else if (c == QLatin1Char(',') && !quoted) {
                values << value;
                value.clear();
            } else {
                value += c;
            }
        }
        values << value;
        property.params.emplace_back(key, values);
    }
    return std::nullopt;
}

/// RFC 2425 §5.8.1 (vCard 3.0's line rule): a content line longer than 75 octets is folded into
/// physical lines of at most 75 octets (CRLF, then a space that belongs to no value), between characters
/// -- never inside a UTF-8 sequence or a surrogate pair.
QString folded(const QString& line) {
    constexpr int kMaxOctets = 75;
    QString out;
    out.reserve(line.size() + line.size() / 24);
    int octets = 0;
    for (qsizetype i = 0; i < line.size();) {
        const bool pair =
            line.at(i).isHighSurrogate() && i + 1 < line.size() && line.at(i + 1).isLowSurrogate();
        const char32_t cp = pair ? QChar::surrogateToUcs4(line.at(i), line.at(i + 1)) : line.at(i).unicode();
        const int n = cp < 0x80 ? 1 : cp < 0x800 ? 2 : cp < 0x10000 ? 3 : 4; // a lone surrogate: U+FFFD
        if (octets + n > kMaxOctets) {
            out += kCrLf + QLatin1Char(' ');
            octets = 1;
        }
        out += line.mid(i, pair ? 2 : 1);
        octets += n;
        i += pair ? 2 : 1;
    }
    return out;
}

} // namespace

const VCardProperty* VCard::find(const QString& name) const {
    for (const VCardProperty& p : properties)
        if (p.name.compare(name, Qt::CaseInsensitive) == 0)
            return &p;
    return nullptr;
}

void VCard::add(QString name, QStringList values, std::vector<std::pair<QString, QStringList>> params) {
    properties.push_back(VCardProperty{std::move(name), std::move(params), std::move(values)});
}

QString escapeVCardText(const QString& text) {
    QString out;
    out.reserve(text.size() + 8);
    for (qsizetype i = 0; i < text.size(); ++i) {
        const QChar c = text.at(i);
        if (c == QLatin1Char('\\') || c == QLatin1Char(',') || c == QLatin1Char(';')) {
            out += QLatin1Char('\\');
            out += c;
        } else if (c == QLatin1Char('\r')) {
            out += QStringLiteral("\\n");
            if (i + 1 < text.size() && text.at(i + 1) == QLatin1Char('\n'))
                ++i; // CRLF is one line break
        } else if (c == QLatin1Char('\n')) {
            out += QStringLiteral("\\n");
        } else {
            out += c;
        }
    }
    return out;
}

QString unescapeVCardText(const QString& text) {
    QString out;
    out.reserve(text.size());
    for (qsizetype i = 0; i < text.size(); ++i) {
        const QChar c = text.at(i);
        if (c != QLatin1Char('\\') || i + 1 == text.size()) {
            out += c;
            continue;
        }
        const QChar next = text.at(++i);
        out += (next == QLatin1Char('n') || next == QLatin1Char('N')) ? QChar(QLatin1Char('\n')) : next;
    }
    return out;
}

QString toVCardText(const VCard& card) {
    QString text = QStringLiteral("BEGIN:VCARD") + kCrLf + QStringLiteral("VERSION:3.0") + kCrLf;
    for (const VCardProperty& p : card.properties) {
        QString line = p.name;
        for (const auto& [key, values] : p.params) {
            QStringList quoted;
            for (const QString& v : values)
                quoted << quoteParamValue(v);
            line += QLatin1Char(';') + key + QLatin1Char('=') + quoted.join(QLatin1Char(','));
        }
        line += QLatin1Char(':');
        if (isUri(p.name)) {
            // A line break would end the property; a URI carries it percent-encoded.
            line += p.values.join(QString())
                        .replace(QLatin1Char('\r'), QStringLiteral("%0D"))
                        .replace(QLatin1Char('\n'), QStringLiteral("%0A"));
        } else {
            QStringList escaped;
            for (const QString& v : p.values)
                escaped << escapeVCardText(v);
            line += escaped.join(QLatin1Char(';'));
        }
        text += folded(line) + kCrLf;
    }
    return text + QStringLiteral("END:VCARD") + kCrLf;
}

Result<VCard> parseVCard(const QString& text) {
    // Logical lines with the physical line number each starts on; folded continuations are appended.
    std::vector<std::pair<int, QString>> lines;
    const QStringList physical = QString(text).replace(kCrLf, QStringLiteral("\n")).split(QLatin1Char('\n'));
    for (int i = 0; i < physical.size(); ++i) {
        const QString& line = physical.at(i);
        if (!line.isEmpty() && (line.at(0) == QLatin1Char(' ') || line.at(0) == QLatin1Char('\t')) &&
            !lines.empty())
            lines.back().second += line.mid(1);
        else
            lines.emplace_back(i + 1, line);
    }
    while (!lines.empty() && lines.back().second.trimmed().isEmpty())
        lines.pop_back();

    auto error = [](int line, const QString& message) {
        return Error{{}, QStringLiteral("line %1").arg(line), message, {}};
    };
    if (lines.empty() ||
        lines.front().second.trimmed().compare(QLatin1String("BEGIN:VCARD"), Qt::CaseInsensitive) != 0)
        return error(lines.empty() ? 1 : lines.front().first, QStringLiteral("expected BEGIN:VCARD"));

    VCard card;
    bool versionSeen = false;
    for (std::size_t i = 1; i < lines.size(); ++i) {
        const auto& [lineNumber, line] = lines[i];
        if (line.trimmed().isEmpty())
            continue;
        if (line.trimmed().compare(QLatin1String("END:VCARD"), Qt::CaseInsensitive) == 0) {
            if (i + 1 != lines.size())
                return error(lines[i + 1].first, QStringLiteral("text after END:VCARD"));
            if (!versionSeen)
                return error(lineNumber, QStringLiteral("missing VERSION:3.0"));
            return card;
        }
        // The first ':' outside a quoted parameter value ends the name and parameters.
        qsizetype colon = -1;
        bool quoted = false;
        for (qsizetype k = 0; k < line.size() && colon < 0; ++k) {
            if (line.at(k) == QLatin1Char('"'))
                quoted = !quoted;
            else if (line.at(k) == QLatin1Char(':') && !quoted)
                colon = k;
        }
        if (colon < 0)
            return error(lineNumber, QStringLiteral("expected NAME:value"));
        VCardProperty property;
        if (auto problem = parseNameAndParams(line.left(colon), property))
            return error(lineNumber, *problem);
        const QString raw = line.mid(colon + 1);
        if (property.name == QLatin1String("VERSION")) {
            if (raw.trimmed() != QLatin1String("3.0"))
                return error(
                    lineNumber,
                    QStringLiteral("vCard version %1 is not supported (expected 3.0)").arg(raw.trimmed()));
            versionSeen = true;
            continue;
        }
        if (property.name == QLatin1String("BEGIN"))
            return error(lineNumber, QStringLiteral("nested BEGIN inside a vCard"));
        if (isUri(property.name)) {
            property.values << raw;
        } else if (isStructured(property.name)) {
            for (const QString& part : splitUnescaped(raw, QLatin1Char(';')))
                property.values << unescapeVCardText(part);
        } else {
            property.values << unescapeVCardText(raw);
        }
        card.properties.push_back(std::move(property));
    }
    return error(lines.back().first, QStringLiteral("missing END:VCARD"));
}

} // namespace waymark
