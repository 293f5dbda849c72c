// SPDX-License-Identifier: GPL-3.0-or-later
// The one place where the app's colours are chosen. Left and right are the Okabe-Ito pair
// (Okabe & Ito, "Color Universal Design", 2008): blue #0072B2 and orange #E69F00 stay apart for
// protanopes, deuteranopes and tritanopes alike, and in grey scale. Every view uses these.
#pragma once

#include "core/gait/types.h"

#include <QColor>
#include <QString>

namespace gt::ui {

QColor sideColour(Side side);
QColor sideColourLight(Side side); // the same hue, pale: swing bars, translucent fills
QString sideLabel(Side side);      // "Left", "Right", translated
QColor outOfRangeColour();         // Okabe-Ito vermillion; always paired with a text mark
QColor modelledColour();           // what no sensor measures: the pelvis and the feet

} // namespace gt::ui
