// SPDX-License-Identifier: GPL-3.0-or-later
// Quality flags in the clinician's words.
#pragma once

#include <QString>
#include <QStringList>

#include <cstdint>

namespace gt::ui {

QStringList qualityDescriptions(std::uint32_t flags); // one phrase per flag set, in bit order
QString qualitySummary(std::uint32_t flags);          // "ok", or the phrases joined by "; "
bool excludedFromMeans(std::uint32_t flags);          // as core's summarise() decides

} // namespace gt::ui
