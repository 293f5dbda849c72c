// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/io/sqlite.h"

#include <sqlite3.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include <sys/resource.h>

namespace gt::io::sqlite {

namespace {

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

} // namespace

std::string describe(sqlite3* db, int rc) {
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

Database::Database(const std::string& path, OpenOptions options) : options_(std::move(options)) {
  const int rc = sqlite3_open_v2(path.c_str(), &db_, options_.flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string why = describe(db_, rc);
    sqlite3_close(db_);
    db_ = nullptr;
    options_.raise(options_.what + ": " + why);
  }
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, options_.busyTimeoutMs);
}

Database::~Database() { sqlite3_close(db_); }

void Database::fail(int rc) const {
  options_.raise(options_.what + ": " + describe(db_, rc));
  std::abort(); // a Raise that returned is a bug
}

void Database::exec(const std::string& sql) const {
  const int rc = execCode(sql);
  if (rc != SQLITE_OK) fail(rc);
}

int Database::execCode(const std::string& sql) const {
  return sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr);
}

int Database::userVersion() const {
  Statement st(*this, "PRAGMA user_version");
  return st.row() ? static_cast<int>(st.integer(0)) : 0;
}

void Database::rollbackQuietly() const { sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr); }

Statement::Statement(const Database& db, const std::string& sql) : db_(db) {
  const int rc = sqlite3_prepare_v2(db.get(), sql.c_str(), -1, &st_, nullptr);
  if (rc != SQLITE_OK) db.fail(rc);
}

Statement::~Statement() { sqlite3_finalize(st_); }

Statement& Statement::text(int column, const std::string& value) {
  sqlite3_bind_text(st_, column, value.c_str(), static_cast<int>(value.size()), SQLITE_TRANSIENT);
  return *this;
}

Statement& Statement::integer(int column, std::int64_t value) {
  sqlite3_bind_int64(st_, column, value);
  return *this;
}

Statement& Statement::real(int column, double value) {
  if (std::isfinite(value))
    sqlite3_bind_double(st_, column, value);
  else
    sqlite3_bind_null(st_, column);
  return *this;
}

Statement& Statement::blob(int column, std::span<const std::uint8_t> value) {
  sqlite3_bind_blob(st_, column, value.data(), static_cast<int>(value.size()), SQLITE_TRANSIENT);
  return *this;
}

Statement& Statement::null(int column) {
  sqlite3_bind_null(st_, column);
  return *this;
}

bool Statement::row() {
  const int rc = sqlite3_step(st_);
  if (rc == SQLITE_ROW) return true;
  if (rc != SQLITE_DONE) db_.fail(rc);
  return false;
}

int Statement::stepCode() { return sqlite3_step(st_); }

Statement& Statement::reset() {
  sqlite3_reset(st_);
  return *this;
}

std::string Statement::text(int column) const {
  const unsigned char* t = sqlite3_column_text(st_, column);
  return t ? reinterpret_cast<const char*>(t) : "";
}

std::int64_t Statement::integer(int column) const { return sqlite3_column_int64(st_, column); }

double Statement::real(int column) const {
  return sqlite3_column_type(st_, column) == SQLITE_NULL ? std::nan("") : sqlite3_column_double(st_, column);
}

bool Statement::isNull(int column) const { return sqlite3_column_type(st_, column) == SQLITE_NULL; }

std::span<const std::uint8_t> Statement::blob(int column) const {
  const void* p = sqlite3_column_blob(st_, column);
  const int n = sqlite3_column_bytes(st_, column);
  return p ? std::span(static_cast<const std::uint8_t*>(p), static_cast<std::size_t>(n))
           : std::span<const std::uint8_t>();
}

} // namespace gt::io::sqlite
