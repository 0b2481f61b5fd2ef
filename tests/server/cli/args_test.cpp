// The command-line parser and the help it generates from the same table.
#include "server/cli/args.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "engine/config_error.h"

namespace vt {
namespace {

const std::vector<OptionSpec> kSpecs = {
    {"db", true, false, "the database", "./data/vesseltune.db"},
    {"tag", true, true, "a tag"},
    {"json", false, false, "print JSON"},
    {"scenario", true, false, "the scenario", "", "yes"},
    {"controller", true, false, "the controller", "", "without --spec"},
};

Args Parse(std::vector<std::string> words) {
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  return Args(static_cast<int>(argv.size()), argv.data(), 0, kSpecs);
}

std::string FieldOf(std::vector<std::string> words) {
  try {
    Parse(std::move(words));
  } catch (const ConfigError& e) {
    return e.field() + ": " + e.message();
  }
  return "accepted";
}

TEST(Args, ValuesFlagsRepeatsAndPositionals) {
  const Args a = Parse({"list", "--db", "x.db", "--tag=a", "--tag", "b", "--json", "7"});
  EXPECT_EQ(a.Get("db"), "x.db");
  EXPECT_EQ(a.GetAll("tag"), (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(a.Has("json"));
  EXPECT_FALSE(a.Has("scenario"));
  EXPECT_EQ(a.positional(), (std::vector<std::string>{"list", "7"}));
}

TEST(Args, ShortAndLongHelp) {
  EXPECT_TRUE(Parse({"-h"}).Has("help"));
  EXPECT_TRUE(Parse({"--help"}).Has("help"));
  EXPECT_FALSE(Parse({"--db", "-h"}).Has("help"));  // a value, not the flag
}

TEST(Args, RefusalsNameTheOption) {
  EXPECT_EQ(FieldOf({"--bogus"}), "--bogus: unknown option (see --help)");
  EXPECT_EQ(FieldOf({"--db"}), "--db: needs a value");
  EXPECT_EQ(FieldOf({"--db", "a", "--db", "b"}), "--db: given more than once");
  EXPECT_EQ(FieldOf({"--json=1"}), "--json: takes no value");
}

TEST(Args, ReadingAnUndeclaredOptionIsABug) {
  const Args a = Parse({});
  EXPECT_TRUE(a.Declares("db"));
  EXPECT_TRUE(a.Declares("help"));
  EXPECT_FALSE(a.Declares("port"));
  EXPECT_THROW(a.Has("port"), std::logic_error);
  EXPECT_THROW(a.Get("port"), std::logic_error);
  EXPECT_THROW(a.GetAll("port"), std::logic_error);
}

TEST(Args, HelpNamesEveryOptionWithDefaultAndRequiredMarker) {
  Command c{"demo", "one line", "demo [options]", "What it does.", kSpecs, {"vesseltune demo --scenario calm"}, false,
            nullptr};
  const std::string text = HelpText(c);
  EXPECT_NE(text.find("usage: vesseltune demo [options]\nWhat it does.\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  --db VALUE                 the database (default: ./data/vesseltune.db)\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("  --tag VALUE                a tag (repeatable)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  --json                     print JSON\n"), std::string::npos) << text;
  EXPECT_NE(text.find("--scenario VALUE           (required) the scenario\n"), std::string::npos) << text;
  EXPECT_NE(text.find("(required without --spec) the controller"), std::string::npos) << text;
  EXPECT_NE(text.find("\nexample:\n  vesseltune demo --scenario calm\n"), std::string::npos) << text;
  const auto j = HelpJson(c);
  ASSERT_EQ(j["options"].size(), kSpecs.size());
  EXPECT_EQ(j["options"][0]["default"], "./data/vesseltune.db");
  EXPECT_TRUE(j["options"][1]["default"].is_null());
  EXPECT_EQ(j["options"][3]["required"], "yes");
}

}  // namespace
}  // namespace vt
