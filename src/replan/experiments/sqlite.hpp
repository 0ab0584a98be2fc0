#pragma once
// A thin RAII layer over libsqlite3: a connection and prepared statements whose errors become
// replan::Error naming the database file.
//
// Every connection waits up to kBusyTimeoutSeconds for a lock another process holds (shards
// writing into one file), and BEGIN IMMEDIATE / COMMIT / the journal-mode switch are retried on
// SQLITE_BUSY for as long. A connection opened to read never writes beside the database: a
// WAL-mode file that no process has open (no -wal file beside it) is read with SQLite's
// immutable=1, which creates no -wal or -shm file, and so is one in a directory that cannot be
// written (a read-only copy of finished results).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace replan::experiments {

class Statement;

inline constexpr int kBusyTimeoutSeconds = 60;

class Connection {
 public:
  enum class Mode { read_only, read_write_create };
  Connection(const std::string& path, Mode mode);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  void exec(const std::string& sql);
  // exec(), retried while another connection holds the lock it needs (SQLITE_BUSY), for up
  // to kBusyTimeoutSeconds: BEGIN IMMEDIATE, COMMIT, the journal-mode switch.
  void exec_retrying(const std::string& sql);
  Statement prepare(const std::string& sql);
  std::int64_t last_insert_rowid() const;
  const std::string& path() const { return path_; }
  // The URI the database was opened with (for ATTACH: the same way of reading it).
  const std::string& uri() const { return uri_; }
  // Opened read-only with immutable=1: nothing beside the file is read or written.
  bool immutable() const { return immutable_; }
  [[noreturn]] void fail(const std::string& what) const;
  sqlite3* handle() const { return db_; }

  // PRAGMA quick_check: a damaged file is a replan::Error "results database 'X': corrupt:
  // <the first problem SQLite found>".
  void check_integrity();
  // PRAGMA foreign_key_check: a row that names a missing row of another table (a query of a
  // deleted run, a run of a deleted planner) is a replan::Error naming the table, the row,
  // the column and the table it refers to.
  void check_foreign_keys();

 private:
  void open(const std::string& uri, int flags);
  void close();
  std::string path_, uri_;
  sqlite3* db_ = nullptr;
  bool immutable_ = false;
};

// "file:" URI of a path (percent-encoded) with `query` ("mode=ro&immutable=1"; "" for none).
std::string sqlite_uri(const std::string& path, const std::string& query);

// Binds are 1-based like SQLite's. step() returns true while there is a row.
class Statement {
 public:
  Statement(Connection& c, const std::string& sql);
  ~Statement();
  Statement(Statement&& o) noexcept : c_(o.c_), s_(o.s_) { o.s_ = nullptr; }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, std::int64_t v);
  Statement& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
  Statement& bind(int i, double v);  // NaN binds NULL; +-inf bind as REAL inf
  Statement& bind(int i, const std::string& v);
  Statement& bind(int i, std::optional<double> v);
  Statement& bind_blob(int i, const std::vector<double>& v);
  Statement& bind_null(int i);
  bool step();
  void run() {
    while (step()) {
    }
    reset();
  }
  void reset();

  bool is_null(int col) const;
  std::int64_t integer(int col) const;
  double real(int col) const;  // NULL reads as NaN
  std::string text(int col) const;
  std::vector<double> blob(int col) const;  // whole doubles only: see CheckedRow::path
  std::size_t blob_bytes(int col) const;
  int column_count() const;
  std::string column_name(int col) const;
  enum class Type { integer, real, text, blob, null };
  Type column_type(int col) const;
  Connection& connection() const { return *c_; }

 private:
  Connection* c_;
  sqlite3_stmt* s_ = nullptr;
};

// The current row of a statement over one table, read with checks: a value of the wrong
// type, out of range or of the wrong size is a replan::Error "results database 'X': table
// 'T', row K, column C: <problem>", where the row is named by the statement's first
// `key_columns` columns (e.g. "id 5" or "run_id 3, idx 7").
class CheckedRow {
 public:
  CheckedRow(const Statement& s, std::string table, int key_columns = 1)
      : s_(s), table_(std::move(table)), keys_(key_columns) {}
  [[noreturn]] void fail(int col, const std::string& problem) const;
  std::string row_name() const;

  std::int64_t integer(int col, std::int64_t lo, std::int64_t hi) const;
  int index(int col, std::size_t count) const;  // an id in [0, count)
  bool boolean(int col) const;                  // 0 or 1
  double number(int col) const;                 // any REAL or INTEGER value (infinities too)
  double finite(int col) const;
  double nonnegative(int col) const;                     // finite and >= 0
  std::optional<double> optional_number(int col) const;  // NULL or a number
  std::string text(int col) const;
  std::uint64_t seed(int col) const;  // decimal text of a 64-bit unsigned integer
  // A path BLOB: x0 y0 x1 y1 ... (a multiple of 16 bytes of finite doubles).
  std::vector<double> path(int col) const;
  // A BLOB of doubles (a multiple of 8 bytes).
  std::vector<double> doubles(int col) const;

 private:
  std::string value_text(int col) const;
  const Statement& s_;
  std::string table_;
  int keys_;
};

// BEGIN IMMEDIATE ... COMMIT (both retried while another connection writes), rolled back when
// left by an exception.
class Transaction {
 public:
  explicit Transaction(Connection& c);
  ~Transaction();
  void commit();

 private:
  Connection& c_;
  bool done_ = false;
};

}  // namespace replan::experiments
