// Declared options: defaults, typing of command-line strings, and the message of every refusal
// (unknown key, wrong type, out of range, bad choice), plus KEY=VALUE parsing.

#include "columba/options.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>

#include "framework_test_support.hpp"

namespace columba {
namespace {

using ::testing::HasSubstr;

OptionSet demo_options() {
  return OptionSet()
      .integer("population", 150, 2, 1000, "swarm size")
      .real("w", 0.7, Range{0.0, 1.0, true, false}, "inertia in (0, 1]")
      .boolean("elitist", false, "keep the best")
      .choice("init", "chaotic", {"chaotic", "uniform"}, "initial population")
      .text("label", "", "free text")
      .optional_integer("seed_offset", -10, 10, "optional integer")
      .optional_real("scale", Range{0.0, std::nullopt, true, false}, "optional positive real");
}

Options resolve(const nlohmann::json& given) {
  return demo_options().resolve(given, "solver 'demo'");
}

std::string refusal(const nlohmann::json& given) {
  const Error e = test::expect_error([&] { resolve(given); });
  EXPECT_TRUE(e.is_usage()) << e.what();
  return e.what();
}

TEST(Options, MissingKeysTakeTheirDefaultsAndOptionalOnesStayUnset) {
  for (const nlohmann::json& nothing : {nlohmann::json(nullptr), nlohmann::json::object()}) {
    const Options o = resolve(nothing);
    EXPECT_EQ(o.integer("population"), 150);
    EXPECT_DOUBLE_EQ(o.real("w"), 0.7);
    EXPECT_FALSE(o.boolean("elitist"));
    EXPECT_EQ(o.text("init"), "chaotic");
    EXPECT_EQ(o.text("label"), "");
    EXPECT_FALSE(o.has("seed_offset"));
    EXPECT_FALSE(o.has("scale"));
    EXPECT_EQ(o.owner(), "solver 'demo'");
    EXPECT_EQ(o.json().size(), 5u);  // every option with a default, as result files record them
  }
}

TEST(Options, StringsFromTheCommandLineAreTypedByTheDeclaration) {
  const Options o = resolve({{"population", "42"},
                             {"w", "0.25"},
                             {"elitist", "yes"},
                             {"init", "uniform"},
                             {"label", "run 7"},
                             {"seed_offset", "-3"},
                             {"scale", "1e-3"}});
  EXPECT_EQ(o.integer("population"), 42);
  EXPECT_DOUBLE_EQ(o.real("w"), 0.25);
  EXPECT_TRUE(o.boolean("elitist"));
  EXPECT_EQ(o.text("init"), "uniform");
  EXPECT_EQ(o.text("label"), "run 7");
  EXPECT_EQ(o.integer("seed_offset"), -3);
  EXPECT_DOUBLE_EQ(o.real("scale"), 1e-3);
  EXPECT_TRUE(o.json()["population"].is_number_integer());
  EXPECT_TRUE(o.json()["w"].is_number_float());
}

TEST(Options, TypedJsonValuesAreAccepted) {
  const Options o = resolve({{"population", 7}, {"w", 1}, {"elitist", true}, {"scale", 2.5}});
  EXPECT_EQ(o.integer("population"), 7);
  EXPECT_DOUBLE_EQ(o.real("w"), 1.0);
  EXPECT_TRUE(o.boolean("elitist"));
  EXPECT_DOUBLE_EQ(o.real("scale"), 2.5);
}

TEST(Options, EveryBooleanForm) {
  for (const char* yes : {"true", "1", "on", "yes"})
    EXPECT_TRUE(resolve({{"elitist", yes}}).boolean("elitist")) << yes;
  for (const char* no : {"false", "0", "off", "no"})
    EXPECT_FALSE(resolve({{"elitist", no}}).boolean("elitist")) << no;
  EXPECT_FALSE(resolve({{"elitist", false}}).boolean("elitist"));
  EXPECT_EQ(refusal({{"elitist", "maybe"}}),
            "solver 'demo': option 'elitist' must be true or false, got 'maybe'");
}

TEST(Options, UnknownKeyNamesTheKeyTheOwnerAndTheValidOptions) {
  EXPECT_EQ(refusal({{"populaton", 10}}),
            "solver 'demo': unknown option 'populaton'; valid options: population, w, elitist, "
            "init, label, seed_offset, scale");
  const Error none = test::expect_error([] { OptionSet().resolve({{"x", 1}}, "problem 'p'"); });
  EXPECT_THAT(none.what(), HasSubstr("unknown option 'x'; valid options: none"));
}

TEST(Options, WrongTypeNamesTheKeyAndTheValue) {
  EXPECT_EQ(refusal({{"population", "many"}}),
            "solver 'demo': option 'population' must be an integer, got 'many'");
  EXPECT_THAT(refusal({{"population", "2.5"}}), HasSubstr("must be an integer, got '2.5'"));
  EXPECT_THAT(refusal({{"population", 2.5}}), HasSubstr("must be an integer, got '2.5'"));
  EXPECT_THAT(refusal({{"population", "12abc"}}), HasSubstr("must be an integer"));
  EXPECT_THAT(refusal({{"population", ""}}), HasSubstr("must be an integer, got ''"));
  EXPECT_THAT(refusal({{"population", true}}), HasSubstr("must be an integer"));
  EXPECT_EQ(refusal({{"w", "fast"}}),
            "solver 'demo': option 'w' must be a finite number, got 'fast'");
  EXPECT_THAT(refusal({{"w", "0.5x"}}), HasSubstr("must be a finite number, got '0.5x'"));
  EXPECT_THAT(refusal({{"label", 5}}), HasSubstr("option 'label' must be a string, got '5'"));
}

TEST(Options, NonFiniteRealsAreRefused) {
  for (const char* text : {"inf", "-inf", "nan", "1e400"})
    EXPECT_THAT(refusal({{"scale", text}}), HasSubstr("option 'scale' must be a finite number"))
        << text;
}

TEST(Options, OutOfRangeNamesTheKeyTheRangeAndTheValue) {
  EXPECT_EQ(refusal({{"population", 1}}),
            "solver 'demo': option 'population' must be in [2, 1000], got '1'");
  EXPECT_THAT(refusal({{"population", "1001"}}), HasSubstr("must be in [2, 1000], got '1001'"));
  EXPECT_EQ(refusal({{"w", 0.0}}), "solver 'demo': option 'w' must be in (0, 1], got '0.0'");
  EXPECT_THAT(refusal({{"w", "1.0000001"}}), HasSubstr("must be in (0, 1]"));
  EXPECT_THAT(refusal({{"scale", "-1"}}), HasSubstr("must be in (0, inf)"));
  // The bounds themselves, where inclusive.
  EXPECT_EQ(resolve({{"population", 2}}).integer("population"), 2);
  EXPECT_EQ(resolve({{"population", "1000"}}).integer("population"), 1000);
  EXPECT_DOUBLE_EQ(resolve({{"w", 1.0}}).real("w"), 1.0);
}

TEST(Options, IntegersBeyondSixtyFourBitsAreRefusedNotWrapped) {
  OptionSet unbounded;
  unbounded.integer("n", 0, std::nullopt, std::nullopt, "any integer");
  const nlohmann::json huge = {{"n", std::numeric_limits<std::uint64_t>::max()}};
  try {
    const Options o = unbounded.resolve(huge, "solver 'demo'");
    ADD_FAILURE() << "BUG: framework/src/options.cpp ValueParser::integer accepts the unsigned "
                     "JSON value 18446744073709551615 as "
                  << o.integer("n");
  } catch (const Error& e) {
    EXPECT_TRUE(e.is_usage());
    EXPECT_THAT(e.what(), HasSubstr("option 'n'"));
  }
  EXPECT_THAT(refusal({{"population", "99999999999999999999"}}), HasSubstr("must be an integer"));
}

TEST(Options, ChoiceListsTheValidChoices) {
  EXPECT_EQ(refusal({{"init", "random"}}),
            "solver 'demo': option 'init' must be one of: chaotic, uniform, got 'random'");
  EXPECT_THAT(refusal({{"init", 1}}), HasSubstr("must be one of: chaotic, uniform"));
  EXPECT_THAT(refusal({{"init", "Chaotic"}}), HasSubstr("got 'Chaotic'"));
}

TEST(Options, GivenOptionsMustBeAnObject) {
  const std::string message = refusal(nlohmann::json::array({1, 2}));
  EXPECT_THAT(message, HasSubstr("solver 'demo': options must be an object"));
}

TEST(Options, ReadingAnUndeclaredOptionIsAPluginBugNotAUsageError) {
  const Options o = resolve(nullptr);
  const Error e = test::expect_error([&] { o.integer("nosuch"); });
  EXPECT_FALSE(e.is_usage());
  EXPECT_THAT(e.what(), HasSubstr("solver 'demo': option 'nosuch' is not set"));
  const Error unset = test::expect_error([&] { o.real("scale"); });
  EXPECT_THAT(unset.what(), HasSubstr("option 'scale' is not set"));
}

TEST(Options, DeclaringAnOptionTwiceIsAnError) {
  const Error e = test::expect_error([] { demo_options().real("w", 0.5, 0.0, 1.0, "again"); });
  EXPECT_THAT(e.what(), HasSubstr("option 'w' declared twice"));
}

TEST(Options, DeclarationsAreKeptInOrderWithTheirSpecs) {
  const OptionSet set = demo_options();
  ASSERT_EQ(set.specs().size(), 7u);
  EXPECT_EQ(set.specs().front().name, "population");
  const OptionSpec* init = set.find("init");
  ASSERT_NE(init, nullptr);
  EXPECT_EQ(init->type, OptionType::choice);
  EXPECT_EQ(init->choices, (std::vector<std::string>{"chaotic", "uniform"}));
  EXPECT_EQ(init->doc, "initial population");
  EXPECT_TRUE(set.find("seed_offset")->default_value.is_null());
  EXPECT_EQ(set.find("nosuch"), nullptr);
  EXPECT_STREQ(to_string(OptionType::boolean), "boolean");
}

TEST(Range, ContainsAndPrintsItsBounds) {
  EXPECT_EQ((Range{2.0, 100000.0}).to_string(), "[2, 100000]");
  EXPECT_EQ((Range{0.0, 1.0, true, true}).to_string(), "(0, 1)");
  EXPECT_EQ((Range{0.0, std::nullopt}).to_string(), "[0, inf)");
  EXPECT_EQ((Range{std::nullopt, 5.0}).to_string(), "(-inf, 5]");
  EXPECT_EQ((Range{0.5, 1.5, false, true}).to_string(), "[0.5, 1.5)");
  // The named forms say the same.
  EXPECT_EQ(Range::closed(2.0, 100000.0).to_string(), "[2, 100000]");
  EXPECT_EQ(Range::open(0.0, 1.0).to_string(), "(0, 1)");
  EXPECT_EQ(Range::left_open(0.0, 1.0).to_string(), "(0, 1]");
  EXPECT_EQ(Range::right_open(0.5, 1.5).to_string(), "[0.5, 1.5)");
  EXPECT_EQ(Range::at_least(0.0).to_string(), "[0, inf)");
  EXPECT_EQ(Range::above(0.0).to_string(), "(0, inf)");
  const Range open{0.0, 1.0, true, true};
  EXPECT_FALSE(open.contains(0.0));
  EXPECT_TRUE(open.contains(0.5));
  EXPECT_FALSE(open.contains(1.0));
  const Range closed{0.0, 1.0};
  EXPECT_TRUE(closed.contains(0.0));
  EXPECT_TRUE(closed.contains(1.0));
  EXPECT_FALSE(closed.contains(-1e-300));
  EXPECT_TRUE(Range{}.contains(-1e300));
}

TEST(ParseKeyValues, SplitsAtTheFirstEqualsSign) {
  const nlohmann::json o = parse_key_values({"dim=30", "map=a=b", "empty="}, "--problem-opt");
  EXPECT_EQ(o, (nlohmann::json{{"dim", "30"}, {"map", "a=b"}, {"empty", ""}}));
  EXPECT_EQ(parse_key_values({}, "--problem-opt"), nlohmann::json::object());
}

TEST(ParseKeyValues, MissingEqualsOrEmptyKeyNamesTheFlagAndTheArgument) {
  const Error e = test::expect_error([] { parse_key_values({"dim30"}, "--problem-opt"); });
  EXPECT_TRUE(e.is_usage());
  EXPECT_STREQ(e.what(), "--problem-opt expects KEY=VALUE, got 'dim30'");
  const Error empty = test::expect_error([] { parse_key_values({"=3"}, "--solver-opt"); });
  EXPECT_STREQ(empty.what(), "--solver-opt expects KEY=VALUE, got '=3'");
}

TEST(OptionSet, AnEnumChoiceIsDeclaredOnceAndReadBackTyped) {
  enum class Shape { round, square };
  const OptionSet set = OptionSet().choice(
      "shape", Shape::square, {{"round", Shape::round}, {"square", Shape::square}}, "a shape");
  EXPECT_EQ(set.find("shape")->default_value, "square");
  EXPECT_EQ(set.find("shape")->choices, (std::vector<std::string>{"round", "square"}));
  EXPECT_EQ(set.resolve(nullptr, "t").choice<Shape>("shape"), Shape::square);
  EXPECT_EQ(set.resolve({{"shape", "round"}}, "t").choice<Shape>("shape"), Shape::round);
  EXPECT_THROW((void)set.resolve({{"shape", "oval"}}, "t"), Error);
}

}  // namespace
}  // namespace columba
