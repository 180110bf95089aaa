// The gnuplot driver of the report: one script and its data per figure under DIR/figures,
// rendered to PNG and SVG when gnuplot is installed. Internal to the report.
//
// gnuplot is found with `command -v gnuplot`; IMITATE_NO_GNUPLOT=1 (any value but "" and "0")
// makes the report behave as if it were missing (the tests use it). Without gnuplot the data and
// scripts are still written: rerun one in DIR/figures with gnuplot -e "fmt='svg'" <fig>.gp.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace imitate::report {

/// A single-quoted gnuplot string.
std::string gpString(const std::string& s);
/// A double-quoted gnuplot string; '\n' breaks lines.
std::string gpDoubleQuoted(const std::string& s);

bool gnuplotAvailable();

struct Figure {
  std::string name;     ///< file stem
  std::string caption;  ///< markdown caption
  bool rendered = false;
  std::string skipped;  ///< why it was not made (empty: it was made)
};

/// The report's markdown list of `figures`: each rendered one as its PNG with its caption (and
/// where its SVG is), a skipped one with why, a failed render with where to look; without
/// `gnuplot` only the skipped ones are listed.
std::string figureList(const std::vector<Figure>& figures, bool gnuplot);

class FigureMaker {
 public:
  /// Creates DIR/figures; with `gnuplot`, checks for the pngcairo terminal and starts a log.
  FigureMaker(const std::string& dir, bool gnuplot);
  const std::filesystem::path& dir() const { return dir_; }
  bool gnuplot() const { return gnuplot_; }

  /// Writes DIR/figures/<file>.
  void writeFile(const std::string& file, const std::string& content) const;
  /// The script's start: terminal (PNG or SVG by the variable fmt), size w x h pixels, output.
  std::string preamble(const std::string& name, int w, int h) const;
  /// Writes NAME.gp and renders the PNG and the SVG; true when both exist and are non-empty.
  bool render(const std::string& name, const std::string& script) const;

 private:
  std::filesystem::path dir_;
  bool gnuplot_ = false;
  bool pngcairo_ = false;
};

}  // namespace imitate::report
