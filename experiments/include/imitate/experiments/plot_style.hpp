// How the report's figures draw each method: one colour and one marker per method, assigned
// once per report and used by every figure, so a method looks the same in all of them.
//
// The methods of the default protocol (specs/paper.yaml) have fixed styles, so a method keeps
// its look from one report to the next whatever else was run; any other method (or a second
// group of the same name with other options) takes the first colour and the first marker that
// no method of the report uses yet, in the report's method order. Colours and markers are
// unique within a report while the palette (16 colours) and the markers (15) last.
#pragma once

#include <string>
#include <vector>

namespace imitate {

struct MethodStyle {
  std::string color;       ///< "#rrggbb"
  std::string color_name;  ///< for legends written in words: "blue"
  int point_type = 7;      ///< gnuplot point type (pngcairo and svg terminals)
  std::string marker;      ///< the marker in words: "filled circle"
};

/// The styles of the methods named `names` (a report's groups, in its order; a name may repeat
/// for groups that differ in options), one per name, deterministic.
std::vector<MethodStyle> methodStyles(const std::vector<std::string>& names);

}  // namespace imitate
