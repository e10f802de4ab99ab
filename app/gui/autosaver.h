#pragma once

#include <QObject>
#include <QPointer>

class QTimer;

namespace waymark {

class Document;

/// Every few minutes, writes a document with unsaved changes to a side file (see autosavePath), so a
/// crash loses at most that much work. The side file goes away when the document is saved or closed.
class Autosaver : public QObject {
    Q_OBJECT

public:
    explicit Autosaver(QObject* parent = nullptr);

    void setDocument(Document* document);
    void setInterval(int milliseconds);
    int interval() const;
    /// Writes the side file now if there are unsaved changes since the last one; returns whether it wrote.
    bool saveNow();
    /// Removes the side file (clean close).
    void discard();

Q_SIGNALS:
    void autosaved(const QString& path);
    void failed(const QString& message);

private:
    QPointer<Document> m_document;
    QTimer* m_timer;
    int m_savedIndex = -1;
    QString m_lastPath;
};

} // namespace waymark
