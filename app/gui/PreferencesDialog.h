#pragma once
// Edit ▸ Preferences: the settings of Settings.h, one spin box each.

#include "Settings.h"

#include <QDialog>
#include <vector>

class QSpinBox;

namespace sf::gui {

class PreferencesDialog : public QDialog {
    Q_OBJECT
public:
    explicit PreferencesDialog(QWidget* parent = nullptr);
    void accept() override;

private:
    std::vector<std::pair<const settings::IntSetting*, QSpinBox*>> fields_;
};

} // namespace sf::gui
