#pragma once
// A spin box made from a core parameter declaration: its range, unit, default
// and tooltip come from the ParameterInfo, so the GUI matches the CLI and the
// project file. Large ranges (Young's modulus) step by a factor.

#include "common/Parameter.h"

#include <QDoubleSpinBox>

namespace sf::widgets {

class ParameterSpinBox : public QDoubleSpinBox {
    Q_OBJECT
public:
    ParameterSpinBox(const ParameterInfo& info, QWidget* parent = nullptr);
    const ParameterInfo& info() const { return info_; }
    void stepBy(int steps) override;
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

private:
    ParameterInfo info_;
};

} // namespace sf::widgets
