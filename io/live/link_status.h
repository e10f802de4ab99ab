#pragma once

#include <QList>
#include <QObject>
#include <QString>

#include <atomic>
#include <mutex>

namespace waymark {

/// The state of one transport as a model object: what it is doing, and the problems it met, kept by key
/// (one entry per kind of problem and robot, with a count) with a hint for whoever can fix them.
/// Thread-safe; `changed` is emitted once per batch of updates (see markSeen), never per message.
class LinkStatus : public QObject {
    Q_OBJECT

public:
    enum class State { Idle, Connecting, Connected, Reconnecting, Error };

    struct Problem {
        QString key;
        QString message;
        QString hint;
        qint64 count = 0;
        qint64 lastMs = 0;
    };

    static constexpr int kMaxProblems = 200;

    explicit LinkStatus(QString name, QObject* parent = nullptr);

    QString name() const;
    void setName(const QString& name);
    void setState(State state, const QString& detail = {});
    State state() const;
    QString detail() const;

    void report(const QString& key, const QString& message, const QString& hint);
    void clearProblems();
    QList<Problem> problems() const;

    void markSeen() { m_dirty.store(false); }

Q_SIGNALS:
    void changed();

private:
    void touch();

    mutable std::mutex m_mutex;
    QString m_name;
    State m_state = State::Idle;
    QString m_detail;
    QList<Problem> m_problems;
    std::atomic<bool> m_dirty{false};
};

QString toString(LinkStatus::State state);

} // namespace waymark
