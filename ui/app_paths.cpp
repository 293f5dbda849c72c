// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/app_paths.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace gt::ui {

QString bundledDemoPath(const QString& fileName) {
  const QString exeDir = QCoreApplication::applicationDirPath();
  // Installed: PREFIX/bin. Build tree: BUILD/app/gui or BUILD/tests/ui, with BUILD/share.
  for (const QString& up : {QStringLiteral(".."), QStringLiteral("../..")}) {
    const QString candidate =
        QDir::cleanPath(exeDir + QLatin1Char('/') + up + QStringLiteral("/share/gaittracker/demo/") + fileName);
    if (QFileInfo(candidate).isFile()) return candidate;
  }
  return {};
}

} // namespace gt::ui
