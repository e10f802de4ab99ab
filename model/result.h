#pragma once

#include <QString>
#include <QStringList>

#include <optional>
#include <utility>
#include <variant>

namespace waymark {

/// What went wrong reading, writing or checking something, and where.
struct Error {
    QString file;           ///< the offending file, empty when not about a file
    QString location;       ///< "line 12", "field maps[2].floor", "byte 4711", ...
    QString message;        ///< what was wrong, what was expected
    QStringList details;    ///< further problems of the same failure, one per line
    bool ioFailure = false; ///< the file could not be opened, read or written at all (not its content)

    /// An error opening, reading or writing `file`.
    static Error io(const QString& file, const QString& message);

    /// "file: location: message" with the empty parts left out, then the details.
    QString toString() const;
};

/// Empty when an operation succeeded.
using Status = std::optional<Error>;

/// Either a value or the Error that prevented it.
template <class T> class Result {
public:
    Result(T value)
        : m_value(std::move(value)) {}
    Result(Error error)
        : m_value(std::move(error)) {}

    bool ok() const { return m_value.index() == 0; }
    explicit operator bool() const { return ok(); }

    T& value() & { return std::get<0>(m_value); }
    const T& value() const& { return std::get<0>(m_value); }
    T&& value() && { return std::get<0>(std::move(m_value)); }
    const Error& error() const { return std::get<1>(m_value); }

private:
    std::variant<T, Error> m_value;
};

} // namespace waymark
