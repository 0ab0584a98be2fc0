#include "replan/experiments/sqlite.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>
#include <thread>

#include <sqlite3.h>

#include "replan/core/error.hpp"

namespace replan::experiments {

namespace {

bool is_busy(int rc) { return (rc & 0xff) == SQLITE_BUSY || (rc & 0xff) == SQLITE_LOCKED; }

// Bytes 18 and 19 of an SQLite header are 2 and 2 in WAL mode.
bool header_says_wal(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return false;
  unsigned char h[20] = {0};
  const ::ssize_t n = ::pread(fd, h, sizeof h, 0);
  ::close(fd);
  return n == static_cast<::ssize_t>(sizeof h) && std::memcmp(h, "SQLite format 3", 16) == 0 && h[18] == 2 &&
         h[19] == 2;
}

std::string quoted(const std::string& identifier) {
  std::string q = "\"";
  for (const char ch : identifier) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

}  // namespace

std::string sqlite_uri(const std::string& path, const std::string& query) {
  // An absolute path gets an empty authority (file:///a/b), so that one starting with "//"
  // is not read as a host name; everything but unreserved characters is percent-encoded.
  std::string u = path.empty() || path[0] != '/' ? "file:" : "file://";
  const char* hex = "0123456789ABCDEF";
  for (const char ch : path) {
    const auto c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      u += ch;
    } else {
      u += '%';
      u += hex[c >> 4];
      u += hex[c & 15];
    }
  }
  return query.empty() ? u : u + "?" + query;
}

void Connection::open(const std::string& uri, int flags) {
  uri_ = uri;
  if (sqlite3_open_v2(uri.c_str(), &db_, flags | SQLITE_OPEN_URI | SQLITE_OPEN_FULLMUTEX, nullptr) !=
      SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    close();
    throw Error("results database '" + printable(path_) + "': cannot open: " + why);
  }
  sqlite3_busy_timeout(db_, kBusyTimeoutSeconds * 1000);
}

void Connection::close() {
  sqlite3_close(db_);
  db_ = nullptr;
}

Connection::Connection(const std::string& path, Mode mode) : path_(path) {
  if (mode == Mode::read_write_create) {
    open(sqlite_uri(path, ""), SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    return;
  }
  // To read. A WAL-mode database without its -wal file is open in no process (SQLite keeps
  // the -wal file while any connection has it open): read it as immutable, so that SQLite
  // creates no -wal and -shm files beside it (the directory may be read-only; reading never
  // writes). Otherwise (a runner is writing, or a killed one left its log) read through the
  // log, which needs the -shm file; when that cannot be created, an empty log is no loss.
  const std::string log = path + "-wal";
  struct stat log_stat {};
  const bool has_log = ::stat(log.c_str(), &log_stat) == 0;
  if (!has_log && header_says_wal(path)) {
    open(sqlite_uri(path, "mode=ro&immutable=1"), SQLITE_OPEN_READONLY);
    immutable_ = true;
    return;
  }
  open(sqlite_uri(path, "mode=ro"), SQLITE_OPEN_READONLY);
  const int rc = sqlite3_exec(db_, "SELECT COUNT(*) FROM sqlite_master", nullptr, nullptr, nullptr);
  if ((rc & 0xff) != SQLITE_CANTOPEN && (rc & 0xff) != SQLITE_READONLY) return;  // other errors: at use
  if (has_log && log_stat.st_size > 0) {
    const std::string why = sqlite3_errmsg(db_);
    close();
    throw Error("results database '" + printable(path_) + "': cannot read it: its write-ahead log '" +
                printable(log) +
                "' holds changes not yet in the file, and SQLite cannot create the -shm file beside it (" +
                why + "): open it once where its directory can be written");
  }
  close();
  open(sqlite_uri(path, "mode=ro&immutable=1"), SQLITE_OPEN_READONLY);
  immutable_ = true;
}

Connection::~Connection() { sqlite3_close(db_); }

void Connection::fail(const std::string& what) const {
  const int code = sqlite3_errcode(db_) & 0xff;
  if (code == SQLITE_CORRUPT || code == SQLITE_NOTADB)
    throw Error("results database '" + printable(path_) + "': corrupt: " + sqlite3_errmsg(db_) + " (" + what +
                ")");
  throw Error("results database '" + printable(path_) + "': " + what + ": " + sqlite3_errmsg(db_));
}

void Connection::exec(const std::string& sql) {
  char* msg = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &msg) != SQLITE_OK) {
    const std::string why = msg ? msg : "unknown error";
    sqlite3_free(msg);
    throw Error("results database '" + printable(path_) + "': " + why);
  }
}

void Connection::exec_retrying(const std::string& sql) {
  // The busy handler waits for most locks, but SQLite returns SQLITE_BUSY at once where
  // waiting could deadlock (e.g. two connections switching a new file to WAL mode).
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(kBusyTimeoutSeconds);
  for (int attempt = 0;; ++attempt) {
    char* msg = nullptr;
    const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &msg);
    if (rc == SQLITE_OK) return;
    const std::string why = msg ? msg : sqlite3_errstr(rc);
    sqlite3_free(msg);
    if (!is_busy(rc) || std::chrono::steady_clock::now() >= give_up)
      throw Error("results database '" + printable(path_) + "': " + why);
    std::this_thread::sleep_for(std::chrono::milliseconds(1 + std::min(attempt, 6) * 8));
  }
}

void Connection::check_integrity() {
  sqlite3_stmt* s = nullptr;
  int rc = sqlite3_prepare_v2(db_, "PRAGMA quick_check", -1, &s, nullptr);
  std::string problem;
  while (rc == SQLITE_OK || rc == SQLITE_ROW) {
    rc = sqlite3_step(s);
    if (rc != SQLITE_ROW) break;
    // "ok", or the problems (several per row, one a line, under "*** in database main ***").
    const auto* t = sqlite3_column_text(s, 0);
    std::istringstream lines(t ? reinterpret_cast<const char*>(t) : "");
    for (std::string line; problem.empty() && std::getline(lines, line);)
      if (!line.empty() && line != "ok" && line.rfind("*** in database", 0) != 0) problem = line;
  }
  const int code = rc & 0xff;
  const std::string why = sqlite3_errmsg(db_);
  sqlite3_finalize(s);
  if (!problem.empty())
    throw Error("results database '" + printable(path_) + "': corrupt: " + printable(problem));
  if (code == SQLITE_NOTADB)
    throw Error("results database '" + printable(path_) + "': corrupt: not an SQLite database (" + why + ")");
  if (code == SQLITE_CORRUPT) throw Error("results database '" + printable(path_) + "': corrupt: " + why);
  if (rc != SQLITE_DONE) throw Error("results database '" + printable(path_) + "': cannot check it: " + why);
}

void Connection::check_foreign_keys() {
  Statement s(*this, "PRAGMA foreign_key_check");
  if (!s.step()) return;
  const std::string table = s.text(0), parent = s.text(2);
  const bool has_rowid = !s.is_null(1);
  const std::int64_t rowid = s.integer(1), fk = s.integer(3);
  const std::string where =
      "results database '" + printable(path_) + "': inconsistent: table '" + printable(table) + "'";
  std::string from, to;
  {
    Statement l(*this, "SELECT \"from\", \"to\" FROM pragma_foreign_key_list(?) WHERE id = ? ORDER BY seq");
    l.bind(1, table).bind(2, fk);
    if (l.step()) from = l.text(0), to = l.text(1);
  }
  {
    Statement p(*this, "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = ?");
    p.bind(1, parent);
    p.step();
    if (p.integer(0) == 0 || from.empty() || to.empty())
      throw Error(where + " refers to rows of table '" + printable(parent) + "', which " +
                  (p.integer(0) == 0 ? "is missing" : "has no such key"));
  }
  std::vector<std::string> keys;
  {
    Statement k(*this, "SELECT name FROM pragma_table_info(?) WHERE pk > 0 ORDER BY pk");
    k.bind(1, table);
    while (k.step()) keys.push_back(k.text(0));
  }
  if (keys.empty()) keys.push_back("rowid");
  std::string sql = "SELECT ";
  for (const auto& k : keys) sql += quoted(k) + ", ";
  sql += quoted(from) + " FROM " + quoted(table) + " WHERE ";
  sql += has_rowid ? "rowid = ?"
                   : quoted(from) + " IS NOT NULL AND " + quoted(from) + " NOT IN (SELECT " + quoted(to) +
                         " FROM " + quoted(parent) + ") LIMIT 1";
  Statement row(*this, sql);
  if (has_rowid) row.bind(1, rowid);
  if (!row.step())
    throw Error(where + " has a row that refers to a missing row of table '" + printable(parent) + "'");
  const CheckedRow r(row, table, static_cast<int>(keys.size()));
  const int col = static_cast<int>(keys.size());
  std::string value;
  switch (row.column_type(col)) {
    case Statement::Type::integer:
      value = std::to_string(row.integer(col));
      break;
    case Statement::Type::text:
      value = "'" + printable(row.text(col)) + "'";
      break;
    default:
      value = "a value of another type";
  }
  throw Error(where + ", row " + r.row_name() + ", column " + printable(from) + ": " + value +
              " is not the " + printable(to) + " of any row of table '" + printable(parent) + "'");
}

Statement Connection::prepare(const std::string& sql) { return Statement(*this, sql); }

std::int64_t Connection::last_insert_rowid() const { return sqlite3_last_insert_rowid(db_); }

Statement::Statement(Connection& c, const std::string& sql) : c_(&c) {
  if (sqlite3_prepare_v2(c.handle(), sql.c_str(), -1, &s_, nullptr) != SQLITE_OK)
    c.fail("cannot prepare '" + sql.substr(0, 60) + "'");
}

Statement::~Statement() { sqlite3_finalize(s_); }

Statement& Statement::bind(int i, std::int64_t v) {
  if (sqlite3_bind_int64(s_, i, v) != SQLITE_OK) c_->fail("bind");
  return *this;
}
Statement& Statement::bind(int i, double v) {
  if (std::isnan(v)) return bind_null(i);
  if (sqlite3_bind_double(s_, i, v) != SQLITE_OK) c_->fail("bind");
  return *this;
}
Statement& Statement::bind(int i, const std::string& v) {
  if (sqlite3_bind_text(s_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT) != SQLITE_OK)
    c_->fail("bind");
  return *this;
}
Statement& Statement::bind(int i, std::optional<double> v) { return v ? bind(i, *v) : bind_null(i); }
Statement& Statement::bind_blob(int i, const std::vector<double>& v) {
  // Little-endian IEEE doubles (the only byte order replan builds for): exact and compact.
  // An empty vector's data() may be null, which SQLite would bind as NULL: bind zero bytes.
  if (v.empty()) {
    if (sqlite3_bind_zeroblob(s_, i, 0) != SQLITE_OK) c_->fail("bind");
    return *this;
  }
  if (sqlite3_bind_blob(s_, i, v.data(), static_cast<int>(v.size() * sizeof(double)), SQLITE_TRANSIENT) !=
      SQLITE_OK)
    c_->fail("bind");
  return *this;
}
Statement& Statement::bind_null(int i) {
  if (sqlite3_bind_null(s_, i) != SQLITE_OK) c_->fail("bind");
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(s_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  c_->fail("query failed");
}

void Statement::reset() {
  sqlite3_reset(s_);
  sqlite3_clear_bindings(s_);
}

bool Statement::is_null(int col) const { return sqlite3_column_type(s_, col) == SQLITE_NULL; }
std::int64_t Statement::integer(int col) const { return sqlite3_column_int64(s_, col); }
double Statement::real(int col) const {
  return is_null(col) ? std::numeric_limits<double>::quiet_NaN() : sqlite3_column_double(s_, col);
}
std::string Statement::text(int col) const {
  const auto* p = sqlite3_column_text(s_, col);
  return p ? std::string(reinterpret_cast<const char*>(p),
                         static_cast<std::size_t>(sqlite3_column_bytes(s_, col)))
           : std::string();
}
std::size_t Statement::blob_bytes(int col) const {
  return static_cast<std::size_t>(sqlite3_column_bytes(s_, col));
}
std::vector<double> Statement::blob(int col) const {
  const void* p = sqlite3_column_blob(s_, col);
  const auto bytes = static_cast<std::size_t>(sqlite3_column_bytes(s_, col));
  std::vector<double> v(bytes / sizeof(double));
  if (p != nullptr && !v.empty()) std::memcpy(v.data(), p, v.size() * sizeof(double));
  return v;
}

int Statement::column_count() const { return sqlite3_column_count(s_); }
std::string Statement::column_name(int col) const { return sqlite3_column_name(s_, col); }
Statement::Type Statement::column_type(int col) const {
  switch (sqlite3_column_type(s_, col)) {
    case SQLITE_INTEGER:
      return Type::integer;
    case SQLITE_FLOAT:
      return Type::real;
    case SQLITE_TEXT:
      return Type::text;
    case SQLITE_BLOB:
      return Type::blob;
    default:
      return Type::null;
  }
}

std::string CheckedRow::value_text(int col) const {
  switch (s_.column_type(col)) {
    case Statement::Type::integer:
      return "the integer " + std::to_string(s_.integer(col));
    case Statement::Type::real: {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", s_.real(col));
      return std::string("the number ") + buf;
    }
    case Statement::Type::text:
      return "the text '" + printable(s_.text(col), 60) + "'";
    case Statement::Type::blob:
      return "a BLOB";
    case Statement::Type::null:
      break;
  }
  return "NULL";
}

std::string CheckedRow::row_name() const {
  if (keys_ <= 0) return "1 (the only one)";
  std::string name;
  for (int k = 0; k < keys_ && k < s_.column_count(); ++k) {
    if (k) name += ", ";
    name += printable(s_.column_name(k)) + " ";
    switch (s_.column_type(k)) {
      case Statement::Type::integer:
        name += std::to_string(s_.integer(k));
        break;
      case Statement::Type::text:
        name += "'" + printable(s_.text(k), 60) + "'";
        break;
      default:
        name += value_text(k);
    }
  }
  return name;
}

void CheckedRow::fail(int col, const std::string& problem) const {
  throw Error("results database '" + printable(s_.connection().path()) + "': table '" + table_ + "', row " +
              row_name() + ", column " + printable(s_.column_name(col)) + ": " + problem);
}

std::int64_t CheckedRow::integer(int col, std::int64_t lo, std::int64_t hi) const {
  if (s_.column_type(col) != Statement::Type::integer)
    fail(col, "expected an integer, found " + value_text(col));
  const std::int64_t v = s_.integer(col);
  if (v < lo || v > hi)
    fail(col,
         std::to_string(v) + " is out of range (" + std::to_string(lo) + " to " + std::to_string(hi) + ")");
  return v;
}

int CheckedRow::index(int col, std::size_t count) const {
  if (s_.column_type(col) != Statement::Type::integer) fail(col, "expected an id, found " + value_text(col));
  const std::int64_t v = s_.integer(col);
  if (v < 0 || static_cast<std::uint64_t>(v) >= count)
    fail(col, "id " + std::to_string(v) + " names no row (" +
                  (count == 0 ? std::string("there are none") : "ids are 0 to " + std::to_string(count - 1)) +
                  ")");
  return static_cast<int>(v);
}

bool CheckedRow::boolean(int col) const { return integer(col, 0, 1) != 0; }

double CheckedRow::number(int col) const {
  const auto t = s_.column_type(col);
  if (t != Statement::Type::integer && t != Statement::Type::real)
    fail(col, "expected a number, found " + value_text(col));
  return s_.real(col);
}

double CheckedRow::finite(int col) const {
  const double v = number(col);
  if (!std::isfinite(v)) fail(col, "expected a finite number, found " + value_text(col));
  return v;
}

double CheckedRow::nonnegative(int col) const {
  const double v = finite(col);
  if (v < 0.0) fail(col, "expected a number >= 0, found " + value_text(col));
  return v;
}

std::optional<double> CheckedRow::optional_number(int col) const {
  if (s_.is_null(col)) return std::nullopt;
  return number(col);
}

std::string CheckedRow::text(int col) const {
  if (s_.column_type(col) != Statement::Type::text) fail(col, "expected text, found " + value_text(col));
  return s_.text(col);
}

std::uint64_t CheckedRow::seed(int col) const {
  const std::string t = s_.column_type(col) == Statement::Type::text ? s_.text(col) : std::string();
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || end != t.data() + t.size())
    fail(col, value_text(col) + " is not a seed (the decimal text of an integer from 0 to 2^64 - 1)");
  return v;
}

std::vector<double> CheckedRow::doubles(int col) const {
  if (s_.column_type(col) != Statement::Type::blob)
    fail(col, "expected a BLOB of doubles, found " + value_text(col));
  const std::size_t bytes = s_.blob_bytes(col);
  if (bytes % sizeof(double) != 0)
    fail(col,
         "a BLOB of " + std::to_string(bytes) + " bytes is not a list of doubles (a multiple of 8 bytes)");
  return s_.blob(col);
}

std::vector<double> CheckedRow::path(int col) const {
  if (s_.column_type(col) != Statement::Type::blob)
    fail(col, "expected a path BLOB, found " + value_text(col));
  const std::size_t bytes = s_.blob_bytes(col);
  if (bytes % (2 * sizeof(double)) != 0)
    fail(col, "a path BLOB of " + std::to_string(bytes) +
                  " bytes is not a list of points (x y pairs of doubles: a multiple of 16 bytes)");
  std::vector<double> v = s_.blob(col);
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) fail(col, "point " + std::to_string(i / 2) + " of the path is not finite");
  return v;
}

Transaction::Transaction(Connection& c) : c_(c) { c_.exec_retrying("BEGIN IMMEDIATE"); }
Transaction::~Transaction() {
  if (!done_) sqlite3_exec(c_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}
void Transaction::commit() {
  c_.exec_retrying("COMMIT");
  done_ = true;
}

}  // namespace replan::experiments
