#include "properties_dock.h"

#include "pose_editor.h"

#include "model/field_rules.h"

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QVBoxLayout>

namespace waymark {

namespace {

bool isText(Property p) {
    switch (p) {
    case Property::Name:
    case Property::Department:
    case Property::Room:
    case Property::Phone:
    case Property::Email:
    case Property::Url:
    case Property::Hours:
    case Property::Description:
    case Property::SourcePath:
        return true;
    default:
        return false;
    }
}

} // namespace

PropertiesDock::PropertiesDock(SelectionModel* selection, QWidget* parent)
    : QDockWidget(QStringLiteral("Properties"), parent)
    , m_selection(selection) {
    setObjectName(QStringLiteral("PropertiesDock"));
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_body = new QWidget;
    m_bodyLayout = new QVBoxLayout(m_body);
    scroll->setWidget(m_body);
    setWidget(scroll);
    connect(m_selection, &SelectionModel::shownChanged, this, &PropertiesDock::rebuild);
    rebuild();
}

void PropertiesDock::setDocument(Document* document) {
    if (m_document)
        disconnect(m_document, nullptr, this, nullptr);
    m_document = document;
    if (m_document)
        connect(m_document, &Document::changed, this, &PropertiesDock::onDocumentChanged);
    rebuild();
}

void PropertiesDock::onDocumentChanged(const Change& change) {
    if (!m_shown)
        return;
    const bool aboutShown = change.kind == m_shown->kind && change.id == m_shown->id;
    // Choices in the combo boxes (floors, maps) and the placement list change the form itself.
    const bool listsChanged =
        ((change.kind == ObjectKind::Floor || change.kind == ObjectKind::Map) &&
         (change.type != Change::Type::Modified || change.property == Property::Name)) ||
        change.type == Change::Type::ScheduleChanged;
    if ((aboutShown && change.type == Change::Type::PlacementChanged) || listsChanged)
        rebuild();
    else if (aboutShown)
        refreshValues();
}

void PropertiesDock::rebuild() {
    // Deleted later: a rebuild may be triggered from inside one of the editors' signals.
    QLayoutItem* child;
    while ((child = m_bodyLayout->takeAt(0))) {
        if (child->widget())
            child->widget()->deleteLater();
        delete child;
    }
    m_editors.clear();
    m_placementEditors.clear();
    m_shown = m_selection->shown();
    const Project* project = m_document ? &m_document->project() : nullptr;
    if (!project || !m_shown || !project->contains(m_shown->kind, m_shown->id)) {
        auto* hint =
            new QLabel(QStringLiteral("Select a POI, a switching node, a map or a floor to edit it."));
        hint->setWordWrap(true);
        hint->setEnabled(false);
        m_bodyLayout->addWidget(hint);
        m_bodyLayout->addStretch();
        m_shown.reset();
        return;
    }

    m_title = new QLabel;
    QFont bold = m_title->font();
    bold.setBold(true);
    m_title->setFont(bold);
    m_bodyLayout->addWidget(m_title);
    auto* formHolder = new QWidget;
    auto* form = new QFormLayout(formHolder);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows); // a narrow dock puts a field under its label
    for (Property p : propertiesOf(m_shown->kind))
        if (QWidget* e = createEditor(p)) {
            m_editors.insert(int(p), e);
            form->addRow(displayName(p), e);
        }
    m_bodyLayout->addWidget(formHolder);

    if (m_shown->kind == ObjectKind::SwitchingNode) {
        const SwitchingNode* node = project->find<SwitchingNode>(m_shown->id);
        auto* box = new QGroupBox(QStringLiteral("Placements (pose of the tag on each map)"));
        auto* placements = new QFormLayout(box);
        placements->setRowWrapPolicy(QFormLayout::WrapLongRows);
        for (auto it = node->placements.begin(); it != node->placements.end(); ++it) {
            auto* editor = new PoseEditor;
            const QString mapId = it.key();
            editor->setObjectName(QStringLiteral("placement:") + mapId);
            connect(editor, &PoseEditor::edited, this, [this, mapId, editor](const Pose2D& pose) {
                if (!m_document || !m_shown)
                    return;
                const auto problem = placementProblem(m_document->project(), mapId, pose);
                markProblem(editor, problem);
                m_message->setText(problem.value_or(QString()));
                if (!problem)
                    m_document->setPlacement(m_shown->id, mapId, pose);
                else if (const SwitchingNode* node = m_document->project().find<SwitchingNode>(m_shown->id))
                    editor->setPose(node->placements.value(mapId));
            });
            m_placementEditors.insert(mapId, editor);
            const LocalMap* map = project->find<LocalMap>(mapId);
            placements->addRow(map ? map->name : mapId, editor);
        }
        if (node->placements.isEmpty())
            placements->addRow(
                new QLabel(QStringLiteral("Not placed yet: use the Add switching node tool.")));
        m_bodyLayout->addWidget(box);
    }
    m_message = new QLabel;
    m_message->setStyleSheet(QStringLiteral("color: #b01010"));
    m_message->setWordWrap(true);
    m_bodyLayout->addWidget(m_message);
    m_bodyLayout->addStretch();
    refreshValues();
}

QWidget* PropertiesDock::createEditor(Property property) {
    const Project& project = m_document->project();
    QWidget* editor = nullptr;
    if (isText(property)) {
        auto* line = new QLineEdit;
        line->setReadOnly(property == Property::SourcePath);
        connect(line, &QLineEdit::editingFinished, this, [this, property, line] {
            if (line->isModified()) {
                line->setModified(false);
                commit(property, line->text());
            }
        });
        // A refused value stays in the field, framed, until it is put right.
        connect(line, &QLineEdit::textEdited, this, [this, property, line](const QString& text) {
            if (line->property("invalid").toBool() && m_document && m_shown)
                markProblem(line,
                            fieldProblem(m_document->project(), m_shown->kind, m_shown->id, property, text));
        });
        editor = line;
    } else if (property == Property::Category || property == Property::ConnectorKind ||
               property == Property::FloorId || property == Property::MapId ||
               property == Property::Schedule) {
        auto* combo = new QComboBox;
        if (property == Property::Category) {
            for (const QString& c : poiCategoryNames())
                combo->addItem(QString(c).replace(QLatin1Char('_'), QLatin1Char(' ')), c);
        } else if (property == Property::ConnectorKind) {
            for (ConnectorKind k : {ConnectorKind::Elevator, ConnectorKind::Stairs, ConnectorKind::Ramp})
                combo->addItem(toString(k), toString(k));
        } else if (property == Property::FloorId) {
            combo->addItem(QStringLiteral("— not assigned —"), QString());
            for (const Floor* f : project.floorsByOrder())
                combo->addItem(f->name, f->id);
        } else if (property == Property::Schedule) {
            combo->addItem(QStringLiteral("— none (nominal cost) —"), QString());
            for (const EdgeCostSchedule& s : project.schedules)
                combo->addItem(s.name, s.id);
            combo->setToolTip(QStringLiteral("Project → Edge-Cost Schedules… edits the schedules"));
        } else {
            for (const LocalMap& m : project.maps)
                combo->addItem(m.name, m.id);
        }
        connect(combo, &QComboBox::activated, this,
                [this, property, combo](int index) { commit(property, combo->itemData(index).toString()); });
        editor = combo;
    } else if (property == Property::Order || property == Property::TagId) {
        auto* spin = new QSpinBox;
        spin->setRange(property == Property::TagId ? 0 : -99, 999999);
        spin->setKeyboardTracking(false);
        connect(spin, &QSpinBox::editingFinished, this,
                [this, property, spin] { commit(property, spin->value()); });
        editor = spin;
    } else if (property == Property::ElevationM || property == Property::TravelTimeS ||
               property == Property::MeanPressureHpa) {
        auto* spin = new QDoubleSpinBox;
        spin->setKeyboardTracking(false);
        if (property == Property::MeanPressureHpa) {
            spin->setRange(0, 1100);
            spin->setDecimals(2);
            spin->setSuffix(QStringLiteral(" hPa"));
            spin->setSpecialValueText(QStringLiteral("— not measured —"));
        } else if (property == Property::ElevationM) {
            spin->setRange(-1000, 10000);
            spin->setDecimals(2);
            spin->setSuffix(QStringLiteral(" m"));
        } else {
            spin->setRange(0, 86400);
            spin->setDecimals(1);
            spin->setSuffix(QStringLiteral(" s"));
        }
        connect(spin, &QDoubleSpinBox::editingFinished, this, [this, property, spin] {
            const bool unset = property == Property::MeanPressureHpa && spin->value() == spin->minimum();
            commit(property, unset ? QVariant() : QVariant(spin->value()));
        });
        editor = spin;
    } else if (property == Property::Pose || property == Property::FloorPlacement) {
        auto* pose = new PoseEditor;
        connect(pose, &PoseEditor::edited, this,
                [this, property](const Pose2D& p) { commit(property, QVariant::fromValue(p)); });
        editor = pose;
    } else if (property == Property::NodeIds) {
        auto* line = new QLineEdit;
        line->setPlaceholderText(QStringLiteral("switching node ids, comma separated"));
        connect(line, &QLineEdit::editingFinished, this, [this, line] {
            if (!line->isModified())
                return;
            line->setModified(false);
            QStringList ids;
            for (const QString& id : line->text().split(QLatin1Char(','), Qt::SkipEmptyParts))
                ids << id.trimmed();
            commit(Property::NodeIds, ids);
        });
        editor = line;
    }
    if (editor)
        editor->setObjectName(toString(property));
    return editor;
}

void PropertiesDock::refreshValues() {
    if (!m_document || !m_shown)
        return;
    const Project& project = m_document->project();
    if (!project.contains(m_shown->kind, m_shown->id))
        return;
    const auto name = readProperty(project, m_shown->kind, m_shown->id, Property::Name);
    m_title->setText(QStringLiteral("%1 “%2” (%3)")
                         .arg(toString(m_shown->kind), name ? name->toString() : QString(), m_shown->id));
    for (Property p : propertiesOf(m_shown->kind))
        if (const auto value = readProperty(project, m_shown->kind, m_shown->id, p))
            showValue(p, *value);
    if (m_shown->kind == ObjectKind::SwitchingNode)
        if (const SwitchingNode* node = project.find<SwitchingNode>(m_shown->id))
            for (auto it = m_placementEditors.begin(); it != m_placementEditors.end(); ++it)
                it.value()->setPose(node->placements.value(it.key()));
}

void PropertiesDock::showValue(Property property, const QVariant& value) {
    QWidget* editor = m_editors.value(int(property));
    if (!editor)
        return;
    const QSignalBlocker block(editor);
    if (auto* line = qobject_cast<QLineEdit*>(editor)) {
        if (line->property("invalid").toBool())
            return; // the refused text stays for the user to put right (Escape or undo drop it)
        QString text = property == Property::NodeIds ? value.toStringList().join(QStringLiteral(", "))
                                                     : value.toString();
        if (property == Property::SourcePath) {
            // Shown from the project's folder (what the file stores), the whole path in the tooltip.
            line->setToolTip(text);
            if (m_document && !m_document->filePath().isEmpty()) {
                const QString relative = QFileInfo(m_document->filePath()).dir().relativeFilePath(text);
                if (!relative.startsWith(QStringLiteral("../../")))
                    text = relative;
            }
        }
        if (line->text() != text)
            line->setText(text);
        line->setModified(false);
    } else if (auto* combo = qobject_cast<QComboBox*>(editor)) {
        combo->setCurrentIndex(combo->findData(value.toString()));
    } else if (auto* spin = qobject_cast<QSpinBox*>(editor)) {
        spin->setValue(value.toInt());
    } else if (auto* dspin = qobject_cast<QDoubleSpinBox*>(editor)) {
        dspin->setValue(value.isNull() ? dspin->minimum() : value.toDouble());
    } else if (auto* pose = qobject_cast<PoseEditor*>(editor)) {
        pose->setPose(value.isNull() ? Pose2D{} : value.value<Pose2D>());
    }
}

void PropertiesDock::revertFields() {
    for (QWidget* editor : std::as_const(m_editors))
        markProblem(editor, std::nullopt);
    for (PoseEditor* editor : std::as_const(m_placementEditors))
        markProblem(editor, std::nullopt);
    if (m_message)
        m_message->clear();
    refreshValues();
}

void PropertiesDock::keyPressEvent(QKeyEvent* event) {
    // Fields leave Enter and Escape to their parents once they have taken them (committed the value).
    switch (event->key()) {
    case Qt::Key_Escape:
        revertFields();
        [[fallthrough]];
    case Qt::Key_Return:
    case Qt::Key_Enter:
        event->accept();
        Q_EMIT editingDone();
        return;
    default:
        QDockWidget::keyPressEvent(event);
    }
}

void PropertiesDock::markProblem(QWidget* editor, const std::optional<QString>& problem) {
    if (!editor || editor->property("invalid").toBool() == problem.has_value()) {
        if (editor && problem)
            editor->setToolTip(*problem);
        return;
    }
    editor->setProperty("invalid", problem.has_value());
    editor->setToolTip(problem.value_or(QString()));
    editor->setStyleSheet(problem ? QStringLiteral("QLineEdit, QAbstractSpinBox { border: 2px solid #d02020; "
                                                   "border-radius: 3px; background: #fff0f0; color: black; }")
                                  : QString());
}

void PropertiesDock::commit(Property property, const QVariant& value) {
    if (!m_document || !m_shown)
        return;
    const ObjectRef shown = *m_shown;
    QWidget* editor = m_editors.value(int(property));
    if (const auto problem = fieldProblem(m_document->project(), shown.kind, shown.id, property, value)) {
        markProblem(editor, problem);
        if (m_message)
            m_message->setText(*problem);
        // A line keeps the refused text to be put right; a pose goes back to where the object is.
        if (!qobject_cast<QLineEdit*>(editor))
            if (const auto current = readProperty(m_document->project(), shown.kind, shown.id, property))
                showValue(property, *current);
        return;
    }
    markProblem(editor, std::nullopt);
    const bool ok = m_document->setProperty(shown.kind, shown.id, property, value);
    if (m_message)
        m_message->setText(ok ? QString()
                              : QStringLiteral("“%1” is not a valid %2.")
                                    .arg(value.toString(), displayName(property).toLower()));
    if (!ok)
        refreshValues();
}

} // namespace waymark
