#pragma once

#include "io/doorplate.h"
#include "io/doorplate_sheet.h"

#include <QWidget>

#include <vector>

namespace waymark {

/// A plate, or a page of plates, drawn by the renderer the printout uses, at true size times a zoom, with
/// millimetre rulers along the top and the left edge.
class PlatePreview : public QWidget {
    Q_OBJECT

public:
    explicit PlatePreview(QWidget* parent = nullptr);

    /// One plate; the preview keeps a copy.
    void showPlate(const Doorplate& plate);
    /// One page of a sheet: the plates in its slots (copied).
    void showSheet(const SheetLayout& layout, const std::vector<const Doorplate*>& plates);
    void clear(const QString& message);

    /// 1.0 draws a millimetre as a millimetre on this screen.
    void setZoom(double zoom);
    double zoom() const { return m_zoom; }
    void setShowQuietZone(bool show);

    /// Screen pixels per millimetre at zoom 1: from the screen's physical resolution when it reports a
    /// plausible one, else from its logical DPI.
    double pixelsPerMm() const;
    /// The area shown, in millimetres.
    QSizeF contentMm() const;

    QSize sizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    void contentChanged();

    enum class Mode { Empty, Plate, Sheet };
    Mode m_mode = Mode::Empty;
    std::vector<Doorplate> m_plates;
    SheetLayout m_layout;
    QString m_message;
    double m_zoom = 1.0;
    bool m_showQuietZone = false;
};

} // namespace waymark
