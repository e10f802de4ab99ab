#pragma once

#include "add_switching_node_tool.h"

#include <QDialog>

class QComboBox;
class QLabel;
class QRadioButton;
class QSpinBox;

namespace waymark {

/// Asks which tag a new switching node placement on a map carries: a new id (the next free one is
/// proposed) or a tag already placed on other maps, showing where each tag is placed.
class TagIdDialog : public QDialog {
    Q_OBJECT

public:
    TagIdDialog(const Project& project, const QString& mapId, QWidget* parent = nullptr);

    TagChoice choice() const;

    /// A TagChooser: runs the dialog modally.
    static std::optional<TagChoice> choose(QWidget* parent, const Project& project, const QString& mapId);

private:
    void updateInfo();

    const Project& m_project;
    QString m_mapId;
    QRadioButton* m_newTag;
    QRadioButton* m_existingTag;
    QSpinBox* m_tagId;
    QComboBox* m_existing;
    QLabel* m_info;
};

} // namespace waymark
