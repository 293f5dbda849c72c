// SPDX-License-Identifier: GPL-3.0-or-later
// Where the bundled files are: beside the executable's prefix once installed
// (PREFIX/bin/gaittracker -> PREFIX/share/gaittracker), or in the build tree (BUILD/share).
#pragma once

#include <QString>

namespace gt::ui {

// The full path of a bundled demo recording (e.g. "demo-normal.csv"), or empty when none is found.
QString bundledDemoPath(const QString& fileName);

} // namespace gt::ui
