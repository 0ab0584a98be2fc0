#pragma once
// A thin RAII layer over libsqlite3: a connection and prepared statements whose errors become
// replan::Error naming the database file.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace replan::experiments {

class Statement;

class Connection {
 public:
  enum class Mode { read_only, read_write_create };
  Connection(const std::string& path, Mode mode);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  void exec(const std::string& sql);
  Statement prepare(const std::string& sql);
  std::int64_t last_insert_rowid() const;
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(const std::string& what) const;
  sqlite3* handle() const { return db_; }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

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
  std::vector<double> blob(int col) const;
  int column_count() const;
  std::string column_name(int col) const;
  enum class Type { integer, real, text, blob, null };
  Type column_type(int col) const;

 private:
  Connection* c_;
  sqlite3_stmt* s_ = nullptr;
};

// BEGIN IMMEDIATE ... COMMIT, rolled back when left by an exception.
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
