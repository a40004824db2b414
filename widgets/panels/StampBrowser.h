#pragma once
// Stage 6, Stamps: every stamp as a thumbnail of its normal displacement on
// one shared diverging scale (with its legend), sorted by size or by
// trajectory and filtered by trajectory, size or surface region; and the
// selected stamp's editor: gain, smoothing, crop radius, enabled, delete;
// and the baking of all stamps (chart radius and samples), re-baked on request.
// The browser only asks; the window applies each edit through the undo stack.

#include "mesh/UpAxis.h"
#include "train/TrainingSet.h"

#include <QWidget>

#include <functional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSpinBox;

namespace sf::widgets {

struct StampRef {
    int trajectory = -1; // into TrainingSet::trajectories
    int example = -1;    // into its examples and stamps
    bool valid() const { return trajectory >= 0 && example >= 0; }
    bool operator==(const StampRef&) const = default;
};

class StampBrowser : public QWidget {
    Q_OBJECT
public:
    explicit StampBrowser(QWidget* parent = nullptr);

    // Lists the stamps of `set` (nullptr: none); `up` for the region filter.
    // The selection is kept where the stamp still is.
    void showStamps(const sf::TrainingSet* set, sf::UpAxis up);
    StampRef selected() const;
    void select(const StampRef& stamp);
    // The stamps listed (after the filters).
    int listedCount() const;
    // The scale the thumbnails share (m): the largest normal displacement listed.
    double sharedScale() const { return scale_; }
    bool coverageShown() const;
    void setCoverageShown(bool shown);
    // Off while training runs: a re-bake then would be lost to the run's result.
    void setBakingEnabled(bool enabled);

signals:
    void stampSelected(const sf::widgets::StampRef& stamp);
    void editRequested(const sf::widgets::StampRef& stamp, const sf::StampEdit& edit, const QString& what);
    void deleteRequested(const sf::widgets::StampRef& stamp);
    // The coverage map asked for (or no longer).
    void coverageToggled(bool shown);
    // Every stamp baked again from its example with `settings` (the edits kept).
    void rebakeRequested(const sf::StampSettings& settings);

private:
    void rebuild();
    void showEditor();
    void requestEdit(const QString& what, const std::function<void(sf::StampEdit&)>& change);

    const sf::TrainingSet* set_ = nullptr;
    sf::UpAxis up_ = sf::kDefaultUpAxis;
    double scale_ = 0.0;
    QComboBox* sort_;
    QComboBox* trajectory_;
    QDoubleSpinBox* minimum_;
    QLineEdit* region_;
    QLabel* legend_;
    QListWidget* list_;
    QLabel* selectedText_;
    QDoubleSpinBox* gain_;
    QSpinBox* smoothing_;
    QDoubleSpinBox* crop_;
    QCheckBox* enabled_;
    QPushButton* delete_;
    QCheckBox* coverage_;
    QDoubleSpinBox* bakeRadius_;
    QSpinBox* bakeSamples_;
    QPushButton* rebake_;
    double bakedRadius_ = 0.0; // exact, m: what the field shows rounded
    bool bakingEnabled_ = true;
};

} // namespace sf::widgets
