#include "link_status.h"

#include <QDateTime>

namespace waymark {

LinkStatus::LinkStatus(QString name, QObject* parent)
    : QObject(parent)
    , m_name(std::move(name)) {}

QString LinkStatus::name() const {
    std::lock_guard lock(m_mutex);
    return m_name;
}

void LinkStatus::setName(const QString& name) {
    {
        std::lock_guard lock(m_mutex);
        m_name = name;
    }
    touch();
}

void LinkStatus::setState(State state, const QString& detail) {
    {
        std::lock_guard lock(m_mutex);
        if (state == m_state && detail == m_detail)
            return;
        m_state = state;
        m_detail = detail;
    }
    touch();
}

LinkStatus::State LinkStatus::state() const {
    std::lock_guard lock(m_mutex);
    return m_state;
}

QString LinkStatus::detail() const {
    std::lock_guard lock(m_mutex);
    return m_detail;
}

void LinkStatus::report(const QString& key, const QString& message, const QString& hint) {
    {
        std::lock_guard lock(m_mutex);
        const qint64 now = QDateTime::currentMSecsSinceEpoch();
        auto it = std::find_if(m_problems.begin(), m_problems.end(),
                               [&](const Problem& p) { return p.key == key; });
        if (it != m_problems.end()) {
            it->message = message;
            it->hint = hint;
            ++it->count;
            it->lastMs = now;
        } else {
            if (m_problems.size() >= kMaxProblems)
                m_problems.removeFirst(); // the oldest kind of problem gives way
            m_problems.push_back({key, message, hint, 1, now});
        }
    }
    touch();
}

void LinkStatus::clearProblems() {
    {
        std::lock_guard lock(m_mutex);
        m_problems.clear();
    }
    touch();
}

QList<LinkStatus::Problem> LinkStatus::problems() const {
    std::lock_guard lock(m_mutex);
    return m_problems;
}

void LinkStatus::touch() {
    if (!m_dirty.exchange(true))
        Q_EMIT changed();
}

QString toString(LinkStatus::State state) {
    switch (state) {
    case LinkStatus::State::Idle:
        return QStringLiteral("idle");
    case LinkStatus::State::Connecting:
        return QStringLiteral("connecting");
    case LinkStatus::State::Connected:
        return QStringLiteral("connected");
    case LinkStatus::State::Reconnecting:
        return QStringLiteral("reconnecting");
    case LinkStatus::State::Error:
        return QStringLiteral("error");
    }
    return {};
}

} // namespace waymark
