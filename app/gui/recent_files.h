#pragma once

#include <QObject>
#include <QStringList>

class QMenu;

namespace waymark {

/// The recently opened projects, kept in QSettings, offered in a menu.
class RecentFiles : public QObject {
    Q_OBJECT

public:
    static constexpr int kMaxFiles = 10;

    explicit RecentFiles(QMenu* menu, QObject* parent = nullptr);

    void add(const QString& path);
    QStringList files() const;
    void clear();

Q_SIGNALS:
    void openRequested(const QString& path);

private:
    void rebuildMenu();

    QMenu* m_menu;
};

} // namespace waymark
