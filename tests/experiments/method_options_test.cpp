// Every method of the registry: its options' text round-trips (toMap -> set), an unknown key
// lists the valid keys, and non-finite text is handled alike everywhere: "nan" is refused by
// every option, "inf" by every option whose range does not include it (and where it is
// accepted, it is written back as "inf").
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "imitate/core/error.hpp"
#include "imitate/experiments/method_registry.hpp"

namespace imitate {
namespace {

using ::testing::HasSubstr;

std::string errorOf(const MethodSpec& spec) {
  try {
    (void)makeMethod(spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MethodOptions, EveryMethodRoundTripsItsOptions) {
  int checked = 0;
  for (const auto& name : methodNames()) {
    const auto m = makeMethod({name, {}});
    const auto text = m->options();
    const auto again = makeMethod({name, text});
    EXPECT_EQ(again->options(), text) << name;
    checked += static_cast<int>(text.size());
  }
  EXPECT_GT(checked, 50);
}

TEST(MethodOptions, UnknownKeyListsTheValidKeys) {
  for (const auto& name : methodNames()) {
    const std::string e = errorOf({name, {{"no_such_option", "1"}}});
    ASSERT_FALSE(e.empty()) << name;
    const auto keys = makeMethod({name, {}})->options();
    if (keys.empty()) {
      EXPECT_THAT(e, HasSubstr("takes no options")) << name;
      continue;
    }
    EXPECT_THAT(e, HasSubstr("unknown option 'no_such_option'")) << name;
    for (const auto& [k, v] : keys) EXPECT_THAT(e, HasSubstr(k)) << name;
  }
}

TEST(MethodOptions, NonFiniteTextIsHandledAlikeEverywhere) {
  int inf_fields = 0;
  for (const auto& name : methodNames()) {
    for (const auto& [key, value] : makeMethod({name, {}})->options()) {
      EXPECT_THAT(errorOf({name, {{key, "nan"}}}), HasSubstr(key + ": expected"))
          << name << " " << key;
      for (const char* inf : {"inf", "-inf"}) {
        std::unique_ptr<Method> m;
        try {
          m = makeMethod({name, {{key, inf}}});
        } catch (const InputError& e) {
          EXPECT_THAT(e.what(), HasSubstr(key)) << name << " " << key;
          continue;
        }
        EXPECT_EQ(m->options().at(key), inf) << name << " " << key;
        ++inf_fields;
      }
    }
  }
  // The fields that give infinity a meaning: Ipopt's clearance_horizon, NLopt's stopval.
  EXPECT_GT(inf_fields, 0);
}

}  // namespace
}  // namespace imitate
