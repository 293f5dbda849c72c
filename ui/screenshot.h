// SPDX-License-Identifier: GPL-3.0-or-later
// A picture of a window with its Qt3D views in it: QWidget::grab() leaves a Qt3D view blank, so
// each view's own render capture is painted over its place in the grab.
#pragma once

#include <QImage>

#include <functional>

class QWidget;

namespace gt::ui {

class SkeletonView;

// Calls `done` (on the GUI thread) once the 3D view has delivered its picture.
void grabWithScene(QWidget* window, SkeletonView* view, std::function<void(const QImage&)> done);

} // namespace gt::ui
