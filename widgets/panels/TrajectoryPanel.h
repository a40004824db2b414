#pragma once
// Stage 4, Paths: the project's probe trajectories (name, training or test,
// frames, source), playback along the selected one, and every way to add one:
// keyframes, a script, an imported tool track, a recording of the interactive
// probe, and the generators (a press or a slide at the top, or a grid of them
// spread over a region of the skin, reproducible from the seed, previewed in
// the viewport as the fields change). The panel only asks; the window makes
// the trajectories and applies the edit.

#include "train/Trajectory.h"
#include "train/TrajectoryGenerator.h"

#include <QWidget>

#include <cstdint>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSlider;
class QSpinBox;
class QTimer;
class QToolButton;
class QTreeWidget;

namespace sf::widgets {

class ParameterSpinBox;

struct GenerateRequest {
    QString kind = "grid"; // "press", "slide" or "grid"
    GeneratedMove gridMove = GeneratedMove::Press;
    int count = int(kGridCount.defaultValue);
    double depthFraction = kPressDepth.defaultValue;
    std::uint64_t seed = 1;
    QString region = "up";
    int frames = int(kGeneratedFrames.defaultValue);
    bool test = false;
};

class TrajectoryPanel : public QWidget {
    Q_OBJECT
public:
    explicit TrajectoryPanel(QWidget* parent = nullptr);

    void showTrajectories(const std::vector<sf::Trajectory>& trajectories);
    // The selected trajectory's index, or -1.
    int currentTrajectory() const;
    GenerateRequest request() const;
    // Playback of the selected trajectory: the frame on the timeline.
    int playbackFrame() const;
    bool playing() const;
    void setPlaying(bool playing);
    void togglePlaying() { setPlaying(!playing()); }
    // The timeline `frames` on (back when negative), stopping playback.
    void stepBy(int frames);
    // The record button follows the probe's recording (it may end without the button).
    void setRecording(bool recording);
    bool previewWanted() const;
    // Under the generator: what the preview shows, or why it shows nothing.
    void showPreviewNote(const QString& text);
    QString previewNote() const;

signals:
    void generateRequested(const sf::widgets::GenerateRequest& request);
    void removeRequested(int index);
    // Training to test or back.
    void roleToggled(int index);
    void trajectorySelected(int index);
    // The timeline moved (scrubbed, stepped or played) to `frame` of trajectory `index`.
    void frameShown(int index, int frame);
    // A keyframe table for trajectory `index` (keyframed), or for a new one (-1).
    void keyframesRequested(int index);
    void scriptRequested();
    void importRequested();
    void recordToggled(bool on);
    // The generator's fields changed (a moment after the last change) or the preview was
    // switched: draw what Generate would add, or nothing (`shown` false).
    void previewRequested(const sf::widgets::GenerateRequest& request, bool shown);

private:
    void updateButtons();
    void updateTimeline();
    QWidget* makeSourceButtons();

    QTreeWidget* list_;
    QPushButton* remove_;
    QPushButton* toggleRole_;
    QPushButton* editKeyframes_;
    QPushButton* record_;
    QCheckBox* preview_;
    QLabel* previewNote_;
    QTimer* previewDelay_;
    QComboBox* kind_;
    QComboBox* move_;
    QSpinBox* count_;
    ParameterSpinBox* depth_;
    QSpinBox* seed_;
    QLineEdit* region_;
    QSpinBox* frames_;
    QCheckBox* test_;
    QPushButton* generate_;
    QSlider* timeline_;
    QToolButton* play_;
    QToolButton* step_;
    QLabel* frameText_;
    QTimer* player_;
    std::vector<int> trajectoryFrames_;          // per trajectory
    std::vector<double> trajectoryFrameSeconds_; // per trajectory
    std::vector<TrajectorySource> trajectorySources_; // per trajectory
};

} // namespace sf::widgets
