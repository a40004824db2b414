#include "SkinPanel.h"

#include "ParameterSpinBox.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStackedWidget>

namespace sf::widgets {
namespace {

// The combo box's rows, in SkinMethod order.
constexpr SkinMethod kMethods[] = {SkinMethod::Imported, SkinMethod::Loop, SkinMethod::Sqrt3,
                                   SkinMethod::EdgeLength, SkinMethod::Decimate};

QString figuresText(const SkinFigures& f) {
    const QLocale locale;
    return QObject::tr("%1 vertices, %2 faces, mean edge %3 m")
        .arg(locale.toString(qulonglong(f.vertices)), locale.toString(qulonglong(f.faces)))
        .arg(f.meanEdgeLength, 0, 'g', 3);
}

// The settings page that goes with a method: none, levels, edge length, vertices.
int pageOf(SkinMethod method) {
    switch (method) {
    case SkinMethod::Loop:
    case SkinMethod::Sqrt3:
        return 1;
    case SkinMethod::EdgeLength:
        return 2;
    case SkinMethod::Decimate:
        return 3;
    case SkinMethod::Imported:
        break;
    }
    return 0;
}

QWidget* labelled(const QString& label, QWidget* field) {
    auto* page = new QWidget;
    auto* form = new QFormLayout(page);
    form->setContentsMargins(0, 0, 0, 0);
    form->addRow(label, field);
    return page;
}

QSpinBox* countBox(const ParameterInfo& info) {
    auto* box = new QSpinBox;
    box->setObjectName(info.key);
    box->setRange(int(info.minimum), int(std::min(info.maximum, 1e9)));
    box->setValue(int(info.defaultValue));
    box->setToolTip(QString("%1\n(%2)").arg(QObject::tr(info.tooltip), info.key));
    box->setKeyboardTracking(false);
    return box;
}

} // namespace

SkinPanel::SkinPanel(QWidget* parent)
    : QWidget(parent), method_(new QComboBox), settings_(new QStackedWidget),
      levels_(countBox(kSkinLevels)), edgeLength_(new ParameterSpinBox(kSkinEdgeLength)),
      targetVertices_(countBox(kSkinTargetVertices)), source_(new QLabel), skin_(new QLabel),
      preview_(new QLabel), previewButton_(new QPushButton(tr("Preview"))),
      apply_(new QPushButton(tr("Apply"))), cancel_(new QPushButton(tr("Cancel"))),
      progress_(new QProgressBar) {
    setObjectName("skinPanel");
    method_->setObjectName("skinMethod");
    method_->addItems({tr("Imported mesh as is"), tr("Loop subdivision"), tr("√3 subdivision"),
                       tr("Split long edges"), tr("Decimate (quadric)")});
    method_->setToolTip(tr("How the skin is made from the imported mesh: always from the "
                           "imported mesh, so recipes never compound"));
    edgeLength_->setDecimals(5);
    settings_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
    settings_->addWidget(new QWidget);
    settings_->addWidget(labelled(tr(kSkinLevels.label), levels_));
    settings_->addWidget(labelled(tr(kSkinEdgeLength.label), edgeLength_));
    settings_->addWidget(labelled(tr(kSkinTargetVertices.label), targetVertices_));
    for (QLabel* l : {source_, skin_, preview_}) {
        l->setWordWrap(true);
        l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    }
    preview_->setObjectName("skinPreview");
    previewButton_->setObjectName("previewSkin");
    apply_->setObjectName("applySkin");
    cancel_->setObjectName("cancelSkin");
    previewButton_->setToolTip(tr("Build the skin and show it, with its distance from the source"));
    apply_->setToolTip(tr("Make this the project's skin (undoable). The coarse and accurate "
                          "grids are removed, to be rebuilt from the new skin"));
    progress_->setRange(0, 100);
    progress_->setVisible(false);
    cancel_->setVisible(false);

    auto* form = new QFormLayout(this);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->addRow(tr("Skin from"), method_);
    form->addRow(settings_);
    form->addRow(tr("Source"), source_);
    form->addRow(tr("Skin"), skin_);
    form->addRow(tr("Preview"), preview_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(previewButton_);
    buttons->addWidget(apply_);
    buttons->addWidget(cancel_);
    form->addRow(buttons);
    form->addRow(progress_);

    connect(method_, &QComboBox::currentIndexChanged, this, &SkinPanel::recipeEdited);
    connect(levels_, &QSpinBox::valueChanged, this, &SkinPanel::recipeEdited);
    connect(edgeLength_, &QDoubleSpinBox::valueChanged, this, &SkinPanel::recipeEdited);
    connect(targetVertices_, &QSpinBox::valueChanged, this, &SkinPanel::recipeEdited);
    connect(previewButton_, &QPushButton::clicked, this, &SkinPanel::previewRequested);
    connect(apply_, &QPushButton::clicked, this, &SkinPanel::applyRequested);
    connect(cancel_, &QPushButton::clicked, this, &SkinPanel::cancelRequested);
    clearProject();
}

SkinRecipe SkinPanel::recipe() const {
    SkinRecipe r;
    r.method = kMethods[std::max(0, method_->currentIndex())];
    if (r.method == SkinMethod::Loop || r.method == SkinMethod::Sqrt3)
        r.levels = levels_->value();
    else if (r.method == SkinMethod::EdgeLength)
        r.edgeLength = edgeLength_->value();
    else if (r.method == SkinMethod::Decimate)
        r.targetVertices = std::size_t(targetVertices_->value());
    return r;
}

void SkinPanel::setRecipe(const SkinRecipe& recipe) {
    updating_ = true;
    for (int i = 0; i < int(std::size(kMethods)); ++i)
        if (kMethods[i] == recipe.method)
            method_->setCurrentIndex(i);
    if (recipe.levels > 0)
        levels_->setValue(recipe.levels);
    if (recipe.edgeLength > 0)
        edgeLength_->setValue(recipe.edgeLength);
    if (recipe.targetVertices > 0)
        targetVertices_->setValue(int(recipe.targetVertices));
    settings_->setCurrentIndex(pageOf(recipe.method));
    updating_ = false;
}

void SkinPanel::recipeEdited() {
    settings_->setCurrentIndex(pageOf(recipe().method));
    if (updating_)
        return;
    preview_->setText(tr("not built yet"));
    emit recipeChanged();
}

void SkinPanel::showProject(const SkinFigures& source, const SkinFigures& skin,
                            const SkinRecipe& recipe) {
    setEnabled(true);
    source_->setText(figuresText(source));
    skin_->setText(figuresText(skin) + "\n" + QString::fromStdString(describe(recipe)));
    targetVertices_->setMaximum(int(std::min<std::size_t>(source.vertices, 1'000'000'000)));
    setRecipe(recipe);
    preview_->setText(tr("not built yet"));
}

void SkinPanel::clearProject() {
    source_->clear();
    skin_->clear();
    preview_->clear();
    setEnabled(false);
}

void SkinPanel::showPreview(const SkinFigures& skin, double hausdorffRelative) {
    preview_->setText(figuresText(skin) + "\n" +
                      tr("Hausdorff distance from the source: %1% of the diagonal")
                          .arg(100.0 * hausdorffRelative, 0, 'g', 3));
}

void SkinPanel::showProblem(const QString& text) {
    preview_->setText(text);
}

void SkinPanel::setBusy(bool busy) {
    previewButton_->setEnabled(!busy);
    apply_->setEnabled(!busy);
    method_->setEnabled(!busy);
    settings_->setEnabled(!busy);
    cancel_->setVisible(busy);
    progress_->setVisible(busy);
    progress_->setValue(0);
    if (busy)
        preview_->setText(tr("Building the skin…"));
}

void SkinPanel::showProgress(double fraction) {
    progress_->setValue(int(100 * fraction));
}

QString SkinPanel::previewText() const {
    return preview_->text();
}

} // namespace sf::widgets
