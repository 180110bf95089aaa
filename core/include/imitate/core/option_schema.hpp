// One description per option, and the one text parser every option goes through.
//
// An OptionTable<Options> lists the fields of an options struct once: name, kind (real,
// integer, flag, choice), unit, valid range and help. From that one list it sets a field from
// text (strict: a whole number, finite unless the field accepts inf; a known choice name; one
// of the boolean spellings), writes every field as text that parses back to the same value,
// validates a filled-in struct naming the field at fault, and lists the valid keys. The CLI
// flags, the experiment spec, the problem file and every method's key=value options are driven
// from such tables, so an option is declared in exactly one place.
//
// Non-finite numbers: "nan" is never accepted; "inf" / "-inf" only where the field's range says
// so (OptionRange::withInf), i.e. where infinity means something (a horizon that is never
// reached, a stop value that never stops).
#pragma once

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "imitate/core/error.hpp"

namespace imitate {

enum class OptionKind { kReal, kInteger, kFlag, kChoice };

/// The valid values of a real or integer option: an interval, closed or open at either end.
struct OptionRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool allow_inf = false;  ///< accept an infinite value (inside the interval)

  static OptionRange any() { return {}; }
  /// [lo, inf)
  static OptionRange atLeast(double lo) { return {lo, kInf, false, true, false}; }
  /// (lo, inf)
  static OptionRange above(double lo) { return {lo, kInf, true, true, false}; }
  /// [lo, hi]
  static OptionRange closed(double lo, double hi) { return {lo, hi, false, false, false}; }
  /// (lo, hi]
  static OptionRange leftOpen(double lo, double hi) { return {lo, hi, true, false, false}; }
  /// [lo, hi)
  static OptionRange rightOpen(double lo, double hi) { return {lo, hi, false, true, false}; }
  /// The same interval, also accepting +-inf where the interval reaches it.
  OptionRange withInf() const {
    OptionRange r = *this;
    r.allow_inf = true;
    if (r.hi == kInf) r.hi_open = false;
    if (r.lo == -kInf) r.lo_open = false;
    return r;
  }
  bool contains(double v) const;
  /// "[0, 1]", "(0, inf)", ...
  std::string text() const;

  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

/// The one text <-> value conversion of option values. Errors are InputError
/// "<key>: expected <what>, got '<text>'".
namespace option_text {
/// A real in `range` ("1.5", "1e-3"; "inf" only with range.allow_inf; never "nan", never
/// surrounding blanks).
double parseReal(const std::string& key, const std::string& text, const OptionRange& range,
                 const std::string& unit);
/// An integer in `range` (written as a whole number, e.g. "20" or "2e3").
long parseInteger(const std::string& key, const std::string& text, const OptionRange& range,
                  const std::string& unit);
/// true/1/yes/on or false/0/no/off.
bool parseFlag(const std::string& key, const std::string& text);
/// The index of `text` in `names`.
int parseChoice(const std::string& key, const std::string& text,
                const std::vector<std::string>& names);
/// Shortest of 12 or 17 significant digits that reads back to the same double; "inf", "-inf".
std::string formatReal(double v);
std::string formatFlag(bool v);
/// "a, b, c".
std::string joined(const std::vector<std::string>& names);
/// "a number in [0, 1] (s)" and the like: what parse* expects.
std::string expected(OptionKind kind, const OptionRange& range, const std::string& unit,
                     const std::vector<std::string>& choices);
}  // namespace option_text

/// One field of an options struct T, type-erased to text.
template <class T>
struct OptionSpec {
  std::string name;
  OptionKind kind = OptionKind::kReal;
  OptionRange range;                         ///< kReal, kInteger
  std::vector<std::string> choices;          ///< kChoice: the accepted names, in enum order
  std::string unit;                          ///< "s", "rad", "1/s", ... or "" (dimensionless)
  std::string help;                          ///< one line
  std::function<std::string(const T&)> get;  ///< the value as text
  std::function<void(T&, const std::string&)> set;  ///< strict parse, range-checked
  std::function<std::string(const T&)> problem;     ///< "" or "must be ..., got ..."

  /// What set() accepts, e.g. "a number in (0, 1] (s)".
  std::string expected() const { return option_text::expected(kind, range, unit, choices); }
};

template <class T>
class OptionTable {
 public:
  /// `owner` names the struct in messages ("nac", "problem").
  explicit OptionTable(std::string owner) : owner_(std::move(owner)) {}

  /// A double field; `field` is a member pointer or a callable `auto& (auto& options)`.
  template <class F>
  OptionTable& real(std::string name, F field, OptionRange range, std::string unit,
                    std::string help) {
    auto ref = accessor(field);
    using V = std::remove_reference_t<decltype(ref(std::declval<T&>()))>;
    static_assert(std::is_same_v<V, double>, "real(): the field must be a double");
    OptionSpec<T> s =
        base(std::move(name), OptionKind::kReal, range, std::move(unit), std::move(help));
    s.get = [ref](const T& o) { return option_text::formatReal(ref(o)); };
    s.set = [ref, key = s.name, range, unit = s.unit](T& o, const std::string& text) {
      ref(o) = option_text::parseReal(key, text, range, unit);
    };
    s.problem = [ref, range, unit = s.unit](const T& o) {
      const double v = ref(o);
      return range.contains(v) ? std::string()
                               : outOfRange(range, unit, option_text::formatReal(v));
    };
    return push(std::move(s));
  }

  /// An int or long field.
  template <class F>
  OptionTable& integer(std::string name, F field, OptionRange range, std::string unit,
                       std::string help) {
    auto ref = accessor(field);
    using V = std::remove_reference_t<decltype(ref(std::declval<T&>()))>;
    static_assert(std::is_integral_v<V> && !std::is_same_v<V, bool>,
                  "integer(): the field must be an int or a long");
    range.allow_inf = false;
    OptionSpec<T> s =
        base(std::move(name), OptionKind::kInteger, range, std::move(unit), std::move(help));
    s.get = [ref](const T& o) { return std::to_string(ref(o)); };
    s.set = [ref, key = s.name, range, unit = s.unit](T& o, const std::string& text) {
      const long v = option_text::parseInteger(key, text, range, unit);
      if (v < static_cast<long>(std::numeric_limits<V>::min()) ||
          v > static_cast<long>(std::numeric_limits<V>::max()))
        throw InputError(key + ": expected " +
                         option_text::expected(OptionKind::kInteger, range, unit, {}) +
                         " that fits the field, got '" + text + "'");
      ref(o) = static_cast<V>(v);
    };
    s.problem = [ref, range, unit = s.unit](const T& o) {
      const double v = static_cast<double>(ref(o));
      return range.contains(v) ? std::string() : outOfRange(range, unit, std::to_string(ref(o)));
    };
    return push(std::move(s));
  }

  /// A bool field.
  template <class F>
  OptionTable& flag(std::string name, F field, std::string help) {
    auto ref = accessor(field);
    using V = std::remove_reference_t<decltype(ref(std::declval<T&>()))>;
    static_assert(std::is_same_v<V, bool>, "flag(): the field must be a bool");
    OptionSpec<T> s = base(std::move(name), OptionKind::kFlag, {}, "", std::move(help));
    s.get = [ref](const T& o) { return option_text::formatFlag(ref(o)); };
    s.set = [ref, key = s.name](T& o, const std::string& text) {
      ref(o) = option_text::parseFlag(key, text);
    };
    s.problem = [](const T&) { return std::string(); };
    return push(std::move(s));
  }

  /// An enum field with the name of each value.
  template <class F, class E>
  OptionTable& choice(std::string name, F field, std::vector<std::pair<std::string, E>> values,
                      std::string help) {
    auto ref = accessor(field);
    using V = std::remove_reference_t<decltype(ref(std::declval<T&>()))>;
    static_assert(std::is_same_v<V, E>, "choice(): the values must have the field's type");
    std::vector<std::string> names;
    for (const auto& v : values) names.push_back(v.first);
    OptionSpec<T> s = base(std::move(name), OptionKind::kChoice, {}, "", std::move(help));
    s.choices = names;
    s.get = [ref, values](const T& o) {
      for (const auto& v : values)
        if (v.second == ref(o)) return v.first;
      return std::string("?");
    };
    s.set = [ref, key = s.name, values, names](T& o, const std::string& text) {
      ref(o) = values[option_text::parseChoice(key, text, names)].second;
    };
    s.problem = [ref, values, names](const T& o) {
      for (const auto& v : values)
        if (v.second == ref(o)) return std::string();
      return "must be one of " + option_text::joined(names);
    };
    return push(std::move(s));
  }

  /// A std::string field restricted to `names`.
  template <class F>
  OptionTable& choice(std::string name, F field, std::vector<std::string> names, std::string help) {
    auto ref = accessor(field);
    using V = std::remove_reference_t<decltype(ref(std::declval<T&>()))>;
    static_assert(std::is_same_v<V, std::string>, "choice(): the field must be a std::string");
    OptionSpec<T> s = base(std::move(name), OptionKind::kChoice, {}, "", std::move(help));
    s.choices = names;
    s.get = [ref](const T& o) { return ref(o); };
    s.set = [ref, key = s.name, names](T& o, const std::string& text) {
      ref(o) = names[option_text::parseChoice(key, text, names)];
    };
    s.problem = [ref, names](const T& o) {
      if (std::find(names.begin(), names.end(), ref(o)) != names.end()) return std::string();
      return "must be one of " + option_text::joined(names) + ", got '" + ref(o) + "'";
    };
    return push(std::move(s));
  }

  /// A constraint across fields: returns "" when it holds, else the message (naming the fields).
  OptionTable& check(std::function<std::string(const T&)> rule) {
    checks_.push_back(std::move(rule));
    return *this;
  }

  /// Every option (and check) of `sub`, reached through `field` (a member pointer or accessor
  /// to the sub-struct), named prefix + name, or rename[name] where given.
  template <class F, class S>
  OptionTable& include(F field, const OptionTable<S>& sub, const std::string& prefix = "",
                       const std::map<std::string, std::string>& rename = {}) {
    auto ref = accessor(field);
    for (const OptionSpec<S>& in : sub.specs()) {
      OptionSpec<T> s;
      const auto it = rename.find(in.name);
      s.name = it != rename.end() ? it->second : prefix + in.name;
      s.kind = in.kind;
      s.range = in.range;
      s.choices = in.choices;
      s.unit = in.unit;
      s.help = in.help;
      s.get = [ref, g = in.get](const T& o) { return g(ref(o)); };
      // The sub-table's parser names its own key; the outer name is what the user typed.
      s.set = [ref, f = in.set, outer = s.name, inner = in.name](T& o, const std::string& text) {
        try {
          f(ref(o), text);
        } catch (const InputError& e) {
          throw InputError(renamed(e.what(), inner, outer));
        }
      };
      s.problem = [ref, p = in.problem](const T& o) { return p(ref(o)); };
      push(std::move(s));
    }
    for (const auto& rule : sub.checks())
      checks_.push_back([ref, rule](const T& o) { return rule(ref(o)); });
    return *this;
  }

  /// Replaces the help of option `key` (e.g. one included from a shared table whose default
  /// differs in this struct, so the reason for this default can stand beside it). Throws
  /// std::logic_error for an unknown key.
  OptionTable& help(const std::string& key, std::string text) {
    for (auto& s : specs_)
      if (s.name == key) {
        s.help = std::move(text);
        return *this;
      }
    throw std::logic_error("OptionTable " + owner_ + ": help for unknown option " + key);
  }

  const std::string& owner() const { return owner_; }
  const std::vector<OptionSpec<T>>& specs() const { return specs_; }
  const std::vector<std::function<std::string(const T&)>>& checks() const { return checks_; }
  /// The option named `key`, or nullptr.
  const OptionSpec<T>* find(const std::string& key) const {
    for (const auto& s : specs_)
      if (s.name == key) return &s;
    return nullptr;
  }
  bool has(const std::string& key) const { return find(key) != nullptr; }
  /// The names in table order.
  std::vector<std::string> keys() const {
    std::vector<std::string> k;
    for (const auto& s : specs_) k.push_back(s.name);
    return k;
  }
  /// The names sorted, joined with ", " (for "valid: ..." messages).
  std::string keyList() const {
    std::vector<std::string> k = keys();
    std::sort(k.begin(), k.end());
    return option_text::joined(k);
  }

  /// Sets option `key` of `options` from `text`. Throws InputError "unknown option 'key' for
  /// <owner>; valid: ..." for an unknown key, or "<key>: expected ..., got '<text>'".
  /// `owner` overrides the table's owner in the message (e.g. "cmaes" for the pagmo table).
  void set(T& options, const std::string& key, const std::string& text,
           const std::string& owner = "") const {
    const OptionSpec<T>* s = find(key);
    if (!s)
      throw InputError("unknown option '" + key + "' for " + (owner.empty() ? owner_ : owner) +
                       "; valid: " + keyList());
    s->set(options, text);
  }
  /// Sets every pair of `values` (in map order).
  void setAll(T& options, const std::map<std::string, std::string>& values,
              const std::string& owner = "") const {
    for (const auto& [k, v] : values) set(options, k, v, owner);
  }
  /// Every option as text; set() of each pair gives back the same struct.
  std::map<std::string, std::string> toMap(const T& options) const {
    std::map<std::string, std::string> m;
    for (const auto& s : specs_) m[s.name] = s.get(options);
    return m;
  }
  /// False, with "<owner>: <name> must be ..., got ..." (or a check's message) in `error`, when
  /// a field is out of its range or a cross-field check fails.
  bool validate(const T& options, std::string* error, const std::string& owner = "") const {
    const std::string who = owner.empty() ? owner_ : owner;
    for (const auto& s : specs_) {
      const std::string why = s.problem(options);
      if (!why.empty()) {
        if (error) *error = who + ": " + s.name + " " + why;
        return false;
      }
    }
    for (const auto& rule : checks_) {
      const std::string why = rule(options);
      if (!why.empty()) {
        if (error) *error = who + ": " + why;
        return false;
      }
    }
    return true;
  }

 private:
  template <class F>
  static auto accessor(F field) {
    if constexpr (std::is_member_object_pointer_v<F>) {
      return [field](auto& o) -> auto& { return o.*field; };
    } else {
      return field;
    }
  }
  static OptionSpec<T> base(std::string name, OptionKind kind, OptionRange range, std::string unit,
                            std::string help) {
    OptionSpec<T> s;
    s.name = std::move(name);
    s.kind = kind;
    s.range = range;
    s.unit = std::move(unit);
    s.help = std::move(help);
    return s;
  }
  static std::string outOfRange(const OptionRange& range, const std::string& unit,
                                const std::string& got) {
    return "must be in " + range.text() + (unit.empty() ? "" : " " + unit) + ", got " + got;
  }
  // "inner: ..." -> "outer: ..." at the start of a parser message.
  static std::string renamed(const std::string& what, const std::string& inner,
                             const std::string& outer) {
    if (inner != outer && what.compare(0, inner.size() + 1, inner + ":") == 0)
      return outer + what.substr(inner.size());
    return what;
  }
  OptionTable& push(OptionSpec<T> s) {
    if (has(s.name))
      throw std::logic_error("OptionTable " + owner_ + ": duplicate option " + s.name);
    specs_.push_back(std::move(s));
    return *this;
  }

  std::string owner_;
  std::vector<OptionSpec<T>> specs_;
  std::vector<std::function<std::string(const T&)>> checks_;
};

}  // namespace imitate
