// Tests of the one results.jsonl reader (imitate/experiments/results_reader.hpp) that the
// runner's --resume and the report share: headers and records, a torn last line, a malformed
// line (an error naming file:line, or skipped and counted), and cutting off the torn line.
#include "imitate/experiments/results_reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "imitate/core/error.hpp"

namespace imitate {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kHeader = R"({"type":"header","spec":{"runs":1}})";
const std::string kCell1 = R"({"type":"cell","key":"a|{}|1|1","success":true})";
const std::string kCell2 = R"({"type":"cell","key":"a|{}|2|1","success":false})";

fs::path write(const std::string& name, const std::string& content) {
  const fs::path p = fs::path(::testing::TempDir()) / ("imitate_results_reader_" + name);
  std::ofstream(p, std::ios::binary | std::ios::trunc) << content;
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ResultsReader, HeadersAndRecordsWithLineNumbers) {
  const fs::path p = write("plain", kHeader + "\n" + kCell1 + "\n\n" + kHeader + "\n" + kCell2 +
                                        "\n" + R"({"type":"note"})" + "\n");
  const StoredResults r = readResults(p.string());
  EXPECT_EQ(r.path, p.string());
  EXPECT_EQ(r.header, kHeader);
  EXPECT_EQ(r.extra_headers, 1);  // a resumed run
  ASSERT_EQ(r.records.size(), 2u);
  EXPECT_EQ(r.records[0].line, 2);
  EXPECT_EQ(r.records[0].text, kCell1);
  EXPECT_EQ(r.records[1].line, 5);  // the blank line 3 counts as a line
  EXPECT_FALSE(r.torn_last_line);
  EXPECT_EQ(r.droppedLines(), 0);
  EXPECT_EQ(r.whole_bytes, fs::file_size(p));
}

TEST(ResultsReader, MissingFileIsEmpty) {
  const StoredResults r = readResults("/nonexistent/results.jsonl");
  EXPECT_TRUE(r.header.empty());
  EXPECT_TRUE(r.records.empty());
  EXPECT_EQ(r.droppedLines(), 0);
}

TEST(ResultsReader, TornLastLineIsDroppedEvenWhenItParses) {
  // Half a record, and a whole record that lost only its newline: both are a write cut short.
  for (const std::string& last : {std::string(R"({"type":"cell","key":"a|{}|2)"), kCell2}) {
    const std::string whole = kHeader + "\n" + kCell1 + "\n";
    const fs::path p = write("torn", whole + last);
    const StoredResults r = readResults(p.string());
    ASSERT_EQ(r.records.size(), 1u);
    EXPECT_EQ(r.records[0].text, kCell1);
    EXPECT_TRUE(r.torn_last_line);
    EXPECT_EQ(r.droppedLines(), 1);
    EXPECT_EQ(r.whole_bytes, whole.size());
    dropTornLastLine(r);
    EXPECT_EQ(slurp(p), whole);
    EXPECT_FALSE(readResults(p.string()).torn_last_line);
  }
}

TEST(ResultsReader, DropTornLastLineLeavesAWholeFileAlone) {
  const std::string whole = kHeader + "\n" + kCell1 + "\n";
  const fs::path p = write("whole", whole);
  dropTornLastLine(readResults(p.string()));
  EXPECT_EQ(slurp(p), whole);
}

TEST(ResultsReader, MalformedLineIsAnErrorNamingFileAndLine) {
  const fs::path p = write("bad", kHeader + "\n" + kCell1 + "\nthis is not JSON\n" + kCell2 + "\n");
  try {
    readResults(p.string());
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(p.string() + ":3: not valid JSON"));
  }
  const fs::path q = write("array", kHeader + "\n[1, 2]\n");
  try {
    readResults(q.string(), OnBadLine::kThrow);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(q.string() + ":2: not a JSON object"));
  }
}

TEST(ResultsReader, MalformedLineSkippedAndCountedOnRequest) {
  const fs::path p = write(
      "skip", kHeader + "\n" + kCell1 + "\nthis is not JSON\n" + kCell2 + "\n" + R"({"type":"ce)");
  const StoredResults r = readResults(p.string(), OnBadLine::kSkip);
  ASSERT_EQ(r.records.size(), 2u);
  EXPECT_EQ(r.records[1].line, 4);
  ASSERT_EQ(r.bad_lines.size(), 1u);
  EXPECT_EQ(r.bad_lines[0], 3);
  EXPECT_TRUE(r.torn_last_line);
  EXPECT_EQ(r.droppedLines(), 2);
}

TEST(ResultsReader, CarriageReturnsAreStripped) {
  const fs::path p = write("crlf", kHeader + "\r\n" + kCell1 + "\r\n");
  const StoredResults r = readResults(p.string());
  EXPECT_EQ(r.header, kHeader);
  ASSERT_EQ(r.records.size(), 1u);
  EXPECT_EQ(r.records[0].text, kCell1);
}

}  // namespace
}  // namespace imitate
