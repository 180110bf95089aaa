// Internal to imitate::experiments: reading YAML fields with errors that name the file, the
// line and the field (the experiment spec, suite and family files share them).
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cmath>
#include <set>
#include <string>

#include "imitate/core/error.hpp"

namespace imitate::yaml_fields {

struct Ctx {
  std::string source;
  std::string where(const YAML::Node& n, const std::string& field) const {
    const auto m = n.Mark();
    std::string s = source;
    if (m.line >= 0) s += ":" + std::to_string(m.line + 1);
    return s + ": field '" + field + "'";
  }
};

// A mapping's key as text: a list, a mapping or a null as a key is an error, not a
// yaml-cpp conversion exception.
inline std::string keyText(const Ctx& c, const YAML::Node& key, const std::string& parent) {
  if (!key.IsScalar())
    throw InputError(c.where(key, parent.empty() ? "(top level)" : parent) +
                     " has a key that is not a name (" +
                     (key.IsSequence() ? "a list"
                      : key.IsMap()    ? "a mapping"
                                       : "empty") +
                     ")");
  return key.Scalar();
}

inline void checkKeys(const Ctx& c, const YAML::Node& map, const std::string& field,
                      const std::set<std::string>& allowed) {
  if (!map.IsMap()) throw InputError(c.where(map, field) + " must be a mapping");
  for (const auto& kv : map) {
    const std::string key = keyText(c, kv.first, field);
    if (!allowed.count(key)) {
      std::string valid;
      for (const auto& a : allowed) valid += (valid.empty() ? "" : ", ") + a;
      throw InputError(c.where(kv.first, field.empty() ? key : field + "." + key) +
                       " is unknown; valid: " + valid);
    }
  }
}

template <typename T>
T scalar(const Ctx& c, const YAML::Node& n, const std::string& field) {
  if (!n.IsScalar()) throw InputError(c.where(n, field) + " must be a scalar");
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(c.where(n, field) + " has the wrong type: '" + n.Scalar() + "'");
  }
}

inline double number(const Ctx& c, const YAML::Node& n, const std::string& field) {
  const double v = scalar<double>(c, n, field);
  if (!std::isfinite(v)) throw InputError(c.where(n, field) + " is not finite");
  return v;
}

inline long integer(const Ctx& c, const YAML::Node& n, const std::string& field, long lo, long hi) {
  const double v = number(c, n, field);
  if (v != std::floor(v) || v < lo || v > hi)
    throw InputError(c.where(n, field) + " must be an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  return static_cast<long>(v);
}

inline Eigen::VectorXd vector(const Ctx& c, const YAML::Node& n, const std::string& field,
                              int size) {
  if (!n.IsSequence() || (size > 0 && static_cast<int>(n.size()) != size))
    throw InputError(c.where(n, field) + " must be a list of " +
                     (size > 0 ? std::to_string(size) + " " : "") + "numbers");
  Eigen::VectorXd v(n.size());
  for (size_t i = 0; i < n.size(); ++i)
    v[i] = number(c, n[i], field + "[" + std::to_string(i) + "]");
  return v;
}

}  // namespace imitate::yaml_fields
