// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/colours.h"

#include <QCoreApplication>

namespace gt::ui {

QColor sideColour(Side side) { return side == Side::Left ? QColor(0x00, 0x72, 0xB2) : QColor(0xE6, 0x9F, 0x00); }

QColor sideColourLight(Side side) { return side == Side::Left ? QColor(0xB3, 0xD4, 0xE8) : QColor(0xF8, 0xE2, 0xB3); }

QString sideLabel(Side side) {
  return side == Side::Left ? QCoreApplication::translate("gt::ui", "Left")
                            : QCoreApplication::translate("gt::ui", "Right");
}

QColor outOfRangeColour() { return QColor(0xD5, 0x5E, 0x00); }

QColor modelledColour() { return QColor(0x9A, 0x9A, 0x9A); }

} // namespace gt::ui
