#pragma once
// One YAML input file being read (a MoveIt scene, a MotionBenchMaker request, an arm
// scenario): parsing, node access that checks every node's type, and errors of the form
//
//   <kind> '<file>': line N: field '<field>': <problem>
//
// Every map in the document (also the parts a reader ignores) is checked for duplicate keys,
// which yaml-cpp accepts silently (its lookups return the first value).
#include <yaml-cpp/anchor.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "replan/core/error.hpp"

namespace replan {

// A node of the document and where it is: its path ("world.collision_objects[0].pose") and
// the line to report (a map entry's key line, a list item's own line; for a missing field,
// the line of the map that lacks it).
struct YamlNode {
  YAML::Node node;  // meaningful only when found
  std::string field;
  int line = 0;  // 1-based; 0 when unknown
  bool found = false;

  bool is_null() const { return found && node.IsNull(); }
};

namespace detail {

// A pass over the parser's events that records the first key given twice in one map (its
// path and both lines). Events, not the loaded tree: aliases are not expanded, so this is
// linear in the text.
class YamlDuplicateKeys : public YAML::EventHandler {
 public:
  struct Duplicate {
    std::string field;
    int line = 0, first_line = 0;
  };
  std::vector<Duplicate> found;  // at most one: the first

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override {
    const std::string key = "~";
    start(mark, &key);
    end();
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    start(mark, nullptr);
    end();
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    start(mark, &value);
    end();
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    start(mark, nullptr);
    stack_.push_back(frame(false));
  }
  void OnSequenceEnd() override {
    stack_.pop_back();
    end();
  }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    start(mark, nullptr);
    stack_.push_back(frame(true));
  }
  void OnMapEnd() override {
    stack_.pop_back();
    end();
  }

 private:
  struct Frame {
    bool map = false;
    bool at_key = true;               // map: the next node is a key
    std::size_t index = 0;            // list: the next item's index
    std::string key = "?";            // map: the current key (a scalar's text; "?" for other keys)
    std::map<std::string, int> keys;  // map: key -> its line
  };
  std::vector<Frame> stack_;

  static Frame frame(bool map) {
    Frame f;
    f.map = map;
    return f;
  }

  std::string path() const {
    std::string p;
    for (const Frame& f : stack_) {
      if (f.map)
        p += (p.empty() ? "" : ".") + printable(f.key, 60);
      else
        p += "[" + std::to_string(f.index) + "]";
    }
    return p;
  }
  // A node begins; `scalar` is its text when it is a scalar.
  void start(const YAML::Mark& mark, const std::string* scalar) {
    if (stack_.empty()) return;
    Frame& f = stack_.back();
    if (!f.map || !f.at_key) return;
    f.key = scalar != nullptr ? *scalar : "?";
    if (scalar == nullptr || !found.empty()) return;
    const int line = mark.line + 1;
    const auto [it, inserted] = f.keys.emplace(*scalar, line);
    if (!inserted) found.push_back({path(), line, it->second});
  }
  // A node ended (a scalar, or the end of a list or map).
  void end() {
    if (stack_.empty()) return;
    Frame& f = stack_.back();
    if (f.map)
      f.at_key = !f.at_key;
    else
      ++f.index;
  }
};

}  // namespace detail

struct YamlSource {
  std::string kind;    // "scene", "request", "scenario": the first word of every message
  std::string source;  // the file name (or a label for in-memory text)

  [[noreturn]] void fail(int line, const std::string& field, const std::string& problem) const {
    std::string m = kind + " '" + printable(source) + "'";
    if (line > 0) m += ": line " + std::to_string(line);
    if (!field.empty()) m += ": field '" + field + "'";
    throw Error(m + ": " + problem);
  }
  [[noreturn]] void fail(const YamlNode& n, const std::string& problem) const {
    fail(n.line, n.field, problem);
  }

  // "null", "a list", "a map" or the scalar's text, quoted and cut: what a field holds.
  static std::string describe(const YamlNode& n) {
    if (!n.found) return "nothing";
    switch (n.node.Type()) {
      case YAML::NodeType::Null:
        return "null";
      case YAML::NodeType::Sequence:
        return "a list";
      case YAML::NodeType::Map:
        return "a map";
      case YAML::NodeType::Scalar:
        return "'" + printable(n.node.Scalar(), 40) + "'";
      default:
        return "nothing";
    }
  }

  // The document's root, which must be a map; every map in the document is checked for
  // duplicate keys first.
  YamlNode load_map(const std::string& yaml) const {
    YAML::Node root;
    try {
      std::istringstream in(yaml);
      YAML::Parser parser(in);
      detail::YamlDuplicateKeys dup;
      parser.HandleNextDocument(dup);  // the first document: the one YAML::Load reads
      if (!dup.found.empty()) {
        const auto& d = dup.found.front();
        fail(d.line, d.field, "duplicate key (first given on line " + std::to_string(d.first_line) + ")");
      }
      root = YAML::Load(yaml);
    } catch (const YAML::Exception& e) {
      fail(e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "not valid YAML: " + printable(e.msg));
    }
    YamlNode r{root, "(top level)", line_of(root, 1), true};
    if (!root.IsMap()) fail(r, "expected a map, got " + describe(r));
    return r;
  }

  // Fails unless n is a map ("missing" when it is absent).
  void expect_map(const YamlNode& n, const std::string& what = "a map") const {
    if (!n.found) fail(n, "missing (expected " + what + ")");
    if (!n.node.IsMap()) fail(n, "expected " + what + ", got " + describe(n));
  }
  // Fails unless n is a list; returns its length.
  std::size_t expect_list(const YamlNode& n, const std::string& what = "a list") const {
    if (!n.found) fail(n, "missing (expected " + what + ")");
    if (!n.node.IsSequence()) fail(n, "expected " + what + ", got " + describe(n));
    return n.node.size();
  }

  // The entry `key` of map `m` (expect_map(m) first); not found when absent.
  YamlNode child(const YamlNode& m, std::string_view key) const {
    expect_map(m);
    const std::string field = (m.field == "(top level)" ? "" : m.field + ".") + std::string(key);
    for (auto it = m.node.begin(); it != m.node.end(); ++it) {
      if (it->first.IsScalar() && it->first.Scalar() == key)
        return {it->second, field, line_of(it->first, m.line), true};
    }
    return {YAML::Node(), field, m.line, false};
  }
  // Item i of list l (i < expect_list(l)).
  YamlNode item(const YamlNode& l, std::size_t i) const {
    const YAML::Node n = l.node[i];
    return {n, l.field + "[" + std::to_string(i) + "]", line_of(n, l.line), true};
  }

  // Fails on a key of map m that is not in `keys` (or is not plain text).
  void known_keys(const YamlNode& m, std::initializer_list<std::string_view> keys) const {
    expect_map(m);
    const std::string prefix = m.field == "(top level)" ? "" : m.field + ".";
    for (auto it = m.node.begin(); it != m.node.end(); ++it) {
      const int line = line_of(it->first, m.line);
      if (!it->first.IsScalar())
        fail(line, m.field, "a key is " + describe({it->first, "", 0, true}) + ", not text");
      const std::string& k = it->first.Scalar();
      bool known = false;
      for (std::string_view x : keys) known = known || k == x;
      if (!known) {
        std::string list;
        for (std::string_view x : keys) list += (list.empty() ? "" : ", ") + std::string(x);
        fail(line, prefix + printable(k, 60), "unknown field (known: " + list + ")");
      }
    }
  }

  // A scalar's text.
  std::string text(const YamlNode& n, const std::string& what = "text") const {
    if (!n.found) fail(n, "missing (expected " + what + ")");
    if (!n.node.IsScalar()) fail(n, "expected " + what + ", got " + describe(n));
    return n.node.Scalar();
  }

  // A finite number.
  double number(const YamlNode& n) const {
    if (!n.found) fail(n, "missing (expected a number)");
    if (!n.node.IsScalar()) fail(n, "expected a number, got " + describe(n));
    double v = 0.0;
    try {
      v = n.node.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, describe(n) + " is not a number");
    }
    if (!std::isfinite(v)) fail(n, "must be finite, got " + describe(n));
    return v;
  }
  // A number in [lo, hi] (lo_open: in (lo, hi]).
  double number_in(const YamlNode& n, double lo, double hi, bool lo_open = false,
                   const std::string& unit = "") const {
    const double v = number(n);
    const bool above_lo = lo_open ? v > lo : v >= lo;
    if (!above_lo || !(v <= hi)) range_fail(n, lo, hi, lo_open, unit);
    return v;
  }
  // A list of `count` numbers (count 0: any length up to max_count), each in [lo, hi].
  std::vector<double> numbers(const YamlNode& n, std::size_t count, double lo, double hi,
                              bool lo_open = false, const std::string& unit = "",
                              std::size_t max_count = 1000) const {
    const std::string what =
        count > 0 ? "a list of " + std::to_string(count) + " numbers" : "a list of numbers";
    const std::size_t size = expect_list(n, what);
    if (count != 0 && size != count)
      fail(n, "expected " + std::to_string(count) + " numbers, got " + std::to_string(size));
    if (size > max_count) fail(n, "more than " + std::to_string(max_count) + " numbers");
    std::vector<double> v;
    for (std::size_t i = 0; i < size; ++i) v.push_back(number_in(item(n, i), lo, hi, lo_open, unit));
    return v;
  }

 private:
  static int line_of(const YAML::Node& n, int fallback) {
    const int line = n.Mark().line;
    return line >= 0 ? line + 1 : fallback;
  }
  [[noreturn]] void range_fail(const YamlNode& n, double lo, double hi, bool lo_open,
                               const std::string& unit) const {
    const std::string u = unit.empty() ? "" : " " + unit;
    std::ostringstream s;
    if (lo == 0.0 && lo_open)
      s << "must be positive and at most " << hi << u;
    else if (lo == 0.0)
      s << "must be non-negative and at most " << hi << u;
    else if (lo == -hi)
      s << "must be at most " << hi << u << " in magnitude";
    else
      s << "must be in " << (lo_open ? "(" : "[") << lo << ", " << hi << "]" << u;
    s << ", got " << describe(n);
    fail(n, s.str());
  }
};

}  // namespace replan
