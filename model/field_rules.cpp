#include "field_rules.h"

#include <QRegularExpression>
#include <QUrl>

#include <cmath>

namespace waymark {

namespace {

std::optional<QString> outsideMap(const LocalMap* map, const Pose2D& pose) {
    if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta))
        return QStringLiteral("The pose must be a finite number.");
    if (!map || !map->grid || map->grid->cellAt({pose.x, pose.y}))
        return std::nullopt; // a map that is not loaded cannot be checked
    const OccupancyGrid& g = *map->grid;
    return QStringLiteral("(%1, %2) is outside map “%3” (%4 × %5 m).")
        .arg(pose.x, 0, 'f', 2)
        .arg(pose.y, 0, 'f', 2)
        .arg(map->name)
        .arg(g.width() * g.resolution(), 0, 'f', 1)
        .arg(g.height() * g.resolution(), 0, 'f', 1);
}

} // namespace

bool isValidEmail(const QString& text) {
    // The WHATWG HTML standard's expression for a valid e-mail address, verbatim.
    static const QRegularExpression email(
        QStringLiteral(R"(^[a-zA-Z0-9.!#$%&'*+/=?^_`{|}~-]+@[a-zA-Z0-9](?:[a-zA-Z0-9-]{0,61}[a-zA-Z0-9])?)"
                       R"((?:\.[a-zA-Z0-9](?:[a-zA-Z0-9-]{0,61}[a-zA-Z0-9])?)*$)"));
    return email.match(text).hasMatch();
}

bool isValidPhone(const QString& text) {
    static const QRegularExpression phone(QStringLiteral(R"(^\+?[0-9 ()./-]+(?:\s*(?:ext\.?|x)\s*[0-9]+)?$)"),
                                          QRegularExpression::CaseInsensitiveOption);
    static const QRegularExpression digit(QStringLiteral("[0-9]"));
    return phone.match(text.trimmed()).hasMatch() && text.count(digit) >= 3;
}

std::optional<QString> fieldProblem(const Project& project, ObjectKind kind, const QString& id,
                                    Property property, const QVariant& value) {
    const QString text = value.toString().trimmed();
    switch (property) {
    case Property::Name:
        if (text.isEmpty())
            return QStringLiteral("A name cannot be empty.");
        if (kind == ObjectKind::Poi)
            if (const Poi* other = project.poiByName(text); other && other->id != id)
                return QStringLiteral("“%1” is the name of another POI: POI names are unique.").arg(text);
        return std::nullopt;
    case Property::Email:
        if (!text.isEmpty() && !isValidEmail(text))
            return QStringLiteral("“%1” is not an e-mail address (name@hospital.example).").arg(text);
        return std::nullopt;
    case Property::Phone:
        if (!text.isEmpty() && !isValidPhone(text))
            return QStringLiteral(
                       "“%1” is not a phone number (digits, spaces, + - ( ) . /, as +45 3531 2000).")
                .arg(text);
        return std::nullopt;
    case Property::Url:
        if (!text.isEmpty()) {
            const QUrl url = QUrl::fromUserInput(text);
            if (!url.isValid() || url.host().isEmpty() || !url.host().contains(QLatin1Char('.')) ||
                text.contains(QLatin1Char(' ')))
                return QStringLiteral("“%1” is not a web address (https://hospital.example/ward).").arg(text);
        }
        return std::nullopt;
    case Property::Pose:
        if (kind == ObjectKind::Poi)
            if (const Poi* poi = project.find<Poi>(id))
                return outsideMap(project.find<LocalMap>(poi->mapId), value.value<Pose2D>());
        return std::nullopt;
    default:
        return std::nullopt;
    }
}

std::optional<QString> placementProblem(const Project& project, const QString& mapId, const Pose2D& pose) {
    return outsideMap(project.find<LocalMap>(mapId), pose);
}

} // namespace waymark
