// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/screenshot.h"

#include "ui/skeleton_view.h"

#include <QPainter>
#include <QPixmap>
#include <QPointer>
#include <QWidget>

namespace gt::ui {

void grabWithScene(QWidget* window, SkeletonView* view, std::function<void(const QImage&)> done) {
  QPointer<QWidget> w = window;
  QPointer<QWidget> area = view->renderArea();
  view->capture([w, area, done = std::move(done)](const QImage& scene) {
    if (!w) return;
    QImage shot = w->grab().toImage();
    if (area && area->isVisible() && !scene.isNull()) {
      QPainter p(&shot);
      const QRect target(area->mapTo(w.data(), QPoint(0, 0)), area->size());
      p.drawImage(target, scene);
    }
    done(shot);
  });
}

} // namespace gt::ui
