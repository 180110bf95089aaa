// Number and text formatting of the report: markdown cells, CSV fields, gnuplot data values.
// Every number is written in the classic locale. Internal to the report.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "imitate/experiments/report.hpp"

namespace imitate::report {

/// Fixed decimals; "–" for NaN.
std::string fmt(double v, int decimals);
/// Significant digits, for values of any scale; "–" for NaN.
std::string sig(double v, int digits);
/// For CSV: 10 significant digits; "" for NaN.
std::string num(double v);
/// For gnuplot data files: 9 significant digits; "NaN" for NaN.
std::string dat(double v);
/// A JSON number; null for NaN.
nlohmann::json jnum(double v);
/// Rounded, with thousands separators: "10,000"; "–" for NaN.
std::string thousands(double v);
/// Quoted when it holds a comma, a quote or a newline.
std::string csvField(const std::string& s);
/// '|' escaped for a markdown table cell.
std::string mdEscape(const std::string& s);
/// "1–3, 5, 7–9"; "none" when empty.
std::string ranges(const std::vector<int>& v);
/// "8/9 (88.9%)"
std::string successText(const GroupStats& g);
/// Writes the file whole; InputError when that fails.
void writeText(const std::filesystem::path& p, const std::string& content);

}  // namespace imitate::report
