#include "autosaver.h"

#include "project_session.h"

#include "io/project_file.h"
#include "model/document.h"

#include <QFile>
#include <QTimer>

namespace waymark {

Autosaver::Autosaver(QObject* parent)
    : QObject(parent)
    , m_timer(new QTimer(this)) {
    m_timer->setInterval(2 * 60 * 1000);
    connect(m_timer, &QTimer::timeout, this, &Autosaver::saveNow);
    m_timer->start();
}

void Autosaver::setDocument(Document* document) {
    m_document = document;
    m_savedIndex = document ? document->undoStack()->cleanIndex() : -1;
    m_lastPath.clear();
}

void Autosaver::setInterval(int milliseconds) {
    m_timer->setInterval(milliseconds);
}

int Autosaver::interval() const {
    return m_timer->interval();
}

bool Autosaver::saveNow() {
    if (!m_document || !m_document->isModified() || m_document->undoStack()->index() == m_savedIndex)
        return false;
    const QString path = autosavePath(m_document->filePath());
    if (Status s = writeProjectFile(path, m_document->project())) {
        Q_EMIT failed(s->toString());
        return false;
    }
    m_savedIndex = m_document->undoStack()->index();
    m_lastPath = path;
    Q_EMIT autosaved(path);
    return true;
}

void Autosaver::discard() {
    if (m_document)
        QFile::remove(autosavePath(m_document->filePath()));
    if (!m_lastPath.isEmpty())
        QFile::remove(m_lastPath);
    m_lastPath.clear();
}

} // namespace waymark
