#pragma once

#include <QIcon>
#include <QKeySequence>
#include <QObject>
#include <QPoint>

class QKeyEvent;
class QMouseEvent;

namespace waymark {

class AnnotationItem;
class MapView;

/// An editing tool: turns mouse and key input on a MapView into document commands. Tools never change
/// the model themselves (they push commands through the Document) and may move items only as a preview.
class AbstractTool : public QObject {
    Q_OBJECT

public:
    AbstractTool(const QString& name, const QKeySequence& shortcut, QObject* parent = nullptr);

    const QString& name() const { return m_name; }
    const QKeySequence& shortcut() const { return m_shortcut; }
    virtual QIcon icon() const = 0;
    virtual QString statusTip() const = 0;
    virtual Qt::CursorShape cursor() const { return Qt::ArrowCursor; }

    virtual void activate(MapView* view);
    virtual void deactivate(MapView* view);
    virtual void mousePressed(MapView* view, QMouseEvent* event);
    virtual void mouseMoved(MapView* view, QMouseEvent* event);
    virtual void mouseReleased(MapView* view, QMouseEvent* event);
    /// Returns true when the tool used the key.
    virtual bool keyPressed(MapView* view, QKeyEvent* event);

Q_SIGNALS:
    void statusMessage(const QString& message);

protected:
    /// The annotation under a viewport position (topmost), if any.
    static AnnotationItem* annotationAt(MapView* view, const QPoint& viewPos);
    /// The highlighted annotation whose heading handle is under a viewport position, if any.
    static AnnotationItem* handleAt(MapView* view, const QPoint& viewPos);

private:
    QString m_name;
    QKeySequence m_shortcut;
};

} // namespace waymark
