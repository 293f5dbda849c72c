// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/io/session/schema.h"
#include "core/io/errors.h"
#include "core/io/files.h"

#include <sqlite3.h>

#include <cstring>
#include <ctime>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/vfs.h>
#include <unistd.h>

namespace gt::io::session {

namespace detail {

const std::array<const char*, kSchemaVersion>& migrations() {
  static constexpr std::array<const char*, kSchemaVersion> steps = {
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
  return steps;
}

void raise(const std::string& message) { throw SessionError(message); }

std::unique_ptr<sqlite::Database> open(const std::string& path, int flags, int busyTimeoutMs) {
  try {
    requireRegularFile(path);
  } catch (const IoError& e) {
    throw SessionError(std::string("session file ") + path + ": " + e.what());
  }
  return std::make_unique<sqlite::Database>(path,
                                            sqlite::OpenOptions{flags, busyTimeoutMs, "session file " + path, raise});
}

void migrate(const sqlite::Database& db, int from, const std::string& path) {
  if (from > kSchemaVersion) {
    throw SessionError("session file " + path + ": written by a newer GaitTracker (schema " + std::to_string(from) +
                       ", this program reads up to " + std::to_string(kSchemaVersion) + ")");
  }
  if (from == kSchemaVersion) return;
  db.exec("BEGIN IMMEDIATE");
  for (int v = from; v < kSchemaVersion; ++v) db.exec(migrations()[static_cast<std::size_t>(v)]);
  db.exec("PRAGMA user_version = " + std::to_string(kSchemaVersion));
  db.exec("COMMIT");
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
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

std::optional<Source> sourceFromName(std::string_view s) {
  for (Source src : {Source::Kit, Source::WitMotion, Source::Recording}) {
    if (sourceName(src) == s) return src;
  }
  return std::nullopt;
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

} // namespace detail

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

} // namespace gt::io::session
