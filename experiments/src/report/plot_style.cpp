// The per-method figure styles (plot_style.hpp).
#include "imitate/experiments/plot_style.hpp"

#include <array>
#include <map>
#include <set>

namespace imitate {

namespace {

struct Color {
  const char* hex;
  const char* name;
};
// Distinct on white and from one another; the first ten are matplotlib's tab10, so the colours
// people know for the first methods stay.
constexpr std::array<Color, 16> kPalette = {{{"#1f77b4", "blue"},
                                             {"#ff7f0e", "orange"},
                                             {"#2ca02c", "green"},
                                             {"#d62728", "red"},
                                             {"#9467bd", "purple"},
                                             {"#8c564b", "brown"},
                                             {"#e377c2", "pink"},
                                             {"#7f7f7f", "grey"},
                                             {"#bcbd22", "olive"},
                                             {"#17becf", "cyan"},
                                             {"#000000", "black"},
                                             {"#393b79", "navy"},
                                             {"#e7ba52", "gold"},
                                             {"#843c39", "maroon"},
                                             {"#637939", "moss"},
                                             {"#a55194", "plum"}}};

struct Marker {
  int point_type;
  const char* name;
};
// gnuplot's point types, the same in the pngcairo, png and svg terminals.
constexpr std::array<Marker, 15> kMarkers = {{{7, "filled circle"},
                                              {6, "open circle"},
                                              {5, "filled square"},
                                              {4, "open square"},
                                              {9, "filled triangle"},
                                              {8, "open triangle"},
                                              {11, "filled down-triangle"},
                                              {10, "open down-triangle"},
                                              {13, "filled diamond"},
                                              {12, "open diamond"},
                                              {15, "filled pentagon"},
                                              {14, "open pentagon"},
                                              {1, "plus"},
                                              {2, "cross"},
                                              {3, "star"}}};

// The default protocol's methods: (palette index, marker index). The DS alone is black; the
// learners the paper compares (nac, nac-no-ds) blue and orange; each family shares no colour.
const std::map<std::string, std::pair<int, int>>& fixedStyles() {
  static const std::map<std::string, std::pair<int, int>> fixed = {
      {"ds-only", {10, 12}},
      {"nac", {0, 0}},
      {"nac-no-ds", {1, 1}},
      {"nlopt:LN_COBYLA", {2, 2}},
      {"nlopt:LN_SBPLX", {8, 3}},
      {"nlopt:GN_CRS2_LM", {14, 13}},
      {"ipopt", {4, 4}},
      {"ompl:RRTConnect:projected", {5, 6}},
      {"ompl+nac", {9, 7}},
      {"pibb", {3, 8}},
      {"power", {6, 9}},
      {"cmaes", {13, 5}},
      {"xnes", {11, 10}},
      {"modulation", {7, 11}},
      {"modulation+cmaes", {12, 14}},
  };
  return fixed;
}

MethodStyle make(int color, int marker) {
  const Color& c = kPalette[static_cast<size_t>(color) % kPalette.size()];
  const Marker& m = kMarkers[static_cast<size_t>(marker) % kMarkers.size()];
  return {c.hex, c.name, m.point_type, m.name};
}

}  // namespace

std::vector<MethodStyle> methodStyles(const std::vector<std::string>& names) {
  std::vector<int> color(names.size(), -1), marker(names.size(), -1);
  std::vector<bool> used_colors(kPalette.size(), false), used_markers(kMarkers.size(), false);
  std::set<std::string> named;
  // First the fixed styles (the first group of each name), then the others in order.
  for (size_t i = 0; i < names.size(); ++i) {
    const auto it = fixedStyles().find(names[i]);
    if (it == fixedStyles().end() || !named.insert(names[i]).second) continue;
    color[i] = it->second.first;
    marker[i] = it->second.second;
    used_colors[static_cast<size_t>(color[i])] = true;
    used_markers[static_cast<size_t>(marker[i])] = true;
  }
  // The first colour (marker) no method uses yet; when all are taken they repeat in order.
  auto firstFree = [](std::vector<bool>& used, size_t& wrap) {
    for (size_t k = 0; k < used.size(); ++k) {
      if (used[k]) continue;
      used[k] = true;
      return static_cast<int>(k);
    }
    return static_cast<int>(wrap++ % used.size());
  };
  size_t wrap_colors = 0, wrap_markers = 0;
  for (size_t i = 0; i < names.size(); ++i) {
    if (color[i] >= 0) continue;
    color[i] = firstFree(used_colors, wrap_colors);
    marker[i] = firstFree(used_markers, wrap_markers);
  }
  std::vector<MethodStyle> out;
  for (size_t i = 0; i < names.size(); ++i) out.push_back(make(color[i], marker[i]));
  return out;
}

}  // namespace imitate
