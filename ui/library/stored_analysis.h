// SPDX-License-Identifier: GPL-3.0-or-later
// The analysis a session file keeps (issue 15): stored by the app as `gaittracker-cli analyze`
// stores it (app/cli/analyze.cpp: the same JSON and provenance), so that the library and its
// trends find it; and analysed again where none is stored or an older program made it.
#pragma once

#include "core/gait/params.h"
#include "core/gait/result.h"

#include <QString>

#include <string>

namespace gt::ui {

// Stores `result` as the session file's analysis unless the newest stored one is the same.
// Returns what went wrong, in one line; empty when it is stored.
QString storeInSession(const std::string& file, const AnalysisResult& result, const PipelineParams& params = {});

// The session has an analysis made by this program version (io::programVersion()).
bool hasCurrentAnalysis(const std::string& file);

// Reads, analyses (default parameters and the file's own measurements, as `analyze` without
// options) and stores. Returns what
// went wrong, in one line; empty when it is stored.
QString analyseAndStore(const std::string& file);

} // namespace gt::ui
