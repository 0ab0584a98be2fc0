#include "replan/experiments/csv_export.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/experiments/database.hpp"

namespace replan::experiments {

namespace {

std::string exact(double v) {
  char buf[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (const char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

// `keys`: the columns that name a row in an error (a path BLOB of the wrong size).
std::string table_csv(Connection& c, const std::string& table, int keys, const std::string& sql) {
  auto s = c.prepare(sql);
  std::ostringstream o;
  bool header = false;
  while (s.step()) {
    const int n = s.column_count();
    if (!header) {
      for (int i = 0; i < n; ++i) o << (i ? "," : "") << csv_field(s.column_name(i));
      o << "\n";
      header = true;
    }
    for (int i = 0; i < n; ++i) {
      if (i) o << ",";
      switch (s.column_type(i)) {
        case Statement::Type::null:
          break;
        case Statement::Type::integer:
          o << s.integer(i);
          break;
        case Statement::Type::real:
          o << exact(s.real(i));
          break;
        case Statement::Type::text:
          o << csv_field(s.text(i));
          break;
        case Statement::Type::blob: {  // the BLOBs are paths
          const auto v = CheckedRow(s, table, keys).path(i);
          std::string path;
          for (std::size_t k = 0; k + 1 < v.size(); k += 2)
            path += (k ? ";" : "") + exact(v[k]) + " " + exact(v[k + 1]);
          o << csv_field(path);
          break;
        }
      }
    }
    o << "\n";
  }
  if (!header) {  // an empty table still gets its header
    const int n = s.column_count();
    for (int i = 0; i < n; ++i) o << (i ? "," : "") << csv_field(s.column_name(i));
    o << "\n";
  }
  return o.str();
}

std::vector<std::string> export_tables(ResultsDatabase& db, const std::string& dir) {
  struct Table {
    std::string name;
    int keys;  // the leading columns that name a row
    std::string sql;
  };
  const std::vector<Table> tables{
      {"experiment", 1, "SELECT * FROM experiment"},
      {"sessions", 1, "SELECT * FROM sessions ORDER BY id"},
      {"planners", 1, "SELECT * FROM planners ORDER BY id"},
      {"planner_params", 2, "SELECT * FROM planner_params ORDER BY planner_id, name"},
      {"worlds", 1, "SELECT * FROM worlds ORDER BY id"},
      {"budgets", 1, "SELECT * FROM budgets ORDER BY id"},
      {"runs", 1,
       "SELECT r.*, p.label AS planner, w.label AS world, b.seconds AS budget FROM runs r "
       "JOIN planners p ON p.id = r.planner_id JOIN worlds w ON w.id = r.world_id "
       "JOIN budgets b ON b.id = r.budget_id ORDER BY r.id"},
      {"queries", 2,
       "SELECT q.*, p.label AS planner, w.label AS world, b.seconds AS budget, "
       "r.run_index AS run_index FROM queries q JOIN runs r ON r.id = q.run_id "
       "JOIN planners p ON p.id = r.planner_id JOIN worlds w ON w.id = r.world_id "
       "JOIN budgets b ON b.id = r.budget_id ORDER BY q.run_id, q.idx"},
  };
  std::vector<Table> all = tables;
  // The tables added later, each absent in databases written before it: set-up times (OMPL
  // bridge), CPU times, preempted counts, what --realtime obtained.
  const Table later[] = {
      {"query_setup", 2, "SELECT * FROM query_setup ORDER BY run_id, idx"},
      {"query_cpu", 2, "SELECT * FROM query_cpu ORDER BY run_id, idx"},
      {"run_timing", 1, "SELECT * FROM run_timing ORDER BY run_id"},
      {"session_realtime", 1, "SELECT * FROM session_realtime ORDER BY session_id"},
  };
  for (const Table& t : later) {
    auto has =
        db.connection().prepare("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = ?");
    has.bind(1, std::string(t.name));
    has.step();
    if (has.integer(0) > 0) all.push_back(t);
  }
  // Every table read (and checked) before the first file is written: a database with a bad
  // value gets no export at all, not part of one.
  std::vector<std::string> texts;
  for (const auto& t : all) texts.push_back(table_csv(db.connection(), t.name, t.keys, t.sql));
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error("export: cannot create '" + dir + "': " + ec.message());
  std::vector<std::string> written;
  for (std::size_t i = 0; i < all.size(); ++i) {
    write_file_atomically((std::filesystem::path(dir) / (all[i].name + ".csv")).string(), texts[i]);
    written.push_back(all[i].name + ".csv");
  }
  return written;
}

}  // namespace

std::vector<std::string> export_csv(const std::string& db_path, const std::string& dir) {
  std::vector<std::string> written;
  read_existing(db_path, [&](ResultsDatabase& db) { written = export_tables(db, dir); });
  return written;
}

}  // namespace replan::experiments
