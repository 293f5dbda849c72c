// SPDX-License-Identifier: GPL-3.0-or-later
// Sessions and the recording CSV (docs/formats.md): import, export, and opening either by content.
#pragma once

#include "core/gait/result.h"
#include "core/gait/types.h"
#include "core/io/session/session.h"

#include <map>
#include <string>

namespace gt::io::session {

// A session file or a recording CSV, told apart by content (not by the file name). Throws
// SessionError for a session, gt::io::ParseError or IoError for a CSV.
Recording loadRecordingAnyFormat(const std::string& path);

// The subject's measurements a recording's metadata holds, for its analysis: `hip_width_m`,
// `thigh_length_m`, `shank_length_m` and the patient's `height_m` (entered in the app's Patient panel and kept in the
// session file; a recording CSV's `# key: value` lines), with those of `given` that are set (finite) taking their
// place. Every program that analyses a file (gaittracker-cli analyze, the app, the library) takes its SubjectInfo from
// here, so that all make the same analysis of it (issue 15). A value that is not a number of metres in the range the
// CLI's options accept is ignored.
SubjectInfo subjectFromMetadata(const std::map<std::string, std::string>& metadata, const SubjectInfo& given = {});

// A recording CSV as a new session ("recording" source: the values as the CSV gave them).
void importRecordingCsv(const std::string& csvPath, const std::string& sessionPath, SessionInfo info);

// The session's recording as a recording CSV, owner-only (writeFileOwnerOnly).
void exportRecordingCsv(const std::string& sessionPath, const std::string& csvPath);

} // namespace gt::io::session
