#pragma once

#include "result.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace waymark {

/// One content line of a vCard: `NAME;PARAM=a,b:value`. `values` are the value's components, already
/// unescaped: one for a text property, several for a structured one (N, ORG, ADR split at ';').
struct VCardProperty {
    QString name; ///< upper case, without a group prefix
    std::vector<std::pair<QString, QStringList>> params;
    QStringList values;

    /// The first component, or the whole value of a single-valued property.
    QString value() const { return values.value(0); }
    friend bool operator==(const VCardProperty&, const VCardProperty&) = default;
};

/// A vCard 3.0 (RFC 2426): the properties between BEGIN:VCARD and END:VCARD, in order, without
/// BEGIN, VERSION and END themselves.
struct VCard {
    std::vector<VCardProperty> properties;

    /// The first property called `name` (case-insensitive), or null.
    const VCardProperty* find(const QString& name) const;
    void add(QString name, QStringList values, std::vector<std::pair<QString, QStringList>> params = {});

    friend bool operator==(const VCard&, const VCard&) = default;
};

/// RFC 2426 §4 text escaping: backslash, comma and semicolon get a backslash, a line break becomes "\n".
QString escapeVCardText(const QString& text);
/// The inverse of escapeVCardText; "\N" is accepted as a line break too.
QString unescapeVCardText(const QString& text);

/// The vCard as text: CRLF line ends, lines longer than 75 octets (UTF-8) folded as RFC 2425 §5.8.1
/// says (CRLF + space, between characters), text values escaped. Properties of type uri (URL) are
/// written verbatim.
QString toVCardText(const VCard& card);

/// Parses one vCard 3.0. Unfolds lines (CRLF or LF followed by a space or tab), accepts LF line ends,
/// ignores group prefixes ("item1.TEL"). Errors name the line.
Result<VCard> parseVCard(const QString& text);

} // namespace waymark
