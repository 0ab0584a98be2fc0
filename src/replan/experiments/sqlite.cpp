#include "replan/experiments/sqlite.hpp"

#include <cmath>
#include <cstring>
#include <limits>

#include <sqlite3.h>

#include "replan/core/error.hpp"

namespace replan::experiments {

Connection::Connection(const std::string& path, Mode mode) : path_(path) {
  const int flags =
      mode == Mode::read_only ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  if (sqlite3_open_v2(path.c_str(), &db_, flags | SQLITE_OPEN_FULLMUTEX, nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw Error("results database '" + path + "': cannot open: " + why);
  }
  sqlite3_busy_timeout(db_, 10000);
}

Connection::~Connection() { sqlite3_close(db_); }

void Connection::fail(const std::string& what) const {
  throw Error("results database '" + path_ + "': " + what + ": " + sqlite3_errmsg(db_));
}

void Connection::exec(const std::string& sql) {
  char* msg = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &msg) != SQLITE_OK) {
    const std::string why = msg ? msg : "unknown error";
    sqlite3_free(msg);
    throw Error("results database '" + path_ + "': " + why);
  }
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

Transaction::Transaction(Connection& c) : c_(c) { c_.exec("BEGIN IMMEDIATE"); }
Transaction::~Transaction() {
  if (!done_) sqlite3_exec(c_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}
void Transaction::commit() {
  c_.exec("COMMIT");
  done_ = true;
}

}  // namespace replan::experiments
