#pragma once
// The rules every panel's fields follow, installed once per panel:
// - a spin box or combo box takes the mouse wheel only when it has the focus
//   (a click or Tab gives it), so a wheel over the dock scrolls the dock and
//   never edits a value in passing;
// - a number field does not claim a plain letter key (it takes no letters),
//   so the window's single-letter tool shortcuts (P, A, B, K, F, R) work
//   while a field has the focus.

class QWidget;

namespace sf::widgets {

// Applies the rules to every spin box and combo box inside `root` now (call
// again for fields added later).
void guardFields(QWidget* root);

} // namespace sf::widgets
