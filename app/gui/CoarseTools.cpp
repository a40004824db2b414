#include "CoarseTools.h"

#include "ActionHint.h"
#include "CoarseEdit.h"
#include "InteractiveProbe.h"
#include "ProjectDocument.h"
#include "Settings.h"

#include "common/Error.h"
#include "panels/CoarsePanel.h"
#include "viewport/Viewport.h"

#include <QAction>
#include <QActionGroup>
#include <QRect>

#include <algorithm>

namespace sf::gui {
namespace {

// Boxes grow by a hundredth of a cell, so that the nodes framed on screen stay
// inside the box that is stored, whatever the rounding.
constexpr double kBoxMargin = 0.01;

QAction* toolAction(const QString& text, const QString& tip, const QKeySequence& key,
                    QActionGroup* group) {
    auto* action = new QAction(text, group);
    action->setCheckable(true);
    action->setToolTip(tip);
    action->setShortcut(key);
    return action;
}

} // namespace

CoarseTools::CoarseTools(ProjectDocument* document, widgets::Viewport* viewport,
                         widgets::CoarsePanel* panel, QObject* parent)
    : QObject(parent), document_(document), viewport_(viewport), panel_(panel),
      interactive_(new InteractiveProbe(viewport, this)), group_(new QActionGroup(this)) {
    group_->setExclusionPolicy(QActionGroup::ExclusionPolicy::ExclusiveOptional);
    probe_ = toolAction(tr("&Probe"),
                        tr("Drive the probe with the mouse: press on the skin, drag to slide; the "
                           "coarse model runs live (Alt+drag rotates the view)"),
                        Qt::Key_P, group_);
    probe_->setObjectName("probeAction");
    fixBox_ = toolAction(tr("&Fix Nodes in Box"),
                         tr("Drag a box: the grid nodes in it, through the whole depth, are held "
                            "in place"),
                         Qt::Key_B, group_);
    fixBox_->setObjectName("fixBoxAction");
    stiffnessBox_ = toolAction(tr("Set &Stiffness in Box"),
                               tr("Drag a box: the elements whose centres are in it get the "
                                  "region modulus"),
                               Qt::Key_K, group_);
    stiffnessBox_->setObjectName("stiffnessBoxAction");
    panel_->setToolActions(probe_, fixBox_, stiffnessBox_);
    panel_->setPressDepth(settings::pressDepth());
    interactive_->setDepthFraction(settings::pressDepth());
    connect(panel_, &widgets::CoarsePanel::pressDepthChanged, this, [this](double f) {
        interactive_->setDepthFraction(f);
        settings::setPressDepth(f);
    });
    connect(group_, &QActionGroup::triggered, this, &CoarseTools::toolChosen);
    connect(viewport_, &widgets::Viewport::boxSelected, this,
            [this](const QRect& rect, Qt::KeyboardModifiers) { boxSelected(rect); });
    connect(panel_, &widgets::CoarsePanel::removeSupportRequested, this, &CoarseTools::removeSupport);
    connect(panel_, &widgets::CoarsePanel::resetStiffnessRequested, this, &CoarseTools::resetStiffness);
    connect(interactive_, &InteractiveProbe::failed, this, [this](const QString& message) {
        probe_->setChecked(false);
        emit failed(tr("Cannot run the coarse model"), message);
    });
    refresh();
}

CoarseTools::~CoarseTools() = default;

void CoarseTools::refresh() {
    const bool has = document_->hasProject() && document_->project().coarse;
    const QString reason = !document_->hasProject()
                               ? tr("Needs a project: File ▸ New from Mesh or Open")
                               : tr("Needs a coarse grid: Build Coarse Grid in the Coarse Model dock");
    for (QAction* a : group_->actions()) {
        enableWithReason(a, has, reason);
        if (!has)
            a->setChecked(false);
    }
    if (probe_->isChecked())
        interactive_->start(document_->project()); // on the grid as it is now
    else
        interactive_->stop();
    if (!has || (!fixBox_->isChecked() && !stiffnessBox_->isChecked() && !probe_->isChecked()))
        viewport_->setInteraction(widgets::Viewport::Interaction::Camera);
}

void CoarseTools::toolChosen(QAction* action) {
    using Mode = widgets::Viewport::Interaction;
    interactive_->stop();
    if (!action->isChecked()) {
        viewport_->setInteraction(Mode::Camera);
        return;
    }
    if (action == probe_) {
        interactive_->start(document_->project());
        emit logged(tr("Probe: press on the skin and drag; P again to stop"));
    } else {
        viewport_->setInteraction(Mode::BoxSelect);
    }
}

void CoarseTools::boxSelected(const QRect& rect) {
    if (fixBox_->isChecked())
        fixNodesInBox(rect);
    else if (stiffnessBox_->isChecked())
        setStiffnessInBox(rect, panel_->regionModulus());
}

std::vector<int> CoarseTools::nodesInRect(const std::vector<Eigen::Vector3d>& points,
                                          const QRect& rect) const {
    const QRectF area(rect);
    std::vector<int> inside;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto p = viewport_->projectToWidget(points[i]);
        if (p && area.contains(*p))
            inside.push_back(int(i));
    }
    return inside;
}

void CoarseTools::fixNodesInBox(const QRect& rect) {
    const CoarseSetup& current = *document_->project().coarse;
    std::vector<Eigen::Vector3d> framed;
    for (int n : nodesInRect(current.grid.nodes, rect))
        framed.push_back(current.grid.nodes[std::size_t(n)]);
    if (framed.empty()) {
        emit logged(tr("The box framed no grid node; nothing changed"));
        return;
    }
    CoarseSetup setup = current;
    const SupportRegion box = boxAround(framed, kBoxMargin * current.grid.cellSize);
    setup.supports.push_back(box);
    const auto inBox = std::count_if(current.grid.nodes.begin(), current.grid.nodes.end(),
                                     [&](const Eigen::Vector3d& n) {
                                         return box.contains(n, 1e-6 * current.grid.cellSize);
                                     });
    if (apply(std::move(setup), [&](const CoarseSetup& s) {
            return tr("Fix a box of %1 nodes (%2 fixed in all)").arg(inBox).arg(s.settings.fixedNodes.size());
        }))
        emit logged(tr("Fixed the nodes in a box: %1 in it, %2 fixed in all")
                        .arg(inBox)
                        .arg(document_->project().coarse->settings.fixedNodes.size()));
}

void CoarseTools::setStiffnessInBox(const QRect& rect, double modulus) {
    const CoarseSetup& current = *document_->project().coarse;
    std::vector<Eigen::Vector3d> centres;
    centres.reserve(current.grid.elements.size());
    for (const auto& element : current.grid.elements) {
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (int n : element)
            c += current.grid.nodes[std::size_t(n)];
        centres.push_back(c / 8.0);
    }
    const std::vector<int> framed = nodesInRect(centres, rect);
    if (framed.empty()) {
        emit logged(tr("The box framed no element; nothing changed"));
        return;
    }
    CoarseSetup setup = current;
    auto& moduli = setup.settings.youngsModuli;
    if (moduli.empty())
        moduli.assign(current.grid.elements.size(), current.settings.material.youngsModulus);
    for (int e : framed)
        moduli[std::size_t(e)] = modulus;
    apply(std::move(setup), tr("Set the stiffness of %1 elements").arg(framed.size()));
}

void CoarseTools::removeSupport(int index) {
    CoarseSetup setup = *document_->project().coarse;
    if (index < 0 || index >= int(setup.supports.size()))
        return;
    const SupportRegion removed = setup.supports[std::size_t(index)];
    setup.supports.erase(setup.supports.begin() + index);
    apply(std::move(setup), [&](const CoarseSetup& s) {
        return tr("Remove the %1 (%2 fixed in all)")
            .arg(QString::fromStdString(removed.name()))
            .arg(s.settings.fixedNodes.size());
    });
}

void CoarseTools::resetStiffness() {
    CoarseSetup setup = *document_->project().coarse;
    setup.settings.youngsModuli.clear();
    apply(std::move(setup), tr("Reset the stiffness regions"));
}

// Re-resolves the fixed nodes, validates and pushes the edit; a refused edit leaves
// the project as it was and says why.
bool CoarseTools::apply(CoarseSetup setup, const QString& text) {
    return apply(std::move(setup), [&](const CoarseSetup&) { return text; });
}

bool CoarseTools::apply(CoarseSetup setup, const std::function<QString(const CoarseSetup&)>& text) {
    try {
        resolveSupports(setup, document_->project().up);
        setup.settings.validate(setup.grid);
    } catch (const Error& e) {
        emit failed(tr("Cannot change the coarse model"), QString::fromUtf8(e.what()));
        return false;
    }
    const QString label = text(setup); // with the counts the user will see
    document_->undoStack()->push(new SetCoarseCommand(document_, std::move(setup), label));
    return true;
}

} // namespace sf::gui
