// src/core/text.hpp: trimming, KEY=VALUE splitting, lossless doubles, strict number parsing, shell words.
#include "src/core/text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace ftaudit;

TEST(Text, TrimRemovesLeadingAndTrailingWhiteSpaceOnly) {
  EXPECT_EQ(trim("  a b \t\n"), "a b");
  EXPECT_EQ(trim(""), "");
  EXPECT_EQ(trim(" \t "), "");
  EXPECT_EQ(trim("x"), "x");
}

TEST(Text, SplitKeyValueSplitsAtTheFirstEqualsSign) {
  const auto kv = split_key_value("sim.t_end=2=3");
  ASSERT_TRUE(kv);
  EXPECT_EQ(kv->first, "sim.t_end");
  EXPECT_EQ(kv->second, "2=3");
  const auto empty_value = split_key_value("a=");
  ASSERT_TRUE(empty_value);
  EXPECT_EQ(empty_value->second, "");
}

TEST(Text, SplitKeyValueRejectsAMissingKeyOrEqualsSign) {
  EXPECT_FALSE(split_key_value("=1"));
  EXPECT_FALSE(split_key_value("novalue"));
  EXPECT_FALSE(split_key_value(""));
}

TEST(Text, FormatLosslessIsTheShortestRoundTrippingForm) {
  EXPECT_EQ(format_lossless(0.1), "0.1");
  EXPECT_EQ(format_lossless(1.0), "1");
  for (double x : {0.1 + 0.2, 1.0 / 3.0, 6.02214076e23, -2.5e-300, 5e-324}) {
    const std::string s = format_lossless(x);
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), x) << s;
    EXPECT_LE(s.size(), format_17g(x).size()) << s;
  }
  EXPECT_EQ(format_lossless(0.1 + 0.2), "0.30000000000000004");
}

TEST(Text, Format17gAlwaysPrintsSeventeenSignificantDigits) {
  EXPECT_EQ(format_17g(0.1), "0.10000000000000001");
  EXPECT_EQ(format_17g(1.0), "1");
  EXPECT_EQ(format_17g(-0.5), "-0.5");
}

TEST(Text, ParseDoubleAcceptsOnlyAWholeNumber) {
  double x = 0.0;
  EXPECT_TRUE(parse_double("1.5e-3", x));
  EXPECT_EQ(x, 1.5e-3);
  EXPECT_TRUE(parse_double("inf", x));
  EXPECT_TRUE(std::isinf(x));
  EXPECT_FALSE(parse_double("", x));
  EXPECT_FALSE(parse_double("1.5x", x));
  EXPECT_FALSE(parse_double("abc", x));
}

// Hex floats, leading blanks and underflow (1e-400 -> 0) are refused; the twin
// (the same digits in decimal, a tiny but normal number) is accepted.
TEST(Text, ParseDoubleRefusesHexBlanksAndUnderflow) {
  double x = 0.0;
  EXPECT_FALSE(parse_double("0x10", x));
  EXPECT_FALSE(parse_double("0x1p3", x));
  EXPECT_FALSE(parse_double(" 1", x));
  EXPECT_FALSE(parse_double("1e-400", x));
  EXPECT_TRUE(parse_double("16", x));
  EXPECT_TRUE(parse_double("1e-300", x));
  EXPECT_TRUE(parse_double("0", x));
  EXPECT_EQ(x, 0.0);
}

TEST(Text, ParseU64TakesDigitsOnlyWithoutWrapOrSaturation) {
  std::uint64_t n = 0;
  EXPECT_TRUE(parse_u64("18446744073709551615", n));
  EXPECT_EQ(n, UINT64_MAX);
  EXPECT_FALSE(parse_u64("18446744073709551616", n));
  EXPECT_FALSE(parse_u64("99999999999999999999999", n));
  EXPECT_FALSE(parse_u64("-1", n));
  EXPECT_FALSE(parse_u64("+1", n));
  EXPECT_FALSE(parse_u64("0x10", n));
  EXPECT_FALSE(parse_u64("1e8", n));
  EXPECT_FALSE(parse_u64("", n));
  EXPECT_TRUE(parse_u64("007", n));
  EXPECT_EQ(n, 7U);
}

TEST(Text, EditDistanceCountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(edit_distance("", ""), 0U);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3U);
  EXPECT_EQ(edit_distance("sim.tend", "sim.t_end"), 1U);
  EXPECT_EQ(edit_distance("abc", ""), 3U);
}

TEST(Text, ParseLongAcceptsOnlyAWholeDecimalInteger) {
  long n = 0;
  EXPECT_TRUE(parse_long("-42", n));
  EXPECT_EQ(n, -42);
  EXPECT_FALSE(parse_long("", n));
  EXPECT_FALSE(parse_long("4.2", n));
  EXPECT_FALSE(parse_long("42 ", n));
  EXPECT_FALSE(parse_long("99999999999999999999999", n));
}

TEST(Text, ShellWordLeavesAPlainWordAndQuotesEveryOtherSoThatTheShellReadsItBack) {
  EXPECT_EQ(ftaudit::shell_word("runs/sweep-1.2:3"), "runs/sweep-1.2:3");
  EXPECT_EQ(ftaudit::shell_word("a b"), "'a b'");
  EXPECT_EQ(ftaudit::shell_word(""), "''");
  EXPECT_EQ(ftaudit::shell_word("it's"), "'it'\\''s'");
  // The shell's own reading: printf %s WORD prints the original text.
  for (const std::string x : {"a b", "q\"x", "b\\s", "it's", "$HOME", "`id`", "*", "x;y", "tab\there", ""}) {
    const std::string cmd = "printf %s " + ftaudit::shell_word(x);
    FILE* p = ::popen(cmd.c_str(), "r");
    ASSERT_NE(p, nullptr);
    std::string got;
    for (int c; (c = std::fgetc(p)) != EOF;) got += static_cast<char>(c);
    EXPECT_EQ(::pclose(p), 0) << cmd;
    EXPECT_EQ(got, x) << cmd;
  }
}

TEST(Text, ShellCommandQuotesEachWordOnItsOwnSoThatTheShellSplitsItIntoTheOriginalArgv) {
  EXPECT_EQ(ftaudit::shell_command({"ftaudit", "simulate", "--replay", "runs/a:3"}),
            "ftaudit simulate --replay runs/a:3");
  EXPECT_EQ(ftaudit::shell_command({"ftaudit", "--box", "e1=[-0.1,0.1]", "q\"x:0"}),
            "ftaudit --box 'e1=[-0.1,0.1]' 'q\"x:0'");
  // The shell's own reading: printf '<%s>' ARGV prints each original word between brackets.
  const std::vector<std::string> argv = {"a b", "q\"x:0", "it's", "", "$HOME", "*"};
  std::vector<std::string> words = {"printf", "<%s>"};
  words.insert(words.end(), argv.begin(), argv.end());
  FILE* p = ::popen(ftaudit::shell_command(words).c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string got;
  for (int c; (c = std::fgetc(p)) != EOF;) got += static_cast<char>(c);
  EXPECT_EQ(::pclose(p), 0);
  std::string want;
  for (const std::string& a : argv) want += "<" + a + ">";
  EXPECT_EQ(got, want);
}
