#pragma once

#include "model/doorplate_template.h"

#include <QWidget>

#include <functional>
#include <map>
#include <utility>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFontComboBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace waymark {

/// A form for every setting of a doorplate template. It never changes a template itself: each edit is
/// announced with edited(), which the designer turns into an undoable Document edit, and setTemplate()
/// shows what the document holds (after undo too).
class TemplateEditor : public QWidget {
    Q_OBJECT

public:
    explicit TemplateEditor(QWidget* parent = nullptr);

    /// Shows `t` without announcing anything.
    void setTemplate(const DoorplateTemplate& t);
    const DoorplateTemplate& shownTemplate() const { return m_template; }
    /// The folder a chosen logo is stored relative to (the project's).
    void setProjectFolder(const QString& folder) { m_projectFolder = folder; }

    /// The editor of one setting, for tests: "code width" -> its spin box.
    QWidget* field(const QString& what) const;

Q_SIGNALS:
    /// The template with one setting changed; `what` names it ("code width") so that repeated changes of
    /// the same setting merge into one undo step.
    void edited(const waymark::DoorplateTemplate& t, const QString& what);

private:
    QDoubleSpinBox* addLength(QFormLayout* form, const QString& label, const QString& what, double min,
                              double max, double DoorplateTemplate::*member);
    void change(const QString& what, const std::function<void(DoorplateTemplate&)>& apply);
    void showProblems();
    void chooseLogo();
    void chooseColour();

    DoorplateTemplate m_template;
    QString m_projectFolder;
    bool m_updating = false;
    std::map<QString, QWidget*> m_fields;
    std::vector<std::pair<double DoorplateTemplate::*, QDoubleSpinBox*>> m_lengths;
    QLineEdit* m_name = nullptr;
    QComboBox* m_symbology = nullptr;
    QComboBox* m_dataMatrixSize = nullptr;
    QComboBox* m_qrLevel = nullptr;
    QComboBox* m_dictionary = nullptr;
    QSpinBox* m_quietZone = nullptr;
    QComboBox* m_payload = nullptr;
    std::map<PlateField, QCheckBox*> m_shown;
    QFontComboBox* m_font = nullptr;
    QLineEdit* m_logo = nullptr;
    QPushButton* m_colour = nullptr;
    QLabel* m_problems = nullptr;
};

} // namespace waymark
