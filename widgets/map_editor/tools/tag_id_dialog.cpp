#include "tag_id_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QGridLayout>
#include <QLabel>
#include <QRadioButton>
#include <QSpinBox>

namespace waymark {

namespace {

QString placesOf(const Project& project, const SwitchingNode& node) {
    QStringList maps;
    for (auto it = node.placements.begin(); it != node.placements.end(); ++it) {
        const LocalMap* m = project.find<LocalMap>(it.key());
        maps << (m ? m->name : it.key());
    }
    return maps.isEmpty() ? QStringLiteral("no map yet") : maps.join(QStringLiteral(", "));
}

const SwitchingNode* nodeWithTag(const Project& project, int tagId) {
    for (const SwitchingNode& s : project.switchingNodes)
        if (s.tagId == tagId)
            return &s;
    return nullptr;
}

} // namespace

TagIdDialog::TagIdDialog(const Project& project, const QString& mapId, QWidget* parent)
    : QDialog(parent)
    , m_project(project)
    , m_mapId(mapId)
    , m_newTag(new QRadioButton(QStringLiteral("New tag id:")))
    , m_existingTag(new QRadioButton(QStringLiteral("A tag placed on another map:")))
    , m_tagId(new QSpinBox)
    , m_existing(new QComboBox)
    , m_info(new QLabel) {
    setWindowTitle(QStringLiteral("Place a switching node"));
    int nextFree = 1;
    for (const SwitchingNode& s : project.switchingNodes)
        nextFree = std::max(nextFree, s.tagId + 1);
    m_tagId->setRange(0, 999999);
    m_tagId->setValue(nextFree);
    for (const SwitchingNode& s : project.switchingNodes)
        if (!s.placements.contains(mapId))
            m_existing->addItem(QStringLiteral("tag %1 — %2 (on %3)")
                                    .arg(s.tagId)
                                    .arg(s.name.isEmpty() ? s.id : s.name, placesOf(project, s)),
                                s.id);
    m_existingTag->setEnabled(m_existing->count() > 0);
    m_existing->setEnabled(false);
    m_newTag->setChecked(true);
    m_info->setWordWrap(true);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    auto* layout = new QGridLayout(this);
    layout->addWidget(m_newTag, 0, 0);
    layout->addWidget(m_tagId, 0, 1);
    layout->addWidget(m_existingTag, 1, 0);
    layout->addWidget(m_existing, 1, 1);
    layout->addWidget(m_info, 2, 0, 1, 2);
    layout->addWidget(buttons, 3, 0, 1, 2);

    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_newTag, &QRadioButton::toggled, this, [this](bool on) {
        m_tagId->setEnabled(on);
        m_existing->setEnabled(!on);
        updateInfo();
    });
    connect(m_tagId, &QSpinBox::valueChanged, this, &TagIdDialog::updateInfo);
    connect(m_existing, &QComboBox::currentIndexChanged, this, &TagIdDialog::updateInfo);
    updateInfo();
}

TagChoice TagIdDialog::choice() const {
    if (m_existingTag->isChecked())
        return {m_existing->currentData().toString(), 0};
    // Typing the id of a tag that exists places that tag: the same id is the same switching node.
    if (const SwitchingNode* s = nodeWithTag(m_project, m_tagId->value()))
        return {s->id, 0};
    return {QString(), m_tagId->value()};
}

void TagIdDialog::updateInfo() {
    const TagChoice c = choice();
    if (c.existingNodeId.isEmpty()) {
        m_info->setText(
            QStringLiteral("Tag %1 is not used yet. Place the same tag on the neighbouring map to link the "
                           "two maps.")
                .arg(c.newTagId));
        return;
    }
    const SwitchingNode* s = m_project.find<SwitchingNode>(c.existingNodeId);
    if (s && s->placements.contains(m_mapId))
        m_info->setText(
            QStringLiteral("Tag %1 is already placed on this map; placing it again moves it here.")
                .arg(s->tagId));
    else if (s)
        m_info->setText(QStringLiteral("Tag %1 is placed on %2. Placing it here links this map with those.")
                            .arg(s->tagId)
                            .arg(placesOf(m_project, *s)));
}

std::optional<TagChoice> TagIdDialog::choose(QWidget* parent, const Project& project, const QString& mapId) {
    TagIdDialog dialog(project, mapId, parent);
    if (dialog.exec() != QDialog::Accepted)
        return std::nullopt;
    return dialog.choice();
}

} // namespace waymark
