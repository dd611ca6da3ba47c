// SPDX-License-Identifier: BSD-3-Clause
// ConfigNode: every error names file, line and key path, and says what was expected.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <fstream>

#include "glidetrack/io/config_reader.h"

using namespace glidetrack;

namespace {

// Runs f, which must throw ConfigError, and returns the error.
template <typename F>
ConfigError expect_config_error(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ConfigError";
  return ConfigError("", 0, "", "");
}

const char* kText =
    "duration: 600\n"            // 1
    "integration:\n"             // 2
    "  method: rk4\n"            // 3
    "  step: 0.01\n"             // 4
    "inputs:\n"                  // 5
    "  - {t: 0, m0: 0.02}\n"     // 6
    "  - {t: 5, m0: abc}\n"      // 7
    "  - {t: 9, m0: .nan}\n"     // 8
    "name: \"12\"\n"             // 9
    "flag: true\n"               // 10
    "vec: [1, 2, 3]\n";          // 11

}  // namespace

TEST(ConfigReader, ReadsTypedValuesAndFinishesWhenEveryKeyWasRead) {
  // Given a well-formed map
  const ConfigNode root = ConfigNode::parse(kText, "mem.yaml");
  // When every key is read with its type
  EXPECT_EQ(root.get_positive("duration"), 600.0);
  const ConfigNode integ = root.at("integration");
  EXPECT_EQ(integ.get_choice("method", {"rk4", "dopri5"}), "rk4");
  EXPECT_EQ(integ.get_double("step", 1e-6, 1.0), 0.01);
  const auto rows = root.at("inputs").elements();
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& r : rows) {
    r.get_double("t");
    r.at("m0");
  }
  EXPECT_EQ(root.get_string("name"), "12");
  EXPECT_TRUE(root.get_bool("flag"));
  EXPECT_EQ(root.get_vector3("vec"), Eigen::Vector3d(1, 2, 3));
  // Then finish() accepts the file, and each node knows where it came from
  EXPECT_NO_THROW(root.finish());
  EXPECT_EQ(integ.path(), "integration");
  EXPECT_EQ(integ.line(), 2);
  EXPECT_EQ(rows[1].path(), "inputs[1]");
  EXPECT_EQ(rows[1].line(), 7);
}

TEST(ConfigReader, MissingKeyNamesTheKeyPathAndTheLineOfItsMap) {
  const ConfigNode root = ConfigNode::parse(kText, "mem.yaml");
  const ConfigError e = expect_config_error([&] { root.at("integration").get_positive("tolerance"); });
  EXPECT_EQ(e.file(), "mem.yaml");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key_path(), "integration.tolerance");
  EXPECT_STREQ(e.what(),
               "mem.yaml:2: integration.tolerance: expected a positive number (required key), got no such key");
}

TEST(ConfigReader, MissingKeyPointsAtALikelyMisspellingOnceTheKeysAreDeclared) {
  const ConfigNode root = ConfigNode::parse("durtion: 5\nother: 1\n", "mem.yaml");
  root.allow_keys({"duration", "other"});
  const ConfigError e = expect_config_error([&] { root.get_double("duration"); });
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.key_path(), "duration");
  EXPECT_NE(std::string(e.what()).find("'durtion'"), std::string::npos) << e.what();
}

TEST(ConfigReader, UnknownKeyIsRejectedByFinishAtItsOwnLineEvenInsideSequences) {
  // Given a file whose third row has a key no reader asks for
  const ConfigNode root = ConfigNode::parse("inputs:\n  - {t: 0}\n  - {t: 1}\n  - {t: 2, dt: 3}\n", "s.yaml");
  for (const auto& r : root.at("inputs").elements()) r.get_double("t");
  // When the root is finished
  const ConfigError e = expect_config_error([&] { root.finish(); });
  // Then the error is at that key
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key_path(), "inputs[2].dt");
  EXPECT_EQ(e.expectation(), "expected one of the keys t, got the unknown key 'dt'");
}

TEST(ConfigReader, UnreadTopLevelKeyIsUnknown) {
  const ConfigNode root = ConfigNode::parse("a: 1\nb: 2\n", "s.yaml");
  root.get_double("a");
  const ConfigError e = expect_config_error([&] { root.finish(); });
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key_path(), "b");
}

TEST(ConfigReader, HasDoesNotMarkAKeyUsed) {
  const ConfigNode root = ConfigNode::parse("a: 1\n", "s.yaml");
  EXPECT_TRUE(root.has("a"));
  EXPECT_FALSE(root.has("b"));
  EXPECT_THROW(root.finish(), ConfigError);
}

TEST(ConfigReader, WrongTypesAreRejectedWithWhatWasFound) {
  const ConfigNode root = ConfigNode::parse(kText, "mem.yaml");
  const auto rows = root.at("inputs").elements();
  ConfigError e = expect_config_error([&] { rows[1].get_double("m0"); });
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.key_path(), "inputs[1].m0");
  EXPECT_EQ(e.expectation(), "expected a number, got 'abc'");
  e = expect_config_error([&] { root.get_double("integration"); });
  EXPECT_EQ(e.expectation(), "expected a number, got a map");
  e = expect_config_error([&] { root.get_double("name"); });
  EXPECT_EQ(e.expectation(), "expected a number, got the quoted text '12'");
  e = expect_config_error([&] { root.get_vector("vec", 2); });
  EXPECT_EQ(e.expectation(), "expected a sequence of 2 numbers, got a sequence of 3");
  e = expect_config_error([&] { root.get_bool("duration"); });
  EXPECT_EQ(e.expectation(), "expected true or false, got '600'");
  e = expect_config_error([&] { root.at("integration").get_choice("method", {"dopri5"}); });
  EXPECT_EQ(e.expectation(), "expected one of dopri5, got 'rk4'");
  e = expect_config_error([&] { ConfigNode::parse("n: 1.5\n", "i.yaml").get_int("n"); });
  EXPECT_EQ(e.expectation(), "expected an integer, got '1.5'");
  e = expect_config_error([&] { ConfigNode::parse("n:\n", "i.yaml").get_double("n"); });
  EXPECT_EQ(e.expectation(), "expected a number, got nothing");
}

TEST(ConfigReader, NonFiniteNumbersAreRejected) {
  for (const char* v : {".nan", ".inf", "-.inf", "nan", "inf", "1e999", "-1e400"}) {
    const ConfigNode root = ConfigNode::parse(std::string("x: ") + v + "\n", "f.yaml");
    const ConfigError e = expect_config_error([&] { root.get_double("x"); });
    EXPECT_EQ(e.expectation(), std::string("expected a finite number, got '") + v + "'");
    EXPECT_EQ(e.line(), 1);
  }
}

TEST(ConfigReader, RangeChecksNameTheRange) {
  const ConfigNode root = ConfigNode::parse("a: -2\nb: 0\n", "r.yaml");
  EXPECT_EQ(expect_config_error([&] { root.get_double("a", -1.0, 1.0); }).expectation(),
            "expected a number in [-1, 1], got '-2'");
  EXPECT_EQ(expect_config_error([&] { root.get_positive("b"); }).expectation(),
            "expected a positive number, got '0'");
  EXPECT_EQ(root.get_non_negative("b"), 0.0);
  EXPECT_EQ(expect_config_error([&] { root.get_non_negative("a"); }).expectation(),
            "expected a number >= 0, got '-2'");
}

TEST(ConfigReader, OptionalKeysFallBackOnlyWhenAbsent) {
  const ConfigNode root = ConfigNode::parse("a: 2\nb: x\n", "o.yaml");
  EXPECT_EQ(root.get_double_or("a", 5.0), 2.0);
  EXPECT_EQ(root.get_double_or("c", 5.0), 5.0);
  EXPECT_EQ(root.get_int_or("c", 7), 7);
  EXPECT_TRUE(root.get_bool_or("c", true));
  EXPECT_EQ(root.get_string_or("c", "z"), "z");
  // A present optional key is still type-checked.
  EXPECT_THROW(root.get_double_or("b", 1.0), ConfigError);
}

TEST(ConfigReader, SyntaxErrorsReportTheParsersLine) {
  const ConfigError e =
      expect_config_error([] { ConfigNode::parse("a: 1\nb: [1, 2\nc: 3\n", "syntax.yaml"); });
  EXPECT_EQ(e.file(), "syntax.yaml");
  EXPECT_GE(e.line(), 2);
  EXPECT_NE(std::string(e.what()).find("syntax error"), std::string::npos);
}

TEST(ConfigReader, DuplicateKeysAreRejected) {
  const ConfigNode root = ConfigNode::parse("a: 1\nb: 2\na: 3\n", "d.yaml");
  const ConfigError e = expect_config_error([&] { root.get_double("a"); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key_path(), "a");
}

TEST(ConfigReader, TheTopLevelMustBeAMap) {
  EXPECT_EQ(expect_config_error([] { ConfigNode::parse("- 1\n- 2\n", "l.yaml"); }).expectation(),
            "expected a map of keys, got a sequence of 2");
  EXPECT_EQ(expect_config_error([] { ConfigNode::parse("", "e.yaml"); }).expectation(),
            "expected a map of keys, got nothing");
}

TEST(ConfigReader, AMissingFileIsAConfigErrorNamingIt) {
  const ConfigError e = expect_config_error([] { ConfigNode::load_file("/nonexistent/dir/x.yaml"); });
  EXPECT_EQ(e.file(), "/nonexistent/dir/x.yaml");
}

TEST(ConfigReader, RelativePathsResolveAgainstTheFilesDirectory) {
  const ConfigNode root = ConfigNode::load_file(GLIDETRACK_SOURCE_DIR "/config/scenarios/straight_glide.yaml");
  EXPECT_EQ(root.directory(), GLIDETRACK_SOURCE_DIR "/config/scenarios");
  EXPECT_EQ(root.resolve_path("../vehicles/miniglider.yaml"), GLIDETRACK_SOURCE_DIR "/config/vehicles/miniglider.yaml");
  EXPECT_EQ(root.resolve_path("/abs/v.yaml"), "/abs/v.yaml");
  EXPECT_EQ(ConfigNode::parse("a: 1\n", "x.yaml").directory(), ".");
}

TEST(ConfigReader, FailRaisesAtTheNode) {
  const ConfigNode root = ConfigNode::parse("a:\n  b: 1\n", "f.yaml");
  const ConfigNode b = root.at("a").at("b");
  const ConfigError e = expect_config_error([&] { b.fail("expected b > 1, got 1"); });
  EXPECT_STREQ(e.what(), "f.yaml:2: a.b: expected b > 1, got 1");
}

TEST(ConfigReader, OnlyDecimalNumbersAreNumbers) {
  // strtod reads hexadecimal; a config file means decimal.
  for (const char* text : {"0xA", "0x1p3", "-0X10"}) {
    const ConfigNode root = ConfigNode::parse(std::string("x: ") + text + "\n", "h.yaml");
    EXPECT_EQ(expect_config_error([&] { root.get_double("x"); }).expectation(),
              std::string("expected a decimal number, got '") + text + "'");
  }
  const ConfigNode ok = ConfigNode::parse("a: 1\nb: -2.5e-3\nc: .5\nd: 7.\ne: +3E2\n", "d.yaml");
  EXPECT_EQ(ok.get_double("a"), 1.0);
  EXPECT_EQ(ok.get_double("b"), -2.5e-3);
  EXPECT_EQ(ok.get_double("c"), 0.5);
  EXPECT_EQ(ok.get_double("d"), 7.0);
  EXPECT_EQ(ok.get_double("e"), 300.0);
}

TEST(ConfigReader, IntegerRangesAreCheckedBeforeAnyNarrowing) {
  // 4294967297 = 2^32 + 1 read as an int is 1: the range must see the text's value.
  const ConfigNode root = ConfigNode::parse("n: 4294967297\nm: 2147483648\nk: 12\nf: 1e9\nbig: 99999999999999999999\n",
                                            "i.yaml");
  ConfigError e = expect_config_error([&] { root.get_int("n", 1, 10000); });
  EXPECT_EQ(e.expectation(), "expected an integer in [1, 10000], got '4294967297'");
  EXPECT_EQ(e.line(), 1);
  e = expect_config_error([&] { root.get_int("m", 0, 1024); });
  EXPECT_EQ(e.expectation(), "expected an integer in [0, 1024], got '2147483648'");
  EXPECT_EQ(root.get_int("k", 0, 12), 12);
  EXPECT_EQ(expect_config_error([&] { root.get_int("f", 0, 10); }).expectation(),
            "expected an integer in [0, 10], got '1e9'");
  EXPECT_EQ(expect_config_error([&] { root.get_int("big", 0, 10); }).expectation(),
            "expected an integer in [0, 10], got '99999999999999999999'");
  EXPECT_EQ(root.get_int_or("absent", 5, 0, 10), 5);
}

TEST(ConfigReader, ADirectoryOrAnOversizedFileIsRefusedAsAWhole) {
  ConfigError e = expect_config_error([] { ConfigNode::load_file(GLIDETRACK_SOURCE_DIR "/config"); });
  EXPECT_EQ(e.expectation(), "expected a readable YAML file, got a directory");
  // A device that never ends is refused before a byte is read, and so is a FIFO, whose open
  // would otherwise block until a writer came.
  e = expect_config_error([] { ConfigNode::load_file("/dev/zero"); });
  EXPECT_EQ(e.expectation(),
            "expected a readable YAML file, got a special file (a device, a pipe or a socket), not a regular file");
  const std::string fifo = ::testing::TempDir() + "/config_reader_fifo.yaml";
  std::remove(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  e = expect_config_error([&] { ConfigNode::load_file(fifo); });
  EXPECT_NE(e.expectation().find("got a special file"), std::string::npos) << e.what();
  std::remove(fifo.c_str());
  // A regular file one byte over the limit is read up to the limit + 1, no further.
  const std::string big = ::testing::TempDir() + "/config_reader_big.yaml";
  {
    std::ofstream f(big, std::ios::binary);
    f << std::string(kMaxConfigFileBytes + 1, '#');
  }
  e = expect_config_error([&] { ConfigNode::load_file(big); });
  EXPECT_NE(e.expectation().find("of at most 1048576 bytes"), std::string::npos) << e.what();
  std::remove(big.c_str());
}

TEST(ConfigReader, ASecondDocumentIsRefusedAtItsLine) {
  // Given a file of two documents, the second with a syntax error, then the error is at the
  // second one's start, not a syntax error nor a silent success.
  ConfigError e = expect_config_error([] { ConfigNode::parse("a: 1\nb: 2\n---\nc: [\n", "two.yaml"); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key_path(), "");
  EXPECT_NE(e.expectation().find("expected one YAML document, got a second one"), std::string::npos) << e.what();
  // A valid second document is refused as well; an explicit start of the only one is fine.
  EXPECT_EQ(expect_config_error([] { ConfigNode::parse("a: 1\n--- {b: 2}\n", "two.yaml"); }).line(), 2);
  EXPECT_NO_THROW(ConfigNode::parse("---\na: 1\n...\n", "one.yaml"));
}

TEST(ConfigReader, TheNodeCountIsBoundedAliasesIncluded) {
  // 9^6 nodes from six levels of aliases, and 200001 values of one flow sequence.
  std::string bomb = "a: &a [x, x, x, x, x, x, x, x, x]\n";
  const char* names = "abcdef";
  for (int i = 1; i < 6; ++i) {
    bomb += std::string(1, names[i]) + ": &" + names[i] + " [";
    for (int k = 0; k < 9; ++k) bomb += std::string(k ? ", *" : "*") + names[i - 1];
    bomb += "]\n";
  }
  ConfigError e = expect_config_error([&] { ConfigNode::parse(bomb, "bomb.yaml"); });
  EXPECT_NE(e.expectation().find("expected at most 100000 YAML nodes"), std::string::npos) << e.what();
  std::string flow = "x: [0";
  for (int i = 0; i < 200000; ++i) flow += ",0";
  flow += "]\n";
  e = expect_config_error([&] { ConfigNode::parse(flow, "flow.yaml"); });
  EXPECT_NE(e.expectation().find("expected at most 100000 YAML nodes"), std::string::npos) << e.what();
  // Below the limit, aliases read as usual.
  EXPECT_EQ(ConfigNode::parse("a: &v 2.5\nb: *v\n", "ok.yaml").get_double("b"), 2.5);
}

TEST(ConfigReader, AFilePathIsCheckedAtTheKeyThatNamesIt) {
  const ConfigNode root = ConfigNode::parse(
      "missing: no/such/file.yaml\ndir: " GLIDETRACK_SOURCE_DIR "/config\ndevice: /dev/zero\nempty: ''\n"
      "ok: " GLIDETRACK_SOURCE_DIR "/config/vehicles/miniglider.yaml\n",
      "p.yaml");
  ConfigError e = expect_config_error([&] { root.get_file("missing"); });
  EXPECT_EQ(e.key_path(), "missing");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.expectation(), "expected the path of a readable file, got 'no/such/file.yaml', which does not exist");
  EXPECT_NE(expect_config_error([&] { root.get_file("dir"); }).expectation().find("which is a directory"),
            std::string::npos);
  EXPECT_NE(expect_config_error([&] { root.get_file("device"); }).expectation().find("not a regular file"),
            std::string::npos);
  EXPECT_NE(expect_config_error([&] { root.get_file("empty"); }).expectation().find("an empty path"), std::string::npos);
  EXPECT_EQ(root.get_file("ok"), GLIDETRACK_SOURCE_DIR "/config/vehicles/miniglider.yaml");
}
