// The one reader of results.jsonl, for the runner (--resume) and the report.
//
// The runner appends whole lines, one write(2) each (runner.hpp), so a killed run leaves at most
// one torn line, at the end and without its newline: that line is dropped (and, on resume,
// truncated away) and its cell runs again. Any other line must be a JSON object: a header
// ({"type": "header", ...}, one per run or resume, the first describes the experiment) or a
// cell record ({"type": "cell", ...}); objects of another type are skipped. Blank lines are
// skipped. A line in the middle that is not a JSON object did not come from the runner: by
// default it is an InputError naming the file and the line; the report may skip and count it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace imitate {

/// One JSON object of results.jsonl.
struct ResultsLine {
  long line = 0;     ///< 1-based line number in the file
  std::string text;  ///< the line's JSON text
};

struct StoredResults {
  std::string path;
  std::string header;                ///< the first header's JSON text; empty if none
  long extra_headers = 0;            ///< the headers after the first (one per resume)
  std::vector<ResultsLine> records;  ///< the cell records, in file order
  std::vector<long> bad_lines;       ///< lines that are not a JSON object (OnBadLine::kSkip)
  bool torn_last_line = false;       ///< the file ends in a line without its newline (dropped)
  std::uintmax_t whole_bytes = 0;    ///< length of the file up to the end of its last whole line

  /// Lines left out: the bad ones and the torn last one.
  long droppedLines() const {
    return static_cast<long>(bad_lines.size()) + (torn_last_line ? 1 : 0);
  }
};

/// What to do with a line that is not a JSON object (other than a torn last line).
enum class OnBadLine {
  kThrow,  ///< InputError "<path>:<line>: ..."
  kSkip,   ///< leave it out, record its number in StoredResults::bad_lines
};

/// Reads results.jsonl. A missing file gives an empty StoredResults (path set, no lines).
StoredResults readResults(const std::string& path, OnBadLine on_bad = OnBadLine::kThrow);

/// Cuts the torn last line off the file (so appending starts on a fresh line). Does nothing when
/// the read found none. Throws InputError when the file cannot be truncated.
void dropTornLastLine(const StoredResults& results);

}  // namespace imitate
