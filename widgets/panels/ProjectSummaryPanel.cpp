#include "ProjectSummaryPanel.h"

#include "mesh/MeshStats.h"
#include "project/Project.h"

#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QLocale>
#include <QVBoxLayout>

namespace sf::widgets {

ProjectSummaryPanel::ProjectSummaryPanel(QWidget* parent)
    : QWidget(parent), form_(new QFormLayout), upAxis_(new QComboBox(this)) {
    setObjectName("projectSummaryPanel");
    form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    // The up axis sits in a form of its own: showProject rebuilds the other one.
    auto* edits = new QFormLayout;
    edits->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    upAxis_->setObjectName("upAxisBox");
    for (int i = 0; i < 6; ++i) {
        const auto up = static_cast<UpAxis>(i);
        upAxis_->addItem(QString::fromStdString(formatUpAxis(up)), i);
    }
    upAxis_->setToolTip(tr("Which way is up in the skin's coordinates: gravity pulls the other "
                           "way, the bottom support holds the lowest nodes along it, the "
                           "generated press comes down from the highest point, and the standard "
                           "views stand the object on it."));
    edits->addRow(tr("Up axis"), upAxis_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form_);
    layout->addLayout(edits);
    layout->addStretch();
    connect(upAxis_, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (!refreshing_ && index >= 0)
            emit upAxisChosen(static_cast<UpAxis>(upAxis_->itemData(index).toInt()));
    });
    showProject(nullptr);
}

void ProjectSummaryPanel::setField(const QString& field, const QString& text,
                                   const QString& tooltip) {
    for (int row = 0; row < form_->rowCount(); ++row) {
        auto* label = qobject_cast<QLabel*>(form_->itemAt(row, QFormLayout::LabelRole)->widget());
        if (label && label->text() == field) {
            auto* value = qobject_cast<QLabel*>(form_->itemAt(row, QFormLayout::FieldRole)->widget());
            value->setText(text);
            value->setToolTip(tooltip);
            return;
        }
    }
    auto* value = new QLabel(text);
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    value->setToolTip(tooltip);
    form_->addRow(new QLabel(field), value);
}

QString ProjectSummaryPanel::fieldText(const QString& field) const {
    for (int row = 0; row < form_->rowCount(); ++row) {
        auto* label = qobject_cast<QLabel*>(form_->itemAt(row, QFormLayout::LabelRole)->widget());
        if (label && label->text() == field)
            return qobject_cast<QLabel*>(form_->itemAt(row, QFormLayout::FieldRole)->widget())
                ->text();
    }
    return {};
}

void ProjectSummaryPanel::showProject(const Project* project) {
    while (form_->rowCount() > 0)
        form_->removeRow(0);
    refreshing_ = true;
    upAxis_->setCurrentIndex(upAxis_->findData(int(project ? project->up : kDefaultUpAxis)));
    refreshing_ = false;
    upAxis_->setEnabled(project != nullptr);
    if (!project) {
        setField(tr("Project"), tr("none open — File ▸ New from Mesh, or drop a file here"));
        return;
    }
    const QLocale locale;
    const MeshStats stats = computeStats(buildSurfaceMesh(project->skin));
    const RepairReport& r = project->skinSource.repair;
    setField(tr("Project"), QString::fromStdString(project->name));
    setField(tr("Source"), QString::fromStdString(project->skinSource.fileName) + " (" +
                               QString::fromStdString(project->skinSource.format) + ")",
             tr("The mesh is stored in the project; the source file is not read again."));
    setField(tr("Vertices"), locale.toString(qulonglong(stats.vertices)));
    setField(tr("Faces"), locale.toString(qulonglong(stats.faces)));
    setField(tr("Components"), locale.toString(qulonglong(stats.components)));
    setField(tr("Closed"), stats.closed ? tr("yes") : tr("no (%1 boundary edges)")
                                                          .arg(stats.boundaryEdges),
             tr("A closed skin has no boundary edge; the voxeliser prefers one."));
    const Eigen::Vector3d size = stats.bounds.max - stats.bounds.min;
    setField(tr("Size"), QString("%1 × %2 × %3").arg(size.x(), 0, 'g', 4).arg(size.y(), 0, 'g', 4)
                             .arg(size.z(), 0, 'g', 4));
    setField(tr("Repairs"),
             tr("%1 welded, %2 degenerate, %3 duplicate, %4 split")
                 .arg(r.weldedVertices).arg(r.degenerateTriangles).arg(r.duplicateTriangles)
                 .arg(r.splitVertices),
             tr("Vertices welded by position; triangles dropped; vertices duplicated to split "
                "non-manifold edges (%1) and vertices (%2).")
                 .arg(r.nonManifoldEdges).arg(r.nonManifoldVertices));
}

} // namespace sf::widgets
