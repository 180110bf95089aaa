// Tests of the report's per-method figure styles (imitate/experiments/plot_style.hpp): unique
// colours and markers for the default protocol's methods, stable from one report to the next,
// and unique for methods outside the fixed table too.
#include "imitate/experiments/plot_style.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "imitate/experiments/experiment_spec.hpp"

namespace imitate {
namespace {

std::vector<std::string> defaultMethods() {
  std::vector<std::string> names;
  for (const auto& m : defaultExperimentSpec().methods) names.push_back(m.name);
  return names;
}

void expectUnique(const std::vector<MethodStyle>& styles) {
  std::set<std::string> colors, color_names;
  std::set<int> markers;
  for (const auto& s : styles) {
    EXPECT_EQ(s.color.size(), 7u) << s.color;
    EXPECT_EQ(s.color[0], '#');
    EXPECT_TRUE(colors.insert(s.color).second) << "colour used twice: " << s.color;
    EXPECT_TRUE(color_names.insert(s.color_name).second) << s.color_name;
    EXPECT_TRUE(markers.insert(s.point_type).second) << "marker used twice: " << s.marker;
    EXPECT_FALSE(s.marker.empty());
  }
}

TEST(PlotStyle, DefaultProtocolMethodsAreAllDistinct) {
  const auto names = defaultMethods();
  ASSERT_GE(names.size(), 13u);
  const auto styles = methodStyles(names);
  ASSERT_EQ(styles.size(), names.size());
  expectUnique(styles);
}

TEST(PlotStyle, AMethodKeepsItsStyleWhateverElseRan) {
  const auto names = defaultMethods();
  const auto all = methodStyles(names);
  const auto few = methodStyles({"cmaes", "nac"});
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == "nac") {
      EXPECT_EQ(few[1].color, all[i].color);
      EXPECT_EQ(few[1].point_type, all[i].point_type);
    }
    if (names[i] == "cmaes") {
      EXPECT_EQ(few[0].color, all[i].color);
    }
  }
  // Deterministic: the same names, the same styles.
  const auto again = methodStyles(names);
  for (size_t i = 0; i < names.size(); ++i) EXPECT_EQ(again[i].color, all[i].color);
}

TEST(PlotStyle, OtherMethodsAndRepeatedNamesTakeFreeStyles) {
  // The default protocol's 15 methods take all 15 markers: two of them make room for the others.
  auto names = defaultMethods();
  names.resize(names.size() - 2);
  names.push_back("nac");  // a second nac group, other options
  names.push_back("my-method");
  ASSERT_LE(names.size(), 15u);  // within the palette and the markers
  expectUnique(methodStyles(names));
}

TEST(PlotStyle, ManyMethodsStillGetAStyleEach) {
  std::vector<std::string> names;
  for (int i = 0; i < 40; ++i) names.push_back("m" + std::to_string(i));
  const auto styles = methodStyles(names);
  ASSERT_EQ(styles.size(), 40u);
  // Unique while the palette (16) and the markers (15) last.
  expectUnique(std::vector<MethodStyle>(styles.begin(), styles.begin() + 15));
}

}  // namespace
}  // namespace imitate
