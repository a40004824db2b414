// Mouse and keys. The left button belongs to the current interaction mode (camera,
// probe, box selection); the middle and right buttons and the wheel always move the
// camera, so that the user can look around in the middle of a probe session.
#include "viewport/ViewportImpl.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>
#include <vtkCommand.h>

namespace sf::widgets {

namespace {

// Qt reports wheel rotation in eighths of a degree; one notch is 15 degrees.
constexpr int kWheelNotch = 120;

struct ButtonEvents {
    unsigned long press = vtkCommand::NoEvent;
    unsigned long release = vtkCommand::NoEvent;
};

ButtonEvents buttonEvents(Qt::MouseButton button) {
    switch (button) {
    case Qt::LeftButton:
        return {vtkCommand::LeftButtonPressEvent, vtkCommand::LeftButtonReleaseEvent};
    case Qt::MiddleButton:
        return {vtkCommand::MiddleButtonPressEvent, vtkCommand::MiddleButtonReleaseEvent};
    case Qt::RightButton:
        return {vtkCommand::RightButtonPressEvent, vtkCommand::RightButtonReleaseEvent};
    default:
        return {};
    }
}

// Whether a left-button press goes to the mode rather than to the camera.
bool leftGoesToMode(Viewport::Interaction mode, const QMouseEvent* event) {
    return event->button() == Qt::LeftButton && mode != Viewport::Interaction::Camera &&
           !event->modifiers().testFlag(Qt::AltModifier);
}

} // namespace

void Viewport::mousePressEvent(QMouseEvent* event) {
    if (leftGoesToMode(d->interaction, event)) {
        d->applyPendingFit();
        d->leftToMode = true;
        const QPoint pos = event->position().toPoint();
        if (d->interaction == Interaction::Probe) {
            emit probePressed(pos);
        } else {
            if (!d->band)
                d->band = std::make_unique<QRubberBand>(QRubberBand::Rectangle, this);
            d->bandOrigin = pos;
            d->band->setGeometry(QRect(pos, QSize()));
            d->band->show();
        }
        event->accept();
        return;
    }
    const ButtonEvents events = buttonEvents(event->button());
    if (events.press == vtkCommand::NoEvent)
        return QOpenGLWidget::mousePressEvent(event);
    d->applyPendingFit();
    d->fitted = false;
    const int repeat = event->type() == QEvent::MouseButtonDblClick ? 1 : 0;
    d->setEventPosition(event->position(), event->modifiers(), repeat);
    d->interactor->InvokeEvent(events.press, event);
    event->accept();
    update();
}

void Viewport::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton && d->leftToMode) {
        d->leftToMode = false;
        if (d->interaction == Interaction::Probe) {
            emit probeReleased();
        } else if (d->band) {
            const QRect rect = d->band->geometry();
            d->band->hide();
            emit boxSelected(rect, event->modifiers());
        }
        event->accept();
        return;
    }
    const ButtonEvents events = buttonEvents(event->button());
    if (events.release == vtkCommand::NoEvent)
        return QOpenGLWidget::mouseReleaseEvent(event);
    d->setEventPosition(event->position(), event->modifiers());
    d->interactor->InvokeEvent(events.release, event);
    event->accept();
    update();
}

void Viewport::mouseMoveEvent(QMouseEvent* event) {
    if (d->leftToMode) {
        const QPoint pos = event->position().toPoint();
        if (d->interaction == Interaction::Probe)
            emit probeDragged(pos);
        else if (d->band)
            d->band->setGeometry(QRect(d->bandOrigin, pos).normalized());
        event->accept();
        return;
    }
    d->setEventPosition(event->position(), event->modifiers());
    d->interactor->InvokeEvent(vtkCommand::MouseMoveEvent, event);
    event->accept();
    if (event->buttons() != Qt::NoButton)
        update();
}

void Viewport::wheelEvent(QWheelEvent* event) {
    d->applyPendingFit();
    d->fitted = false;
    d->setEventPosition(event->position(), event->modifiers());
    // Accumulate so that high-resolution wheels and touchpads zoom by whole notches.
    d->wheelRemainder += event->angleDelta().y();
    for (; d->wheelRemainder >= kWheelNotch; d->wheelRemainder -= kWheelNotch)
        d->interactor->InvokeEvent(vtkCommand::MouseWheelForwardEvent, event);
    for (; d->wheelRemainder <= -kWheelNotch; d->wheelRemainder += kWheelNotch)
        d->interactor->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, event);
    event->accept();
    update();
}

// Keys never reach VTK's interactor style: its defaults ('e' quits, 'w' wireframe, 's',
// '3' stereo, ...) would bypass the application. Only F, R and Escape mean something here.
void Viewport::keyPressEvent(QKeyEvent* event) {
    const bool plain = (event->modifiers() & ~Qt::KeypadModifier) == Qt::NoModifier;
    if (plain && event->key() == Qt::Key_F) {
        fitView();
        event->accept();
    } else if (plain && event->key() == Qt::Key_R) {
        resetCamera();
        event->accept();
    } else if (plain && event->key() == Qt::Key_Escape && d->leftToMode && d->band) {
        d->leftToMode = false; // a box selection given up half-way
        d->band->hide();
        event->accept();
    } else {
        QOpenGLWidget::keyPressEvent(event);
    }
}

void Viewport::keyReleaseEvent(QKeyEvent* event) {
    QOpenGLWidget::keyReleaseEvent(event);
}

void Viewport::enterEvent(QEnterEvent* event) {
    d->interactor->InvokeEvent(vtkCommand::EnterEvent, event);
    QOpenGLWidget::enterEvent(event);
}

void Viewport::leaveEvent(QEvent* event) {
    d->interactor->InvokeEvent(vtkCommand::LeaveEvent, event);
    QOpenGLWidget::leaveEvent(event);
}

} // namespace sf::widgets
