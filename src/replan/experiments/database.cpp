#include "replan/experiments/database.hpp"

#include <cmath>
#include <ctime>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <thread>

#include <sys/utsname.h>
#include <unistd.h>

#include "replan/collision/simd_kernels.hpp"
#include "replan/core/error.hpp"
#include "replan/environments/world_file.hpp"
#include "replan/incremental/records_json.hpp"

namespace replan::experiments {

namespace {

const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS schema_version (version INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS experiment (
  id INTEGER PRIMARY KEY CHECK (id = 1),
  name TEXT NOT NULL, description TEXT NOT NULL,
  file_path TEXT NOT NULL, file_text TEXT NOT NULL,
  config_json TEXT NOT NULL, config_hash TEXT NOT NULL,
  master_seed TEXT NOT NULL, created_utc TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS sessions (
  id INTEGER PRIMARY KEY, started_utc TEXT NOT NULL, replan_version TEXT NOT NULL,
  machine TEXT NOT NULL, jobs INTEGER NOT NULL, shard TEXT NOT NULL, command TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS planners (
  id INTEGER PRIMARY KEY, name TEXT NOT NULL, display_name TEXT NOT NULL, label TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS planner_params (
  planner_id INTEGER NOT NULL REFERENCES planners(id), name TEXT NOT NULL, value REAL NOT NULL,
  PRIMARY KEY (planner_id, name));
CREATE TABLE IF NOT EXISTS worlds (
  id INTEGER PRIMARY KEY, label TEXT NOT NULL, source TEXT NOT NULL, world_seed TEXT NOT NULL,
  world_set TEXT NOT NULL, representative INTEGER NOT NULL, runs INTEGER NOT NULL,
  sensor_range REAL NOT NULL, world_toml TEXT NOT NULL,
  optimal_cost_lower REAL, optimal_cost_upper REAL);
CREATE TABLE IF NOT EXISTS budgets (id INTEGER PRIMARY KEY, seconds REAL NOT NULL);
CREATE TABLE IF NOT EXISTS runs (
  id INTEGER PRIMARY KEY,
  planner_id INTEGER NOT NULL REFERENCES planners(id),
  world_id INTEGER NOT NULL REFERENCES worlds(id),
  budget_id INTEGER NOT NULL REFERENCES budgets(id),
  run_index INTEGER NOT NULL, seed TEXT NOT NULL,
  outcome TEXT NOT NULL, success INTEGER NOT NULL,
  path_length REAL NOT NULL, solution_time REAL NOT NULL, queries INTEGER NOT NULL,
  max_overrun REAL NOT NULL, sensor_range REAL NOT NULL, global_path BLOB NOT NULL,
  session_id INTEGER NOT NULL REFERENCES sessions(id), jobs INTEGER NOT NULL,
  finished_utc TEXT NOT NULL,
  optimal_cost_lower REAL, optimal_cost_upper REAL,
  UNIQUE (planner_id, world_id, budget_id, run_index));
CREATE TABLE IF NOT EXISTS queries (
  run_id INTEGER NOT NULL REFERENCES runs(id), idx INTEGER NOT NULL,
  start_x REAL NOT NULL, start_y REAL NOT NULL, robot_time REAL NOT NULL,
  first_sensed_query INTEGER NOT NULL, sensed_pieces INTEGER NOT NULL,
  planning_time REAL NOT NULL, overrun REAL NOT NULL, status TEXT NOT NULL,
  iterations INTEGER NOT NULL, planned_path BLOB NOT NULL, followed_path BLOB NOT NULL,
  planned_cost REAL, followed_length REAL NOT NULL,
  optimal_cost_lower REAL, optimal_cost_upper REAL,
  PRIMARY KEY (run_id, idx)) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS query_setup (
  run_id INTEGER NOT NULL REFERENCES runs(id), idx INTEGER NOT NULL, setup_time REAL NOT NULL,
  PRIMARY KEY (run_id, idx)) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS query_cpu (
  run_id INTEGER NOT NULL REFERENCES runs(id), idx INTEGER NOT NULL, cpu_time REAL NOT NULL,
  PRIMARY KEY (run_id, idx)) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS run_timing (
  run_id INTEGER PRIMARY KEY REFERENCES runs(id), preempted INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS session_realtime (
  session_id INTEGER PRIMARY KEY REFERENCES sessions(id), realtime TEXT NOT NULL);
)sql";
// Tables added after the first release, each of its own so that databases written before it
// still open (their readers find the table absent) and merge:
// query_setup: the set-up part of a query's planning time, for planners that report it (the
// OMPL bridge). query_cpu: the thread CPU time of every query's planner call. run_timing: per
// run, the queries preempted (wall time above CPU time by more than half the budget).
// session_realtime: what --realtime obtained, for the sessions that asked for it.

void configure(Connection& c) {
  // WAL: a commit is durable against a killed process; readers never block the runner.
  // Retried: two processes switching one new file to WAL mode get SQLITE_BUSY at once.
  c.exec_retrying("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL; PRAGMA foreign_keys=ON;");
}

// To write: a damaged file is refused before anything is written into it.
std::unique_ptr<Connection> open_writable(const std::string& path) {
  auto c = std::make_unique<Connection>(path, Connection::Mode::read_write_create);
  c->check_integrity();
  configure(*c);
  return c;
}

std::string seed_text(std::uint64_t s) { return std::to_string(s); }

}  // namespace

std::vector<double> flatten(const Path<2>& path) {
  std::vector<double> v;
  v.reserve(path.size() * 2);
  for (const auto& p : path) {
    v.push_back(p[0]);
    v.push_back(p[1]);
  }
  return v;
}

Path<2> unflatten(const std::vector<double>& flat) {
  Path<2> p;
  for (std::size_t i = 0; i + 1 < flat.size(); i += 2) p.push_back({flat[i], flat[i + 1]});
  return p;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string machine_description() {
  std::ostringstream s;
  char host[256] = {0};
  if (gethostname(host, sizeof host - 1) == 0) s << host << "; ";
  utsname u{};
  if (uname(&u) == 0) s << u.sysname << " " << u.release << " " << u.machine << "; ";
  std::ifstream cpu("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpu, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) s << line.substr(colon + 2) << "; ";
      break;
    }
  s << std::thread::hardware_concurrency() << " hardware threads; " << simd_kernel_summary();
  return s.str();
}

// Inside a transaction (so that shards creating one file at the same moment make it once).
void ResultsDatabase::create_schema() {
  db_->exec(kSchema);
  auto count = db_->prepare("SELECT COUNT(*) FROM schema_version");
  count.step();
  if (count.integer(0) == 0) {
    db_->prepare("INSERT INTO schema_version VALUES (?)").bind(1, kSchemaVersion).run();
  } else {
    auto v = db_->prepare("SELECT version FROM schema_version");
    v.step();
    if (count.integer(0) != 1 || v.column_type(0) != Statement::Type::integer ||
        v.integer(0) != kSchemaVersion)
      throw Error("results database '" + printable(db_->path()) + "': schema version " +
                  (count.integer(0) == 1 ? printable(v.text(0), 40) : "unknown") + ", this replan writes " +
                  std::to_string(kSchemaVersion));
  }
}

ResultsDatabase ResultsDatabase::create(const std::string& path) {
  ResultsDatabase d(open_writable(path));
  Transaction t(*d.db_);
  d.create_schema();
  t.commit();
  d.db_->check_foreign_keys();
  return d;
}

ResultsDatabase ResultsDatabase::open_existing(const std::string& path, bool writable) {
  if (::access(path.c_str(), F_OK) != 0)
    throw Error("results database '" + printable(path) + "': no such file");
  ResultsDatabase d(writable ? open_writable(path)
                             : std::make_unique<Connection>(path, Connection::Mode::read_only));
  if (!writable) d.db_->check_integrity();
  bool holds = false;
  {
    auto t =
        d.db_->prepare("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = 'experiment'");
    t.step();
    if (t.integer(0) == 1) {
      auto s = d.db_->prepare("SELECT COUNT(*) FROM experiment");
      s.step();
      holds = s.integer(0) == 1;
    }
  }
  if (!holds)
    throw Error("results database '" + printable(path) +
                "': holds no experiment (not written by 'replan experiment run')");
  d.db_->check_foreign_keys();
  return d;
}

void read_existing(const std::string& path, const std::function<void(ResultsDatabase&)>& read) {
  for (int attempt = 0;; ++attempt) {
    ResultsDatabase db = ResultsDatabase::open_existing(path);
    // Read as immutable (no process had it open), but a runner opened it meanwhile: the file
    // may have changed under the reader. Read it again, through its write-ahead log.
    const bool immutable = db.connection().immutable();
    const auto opened_meanwhile = [&] {
      return immutable && attempt == 0 && ::access((path + "-wal").c_str(), F_OK) == 0;
    };
    try {
      read(db);
      if (!opened_meanwhile()) return;
    } catch (const Error&) {
      if (!opened_meanwhile()) throw;
    }
  }
}

ResultsDatabase ResultsDatabase::open_for(const std::string& path, const ExperimentConfig& config) {
  ResultsDatabase d(open_writable(path));
  // One transaction: of shards starting at the same moment on a new file, one creates the
  // schema and records the experiment, the others then find it.
  Transaction t(*d.db_);
  d.create_schema();
  const std::string stored = d.stored_hash();
  if (stored.empty()) {
    d.store_experiment(config);
  } else if (stored != config_hash(config)) {
    auto s = d.db_->prepare("SELECT name, file_path FROM experiment");
    s.step();
    throw Error("results database '" + printable(path) + "': holds a different experiment ('" +
                printable(s.text(0)) + "' from '" + printable(s.text(1)) + "', configuration " +
                printable(stored) + "; this one is " + config_hash(config) +
                "): use another --db, or the same experiment file");
  }
  t.commit();
  d.db_->check_foreign_keys();
  return d;
}

std::string ResultsDatabase::stored_hash() {
  auto s = db_->prepare("SELECT config_hash FROM experiment WHERE id = 1");
  return s.step() ? s.text(0) : std::string();
}

std::string ResultsDatabase::stored_config_json() {
  auto s = db_->prepare("SELECT config_json FROM experiment WHERE id = 1");
  return s.step() ? s.text(0) : std::string();
}

// Inside open_for's transaction.
void ResultsDatabase::store_experiment(const ExperimentConfig& c) {
  db_->prepare("INSERT INTO experiment VALUES (1, ?, ?, ?, ?, ?, ?, ?, ?)")
      .bind(1, c.name)
      .bind(2, c.description)
      .bind(3, c.file_path)
      .bind(4, c.file_text)
      .bind(5, resolved_config_json(c).dump())
      .bind(6, config_hash(c))
      .bind(7, seed_text(c.seed))
      .bind(8, utc_now())
      .run();
  auto planner = db_->prepare("INSERT INTO planners VALUES (?, ?, ?, ?)");
  auto param = db_->prepare("INSERT INTO planner_params VALUES (?, ?, ?)");
  for (std::size_t i = 0; i < c.planners.size(); ++i) {
    const auto& p = c.planners[i];
    planner.bind(1, static_cast<std::int64_t>(i))
        .bind(2, p.name)
        .bind(3, find_planner(p.name).display_name)
        .bind(4, p.label)
        .run();
    for (const auto& [name, value] : p.params)
      param.bind(1, static_cast<std::int64_t>(i)).bind(2, name).bind(3, value.real()).run();
  }
  auto world = db_->prepare("INSERT INTO worlds VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, NULL, NULL)");
  for (std::size_t i = 0; i < c.worlds.size(); ++i) {
    const auto& w = c.worlds[i];
    const double range = c.options.sensor_range > 0.0 ? c.options.sensor_range : w.world.sensor_range;
    world.bind(1, static_cast<std::int64_t>(i))
        .bind(2, w.label)
        .bind(3, w.source)
        .bind(4, seed_text(w.world_seed))
        .bind(5, w.set)
        .bind(6, w.representative ? 1 : 0)
        .bind(7, w.runs)
        .bind(8, range)
        .bind(9, world_to_toml(w.world))
        .run();
  }
  auto budget = db_->prepare("INSERT INTO budgets VALUES (?, ?)");
  for (std::size_t i = 0; i < c.budgets.size(); ++i)
    budget.bind(1, static_cast<std::int64_t>(i)).bind(2, c.budgets[i]).run();
}

std::int64_t ResultsDatabase::start_session(const SessionInfo& info) {
  Transaction t(*db_);
  db_->prepare(
         "INSERT INTO sessions (started_utc, replan_version, machine, jobs, shard, command) "
         "VALUES (?, ?, ?, ?, ?, ?)")
      .bind(1, utc_now())
      .bind(2, info.replan_version)
      .bind(3, info.machine)
      .bind(4, info.jobs)
      .bind(5, info.shard)
      .bind(6, info.command)
      .run();
  const std::int64_t id = db_->last_insert_rowid();
  if (!info.realtime.empty())
    db_->prepare("INSERT INTO session_realtime VALUES (?, ?)").bind(1, id).bind(2, info.realtime).run();
  t.commit();
  return id;
}

std::set<std::int64_t> ResultsDatabase::finished_run_ids() {
  std::set<std::int64_t> ids;
  auto s = db_->prepare("SELECT id FROM runs");
  while (s.step()) ids.insert(s.integer(0));
  return ids;
}

void ResultsDatabase::store_run(const RunKey& key, const RunRecord& run, std::int64_t session, int jobs,
                                const RunOptima* optima) {
  Transaction t(*db_);
  auto r = db_->prepare("INSERT INTO runs VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  std::optional<double> wlo, whi;
  if (optima && optima->world) {
    wlo = optima->world->lower;
    whi = optima->world->upper;
  }
  r.bind(1, key.id)
      .bind(2, key.planner)
      .bind(3, key.world)
      .bind(4, key.budget)
      .bind(5, key.run)
      .bind(6, seed_text(run.seed))
      .bind(7, std::string(to_string(run.outcome)))
      .bind(8, run.success ? 1 : 0)
      .bind(9, run.path_length)
      .bind(10, run.solution_time)
      .bind(11, run.queries)
      .bind(12, run.max_overrun)
      .bind(13, run.sensor_range)
      .bind_blob(14, flatten(run.global_path))
      .bind(15, session)
      .bind(16, jobs)
      .bind(17, utc_now())
      .bind(18, wlo)
      .bind(19, whi)
      .run();
  auto q = db_->prepare("INSERT INTO queries VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  for (std::size_t i = 0; i < run.query_records.size(); ++i) {
    const QueryRecord& x = run.query_records[i];
    std::optional<double> lo, hi, cost;
    if (optima && i < optima->queries.size() && optima->queries[i]) {
      lo = optima->queries[i]->lower;
      hi = optima->queries[i]->upper;
    }
    if (!x.planned.empty()) cost = path_length(x.planned);
    q.bind(1, key.id)
        .bind(2, x.index)
        .bind(3, x.start[0])
        .bind(4, x.start[1])
        .bind(5, x.robot_time)
        .bind(6, x.first_sensed_query)
        .bind(7, static_cast<std::int64_t>(x.sensed_pieces))
        .bind(8, x.planning_time)
        .bind(9, x.overrun)
        .bind(10, std::string(to_string(x.status)))
        .bind(11, static_cast<std::int64_t>(x.iterations))
        .bind_blob(12, flatten(x.planned))
        .bind_blob(13, flatten(x.followed))
        .bind(14, cost)
        .bind(15, x.followed_length)
        .bind(16, lo)
        .bind(17, hi)
        .run();
  }
  auto setup = db_->prepare("INSERT INTO query_setup VALUES (?, ?, ?)");
  for (const QueryRecord& x : run.query_records)
    if (x.setup_time > 0.0) setup.bind(1, key.id).bind(2, x.index).bind(3, x.setup_time).run();
  auto cpu = db_->prepare("INSERT INTO query_cpu VALUES (?, ?, ?)");
  for (const QueryRecord& x : run.query_records)
    cpu.bind(1, key.id).bind(2, x.index).bind(3, x.cpu_time).run();
  db_->prepare("INSERT INTO run_timing VALUES (?, ?)").bind(1, key.id).bind(2, run.preempted).run();
  if (optima && optima->world) {
    db_->prepare("UPDATE worlds SET optimal_cost_lower = ?, optimal_cost_upper = ? WHERE id = ?")
        .bind(1, optima->world->lower)
        .bind(2, optima->world->upper)
        .bind(3, key.world)
        .run();
  }
  t.commit();
}

std::int64_t ResultsDatabase::merge_from(const std::string& other_path, std::int64_t& skipped) {
  // Checked (integrity, references) and opened to read as report opens it: read-only, and
  // immutable when no process has it open, so that merging never writes beside a shard.
  ResultsDatabase source = open_existing(other_path);
  db_->prepare("ATTACH DATABASE ? AS src").bind(1, source.connection().uri()).run();
  struct Detach {
    Connection& c;
    ~Detach() {
      try {
        c.exec("DETACH DATABASE src");
      } catch (const Error&) {
      }
    }
  } detach{*db_};
  std::string their_hash;
  {
    auto s = db_->prepare("SELECT config_hash FROM src.experiment WHERE id = 1");
    if (s.step()) their_hash = s.text(0);
  }
  Transaction t(*db_);
  const std::string mine = stored_hash();
  if (mine.empty()) {
    for (const char* table : {"experiment", "planners", "planner_params", "worlds", "budgets"})
      db_->exec(std::string("INSERT INTO main.") + table + " SELECT * FROM src." + table);
  } else if (mine != their_hash) {
    throw Error("merge: '" + other_path + "' holds a different experiment (configuration " + their_hash +
                ", the merged database has " + mine + ")");
  }
  // Optimal world costs a shard found fill the ones still missing.
  db_->exec(
      "UPDATE main.worlds SET optimal_cost_lower = (SELECT s.optimal_cost_lower FROM src.worlds s "
      "WHERE s.id = main.worlds.id), optimal_cost_upper = (SELECT s.optimal_cost_upper FROM "
      "src.worlds s WHERE s.id = main.worlds.id) WHERE optimal_cost_lower IS NULL");
  // Sessions get new ids here; runs follow them.
  std::map<std::int64_t, std::int64_t> session_map;
  {
    auto s = db_->prepare(
        "SELECT id, started_utc, replan_version, machine, jobs, shard, command FROM src.sessions");
    auto ins = db_->prepare(
        "INSERT INTO main.sessions (started_utc, replan_version, machine, jobs, shard, command) VALUES (?, "
        "?, ?, ?, ?, ?)");
    while (s.step()) {
      ins.bind(1, s.text(1))
          .bind(2, s.text(2))
          .bind(3, s.text(3))
          .bind(4, s.integer(4))
          .bind(5, s.text(5))
          .bind(6, s.text(6))
          .run();
      session_map[s.integer(0)] = db_->last_insert_rowid();
    }
  }
  db_->exec("CREATE TEMP TABLE IF NOT EXISTS session_map (old INTEGER PRIMARY KEY, new INTEGER)");
  db_->exec("DELETE FROM temp.session_map");
  {
    auto ins = db_->prepare("INSERT INTO temp.session_map VALUES (?, ?)");
    for (const auto& [o, n] : session_map) ins.bind(1, o).bind(2, n).run();
  }
  std::int64_t before = 0, theirs = 0, after = 0;
  {
    auto s = db_->prepare("SELECT (SELECT COUNT(*) FROM main.runs), (SELECT COUNT(*) FROM src.runs)");
    s.step();
    before = s.integer(0);
    theirs = s.integer(1);
  }
  db_->exec("CREATE TEMP TABLE IF NOT EXISTS new_runs (id INTEGER PRIMARY KEY)");
  db_->exec("DELETE FROM temp.new_runs");
  db_->exec("INSERT INTO temp.new_runs SELECT id FROM src.runs WHERE id NOT IN (SELECT id FROM main.runs)");
  db_->exec(
      "INSERT INTO main.runs SELECT r.id, r.planner_id, r.world_id, r.budget_id, "
      "r.run_index, r.seed, r.outcome, r.success, r.path_length, r.solution_time, r.queries, "
      "r.max_overrun, r.sensor_range, r.global_path, m.new, r.jobs, r.finished_utc, "
      "r.optimal_cost_lower, r.optimal_cost_upper FROM src.runs r "
      "JOIN temp.session_map m ON m.old = r.session_id WHERE r.id IN (SELECT id FROM temp.new_runs)");
  db_->exec(
      "INSERT INTO main.queries SELECT q.* FROM src.queries q "
      "WHERE q.run_id IN (SELECT id FROM temp.new_runs)");
  // The later tables, each absent in databases written before it.
  const auto source_has = [&](const char* table) {
    auto has = db_->prepare("SELECT COUNT(*) FROM src.sqlite_master WHERE type = 'table' AND name = ?");
    has.bind(1, std::string(table));
    has.step();
    return has.integer(0) > 0;
  };
  for (const char* table : {"query_setup", "query_cpu", "run_timing"})
    if (source_has(table))
      db_->exec(std::string("INSERT INTO main.") + table + " SELECT s.* FROM src." + table +
                " s WHERE s.run_id IN (SELECT id FROM temp.new_runs)");
  if (source_has("session_realtime"))
    db_->exec(
        "INSERT INTO main.session_realtime SELECT m.new, s.realtime FROM src.session_realtime s "
        "JOIN temp.session_map m ON m.old = s.session_id");
  {
    auto s = db_->prepare("SELECT COUNT(*) FROM main.runs");
    s.step();
    after = s.integer(0);
  }
  t.commit();
  skipped = theirs - (after - before);
  return after - before;
}

}  // namespace replan::experiments
