// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/library/stored_analysis.h"

#include "core/gait/pipeline.h"
#include "core/io/analysis_json.h"
#include "core/io/session/session.h"
#include "core/io/session/session_csv.h"
#include "core/io/version.h"

#include <QCoreApplication>

#include <sstream>
#include <unistd.h>

namespace gt::ui {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("gt::ui::StoredAnalysis", text); }
} // namespace

QString storeInSession(const std::string& file, const AnalysisResult& result, const PipelineParams& params) {
  const io::Provenance provenance{io::programVersion(), file, describeParams(params)};
  std::ostringstream json;
  io::writeAnalysisJson(result, provenance, json);
  try {
    const io::session::SessionContents c = io::session::readSession(file);
    if (c.analysisJson && *c.analysisJson == json.str()) return {};
    if (::access(file.c_str(), W_OK) != 0) {
      return tr("%1 is read-only: its analysis is shown but not stored with it, so the library counts it as not "
                "analysed.")
          .arg(QString::fromStdString(file));
    }
    io::session::storeAnalysis(file, io::programVersion(), json.str());
  } catch (const io::session::SessionError& e) {
    return tr("The analysis is shown but could not be stored in the session: %1").arg(QString::fromStdString(e.what()));
  }
  return {};
}

bool hasCurrentAnalysis(const std::string& file) {
  try {
    return io::session::storedAnalysisVersion(file) == io::programVersion();
  } catch (const io::session::SessionError&) {
    return false;
  }
}

QString analyseAndStore(const std::string& file) {
  try {
    const Recording recording = io::session::loadRecordingAnyFormat(file);
    // With the measurements the file keeps, as gaittracker-cli analyze and the app analyse it.
    PipelineParams params;
    params.subject = io::session::subjectFromMetadata(recording.metadata);
    const AnalysisResult result = analyze(recording, params);
    return storeInSession(file, result, params);
  } catch (const AnalysisError& e) {
    return tr("%1 cannot be analysed: %2").arg(QString::fromStdString(file), QString::fromStdString(e.message));
  } catch (const std::exception& e) {
    return tr("%1 could not be analysed: %2").arg(QString::fromStdString(file), QString::fromStdString(e.what()));
  }
}

} // namespace gt::ui
