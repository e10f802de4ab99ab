#pragma once

#include "widgets/map_editor/selection_model.h"

#include <QAbstractTableModel>

#include <vector>

namespace waymark {

/// Every POI and every switching node placement of the project, one row each (a switching node not
/// placed anywhere gets one row without a map). Field edits update rows in place; additions and removals
/// re-list the rows.
class AnnotationsModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column { Kind, Name, Tag, Map, Floor, X, Y, Heading, ColumnCount };
    enum Role { RefKindRole = Qt::UserRole + 1, RefIdRole, MapIdRole };

    explicit AnnotationsModel(QObject* parent = nullptr);
    void setDocument(Document* document);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

    ObjectRef refAt(int row) const;
    QString mapIdAt(int row) const;
    /// Rows showing `ref` (several for a switching node placed on several maps).
    QList<int> rowsOf(const ObjectRef& ref) const;

private:
    struct Row {
        ObjectKind kind;
        QString id;
        QString mapId;
    };
    void relist();
    void onDocumentChanged(const Change& change);

    Document* m_document = nullptr;
    std::vector<Row> m_rows;
};

} // namespace waymark
