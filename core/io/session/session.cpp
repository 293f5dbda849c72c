// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/io/session/session.h"
#include "core/io/errors.h"
#include "core/io/files.h"
#include "core/io/protocol/witmotion_align.h"

#include <sqlite3.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <map>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/vfs.h>
#include <unistd.h>

namespace gt::io::session {

namespace {

// Each entry takes the schema from version i to i + 1. Files are never rewritten by hand: a new
// version appends a step here, and older files are brought forward when opened for writing.
constexpr std::array<const char*, kSchemaVersion> kMigrations = {
    // 1: metadata, streams and sensors, raw samples, link log, markers.
    R"sql(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE stream(id INTEGER PRIMARY KEY, port TEXT NOT NULL);
CREATE TABLE sensor(stream INTEGER NOT NULL REFERENCES stream(id), slot INTEGER NOT NULL,
                    segment TEXT NOT NULL, PRIMARY KEY(stream, slot));
CREATE TABLE sample(stream INTEGER NOT NULL, idx INTEGER NOT NULL, time_us INTEGER,
                    ranges INTEGER, data BLOB NOT NULL, PRIMARY KEY(stream, idx)) WITHOUT ROWID;
CREATE TABLE link_event(id INTEGER PRIMARY KEY, kind TEXT NOT NULL, stream INTEGER NOT NULL,
                        at_index INTEGER NOT NULL, count INTEGER NOT NULL, message TEXT NOT NULL,
                        host_time_utc TEXT NOT NULL);
CREATE TABLE marker(id INTEGER PRIMARY KEY, idx INTEGER NOT NULL, label TEXT NOT NULL);
)sql",
    // 2: cached analysis results, tagged with the program that computed them so that a newer
    // program can tell a stale cache.
    R"sql(
CREATE TABLE analysis(id INTEGER PRIMARY KEY, program_version TEXT NOT NULL,
                      created_utc TEXT NOT NULL, json TEXT NOT NULL);
)sql",
};

// Long enough for any analysis another program caches in the file (a few ms of writing), short
// enough that a file locked for good still ends the recording with a message.
constexpr int kRecorderBusyTimeoutMs = 10000;
constexpr std::size_t kKitDataBytes = kit::kSensorCount * 6 * 2;
constexpr std::size_t kWitmotionDataBytes = 6 * 2;
constexpr std::size_t kRecordingDataBytes = kSegmentCount * 6 * 4;

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// A file size limit (ulimit -f) fails a write as a full disk does; SQLite does not always keep
// the EFBIG it got (a write cut short reads as a full disk), so a limit in force is named.
std::string fullOrLimited(const char* full) {
  rlimit lim{};
  if (::getrlimit(RLIMIT_FSIZE, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY) {
    return "the file has reached the size limit for files (ulimit -f, " + std::to_string(lim.rlim_cur) +
           " bytes), or " + full;
  }
  return full;
}

std::string describeRc(sqlite3* db, int rc) {
  switch (rc & 0xFF) {
  case SQLITE_FULL: return fullOrLimited("the disk is full");
  case SQLITE_READONLY: return "the file or its folder is read-only";
  case SQLITE_CANTOPEN: return "it cannot be opened";
  case SQLITE_NOTADB: return "it is not a session file";
  case SQLITE_CORRUPT: return "it is damaged";
  case SQLITE_IOERR: {
    const int err = db ? sqlite3_system_errno(db) : 0;
    if (err == ENOSPC || err == EFBIG) return fullOrLimited("the disk is full");
    if (err == EROFS || err == EACCES || err == EPERM) return "the file or its folder is read-only";
    // SQLite does not always keep errno for a failed write; a full disk is by far the most
    // common cause, a failing device the other.
    if (rc == SQLITE_IOERR_WRITE) return fullOrLimited("the disk is full or cannot be written");
    return std::string("a write failed (") + (err ? std::strerror(err) : "I/O error") + ")";
  }
  default: return db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
  }
}

class Db {
public:
  Db(const std::string& path, int flags) : path_(path) {
    // SQLite would open a FIFO and wait on it for ever, or read a device without end.
    try {
      requireRegularFile(path);
    } catch (const IoError& e) {
      throw SessionError(std::string("session file ") + path + ": " + e.what());
    }
    const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
    if (rc != SQLITE_OK) {
      const std::string why = describeRc(db_, rc);
      sqlite3_close(db_);
      throw SessionError("session file " + path + ": " + why);
    }
    sqlite3_extended_result_codes(db_, 1);
    sqlite3_busy_timeout(db_, 2000);
  }
  ~Db() { sqlite3_close(db_); }
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;
  sqlite3* get() const { return db_; }
  [[noreturn]] void fail(int rc) const { throw SessionError("session file " + path_ + ": " + describeRc(db_, rc)); }
  void exec(const char* sql) const {
    const int rc = sqlite3_exec(db_, sql, nullptr, nullptr, nullptr);
    if (rc != SQLITE_OK) fail(rc);
  }

private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

class Stmt {
public:
  Stmt(const Db& db, const char* sql) : db_(db) {
    const int rc = sqlite3_prepare_v2(db.get(), sql, -1, &st_, nullptr);
    if (rc != SQLITE_OK) db.fail(rc);
  }
  ~Stmt() { sqlite3_finalize(st_); }
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;
  sqlite3_stmt* get() const { return st_; }
  bool row() const {
    const int rc = sqlite3_step(st_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    db_.fail(rc);
  }
  std::string text(int col) const {
    const unsigned char* t = sqlite3_column_text(st_, col);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  std::int64_t integer(int col) const { return sqlite3_column_int64(st_, col); }
  bool isNull(int col) const { return sqlite3_column_type(st_, col) == SQLITE_NULL; }
  std::span<const std::uint8_t> blob(int col) const {
    const void* p = sqlite3_column_blob(st_, col);
    const int n = sqlite3_column_bytes(st_, col);
    return p ? std::span(static_cast<const std::uint8_t*>(p), static_cast<std::size_t>(n))
             : std::span<const std::uint8_t>();
  }

private:
  const Db& db_;
  sqlite3_stmt* st_ = nullptr;
};

int userVersion(const Db& db) {
  Stmt st(db, "PRAGMA user_version");
  return st.row() ? static_cast<int>(st.integer(0)) : 0;
}

void migrate(const Db& db, int from, const std::string& path) {
  if (from > kSchemaVersion) {
    throw SessionError("session file " + path + ": written by a newer GaitTracker (schema " + std::to_string(from) +
                       ", this program reads up to " + std::to_string(kSchemaVersion) + ")");
  }
  if (from == kSchemaVersion) return;
  db.exec("BEGIN IMMEDIATE");
  for (int v = from; v < kSchemaVersion; ++v) db.exec(kMigrations[static_cast<std::size_t>(v)]);
  db.exec(("PRAGMA user_version = " + std::to_string(kSchemaVersion)).c_str());
  db.exec("COMMIT");
}

void putFloat(std::vector<std::uint8_t>& out, float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
}

float getFloat(const std::uint8_t* p) {
  const std::uint32_t u = static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
                          static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

std::int16_t getI16(const std::uint8_t* p) { return static_cast<std::int16_t>(p[0] | (p[1] << 8)); }

std::optional<Source> sourceFromName(std::string_view s) {
  for (Source src : {Source::Kit, Source::WitMotion, Source::Recording}) {
    if (sourceName(src) == s) return src;
  }
  return std::nullopt;
}

void bindText(sqlite3_stmt* st, int col, const std::string& s) {
  sqlite3_bind_text(st, col, s.c_str(), static_cast<int>(s.size()), SQLITE_TRANSIENT);
}

const std::array<const char*, 10> kMetaKeys = {"patient_id", "patient_name", "date",   "clinician", "notes",
                                               "kit_id",     "firmware",     "source", "rate_hz",   "state"};

SessionContents readOpen(const Db& db, const std::string& path) {
  SessionContents c;
  c.schemaVersion = userVersion(db);
  if (c.schemaVersion == 0) throw SessionError("session file " + path + ": it is not a session file");
  if (c.schemaVersion > kSchemaVersion) migrate(db, c.schemaVersion, path); // throws the clear message
  std::map<std::string, std::string> meta;
  {
    Stmt st(db, "SELECT key, value FROM meta");
    while (st.row()) meta[st.text(0)] = st.text(1);
  }
  SessionInfo& info = c.info;
  info.patientId = meta["patient_id"];
  info.patientName = meta["patient_name"];
  info.date = meta["date"];
  info.clinician = meta["clinician"];
  info.notes = meta["notes"];
  info.kitId = meta["kit_id"];
  info.firmware = meta["firmware"];
  for (const char* key : kPatientMetaKeys) {
    if (!meta[key].empty()) info.patient[key] = meta[key];
  }
  const std::optional<Source> src = sourceFromName(meta["source"]);
  if (!src) throw SessionError("session file " + path + ": unknown sample source '" + meta["source"] + "'");
  info.source = *src;
  char* end = nullptr;
  info.rateHz = std::strtod(meta["rate_hz"].c_str(), &end);
  if (!(info.rateHz >= 1.0 && info.rateHz <= 10000.0)) {
    throw SessionError("session file " + path + ": sample rate '" + meta["rate_hz"] + "' is not usable");
  }
  c.interrupted = meta["state"] == "recording";
  if (!meta["t0_s"].empty()) {
    c.t0S = std::strtod(meta["t0_s"].c_str(), &end);
    if (!std::isfinite(c.t0S))
      throw SessionError("session file " + path + ": start time '" + meta["t0_s"] + "' is not usable");
  }
  {
    Stmt st(db, "SELECT id, port FROM stream ORDER BY id");
    while (st.row()) {
      if (st.integer(0) != static_cast<std::int64_t>(info.streams.size())) {
        throw SessionError("session file " + path + ": stream numbers are not 0, 1, 2, ...");
      }
      info.streams.push_back(StreamInfo{st.text(1), {}});
    }
  }
  {
    Stmt st(db, "SELECT stream, slot, segment FROM sensor ORDER BY stream, slot");
    while (st.row()) {
      const std::int64_t s = st.integer(0);
      const std::optional<Segment> seg = segmentFromName(st.text(2));
      if (s < 0 || s >= static_cast<std::int64_t>(info.streams.size()) || !seg ||
          st.integer(1) != static_cast<std::int64_t>(info.streams[static_cast<std::size_t>(s)].segments.size())) {
        throw SessionError("session file " + path + ": the sensor-to-segment table is inconsistent");
      }
      info.streams[static_cast<std::size_t>(s)].segments.push_back(*seg);
    }
  }
  {
    Stmt st(db, "SELECT kind, stream, at_index, count, message, host_time_utc FROM link_event ORDER BY id");
    while (st.row()) {
      c.events.push_back(
          LinkEvent{st.text(0), static_cast<int>(st.integer(1)), st.integer(2), st.integer(3), st.text(4), st.text(5)});
    }
  }
  {
    Stmt st(db, "SELECT idx, label FROM marker ORDER BY idx, id");
    while (st.row()) c.markers.push_back(Marker{st.integer(0), st.text(1)});
  }
  if (c.schemaVersion >= 2) {
    Stmt st(db, "SELECT json FROM analysis ORDER BY id DESC LIMIT 1");
    if (st.row()) c.analysisJson = st.text(0);
  }
  {
    Stmt st(db, "SELECT count(*) FROM sample");
    if (st.row()) c.sampleRows = st.integer(0);
  }
  return c;
}

void checkShape(const SessionContents& c, const std::string& path) {
  const auto& streams = c.info.streams;
  const std::size_t expected = c.info.source == Source::WitMotion ? 1u : static_cast<std::size_t>(kSegmentCount);
  if (streams.empty()) throw SessionError("session file " + path + ": it holds no sample stream");
  for (const StreamInfo& s : streams) {
    if (s.segments.size() != expected) {
      throw SessionError("session file " + path + ": a stream has " + std::to_string(s.segments.size()) +
                         " sensors, expected " + std::to_string(expected));
    }
  }
}

std::string dataSizeError(const std::string& path, std::int64_t idx) {
  return "session file " + path + ": sample " + std::to_string(idx) + " has a damaged data field";
}

Recording loadGridStream(const Db& db, const SessionContents& c, const std::string& path) {
  if (c.info.streams.size() != 1) throw SessionError("session file " + path + ": expected one sample stream");
  const std::vector<Segment>& segs = c.info.streams[0].segments;
  std::array<bool, kSegmentCount> seen{};
  for (Segment s : segs) at(seen, s) = true;
  if (std::count(seen.begin(), seen.end(), true) != kSegmentCount) {
    throw SessionError("session file " + path + ": the sensor-to-segment mapping does not name each segment once");
  }
  Recording r;
  r.rateHz = c.info.rateHz;
  r.t0S = c.t0S;
  const bool kit = c.info.source == Source::Kit;
  Stmt st(db, "SELECT idx, ranges, data FROM sample WHERE stream = 0 ORDER BY idx");
  std::optional<std::int64_t> firstRanges;
  bool rangesChanged = false;
  r.frames.reserve(static_cast<std::size_t>(c.sampleRows));
  while (st.row()) {
    const std::int64_t idx = st.integer(0);
    const auto data = st.blob(2);
    Frame f;
    f.index = idx;
    if (kit) {
      if (data.size() != kKitDataBytes) throw SessionError(dataSizeError(path, idx));
      const auto packed = static_cast<std::uint32_t>(st.integer(1));
      if (!firstRanges) {
        firstRanges = packed;
      } else if (*firstRanges != packed) {
        rangesChanged = true;
      }
      for (std::size_t slot = 0; slot < segs.size(); ++slot) {
        kit::RawImu raw{};
        for (std::size_t k = 0; k < 6; ++k) raw[k] = getI16(data.data() + (slot * 6 + k) * 2);
        const auto codes = kit::unpackRanges(static_cast<std::uint8_t>(packed >> (8 * slot)));
        at(f.imu, segs[slot]) = kit::toImuSample(raw, codes);
        if (firstRanges == packed) at(r.ranges, segs[slot]) = kit::toSensorRange(codes);
      }
    } else {
      if (data.size() != kRecordingDataBytes) throw SessionError(dataSizeError(path, idx));
      for (std::size_t slot = 0; slot < segs.size(); ++slot) {
        ImuSample& s = at(f.imu, segs[slot]);
        for (int k = 0; k < 3; ++k) {
          s.accSensorMs2[k] = getFloat(data.data() + (slot * 6 + static_cast<std::size_t>(k)) * 4);
          s.gyrSensorRadS[k] = getFloat(data.data() + (slot * 6 + 3 + static_cast<std::size_t>(k)) * 4);
        }
      }
    }
    r.frames.push_back(f);
  }
  if (rangesChanged) r.warnings.push_back("the full-scale ranges changed during the session");
  return r;
}

void addSessionContext(Recording& r, const SessionContents& c) {
  r.metadata["patient_id"] = c.info.patientId;
  // What the clinician entered goes with the recording, so that reopening it (the app, the
  // report) shows it again (issue 15).
  if (!c.info.patientName.empty()) r.metadata["patient_name"] = c.info.patientName;
  if (!c.info.clinician.empty()) r.metadata["clinician"] = c.info.clinician;
  if (!c.info.notes.empty()) r.metadata["notes"] = c.info.notes;
  for (const auto& [key, value] : c.info.patient) r.metadata[key] = value;
  if (!c.info.date.empty()) r.metadata["date"] = c.info.date;
  if (!c.info.kitId.empty()) r.metadata["kit_id"] = c.info.kitId;
  const bool recovered =
      std::any_of(c.events.begin(), c.events.end(), [](const LinkEvent& e) { return e.kind == "interrupted"; });
  if (c.interrupted || recovered) {
    r.warnings.push_back("the recording was interrupted and never closed; what was saved is used");
  }
  std::int64_t lost = 0;
  for (const LinkEvent& e : c.events) {
    if (e.kind == "gap") lost += e.count;
    if (e.kind == "counter_restart_at") r.counterRestartIndices.push_back(e.atIndex);
  }
  std::sort(r.counterRestartIndices.begin(), r.counterRestartIndices.end());
  if (lost > 0) {
    // The duration to one sample period, the precision it has: 5 samples at 100 Hz are "0.05 s".
    const int decimals =
        c.info.rateHz >= 1.0 && c.info.rateHz < 1e6 ? static_cast<int>(std::ceil(std::log10(c.info.rateHz) - 1e-9)) : 3;
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.*f", decimals, static_cast<double>(lost) / c.info.rateHz);
    r.warnings.push_back("the link lost " + std::to_string(lost) + (lost == 1 ? " sample (" : " samples (") + seconds +
                         " s); the gaps are kept as gaps");
  }
}

// An empty regular file with no journal or log beside it (nobody is writing it: a recorder holds
// its lock from the first byte on, and a session is never empty once created).
bool isLeftoverOfAFailedStart(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode) || st.st_size != 0) return false;
  for (const char* suffix : {"-wal", "-journal"}) {
    struct stat log {};
    if (::lstat((path + suffix).c_str(), &log) == 0) return false;
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return false;
  const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  ::close(fd);
  return free;
}

int tryLock(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return -1;
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

} // namespace

std::string_view sourceName(Source s) {
  switch (s) {
  case Source::Kit: return "kit";
  case Source::WitMotion: return "witmotion";
  case Source::Recording: return "recording";
  }
  return "kit";
}

std::string networkFileSystemWarning(const std::string& folder) {
  struct statfs fs {};
  if (::statfs(folder.c_str(), &fs) != 0) return {};
  switch (static_cast<unsigned long>(fs.f_type)) {
  case 0x6969:     // NFS
  case 0x517B:     // SMB
  case 0xFF534D42: // CIFS
  case 0xFE534D42: // SMB2
  case 0x65735546: // FUSE (sshfs and alike)
  case 0x01021997: // 9P
  case 0x00C36400: // Ceph
  case 0x5346414F: // AFS
    return "the folder " + folder +
           " is on a network file system: SQLite's write-ahead log is unsafe there, so the session is written with "
           "a rollback journal (slower); record to a local disk and copy the closed file instead";
  default: return {};
  }
}

bool looksLikeSessionFile(const std::string& path) {
  try {
    requireRegularFile(path); // no descriptor opened (and closed) for a FIFO or a device
    // Never blocks: a FIFO or a device is no session file (and the CSV reader says what it is).
    const InputFile in(path);
    char head[16] = {};
    return in.readAt(0, head, sizeof head) == sizeof head && std::memcmp(head, "SQLite format 3\0", 16) == 0;
  } catch (const IoError&) {
    return false;
  }
}

std::unique_ptr<Recorder> Recorder::create(const std::string& path, const SessionInfo& info,
                                           const RecorderOptions& options) {
  if (info.patientId.empty()) throw SessionError("session file " + path + ": a patient identifier is required");
  if (info.streams.empty()) throw SessionError("session file " + path + ": no sample stream described");
  // Owner-only from the first byte, whatever the umask: SQLite gives its journal and WAL files
  // the mode of the database file.
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0 && errno == EEXIST && isLeftoverOfAFailedStart(path)) {
    // An empty file with no log beside it holds nothing: what a full disk left at the start of
    // an earlier recording of this name (issue 14 item 10). It does not block this one.
    ::unlink(path.c_str());
    fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  }
  if (fd < 0) {
    const int err = errno;
    if (err == EEXIST) throw SessionError("session file " + path + ": it exists already; choose another name");
    if (err == EACCES || err == EROFS || err == EPERM) {
      throw SessionError("session file " + path + ": the folder is read-only; choose a folder you can write to");
    }
    if (err == ENOSPC) throw SessionError("session file " + path + ": the disk is full");
    throw SessionError("session file " + path + ": cannot be created (" + std::strerror(err) + ")");
  }
  ::fchmod(fd, 0600);
  ::close(fd);

  try {
    return createOn(path, info, options);
  } catch (const SessionError&) {
    // Nothing was recorded yet: what the failed start wrote is not left to block the name.
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) ::unlink((path + suffix).c_str());
    throw;
  }
}

std::unique_ptr<Recorder> Recorder::createOn(const std::string& path, const SessionInfo& info,
                                             const RecorderOptions& options) {
  std::unique_ptr<Recorder> r(new Recorder());
  r->path_ = path;
  r->lastCommit_ = std::chrono::steady_clock::now();
  r->lastIndex_.resize(info.streams.size());
  r->commitInterval_ = options.commitInterval;
  r->rateHz_ = info.rateHz;
  const std::string folder = std::filesystem::path(path).parent_path().empty()
                                 ? std::string(".")
                                 : std::filesystem::path(path).parent_path().string();
  const std::string nfs = networkFileSystemWarning(folder);
  if (!nfs.empty()) {
    r->warnings_.push_back(nfs);
    r->wal_ = false;
  }
  int rc = sqlite3_open_v2(path.c_str(), &r->db_, SQLITE_OPEN_READWRITE, nullptr);
  if (rc != SQLITE_OK) r->fail("cannot be opened", rc);
  sqlite3_extended_result_codes(r->db_, 1);
  // Another program may write the same file while it records (an analysis cached by `analyze` or
  // the app): wait for its short write instead of ending the recording with SQLITE_BUSY. The
  // samples meanwhile wait in the link's and the recorder's buffers.
  sqlite3_busy_timeout(r->db_, kRecorderBusyTimeoutMs);
  r->lockFd_ = tryLock(path);
  auto exec = [&](const std::string& sql) {
    const int e = sqlite3_exec(r->db_, sql.c_str(), nullptr, nullptr, nullptr);
    if (e != SQLITE_OK) r->fail("cannot be written", e);
  };
  exec(r->wal_ ? "PRAGMA journal_mode = WAL" : "PRAGMA journal_mode = DELETE");
  // FULL: a commit survives a power cut too, not only a crash of the program.
  exec("PRAGMA synchronous = FULL");
  exec("BEGIN IMMEDIATE");
  for (const char* m : kMigrations) exec(m);
  exec("PRAGMA user_version = " + std::to_string(kSchemaVersion));
  {
    sqlite3_stmt* st = nullptr;
    sqlite3_prepare_v2(r->db_, "INSERT INTO meta(key, value) VALUES(?, ?)", -1, &st, nullptr);
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.17g", info.rateHz);
    const std::array<std::string, 10> values = {
        info.patientId, info.patientName, info.date,     info.clinician,
        info.notes,     info.kitId,       info.firmware, std::string(sourceName(info.source)),
        rate,           "recording"};
    for (std::size_t i = 0; i < values.size(); ++i) {
      sqlite3_reset(st);
      bindText(st, 1, kMetaKeys[i]);
      bindText(st, 2, values[i]);
      r->step(st, "cannot be written");
    }
    for (const char* key : kPatientMetaKeys) {
      const auto it = info.patient.find(key);
      if (it == info.patient.end() || it->second.empty()) continue;
      sqlite3_reset(st);
      bindText(st, 1, key);
      bindText(st, 2, it->second);
      r->step(st, "cannot be written");
    }
    sqlite3_finalize(st);
  }
  for (std::size_t s = 0; s < info.streams.size(); ++s) {
    sqlite3_stmt* st = nullptr;
    sqlite3_prepare_v2(r->db_, "INSERT INTO stream(id, port) VALUES(?, ?)", -1, &st, nullptr);
    sqlite3_bind_int64(st, 1, static_cast<sqlite3_int64>(s));
    bindText(st, 2, info.streams[s].port);
    r->step(st, "cannot be written");
    sqlite3_finalize(st);
    for (std::size_t slot = 0; slot < info.streams[s].segments.size(); ++slot) {
      sqlite3_prepare_v2(r->db_, "INSERT INTO sensor(stream, slot, segment) VALUES(?, ?, ?)", -1, &st, nullptr);
      sqlite3_bind_int64(st, 1, static_cast<sqlite3_int64>(s));
      sqlite3_bind_int64(st, 2, static_cast<sqlite3_int64>(slot));
      bindText(st, 3, std::string(segmentName(info.streams[s].segments[slot])));
      r->step(st, "cannot be written");
      sqlite3_finalize(st);
    }
  }
  exec("COMMIT");
  auto prepare = [&](const char* sql, sqlite3_stmt** st) {
    const int e = sqlite3_prepare_v2(r->db_, sql, -1, st, nullptr);
    if (e != SQLITE_OK) r->fail("cannot be written", e);
  };
  prepare("INSERT INTO sample(stream, idx, time_us, ranges, data) VALUES(?, ?, ?, ?, ?)", &r->insertSample_);
  prepare("INSERT INTO link_event(kind, stream, at_index, count, message, host_time_utc) VALUES(?, ?, ?, ?, ?, ?)",
          &r->insertEvent_);
  prepare("INSERT INTO marker(idx, label) VALUES(?, ?)", &r->insertMarker_);
  return r;
}

Recorder::~Recorder() {
  if (db_ && !failed_) {
    try {
      close();
    } catch (const SessionError&) {
      // The destructor cannot report; close() is where errors are seen.
    }
  }
  sqlite3_finalize(insertSample_);
  sqlite3_finalize(insertEvent_);
  sqlite3_finalize(insertMarker_);
  if (db_) sqlite3_close(db_);
  if (lockFd_ >= 0) ::close(lockFd_);
}

void Recorder::fail(const std::string& what, int rc) {
  std::string why = describeRc(db_, rc);
  if (db_ && inTransaction_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  inTransaction_ = false;
  failed_ = true;
  if (committedSamples_ > 0 || what != "cannot be opened") {
    why += "; recording stopped, the " + std::to_string(committedSamples_) + " samples saved before are kept";
    // The committed samples may sit in the write-ahead log: fold in what can be; if the disk
    // has no room for that, the log is part of the session and must travel with it.
    if (db_ && wal_ && committedSamples_ > 0) {
      int logPages = 0, folded = 0;
      const int ck = sqlite3_wal_checkpoint_v2(db_, nullptr, SQLITE_CHECKPOINT_TRUNCATE, &logPages, &folded);
      if (ck != SQLITE_OK) {
        why += " in " + path_ + " and " + path_ + "-wal, which belongs to it: copy or move the two together (" + path_ +
               " alone lacks them; opened here once with space free, it takes them in)";
      }
    }
  }
  throw SessionError("session file " + path_ + ": " + why);
}

void Recorder::step(sqlite3_stmt* st, const char* what) {
  const int rc = sqlite3_step(st);
  if (rc != SQLITE_DONE) fail(what, rc);
}

void Recorder::begin() {
  if (failed_) throw SessionError("session file " + path_ + ": recording has stopped after an earlier error");
  if (inTransaction_) return;
  // IMMEDIATE takes the write lock now, where the busy timeout applies; a deferred transaction
  // that upgrades later can get SQLITE_BUSY without waiting.
  const int rc = sqlite3_exec(db_, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr);
  if (rc != SQLITE_OK) fail("cannot be written", rc);
  inTransaction_ = true;
}

void Recorder::noteIndex(int stream, std::int64_t idx) {
  std::optional<std::int64_t>& last = lastIndex_.at(static_cast<std::size_t>(stream));
  if (last && idx > *last + 1) {
    // The recorder sees every sample that reaches the file, so it is the one that logs gaps.
    log(LinkEvent{"gap",
                  stream,
                  *last + 1,
                  idx - *last - 1,
                  std::to_string(idx - *last - 1) + " samples missing after sample " + std::to_string(*last),
                  {}});
  }
  if (!last || idx > *last) last = idx;
}

void Recorder::appendKit(std::int64_t idx, const kit::SampleFrame& frame) {
  begin();
  if (!lastIndex_.at(0)) {
    firstKitIndex_ = idx;
    writeTrialStart();
  }
  noteIndex(0, idx);
  // The decoder keeps indices increasing over a restart of the kit's counter; the recorder,
  // which sees every sample's counter, logs at which sample the time base was lost, so that
  // the analysis splits bouts and calibrates again there (docs/session-files.md).
  if (lastKitCounter_ && static_cast<std::int32_t>(frame.counter - *lastKitCounter_) <= 0) {
    log(LinkEvent{"counter_restart_at",
                  0,
                  idx,
                  1,
                  "the kit's sample counter went back from " + std::to_string(*lastKitCounter_) + " to " +
                      std::to_string(frame.counter) + " at sample " + std::to_string(idx) + " (the kit restarted)",
                  {}});
  }
  lastKitCounter_ = frame.counter;
  std::uint8_t data[kKitDataBytes];
  std::size_t p = 0;
  for (const kit::RawImu& imu : frame.raw) {
    for (std::int16_t v : imu) {
      data[p++] = static_cast<std::uint8_t>(static_cast<std::uint16_t>(v) & 0xFF);
      data[p++] = static_cast<std::uint8_t>(static_cast<std::uint16_t>(v) >> 8);
    }
  }
  std::int64_t packed = 0;
  for (std::size_t i = 0; i < frame.ranges.size(); ++i)
    packed |= static_cast<std::int64_t>(kit::packRanges(frame.ranges[i])) << (8 * i);
  sqlite3_reset(insertSample_);
  sqlite3_bind_int64(insertSample_, 1, 0);
  sqlite3_bind_int64(insertSample_, 2, idx);
  sqlite3_bind_null(insertSample_, 3);
  sqlite3_bind_int64(insertSample_, 4, packed);
  sqlite3_bind_blob(insertSample_, 5, data, sizeof data, SQLITE_TRANSIENT);
  step(insertSample_, "cannot be written");
  ++pendingSamples_;
  commitIfDue();
}

void Recorder::appendWitmotion(int stream, const witmotion::Sample& sample) {
  if (stream < 0 || static_cast<std::size_t>(stream) >= lastIndex_.size()) {
    throw SessionError("session file " + path_ + ": stream " + std::to_string(stream) + " was not declared");
  }
  begin();
  noteIndex(stream, sample.index);
  std::uint8_t data[kWitmotionDataBytes];
  for (std::size_t k = 0; k < 6; ++k) {
    data[2 * k] = static_cast<std::uint8_t>(static_cast<std::uint16_t>(sample.raw[k]) & 0xFF);
    data[2 * k + 1] = static_cast<std::uint8_t>(static_cast<std::uint16_t>(sample.raw[k]) >> 8);
  }
  sqlite3_reset(insertSample_);
  sqlite3_bind_int64(insertSample_, 1, stream);
  sqlite3_bind_int64(insertSample_, 2, sample.index);
  if (sample.moduleTimeS) {
    sqlite3_bind_int64(insertSample_, 3, static_cast<sqlite3_int64>(std::llround(*sample.moduleTimeS * 1e6)));
  } else {
    sqlite3_bind_null(insertSample_, 3);
  }
  sqlite3_bind_null(insertSample_, 4);
  sqlite3_bind_blob(insertSample_, 5, data, sizeof data, SQLITE_TRANSIENT);
  step(insertSample_, "cannot be written");
  ++pendingSamples_;
  commitIfDue();
}

void Recorder::appendRecordingFrame(const Frame& frame) {
  begin();
  noteIndex(0, frame.index);
  std::vector<std::uint8_t> data;
  data.reserve(kRecordingDataBytes);
  // Slots follow the segment order: an imported recording's mapping is the identity.
  for (const ImuSample& s : frame.imu) {
    for (int k = 0; k < 3; ++k) putFloat(data, s.accSensorMs2[k]);
    for (int k = 0; k < 3; ++k) putFloat(data, s.gyrSensorRadS[k]);
  }
  sqlite3_reset(insertSample_);
  sqlite3_bind_int64(insertSample_, 1, 0);
  sqlite3_bind_int64(insertSample_, 2, frame.index);
  sqlite3_bind_null(insertSample_, 3);
  sqlite3_bind_null(insertSample_, 4);
  sqlite3_bind_blob(insertSample_, 5, data.data(), static_cast<int>(data.size()), SQLITE_TRANSIENT);
  step(insertSample_, "cannot be written");
  ++pendingSamples_;
  commitIfDue();
}

void Recorder::log(const LinkEvent& e) {
  begin();
  sqlite3_reset(insertEvent_);
  bindText(insertEvent_, 1, e.kind);
  sqlite3_bind_int64(insertEvent_, 2, e.stream);
  sqlite3_bind_int64(insertEvent_, 3, e.atIndex);
  sqlite3_bind_int64(insertEvent_, 4, e.count);
  bindText(insertEvent_, 5, e.message);
  bindText(insertEvent_, 6, e.hostTimeUtc.empty() ? utcNow() : e.hostTimeUtc);
  step(insertEvent_, "cannot be written");
}

void Recorder::addMarker(const Marker& m) {
  begin();
  sqlite3_reset(insertMarker_);
  sqlite3_bind_int64(insertMarker_, 1, m.index);
  bindText(insertMarker_, 2, m.label);
  step(insertMarker_, "cannot be written");
}

void Recorder::writeTrialStart() {
  // The kit's counter runs from when it started streaming, not from this trial: the trial's
  // time starts at 0 with its first sample (issue 15: a 78.7 s trial read 31.39-110.13 s).
  if (!firstKitIndex_) return;
  const std::int64_t idx = *firstKitIndex_;
  char t0[32];
  std::snprintf(t0, sizeof t0, "%.17g", idx == 0 ? 0.0 : -static_cast<double>(idx) / rateHz_);
  setMeta("t0_s", t0);
}

void Recorder::setMeta(const std::string& key, const std::string& value) {
  if (key == "rate_hz") {
    // The kit's confirmed rate (its STATUS) may come after the first sample: the start follows it.
    const double rate = std::strtod(value.c_str(), nullptr);
    if (std::isfinite(rate) && rate > 0.0 && rate != rateHz_) {
      rateHz_ = rate;
      writeTrialStart();
    }
  }
  begin();
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db_, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)", -1, &st, nullptr);
  bindText(st, 1, key);
  bindText(st, 2, value);
  const int rc = sqlite3_step(st);
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE) fail("cannot be written", rc);
}

void Recorder::commitIfDue() {
  if (std::chrono::steady_clock::now() - lastCommit_ >= commitInterval_) commit();
}

void Recorder::commit() {
  lastCommit_ = std::chrono::steady_clock::now();
  if (!inTransaction_) return;
  const int rc = sqlite3_exec(db_, "COMMIT", nullptr, nullptr, nullptr);
  if (rc != SQLITE_OK) fail("cannot be written", rc);
  inTransaction_ = false;
  committedSamples_ += pendingSamples_;
  pendingSamples_ = 0;
}

void Recorder::close() {
  if (failed_) throw SessionError("session file " + path_ + ": recording has stopped after an earlier error");
  begin();
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db_, "UPDATE meta SET value = 'closed' WHERE key = 'state'", -1, &st, nullptr);
  const int rc = sqlite3_step(st);
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE) fail("cannot be written", rc);
  commit();
  // Back to one file: fold the log into the database and drop it.
  int e = sqlite3_exec(db_, "PRAGMA wal_checkpoint(TRUNCATE)", nullptr, nullptr, nullptr);
  if (e == SQLITE_OK) e = sqlite3_exec(db_, "PRAGMA journal_mode = DELETE", nullptr, nullptr, nullptr);
  // A reader still open (the app showing this session) keeps the log in use: the samples are
  // committed in it and the next writer folds it in, so that is no failure.
  if (e != SQLITE_OK && (e & 0xFF) != SQLITE_BUSY && (e & 0xFF) != SQLITE_LOCKED) fail("cannot be closed", e);
  sqlite3_finalize(insertSample_);
  sqlite3_finalize(insertEvent_);
  sqlite3_finalize(insertMarker_);
  insertSample_ = insertEvent_ = insertMarker_ = nullptr;
  sqlite3_close(db_);
  db_ = nullptr;
}

SessionContents readSession(const std::string& path) {
  if (!looksLikeSessionFile(path)) {
    if (!std::filesystem::exists(path)) throw SessionError("session file " + path + ": it does not exist");
    throw SessionError("session file " + path + ": it is not a session file");
  }
  Db db(path, SQLITE_OPEN_READONLY);
  SessionContents c = readOpen(db, path);
  if (c.schemaVersion < kSchemaVersion && ::access(path.c_str(), W_OK) == 0) {
    Db rw(path, SQLITE_OPEN_READWRITE);
    migrate(rw, c.schemaVersion, path);
    return readOpen(rw, path);
  }
  return c;
}

Recording loadSessionRecording(const std::string& path) {
  const SessionContents c = readSession(path);
  checkShape(c, path);
  Db db(path, SQLITE_OPEN_READONLY);
  Recording r;
  if (c.info.source == Source::WitMotion) {
    if (c.info.streams.size() != kSegmentCount) {
      throw SessionError("session file " + path + ": " + std::to_string(c.info.streams.size()) +
                         " WitMotion modules; a recording needs four (one module is exported as a single-sensor CSV)");
    }
    std::array<std::vector<witmotion::Sample>, kSegmentCount> modules;
    for (int s = 0; s < kSegmentCount; ++s) modules[static_cast<std::size_t>(s)] = loadWitmotionStream(path, s);
    witmotion::AlignParams params;
    params.rateHz = c.info.rateHz;
    for (int s = 0; s < kSegmentCount; ++s)
      params.segmentOfModule[static_cast<std::size_t>(s)] = c.info.streams[static_cast<std::size_t>(s)].segments[0];
    witmotion::Alignment a = witmotion::alignModules(modules, params);
    r = std::move(a.recording);
  } else {
    r = loadGridStream(db, c, path);
  }
  if (r.frames.empty()) throw SessionError("session file " + path + ": it holds no samples");
  addSessionContext(r, c);
  return r;
}

std::vector<witmotion::Sample> loadWitmotionStream(const std::string& path, int stream) {
  Db db(path, SQLITE_OPEN_READONLY);
  Stmt st(db, "SELECT idx, time_us, data FROM sample WHERE stream = ? ORDER BY idx");
  sqlite3_bind_int64(st.get(), 1, stream);
  std::vector<witmotion::Sample> out;
  while (st.row()) {
    witmotion::Sample s;
    s.index = st.integer(0);
    if (!st.isNull(1)) s.moduleTimeS = static_cast<double>(st.integer(1)) * 1e-6;
    const auto data = st.blob(2);
    if (data.size() != kWitmotionDataBytes) throw SessionError(dataSizeError(path, s.index));
    for (std::size_t k = 0; k < 6; ++k) s.raw[k] = getI16(data.data() + 2 * k);
    out.push_back(s);
  }
  return out;
}

std::int64_t recoverInterrupted(const std::string& path) {
  Db db(path, SQLITE_OPEN_READWRITE);
  SessionContents c = readOpen(db, path);
  if (c.schemaVersion < kSchemaVersion) migrate(db, c.schemaVersion, path);
  if (c.interrupted) {
    db.exec("BEGIN IMMEDIATE");
    Stmt ins(db, "INSERT INTO link_event(kind, stream, at_index, count, message, host_time_utc) "
                 "VALUES('interrupted', 0, (SELECT coalesce(max(idx), -1) FROM sample WHERE stream = 0), 0, "
                 "'the recording stopped without closing the file; recovered what was saved', ?)");
    bindText(ins.get(), 1, utcNow());
    ins.row();
    db.exec("UPDATE meta SET value = 'closed' WHERE key = 'state'");
    db.exec("COMMIT");
  }
  db.exec("PRAGMA wal_checkpoint(TRUNCATE)");
  db.exec("PRAGMA journal_mode = DELETE");
  return c.sampleRows;
}

std::vector<std::string> findInterruptedSessions(const std::string& folder) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    if (!entry.is_regular_file(ec)) continue;
    const std::string p = entry.path().string();
    if (!looksLikeSessionFile(p)) continue;
    const int fd = tryLock(p);
    if (fd < 0) continue; // a recorder holds it: not interrupted
    ::close(fd);
    try {
      if (readSession(p).interrupted) out.push_back(p);
    } catch (const SessionError&) {
      // A file that cannot be read is not offered for recovery; opening it will say why.
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string storedAnalysisVersion(const std::string& path) {
  Db db(path, SQLITE_OPEN_READONLY);
  const int v = userVersion(db);
  if (v == 0) throw SessionError("session file " + path + ": it is not a session file");
  if (v < 2) return {}; // the analysis table came with schema 2
  Stmt st(db, "SELECT program_version FROM analysis ORDER BY id DESC LIMIT 1");
  return st.row() ? st.text(0) : std::string();
}

void storeAnalysis(const std::string& path, const std::string& programVersion, const std::string& json) {
  Db db(path, SQLITE_OPEN_READWRITE);
  const int v = userVersion(db);
  if (v == 0) throw SessionError("session file " + path + ": it is not a session file");
  migrate(db, v, path);
  Stmt st(db, "INSERT INTO analysis(program_version, created_utc, json) VALUES(?, ?, ?)");
  bindText(st.get(), 1, programVersion);
  bindText(st.get(), 2, utcNow());
  bindText(st.get(), 3, json);
  st.row();
}

// The session library's edits.

std::map<std::string, std::string> readMeta(const std::string& path) {
  Db db(path, SQLITE_OPEN_READONLY);
  if (userVersion(db) == 0) throw SessionError("session file " + path + ": it is not a session file");
  std::map<std::string, std::string> meta;
  Stmt st(db, "SELECT key, value FROM meta");
  while (st.row()) meta[st.text(0)] = st.text(1);
  return meta;
}

void setEditableMeta(const std::string& path, const std::string& key, const std::string& value) {
  const bool measurement = std::find_if(kMeasurementMetaKeys.begin(), kMeasurementMetaKeys.end(),
                                        [&](const char* k) { return key == k; }) != kMeasurementMetaKeys.end();
  if (key != "title" && key != "tags" && key != "notes" && !measurement) {
    throw SessionError("session file " + path + ": '" + key + "' cannot be changed after recording");
  }
  Db db(path, SQLITE_OPEN_READWRITE);
  const int v = userVersion(db);
  if (v == 0) throw SessionError("session file " + path + ": it is not a session file");
  migrate(db, v, path);
  Stmt st(db,
          value.empty() ? "DELETE FROM meta WHERE key = ?" : "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)");
  bindText(st.get(), 1, key);
  if (!value.empty()) bindText(st.get(), 2, value);
  st.row();
}

void pseudonymise(const std::string& path, const std::string& pseudonym) {
  Db db(path, SQLITE_OPEN_READWRITE);
  const int v = userVersion(db);
  if (v == 0) throw SessionError("session file " + path + ": it is not a session file");
  migrate(db, v, path);
  db.exec("BEGIN IMMEDIATE");
  {
    Stmt st(db, "UPDATE meta SET value = ? WHERE key = 'patient_id'");
    bindText(st.get(), 1, pseudonym);
    st.row();
  }
  // Kept by name, not dropped by name: whatever free text a later version adds (a birth year, a
  // referral) is dropped until it is listed here as safe. The date stays: the longitudinal view
  // of a study needs it.
  db.exec("DELETE FROM meta WHERE key NOT IN ('patient_id', 'date', 'source', 'rate_hz', 'state', 't0_s', "
          "'firmware')");
  db.exec("UPDATE marker SET label = ''");
  db.exec("UPDATE stream SET port = ''");
  // The link's log keeps what happened and when, not its words: they name device paths.
  db.exec("UPDATE link_event SET message = kind");
  db.exec("DELETE FROM analysis");
  db.exec("COMMIT");
  db.exec("VACUUM");
}

} // namespace gt::io::session
