#include "imitate/core/option_schema.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace imitate {

bool OptionRange::contains(double v) const {
  if (std::isnan(v)) return false;
  if (std::isinf(v) && !allow_inf) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string OptionRange::text() const {
  return std::string(lo_open ? "(" : "[") + option_text::formatReal(lo) + ", " +
         option_text::formatReal(hi) + (hi_open ? ")" : "]");
}

namespace option_text {

namespace {
[[noreturn]] void bad(const std::string& key, const std::string& what, const std::string& text) {
  throw InputError(key + ": expected " + what + ", got '" + text + "'");
}
// strtod over the whole text, no blanks, no nan; inf only when asked for.
bool toDouble(const std::string& text, bool allow_inf, double& out) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())) ||
      std::isspace(static_cast<unsigned char>(text.back())))
    return false;
  char* end = nullptr;
  const double d = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || std::isnan(d)) return false;
  if (std::isinf(d)) {
    // Only the spelled-out infinities; an overflow such as "1e999" is an error.
    std::string t = text;
    for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!allow_inf || (t != "inf" && t != "+inf" && t != "-inf" && t != "infinity" &&
                       t != "+infinity" && t != "-infinity"))
      return false;
  }
  out = d;
  return true;
}
}  // namespace

double parseReal(const std::string& key, const std::string& text, const OptionRange& range,
                 const std::string& unit) {
  double v = 0.0;
  if (!toDouble(text, range.allow_inf, v) || !range.contains(v))
    bad(key, expected(OptionKind::kReal, range, unit, {}), text);
  return v;
}

long parseInteger(const std::string& key, const std::string& text, const OptionRange& range,
                  const std::string& unit) {
  double v = 0.0;
  // |v| < 9e18 keeps the conversion to long defined.
  if (!toDouble(text, false, v) || v != std::floor(v) || !range.contains(v) || std::fabs(v) > 9e18)
    bad(key, expected(OptionKind::kInteger, range, unit, {}), text);
  return static_cast<long>(v);
}

bool parseFlag(const std::string& key, const std::string& v) {
  if (v == "true" || v == "1" || v == "yes" || v == "on") return true;
  if (v == "false" || v == "0" || v == "no" || v == "off") return false;
  bad(key, expected(OptionKind::kFlag, {}, "", {}), v);
}

int parseChoice(const std::string& key, const std::string& text,
                const std::vector<std::string>& names) {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == text) return static_cast<int>(i);
  bad(key, expected(OptionKind::kChoice, {}, "", names), text);
}

std::string formatReal(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  // 12 digits keep the usual values short ("0.02", "1e-06"); 17 where 12 would not read back.
  for (int precision : {12, 17}) {
    std::ostringstream o;
    o.precision(precision);
    o << v;
    if (precision == 17 || std::strtod(o.str().c_str(), nullptr) == v) return o.str();
  }
  return "";  // not reached
}

std::string formatFlag(bool v) { return v ? "true" : "false"; }

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string expected(OptionKind kind, const OptionRange& range, const std::string& unit,
                     const std::vector<std::string>& choices) {
  switch (kind) {
    case OptionKind::kFlag:
      return "true or false";
    case OptionKind::kChoice:
      return "one of " + joined(choices);
    case OptionKind::kReal:
    case OptionKind::kInteger: {
      std::string s = kind == OptionKind::kReal ? "a number" : "an integer";
      if (range.lo != -OptionRange::kInf || range.hi != OptionRange::kInf)
        s += " in " + range.text();
      if (!unit.empty()) s += " (" + unit + ")";
      return s;
    }
  }
  return "";
}

}  // namespace option_text
}  // namespace imitate
