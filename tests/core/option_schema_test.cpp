// The option schema: one strict text parser, round-trippable text, validation naming the
// field, unknown keys listing the valid ones, and the problem option table's defaults.
#include "imitate/core/option_schema.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "imitate/core/problem_option_table.hpp"

namespace imitate {
namespace {

using ::testing::HasSubstr;

enum class Colour { kRed, kGreen };

struct Inner {
  double gain = 2.0;
};

struct Demo {
  double step = 0.5;
  double horizon = 1.0;
  int count = 3;
  long big = 7;
  bool on = true;
  Colour colour = Colour::kGreen;
  std::string word = "left";
  Inner inner;
};

const OptionTable<Demo>& demoTable() {
  static const OptionTable<Demo> t = [] {
    using R = OptionRange;
    OptionTable<Demo> d("demo");
    d.real("step", &Demo::step, R::leftOpen(0.0, 1.0), "s", "a step");
    d.real("horizon", &Demo::horizon, R::above(0.0).withInf(), "m", "inf allowed");
    d.integer("count", &Demo::count, R::closed(1, 10), "", "a count");
    d.integer("big", &Demo::big, R::atLeast(0), "", "a long");
    d.flag("on", &Demo::on, "a flag");
    d.choice("colour", &Demo::colour,
             std::vector<std::pair<std::string, Colour>>{{"red", Colour::kRed},
                                                         {"green", Colour::kGreen}},
             "an enum");
    d.choice("word", &Demo::word, std::vector<std::string>{"left", "right"}, "a string");
    OptionTable<Inner> inner("inner");
    inner.real("gain", &Inner::gain, R::atLeast(0.0), "", "nested");
    d.include(&Demo::inner, inner, "inner.");
    d.check([](const Demo& o) {
      return o.count > 5 && !o.on ? std::string("count > 5 needs on") : std::string();
    });
    return d;
  }();
  return t;
}

std::string errorOf(const std::string& key, const std::string& text) {
  Demo d;
  try {
    demoTable().set(d, key, text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OptionSchema, SetsEveryKind) {
  Demo d;
  const auto& t = demoTable();
  t.set(d, "step", "0.25");
  t.set(d, "horizon", "inf");
  t.set(d, "count", "10");
  t.set(d, "big", "2e3");
  t.set(d, "on", "off");
  t.set(d, "colour", "red");
  t.set(d, "word", "right");
  t.set(d, "inner.gain", "4");
  EXPECT_DOUBLE_EQ(d.step, 0.25);
  EXPECT_TRUE(std::isinf(d.horizon));
  EXPECT_EQ(d.count, 10);
  EXPECT_EQ(d.big, 2000);
  EXPECT_FALSE(d.on);
  EXPECT_EQ(d.colour, Colour::kRed);
  EXPECT_EQ(d.word, "right");
  EXPECT_DOUBLE_EQ(d.inner.gain, 4.0);
}

TEST(OptionSchema, OneStrictParserWithClearMessages) {
  EXPECT_EQ(errorOf("step", "x"), "step: expected a number in (0, 1] (s), got 'x'");
  EXPECT_EQ(errorOf("step", "0"), "step: expected a number in (0, 1] (s), got '0'");
  EXPECT_THAT(errorOf("step", " 0.5"), HasSubstr("got ' 0.5'"));
  EXPECT_THAT(errorOf("step", "0.5s"), HasSubstr("expected a number"));
  EXPECT_THAT(errorOf("step", ""), HasSubstr("expected a number"));
  // Non-finite: nan never, inf only where the field allows it.
  EXPECT_THAT(errorOf("step", "inf"), HasSubstr("expected a number"));
  EXPECT_THAT(errorOf("step", "nan"), HasSubstr("expected a number"));
  EXPECT_THAT(errorOf("horizon", "nan"), HasSubstr("expected a number in (0, inf] (m)"));
  EXPECT_THAT(errorOf("horizon", "1e999"), HasSubstr("expected a number"));  // overflow
  EXPECT_THAT(errorOf("horizon", "-inf"), HasSubstr("expected a number"));   // below the range
  EXPECT_EQ(errorOf("horizon", "infinity"), "");
  EXPECT_EQ(errorOf("count", "2.5"), "count: expected an integer in [1, 10], got '2.5'");
  EXPECT_THAT(errorOf("count", "11"), HasSubstr("[1, 10]"));
  EXPECT_THAT(errorOf("count", "inf"), HasSubstr("expected an integer"));
  EXPECT_EQ(errorOf("on", "maybe"), "on: expected true or false, got 'maybe'");
  EXPECT_EQ(errorOf("colour", "blue"), "colour: expected one of red, green, got 'blue'");
  EXPECT_EQ(errorOf("word", "up"), "word: expected one of left, right, got 'up'");
  // A nested option's message names the outer key.
  EXPECT_EQ(errorOf("inner.gain", "-1"), "inner.gain: expected a number in [0, inf), got '-1'");
}

TEST(OptionSchema, UnknownKeyListsTheValidOnes) {
  EXPECT_EQ(errorOf("nope", "1"),
            "unknown option 'nope' for demo; valid: big, colour, count, horizon, inner.gain, on, "
            "step, word");
  Demo d;
  try {
    demoTable().set(d, "nope", "1", "other");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("for other;"));
  }
}

TEST(OptionSchema, ToMapRoundTrips) {
  Demo d;
  d.step = 0.1 + 0.2;  // not exact in 12 digits
  d.horizon = std::numeric_limits<double>::infinity();
  d.count = 4;
  d.colour = Colour::kRed;
  d.inner.gain = 1.0 / 3.0;
  const auto m = demoTable().toMap(d);
  EXPECT_EQ(m.at("horizon"), "inf");
  EXPECT_EQ(m.at("colour"), "red");
  EXPECT_EQ(m.at("on"), "true");
  Demo e;
  e.step = 0.9;
  demoTable().setAll(e, m);
  EXPECT_EQ(e.step, d.step);
  EXPECT_EQ(e.inner.gain, d.inner.gain);
  EXPECT_EQ(demoTable().toMap(e), m);
  // Short values keep their short text (what the records show).
  EXPECT_EQ(option_text::formatReal(0.02), "0.02");
  EXPECT_EQ(option_text::formatReal(1e-6), "1e-06");
  EXPECT_EQ(option_text::formatReal(20.0), "20");
  EXPECT_EQ(option_text::formatReal(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(OptionSchema, ValidateNamesTheField) {
  Demo d;
  std::string why;
  EXPECT_TRUE(demoTable().validate(d, &why)) << why;
  d.step = 2.0;
  EXPECT_FALSE(demoTable().validate(d, &why));
  EXPECT_EQ(why, "demo: step must be in (0, 1] s, got 2");
  d.step = std::nan("");
  EXPECT_FALSE(demoTable().validate(d, &why));
  d = Demo{};
  d.word = "middle";
  EXPECT_FALSE(demoTable().validate(d, &why, "mine"));
  EXPECT_THAT(why, HasSubstr("mine: word must be one of left, right"));
  d = Demo{};
  d.count = 6;
  d.on = false;
  EXPECT_FALSE(demoTable().validate(d, &why));
  EXPECT_EQ(why, "demo: count > 5 needs on");
}

TEST(OptionSchema, HelpReplacesAnIncludedOptionsHelp) {
  OptionTable<Inner> inner("inner");
  inner.real("gain", &Inner::gain, OptionRange::atLeast(0.0), "", "shared help");
  OptionTable<Demo> d("demo");
  d.include(&Demo::inner, inner);
  d.help("gain", "this struct's default, and why");
  EXPECT_EQ(d.find("gain")->help, "this struct's default, and why");
  EXPECT_EQ(inner.find("gain")->help, "shared help");  // the shared table keeps its own
  EXPECT_THROW(d.help("nope", "x"), std::logic_error);
}

TEST(ProblemOptionTable, DefaultsAreValidAndEveryOptionRoundTrips) {
  const auto& t = problemOptionTable();
  const ProblemOptions defaults;
  std::string why;
  EXPECT_TRUE(t.validate(defaults, &why)) << why;
  EXPECT_EQ(t.keys(), (std::vector<std::string>{
                          "dt", "alpha", "beta", "horizon", "settle_time", "max_settle_time",
                          "settle_tolerance", "settle_speed", "ds_mode", "stop_at_contact", "c1",
                          "c2", "c3", "scale_final_by_steps", "success_epsilon", "variance"}));
  ProblemOptions o;
  t.setAll(o, t.toMap(defaults));
  EXPECT_EQ(t.toMap(o), t.toMap(defaults));
  // The cross-field rule of the DS gains.
  o.ds.dt = 0.5;
  EXPECT_FALSE(o.isValid(&why));
  EXPECT_THAT(why, HasSubstr("alpha dt must be <= 1"));
  EXPECT_FALSE(o.ds.isValid(&why));
  RewardOptions r;
  r.c2 = -1;
  EXPECT_FALSE(r.isValid(&why));
  EXPECT_THAT(why, HasSubstr("c2 must be in [0, inf)"));
}

}  // namespace
}  // namespace imitate
