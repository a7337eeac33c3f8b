// rulemine's parser and engine, tested as a library (the command line is tested by run_rulemine.sh).
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tools/rulemine/csv.hpp"
#include "tools/rulemine/generate.hpp"
#include "tools/rulemine/mine.hpp"

namespace vertebra::core::mine {
namespace {

bool parse(const std::string& text, Dataset& data, ParseError& error) {
  std::istringstream in(text);
  return parse_samples(in, data, error);
}

ParseError parse_error(const std::string& text) {
  Dataset data;
  ParseError error;
  EXPECT_FALSE(parse(text, data, error)) << text;
  return error;
}

TEST(RulemineCsv, GoodFile) {
  Dataset data;
  ParseError error;
  ASSERT_TRUE(parse("neuron, x1,x2,y,r\r\n1,0,1,2,0.5\n2,1,,0,-0.25\n# comment\n\n3,4,,1,+1e-3\n", data, error))
      << error.message;
  EXPECT_EQ(data.inputs, 2u);
  ASSERT_EQ(data.rows.size(), 3u);
  EXPECT_EQ(data.rows[0].neuron, 0);
  EXPECT_EQ(data.rows[0].levels[0], 0);
  EXPECT_EQ(data.rows[0].levels[1], 1);
  EXPECT_EQ(data.rows[0].output, 2);
  EXPECT_DOUBLE_EQ(data.rows[0].reward, 0.5);
  EXPECT_EQ(data.rows[1].levels[1], kAbsent);
  EXPECT_DOUBLE_EQ(data.rows[1].reward, -0.25);
  EXPECT_EQ(data.rows[2].line, 6u);
  EXPECT_DOUBLE_EQ(data.rows[2].reward, 1e-3);
}

TEST(RulemineCsv, NoInputColumnsIsAllowed) {
  Dataset data;
  ParseError error;
  ASSERT_TRUE(parse("neuron,y,r\n1,0,1\n", data, error));
  EXPECT_EQ(data.inputs, 0u);
}

TEST(RulemineCsv, EveryErrorNamesItsLineAndColumn) {
  ParseError e = parse_error("");
  EXPECT_EQ(e.line, 1u);
  EXPECT_NE(e.message.find("empty input"), std::string::npos);

  e = parse_error("neuron,x1,x2,r\n1,0,1,0.5\n");
  EXPECT_EQ(e.line, 1u);
  EXPECT_NE(e.message.find("missing column 'y'"), std::string::npos);

  e = parse_error("neuron,x1,x3,y,r\n");
  EXPECT_EQ(e.line, 1u);
  EXPECT_EQ(e.column, 3u);
  EXPECT_NE(e.message.find("expected 'x2'"), std::string::npos);

  e = parse_error("neuron,x1,y,r\n1,0,2,0.5\n2,abc,1,0.1\n");
  EXPECT_EQ(e.line, 3u);
  EXPECT_EQ(e.column, 2u);
  EXPECT_NE(e.message.find("'abc' is not a level"), std::string::npos);

  e = parse_error("neuron,x1,y,r\n1,0,2,0.5\n1,32,1,0.5\n");
  EXPECT_EQ(e.line, 3u);
  EXPECT_EQ(e.column, 2u);
  EXPECT_NE(e.message.find("out of range"), std::string::npos);

  e = parse_error("neuron,x1,y,r\n1,0,2,0.5\n1,0,2\n");
  EXPECT_EQ(e.line, 3u);
  EXPECT_NE(e.message.find("3 columns, expected 4"), std::string::npos);

  e = parse_error("neuron,x1,y,r\n1,0,2,zero\n");
  EXPECT_EQ(e.line, 2u);
  EXPECT_EQ(e.column, 4u);

  e = parse_error("neuron,x1,y,r\n1,0,2,nan\n");
  EXPECT_EQ(e.column, 4u);
  e = parse_error("neuron,x1,y,r\n0,0,2,1\n");
  EXPECT_EQ(e.column, 1u);
  e = parse_error("neuron,x1,y,r\n65,0,2,1\n");
  EXPECT_EQ(e.column, 1u);
  e = parse_error("neuron,x1,y,r\n-1,0,2,1\n");
  EXPECT_EQ(e.column, 1u);
  e = parse_error("neuron,x1,y,r\n1,0,,1\n");
  EXPECT_EQ(e.column, 3u);
  EXPECT_NE(e.message.find("empty output"), std::string::npos);
  e = parse_error("neuron,x1,y,r\n1,0,32,1\n");
  EXPECT_EQ(e.column, 3u);
  e = parse_error("neuron,x1,y,r\n");
  EXPECT_NE(e.message.find("no samples"), std::string::npos);
  EXPECT_EQ(e.line, 1u);
  e = parse_error("neuron,x1,x2,y,r");  // no newline: there is no line 2 to name (found by fuzz_rulemine_csv)
  EXPECT_NE(e.message.find("no samples"), std::string::npos);
  EXPECT_EQ(e.line, 1u);
  e = parse_error("neuron,x1,x2,x3,x4,x5,x6,x7,x8,x9,y,r\n");
  EXPECT_NE(e.message.find("at most 8"), std::string::npos);

  EXPECT_EQ(ParseError({7, 3, "bad"}).describe("f.csv"), "f.csv:7:3: bad");
  EXPECT_EQ(ParseError({7, 0, "bad"}).describe("f.csv"), "f.csv:7: bad");
}

TEST(RulemineEngine, ScaleFromTheData) {
  EXPECT_DOUBLE_EQ(choose_scale(32767.0), 1.0);
  EXPECT_DOUBLE_EQ(choose_scale(0.0), 1.0);
  EXPECT_DOUBLE_EQ(choose_scale(3.2767), 1e-4);
}

MineResult mine_planted(const MineOptions& options, std::uint32_t samples = 4000) {
  std::stringstream csv;
  write_planted_csv(csv, samples, 1);
  Dataset data;
  ParseError error;
  EXPECT_TRUE(parse_samples(csv, data, error)) << error.message;
  MineResult result;
  MineError problem;
  EXPECT_TRUE(mine_laws(data, options, result, problem)) << problem.describe("planted");
  return result;
}

bool has_text(const MineResult& r, const std::string& prefix) {
  for (const MinedLaw& law : r.laws) {
    if (law.text.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

TEST(RulemineEngine, FindsThePlantedRulesSorted) {
  const MineResult r = mine_planted({});
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.samples, 4000u);
  EXPECT_EQ(r.neurons, 4);
  for (const char* planted : {"forall i: (x1=0) & (y=1) ->", "forall i: (x1=1) & (y=2) ->",
                              "forall i: (x1=2) & (y=3) ->", "forall i: (x1=3) & (y=4) ->",
                              "forall i: (x1=4) & (y=0) ->", "forall i: (i=1) & (x2=2) & (y=3) ->"}) {
    EXPECT_TRUE(has_text(r, planted)) << planted;
  }
  for (std::size_t i = 1; i < r.laws.size(); ++i) {
    const MinedLaw& a = r.laws[i - 1];
    const MinedLaw& b = r.laws[i];
    ASSERT_TRUE(a.length < b.length || (a.length == b.length && a.estimate >= b.estimate)) << i;
  }
  for (const MinedLaw& law : r.laws) EXPECT_LE(law.p_value, 0.05);
  // The planted bonus is 0.15 (raw 1500 * 1e-4): a common rule's estimate is near it.
  for (const MinedLaw& law : r.laws) {
    if (law.text.rfind("forall i: (x1=0) & (y=1)", 0) == 0) {
      EXPECT_NEAR(law.estimate, 0.15, 0.03);
    }
  }
}

TEST(RulemineEngine, OptionsChangeTheSearch) {
  MineOptions shallow;
  shallow.d_max = 2;
  for (const MinedLaw& law : mine_planted(shallow).laws) EXPECT_LE(law.length, 2u);
  MineOptions fisher;
  fisher.test = TestKind::kFisher;
  const MineResult f = mine_planted(fisher);
  EXPECT_TRUE(has_text(f, "forall i: (x1=2) & (y=3) ->"));
  MineOptions window;
  window.window = 500;
  const MineResult w = mine_planted(window);
  EXPECT_EQ(w.window, 500u);
  for (const MinedLaw& law : w.laws) EXPECT_LE(law.stats.n, 500u);
  MineOptions strict;
  strict.alpha = 1e-5f;
  EXPECT_LT(mine_planted(strict).laws.size(), mine_planted({}).laws.size());
}

TEST(RulemineEngine, BadWindowIsAnOptionErrorAndTooFewSamplesADataError) {
  std::stringstream csv("neuron,y,r\n1,0,1\n1,1,2\n");
  Dataset data;
  ParseError error;
  ASSERT_TRUE(parse_samples(csv, data, error));
  MineResult result;
  MineError problem;
  MineOptions options;
  options.window = 1;
  EXPECT_FALSE(mine_laws(data, options, result, problem));
  EXPECT_FALSE(problem.data);
  EXPECT_EQ(problem.describe("f.csv"), "bad option: --window 1 outside 2..65535");
  options.window = 0;
  options.min_support = 3;  // more than the 2 samples: the file is too short
  EXPECT_FALSE(mine_laws(data, options, result, problem));
  EXPECT_TRUE(problem.data);
  EXPECT_EQ(problem.describe("f.csv").rfind("f.csv: 2 samples in the file, fewer than --min-support 3", 0), 0u)
      << problem.describe("f.csv");
}

// Rewards outside what the fixed-point scale can hold are the data's fault, and the line of the largest says
// where.
TEST(RulemineEngine, RewardsTheScaleCannotHoldNameTheirLine) {
  for (const char* text : {"neuron,y,r\n1,0,1\n1,1,1e300\n1,0,2\n", "neuron,y,r\n1,0,1e-40\n1,1,-2e-40\n"}) {
    std::stringstream csv(text);
    Dataset data;
    ParseError error;
    ASSERT_TRUE(parse_samples(csv, data, error)) << error.message;
    MineResult result;
    MineError problem;
    EXPECT_FALSE(mine_laws(data, MineOptions{}, result, problem)) << text;
    EXPECT_TRUE(problem.data);
    EXPECT_EQ(problem.line, 3u) << text;
    EXPECT_NE(problem.describe("f.csv").find("f.csv:3: reward"), std::string::npos) << problem.describe("f.csv");
    EXPECT_NE(problem.message.find("fixed-point scale"), std::string::npos);
  }
}

TEST(RulemineEngine, Json) {
  const MineResult r = mine_planted({}, 2000);
  std::stringstream out;
  write_json(out, r, {});
  const nlohmann::json doc = nlohmann::json::parse(out.str());
  EXPECT_EQ(doc["samples"], 2000);
  EXPECT_EQ(doc["test"], "welch");
  EXPECT_EQ(doc["laws"].size(), r.laws.size());
  ASSERT_FALSE(doc["laws"].empty());
  const auto& first = doc["laws"][0];
  EXPECT_EQ(first["text"], r.laws[0].text);
  EXPECT_TRUE(first.contains("estimate"));
  EXPECT_TRUE(first.contains("support"));
  EXPECT_TRUE(first.contains("p_value"));
}

TEST(RulemineGenerate, IsDeterministic) {
  std::stringstream a;
  std::stringstream b;
  std::stringstream c;
  write_planted_csv(a, 100, 3);
  write_planted_csv(b, 100, 3);
  write_planted_csv(c, 100, 4);
  EXPECT_EQ(a.str(), b.str());
  EXPECT_NE(a.str(), c.str());
}

}  // namespace
}  // namespace vertebra::core::mine
