// Text <-> value helpers shared by the baselines' option structs (private to the library).
#pragma once

#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <sstream>
#include <string>

#include "imitate/core/error.hpp"

namespace imitate {
namespace baselines_detail {

inline double parseDouble(const std::string& key, const std::string& v) {
  if (v == "inf" || v == "+inf") return std::numeric_limits<double>::infinity();
  if (v == "-inf") return -std::numeric_limits<double>::infinity();
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size() || std::isnan(d))
    throw InputError("option '" + key + "': '" + v + "' is not a number");
  return d;
}

inline long parseInteger(const std::string& key, const std::string& v, long lo, long hi) {
  const double d = parseDouble(key, v);
  if (d != std::floor(d) || d < static_cast<double>(lo) || d > static_cast<double>(hi))
    throw InputError("option '" + key + "': '" + v + "' is not an integer in [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<long>(d);
}

inline bool parseBool(const std::string& key, const std::string& v) {
  if (v == "true" || v == "1" || v == "yes" || v == "on") return true;
  if (v == "false" || v == "0" || v == "no" || v == "off") return false;
  throw InputError("option '" + key + "': '" + v + "' is not a boolean (true/false)");
}

inline std::string fmt(double d) {
  if (std::isinf(d)) return d > 0 ? "inf" : "-inf";
  std::ostringstream o;
  o.precision(12);
  o << d;
  return o.str();
}

inline std::string joined(const std::map<std::string, std::string>& m) {
  std::string keys;
  for (const auto& kv : m) keys += (keys.empty() ? "" : ", ") + kv.first;
  return keys;
}

}  // namespace baselines_detail
}  // namespace imitate
