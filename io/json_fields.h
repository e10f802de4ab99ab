#pragma once

#include "model/geometry.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QString>

#include <optional>

namespace waymark {

/// Reads typed fields of one JSON object and remembers the first problem with its field path
/// ("pois[3].pose"), so that a reader can check a whole object and report one precise error.
class JsonFields {
public:
    JsonFields(const QJsonObject& object, QString path, QString* firstError);

    QString string(const char* key); ///< required
    QString optionalString(const char* key, const QString& fallback = {});
    double number(const char* key);                        ///< required, finite
    std::optional<double> optionalNumber(const char* key); ///< absent or null -> nullopt
    int integer(const char* key);                          ///< required, whole
    std::optional<int> optionalInteger(const char* key);
    bool boolean(const char* key, bool fallback);
    /// [x, y, theta]
    Pose2D pose(const char* key);
    std::optional<Pose2D> optionalPose(const char* key);
    QJsonArray array(const char* key); ///< required
    QJsonArray optionalArray(const char* key);
    QJsonObject object(const char* key); ///< required

    /// True when the key is there and not null.
    bool has(const char* key) const { return present(key); }

    /// Records a problem of this object (not of a single field).
    void fail(const QString& message);
    QString fieldPath(const char* key) const;
    bool failed() const { return !m_error->isEmpty(); }

    /// The objects of an array field, each with its own path ("floors[2]"); a non-object is an error.
    template <class F> void forEachObject(const QJsonArray& array, const char* key, F&& f) {
        for (int i = 0; i < array.size() && !failed(); ++i) {
            const QString itemPath = QStringLiteral("%1[%2]").arg(fieldPath(key)).arg(i);
            if (!array.at(i).isObject()) {
                *m_error = QStringLiteral("%1: expected an object").arg(itemPath);
                return;
            }
            JsonFields item(array.at(i).toObject(), itemPath, m_error);
            f(item);
        }
    }

private:
    bool present(const char* key) const;
    void typeError(const char* key, const char* expected);

    QJsonObject m_object;
    QString m_path;
    QString* m_error;
};

QJsonArray poseToJson(const Pose2D& pose);

} // namespace waymark
