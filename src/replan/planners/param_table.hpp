#pragma once
// Planner parameters by name. Each parameter struct has one ParamTable: for every parameter
// its name, the member it sets, its range and its meaning; the default is the member's value
// in the table's default struct (the struct's own initializer unless a catalog overrides it).
// The catalogs, the command line, the experiment files and the recorded configuration all list,
// check and apply parameters through it.
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "replan/core/error.hpp"

namespace replan {

enum class ParamType { real, integer, boolean };

struct ParamSpec {
  std::string name;
  double default_value;
  double min_value;
  double max_value;
  ParamType type;
  std::string doc;
};

// One parameter value that remembers its type: integers and booleans are held as such, so
// a table sets an integer member from the integer itself. Made from any number (the type
// follows the C++ type: a front end's parsed double is real until resolve_params gives it
// the spec's type); reads as a double wherever a number is wanted (checks, printing, JSON,
// the database), which every value a spec accepts is exactly: integer ranges are checked to
// lie within +-2^53 when a table is built.
class ParamValue {
 public:
  constexpr ParamValue() = default;
  template <class T>
  requires std::is_arithmetic_v<T>
  constexpr ParamValue(T v) {  // implicit: any number is a value
    if constexpr (std::same_as<T, bool>) {
      type_ = ParamType::boolean;
      integer_ = v ? 1 : 0;
    } else if constexpr (std::integral<T>) {
      type_ = ParamType::integer;
      integer_ = static_cast<std::int64_t>(v);
    } else {
      real_ = static_cast<double>(v);
    }
  }
  // `value` (checked by check_param_value for `type`) as a value of that type.
  static ParamValue of_type(ParamType type, double value) {
    switch (type) {
      case ParamType::boolean:
        return ParamValue(value != 0.0);
      case ParamType::integer:
        return ParamValue(static_cast<std::int64_t>(value));
      case ParamType::real:
        break;
    }
    return ParamValue(value);
  }

  ParamType type() const { return type_; }
  double real() const { return type_ == ParamType::real ? real_ : static_cast<double>(integer_); }
  std::int64_t integer() const {
    return type_ == ParamType::real ? static_cast<std::int64_t>(real_) : integer_;
  }
  bool boolean() const { return type_ == ParamType::real ? real_ != 0.0 : integer_ != 0; }
  operator double() const { return real(); }  // implicit: a value reads as a number

 private:
  ParamType type_ = ParamType::real;
  double real_ = 0.0;
  std::int64_t integer_ = 0;
};

inline std::ostream& operator<<(std::ostream& os, const ParamValue& v) {
  if (v.type() == ParamType::real) return os << v.real();
  return os << v.integer();
}

// JSON (nlohmann, found by argument-dependent lookup): a number, as a double, so recorded
// configurations read and hash as they always did.
template <class Json>
void to_json(Json& j, const ParamValue& v) {
  j = v.real();
}
template <class Json>
void from_json(const Json& j, ParamValue& v) {
  v = ParamValue(j.template get<double>());
}

// Values by parameter name.
using ParamValues = std::map<std::string, ParamValue>;

// Throws replan::Error "planner 'P': parameter 'N' = V is out of range: ..." unless `value`
// is finite, in the spec's range and, for integer and boolean parameters, a whole number.
inline void check_param_value(const std::string& planner, const ParamSpec& spec, double value) {
  const bool whole = spec.type != ParamType::real;
  if (std::isfinite(value) && value >= spec.min_value && value <= spec.max_value &&
      (!whole || value == std::floor(value)))
    return;
  std::ostringstream ss;
  ss << "planner '" << planner << "': parameter '" << spec.name << "' = " << value
     << " is out of range: must be " << (whole ? "an integer " : "") << "in [" << spec.min_value << ", "
     << spec.max_value << "]";
  throw Error(ss.str());
}

template <class P>
class ParamTable {
 public:
  explicit ParamTable(P defaults = {}) : defaults_(defaults) {}

  // The parameter `name` sets the member reached by Path: &P::x, or &P::inner, &Inner::x.
  // Its type (int, std::uint64_t, double, bool, ...) is the member's own.
  template <auto... Path>
  ParamTable& add(const char* name, double lo, double hi, const char* doc) {
    using T = std::remove_cvref_t<decltype((std::declval<P&>().*....*Path))>;
    static_assert(std::is_arithmetic_v<T>, "a parameter is a number or a bool");
    ParamType type = ParamType::real;
    if constexpr (std::same_as<T, bool>) {
      type = ParamType::boolean;
      if (lo != 0 || hi != 1)
        throw std::logic_error(std::string("parameter '") + name + "': a bool is in [0, 1]");
    } else if constexpr (std::integral<T>) {
      type = ParamType::integer;
      // Values of the range then fit T and are exact in a double.
      constexpr double exact = 9007199254740992.0;  // 2^53
      if (lo < static_cast<double>(std::numeric_limits<T>::lowest()) ||
          hi > static_cast<double>(std::numeric_limits<T>::max()) || lo < -exact || hi > exact ||
          lo != std::floor(lo) || hi != std::floor(hi))
        throw std::logic_error(std::string("parameter '") + name + "': range does not fit its integer type");
    }
    fields_.push_back({{name, 0.0, lo, hi, type, doc},
                       [](P& p, const ParamValue& v) {
                         if constexpr (std::same_as<T, bool>)
                           (p.*....*Path) = v.boolean();
                         else if constexpr (std::integral<T>)
                           (p.*....*Path) = static_cast<T>(v.integer());
                         else
                           (p.*....*Path) = static_cast<T>(v.real());
                       },
                       [](const P& p) { return ParamValue((p.*....*Path)); }});
    return *this;
  }

  // The one declaration of max_iterations, shared by every planner that has it.
  ParamTable& max_iterations() {
    return add<&P::max_iterations>(
        "max_iterations", 0, 1e15,
        "stop after this many samples (0 = only the time budget); makes runs exactly repeatable");
  }

  // The simplifier's parameters (a `simplifier` member of type SimplifierParams).
  ParamTable& simplifier(const char* passes_doc) {
    using S = decltype(P::simplifier);
    add<&P::simplifier, &S::smoothing_passes>("smoothing_passes", 0, 64, passes_doc);
    return add<&P::simplifier, &S::cut_fraction>(
        "cut_fraction", 1e-6, 0.5, "how far along its two segments each smoothing pass cuts a corner");
  }

  // A copy of this table whose defaults are changed by `change(P&)`, e.g. another catalog's.
  template <class F>
  ParamTable with_defaults(F&& change) const {
    ParamTable t = *this;
    change(t.defaults_);
    return t;
  }
  ParamTable with_range(const std::string& name, double lo, double hi) const {
    ParamTable t = *this;
    Field& f = t.field(name);
    f.spec.min_value = lo;
    f.spec.max_value = hi;
    return t;
  }
  ParamTable without(const std::string& name) const {
    ParamTable t = *this;
    std::erase_if(t.fields_, [&](const Field& f) { return f.spec.name == name; });
    return t;
  }

  // Every parameter with its default, in the order added.
  std::vector<ParamSpec> specs() const {
    std::vector<ParamSpec> out;
    for (const Field& f : fields_) {
      out.push_back(f.spec);
      out.back().default_value = f.get(defaults_).real();
    }
    return out;
  }
  // The struct with the defaults, then every value of `resolved` (checked by resolve_params).
  P make(const ParamValues& resolved) const {
    P p = defaults_;
    for (const Field& f : fields_)
      if (auto it = resolved.find(f.spec.name); it != resolved.end()) f.set(p, it->second);
    return p;
  }
  // Sets parameter `name` of p to `value` (checked by the caller); false if there is none.
  bool set(P& p, const std::string& name, const ParamValue& value) const {
    for (const Field& f : fields_)
      if (f.spec.name == name) {
        f.set(p, value);
        return true;
      }
    return false;
  }
  // The values of p's parameters, by name.
  ParamValues values(const P& p) const {
    ParamValues v;
    for (const Field& f : fields_) v[f.spec.name] = f.get(p);
    return v;
  }
  const P& defaults() const { return defaults_; }

 private:
  struct Field {
    ParamSpec spec;
    void (*set)(P&, const ParamValue&);
    ParamValue (*get)(const P&);
  };
  Field& field(const std::string& name) {
    for (Field& f : fields_)
      if (f.spec.name == name) return f;
    throw std::logic_error("no parameter '" + name + "' in the table");
  }

  P defaults_;
  std::vector<Field> fields_;
};

}  // namespace replan
