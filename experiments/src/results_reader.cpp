#include "imitate/experiments/results_reader.hpp"

#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "imitate/core/error.hpp"

namespace imitate {

using nlohmann::json;

StoredResults readResults(const std::string& path, OnBadLine on_bad) {
  StoredResults out;
  out.path = path;
  std::ifstream in(path, std::ios::binary);
  if (!in) return out;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  size_t pos = 0;
  long number = 0;
  while (pos < text.size()) {
    const size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) {
      // The runner ends every line with its newline in the same write: a line without one is a
      // write that was cut short, even when what is there happens to parse.
      out.torn_last_line = true;
      break;
    }
    ++number;
    std::string line = text.substr(pos, nl - pos);
    pos = nl + 1;
    out.whole_bytes = pos;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !j.is_object()) {
      if (on_bad == OnBadLine::kThrow)
        throw InputError(path + ":" + std::to_string(number) + ": " +
                         (j.is_discarded() ? "not valid JSON" : "not a JSON object") +
                         " (results.jsonl holds one JSON object per line; only its last line "
                         "may be torn)");
      out.bad_lines.push_back(number);
      continue;
    }
    const auto type = j.find("type");
    if (type == j.end() || !type->is_string()) continue;
    if (*type == "header") {
      if (out.header.empty())
        out.header = line;
      else
        ++out.extra_headers;
    } else if (*type == "cell") {
      out.records.push_back({number, line});
    }
  }
  return out;
}

void dropTornLastLine(const StoredResults& results) {
  if (!results.torn_last_line) return;
  if (::truncate(results.path.c_str(), static_cast<off_t>(results.whole_bytes)) != 0)
    throw InputError(results.path + ": cannot truncate the torn last line");
}

}  // namespace imitate
