// Number and text formatting of the report (format.hpp).
#include "format.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <locale>
#include <sstream>

#include "imitate/core/error.hpp"

namespace imitate::report {

using nlohmann::json;
namespace fs = std::filesystem;

std::string fmt(double v, int decimals) {
  if (!std::isfinite(v)) return "–";
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s << std::fixed << std::setprecision(decimals) << v;
  return s.str();
}

std::string sig(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s << std::setprecision(digits) << v;
  return s.str();
}

std::string num(double v) {
  if (!std::isfinite(v)) return "";
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s << std::setprecision(10) << v;
  return s.str();
}

std::string dat(double v) {
  if (!std::isfinite(v)) return "NaN";
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s << std::setprecision(9) << v;
  return s.str();
}

json jnum(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string thousands(double v) {
  if (!std::isfinite(v)) return "–";
  std::string s = fmt(std::round(v), 0);
  const bool neg = !s.empty() && s[0] == '-';
  std::string digits = neg ? s.substr(1) : s, out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return (neg ? "-" : "") + out;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

std::string mdEscape(const std::string& s) {
  std::string out;
  for (char ch : s) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

std::string ranges(const std::vector<int>& v) {
  std::string out;
  for (size_t i = 0; i < v.size();) {
    size_t j = i;
    while (j + 1 < v.size() && v[j + 1] == v[j] + 1) ++j;
    if (!out.empty()) out += ", ";
    out += std::to_string(v[i]);
    if (j > i) out += "–" + std::to_string(v[j]);
    i = j + 1;
  }
  return out.empty() ? "none" : out;
}

std::string successText(const GroupStats& g) {
  return std::to_string(g.successes) + "/" + std::to_string(g.cells) + " (" +
         fmt(100.0 * g.success_rate, 1) + "%)";
}

void writeText(const fs::path& p, const std::string& content) {
  std::ofstream out(p, std::ios::trunc | std::ios::binary);
  out << content;
  if (!out) throw InputError(p.string() + ": write failed");
}

}  // namespace imitate::report
