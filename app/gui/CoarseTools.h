#pragma once
// The tools that work on a built coarse grid, as checkable actions of which at most
// one is on: the interactive probe, "fix nodes in box" and "set stiffness in box".
// A box is dragged on screen and takes every node (or element centre) it frames,
// through the whole depth of the object; the change is one undoable edit.

#include <Eigen/Core>
#include <QObject>

#include <functional>
#include <vector>

class QAction;
class QActionGroup;
class QRect;

namespace sf {
struct CoarseSetup;
struct HexGrid;
} // namespace sf

namespace sf::widgets {
class CoarsePanel;
class Viewport;
} // namespace sf::widgets

namespace sf::gui {

class InteractiveProbe;
class ProjectDocument;

class CoarseTools : public QObject {
    Q_OBJECT
public:
    CoarseTools(ProjectDocument* document, widgets::Viewport* viewport,
                widgets::CoarsePanel* panel, QObject* parent);
    ~CoarseTools() override;

    QAction* probeAction() const { return probe_; }
    QAction* fixBoxAction() const { return fixBox_; }
    QAction* stiffnessBoxAction() const { return stiffnessBox_; }
    InteractiveProbe* probe() const { return interactive_; }

    // The project or its coarse stage changed: tools off without a grid, the probe
    // restarted on the new one.
    void refresh();

    // The edits behind the box tools (public for tests): `rect` in viewport pixels.
    void fixNodesInBox(const QRect& rect);
    void setStiffnessInBox(const QRect& rect, double modulus);

signals:
    void logged(const QString& line);
    void failed(const QString& title, const QString& message);

private:
    void toolChosen(QAction* action);
    void boxSelected(const QRect& rect);
    void removeSupport(int index);
    void resetStiffness();
    std::vector<int> nodesInRect(const std::vector<Eigen::Vector3d>& points, const QRect& rect) const;
    bool apply(CoarseSetup setup, const QString& text);
    // The label made once the fixed nodes are resolved, to state their count.
    bool apply(CoarseSetup setup, const std::function<QString(const CoarseSetup&)>& text);

    ProjectDocument* document_;
    widgets::Viewport* viewport_;
    widgets::CoarsePanel* panel_;
    InteractiveProbe* interactive_;
    QActionGroup* group_;
    QAction* probe_;
    QAction* fixBox_;
    QAction* stiffnessBox_;
};

} // namespace sf::gui
