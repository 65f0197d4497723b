// Suite files: a full valid suite, and each kind of error with its message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "harness/core/error.h"
#include "harness/suite/suite_file.h"

namespace gooch::suite {
namespace {

namespace fs = std::filesystem;

const char* kValid = R"(name = "demo"
description = "a test suite"

[defaults]
resolution = [64, 48]
samples = 2
background = [0.5, 0.5, 0.5]
lighting = { model = "gooch", b = 0.3 }
edges = { silhouette_width = 4.0, crease_angle = 30.0 }
tolerance = { threshold = 0.02, shift_radius = 1 }

[[case]]
name = "a"
model = "sphere"
lighting = { y = 0.2 }
edges = true

[[case]]
name = "b"
caption = "B"
model = { procedural = "torus", tessellation = 2, minor_radius = 0.2 }
transform = { rotate = [10, 20, 30], scale = 2.0, translate = [1, 2, 3] }
camera = { view_direction = [1, 0, 0], projection = "orthographic" }
light = [0, 1, 0]
lighting = { model = "phong", kd = [0.1, 0.2, 0.3], exponent = 50 }
samples = 1
resolution = 32
tolerance = { max_fraction = 0.01, flip_mean = 0.05 }
reference = "refs/bee.png"

[[figure]]
name = "sheet"
title = "Both"
rows = [["a", "b"]]
)";

TEST(SuiteFile, ParsesAFullSuiteWithDefaultsAndOverrides) {
  const Suite s = parse_suite(kValid, "/tmp/demo/suite.toml");
  EXPECT_EQ(s.name, "demo");
  ASSERT_EQ(s.cases.size(), 2u);
  const CaseSpec& a = s.cases[0];
  EXPECT_EQ(a.width, 64);
  EXPECT_EQ(a.height, 48);
  EXPECT_EQ(a.samples, 2);
  EXPECT_EQ(a.background, glm::dvec4(0.5, 0.5, 0.5, 1.0));
  EXPECT_EQ(a.model.procedural, "sphere");
  EXPECT_EQ(lighting::model_name(a.lighting), "gooch");
  const auto& g = std::get<lighting::GoochParams>(a.lighting);
  EXPECT_EQ(g.b, 0.3);  // from the defaults
  EXPECT_EQ(g.y, 0.2);  // the case's own
  EXPECT_EQ(g.alpha, lighting::GoochParams{}.alpha);
  EXPECT_TRUE(a.edges.silhouettes && a.edges.boundaries && a.edges.creases);
  EXPECT_EQ(a.edges.silhouette_width, 4.0);
  EXPECT_EQ(a.edges.crease_angle_degrees, 30.0);
  EXPECT_EQ(a.tolerance.threshold, 0.02);
  EXPECT_EQ(a.tolerance.shift_radius, 1);
  EXPECT_FALSE(a.light.has_value());
  EXPECT_EQ(a.reference, fs::path("/tmp/demo/a.png"));

  const CaseSpec& b = s.cases[1];
  EXPECT_EQ(b.caption, "B");
  EXPECT_EQ(b.model.procedural, "torus");
  EXPECT_EQ(b.model.tessellation, 2);
  EXPECT_EQ(b.model.options.at("minor_radius"), 0.2);
  EXPECT_EQ(b.transform.scale, 2.0);
  EXPECT_EQ(b.transform.translate, glm::dvec3(1, 2, 3));
  EXPECT_TRUE(b.camera.orthographic);
  ASSERT_TRUE(b.light.has_value());
  EXPECT_EQ(*b.light, glm::dvec3(0, 1, 0));
  EXPECT_EQ(lighting::model_name(b.lighting), "phong");  // a different model starts from its own defaults
  EXPECT_EQ(std::get<lighting::PhongParams>(b.lighting).kd, glm::dvec3(0.1, 0.2, 0.3));
  EXPECT_EQ(std::get<lighting::PhongParams>(b.lighting).exponent, 50.0);
  EXPECT_EQ(b.samples, 1);
  EXPECT_EQ(b.width, 32);
  EXPECT_EQ(b.height, 32);
  EXPECT_EQ(b.tolerance.threshold, 0.02);  // default kept
  EXPECT_EQ(b.tolerance.max_fraction, 0.01);
  ASSERT_TRUE(b.tolerance.flip_mean.has_value());
  EXPECT_EQ(*b.tolerance.flip_mean, 0.05);
  EXPECT_EQ(b.reference, fs::path("/tmp/demo/refs/bee.png"));
  ASSERT_EQ(s.figures.size(), 1u);
  EXPECT_EQ(s.figures[0].rows[0], (std::vector<std::string>{"a", "b"}));
}

// Parses `text` and returns the error message (empty if none).
std::string error_of(const std::string& text) {
  try {
    parse_suite(text, "/tmp/x/suite.toml");
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input);
    return e.what();
  }
  return "";
}

const char* kCase = "[[case]]\nname = \"c\"\nmodel = \"sphere\"\nlighting = { model = \"lambert\" }\n";

TEST(SuiteFile, SyntaxErrorNamesFileAndLine) {
  const std::string e = error_of(std::string(kCase) + "samples = = 3\n");
  EXPECT_NE(e.find("/tmp/x/suite.toml:5"), std::string::npos) << e;
  EXPECT_NE(e.find("TOML syntax error"), std::string::npos) << e;
}

TEST(SuiteFile, UnknownKeyNamesItAndTheExpectedKeys) {
  const std::string e = error_of(std::string(kCase) + "smaples = 4\n");
  EXPECT_NE(e.find("/tmp/x/suite.toml:5:1"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'smaples'"), std::string::npos) << e;
  EXPECT_NE(e.find("samples"), std::string::npos) << e;
  const std::string f = error_of("[[case]]\nname = \"c\"\nmodel = \"sphere\"\nlighting = { model = \"lambert\", kk = 1 }\n");
  EXPECT_NE(f.find("unknown key 'kk'"), std::string::npos) << f;
  EXPECT_NE(f.find("case 'c': lighting"), std::string::npos) << f;
}

TEST(SuiteFile, WrongTypeSaysWhatWasExpected) {
  const std::string e = error_of(std::string(kCase) + "background = \"white\"\n");
  EXPECT_NE(e.find(":5:"), std::string::npos) << e;
  EXPECT_NE(e.find("background: expected an array of 3 or 4 numbers"), std::string::npos) << e;
  const std::string f = error_of(std::string(kCase) + "edges = { creases = 1 }\n");
  EXPECT_NE(f.find("creases: expected true or false, got an integer"), std::string::npos) << f;
}

TEST(SuiteFile, OutOfRangeSaysTheRange) {
  std::string e = error_of(std::string(kCase) + "samples = 3\n");
  EXPECT_NE(e.find("samples: expected 1, 2 or 4, got 3"), std::string::npos) << e;
  e = error_of(std::string(kCase) + "resolution = [0, 10]\n");
  EXPECT_NE(e.find("resolution: each element must be in [1, 8192], got 0"), std::string::npos) << e;
  e = error_of(std::string(kCase) + "tolerance = { threshold = 2.0 }\n");
  EXPECT_NE(e.find("threshold: expected a number in [0, 1], got 2"), std::string::npos) << e;
}

TEST(SuiteFile, MissingModelFileIsNamed) {
  const std::string e = error_of("[[case]]\nname = \"c\"\nmodel = { file = \"meshes/nope.obj\" }\nlighting = { model = \"lambert\" }\n");
  EXPECT_NE(e.find("/tmp/x/suite.toml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("no such model file: /tmp/x/meshes/nope.obj"), std::string::npos) << e;
}

TEST(SuiteFile, UnknownLightingModelListsTheValidOnes) {
  const std::string e = error_of("[[case]]\nname = \"c\"\nmodel = \"sphere\"\nlighting = { model = \"toon\" }\n");
  EXPECT_NE(e.find(":4:"), std::string::npos) << e;
  EXPECT_NE(e.find("toon"), std::string::npos) << e;
  EXPECT_NE(e.find("gooch"), std::string::npos) << e;
}

TEST(SuiteFile, ACoolToWarmPresetSetsTheEndsAndKeysBesideItOverride) {
  const auto lighting_of = [](const std::string& table) {
    return parse_suite("[[case]]\nname = \"c\"\nmodel = \"sphere\"\nlighting = " + table + "\n", "/tmp/x/suite.toml")
        .cases.at(0)
        .lighting;
  };
  // The defaults are McReynolds and Blythe's; "qt3d" gives Qt3D's.
  const auto plain = std::get<lighting::GoochParams>(lighting_of("{ model = \"gooch\" }"));
  EXPECT_EQ(plain.alpha, lighting::kCoolWarmDefault.alpha);
  EXPECT_EQ(plain.beta, lighting::kCoolWarmDefault.beta);
  const auto qt = std::get<lighting::GoochParams>(lighting_of("{ model = \"gooch\", preset = \"qt3d\" }"));
  EXPECT_EQ(qt.alpha, 0.25);
  EXPECT_EQ(qt.beta, 0.5);
  EXPECT_EQ(qt.b, 0.4);
  // A key beside the preset wins, whichever comes first in the table.
  const auto mixed = std::get<lighting::GoochParams>(lighting_of("{ model = \"gooch\", beta = 0.9, preset = \"qt3d\" }"));
  EXPECT_EQ(mixed.beta, 0.9);
  EXPECT_EQ(mixed.alpha, 0.25);
  // The other cool-to-warm models take it too.
  EXPECT_EQ(std::get<lighting::TwoLightParams>(lighting_of("{ model = \"two_light\", preset = \"qt3d\" }")).alpha, 0.25);
  EXPECT_EQ(std::get<lighting::MetalParams>(lighting_of("{ model = \"metal\", preset = \"qt3d\" }")).beta, 0.5);

  std::string e = error_of("[[case]]\nname = \"c\"\nmodel = \"sphere\"\nlighting = { model = \"gooch\", preset = \"k9\" }\n");
  EXPECT_NE(e.find(":4:"), std::string::npos) << e;
  EXPECT_NE(e.find("preset: expected one of mcreynolds-blythe, qt3d, got \"k9\""), std::string::npos) << e;
  e = error_of("[[case]]\nname = \"c\"\nmodel = \"sphere\"\nlighting = { model = \"lambert\", preset = \"qt3d\" }\n");
  EXPECT_NE(e.find("model 'lambert' has no cool-to-warm ends"), std::string::npos) << e;
}

TEST(SuiteFile, AFigureMayMeasureLightness) {
  const Suite s = parse_suite(std::string(kCase) + "[[figure]]\nname = \"f\"\nmeasure = \"lightness\"\nrows = [[\"c\"]]\n",
                              "/tmp/x/suite.toml");
  EXPECT_EQ(s.figures.at(0).measure, "lightness");
  EXPECT_EQ(parse_suite(std::string(kCase) + "[[figure]]\nname = \"f\"\nrows = [[\"c\"]]\n", "/tmp/x/suite.toml")
                .figures.at(0)
                .measure,
            "");
  const std::string e = error_of(std::string(kCase) + "[[figure]]\nname = \"f\"\nmeasure = \"hue\"\nrows = [[\"c\"]]\n");
  EXPECT_NE(e.find("measure: expected one of lightness, got \"hue\""), std::string::npos) << e;
}

TEST(SuiteFile, MissingModelOrLightingOrDuplicateNames) {
  EXPECT_NE(error_of("[[case]]\nname = \"c\"\nlighting = { model = \"lambert\" }\n").find("model: missing"), std::string::npos);
  EXPECT_NE(error_of("[[case]]\nname = \"c\"\nmodel = \"sphere\"\n").find("lighting: missing"), std::string::npos);
  EXPECT_NE(error_of(std::string(kCase) + kCase).find("duplicate case name"), std::string::npos);
  EXPECT_NE(error_of("name = \"x\"\n").find("no [[case]] tables"), std::string::npos);
  EXPECT_NE(error_of(std::string(kCase) + "[[figure]]\nname = \"f\"\nrows = [[\"zz\"]]\n").find("no case named 'zz'"),
            std::string::npos);
}

TEST(SuiteFile, LoadSuiteNamesAnUnreadableFile) {
  try {
    load_suite("/nonexistent/suite-dir");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/suite-dir"), std::string::npos) << e.what();
  }
}

TEST(SuiteFile, GlobSelectionAndShardsAreDeterministic) {
  EXPECT_TRUE(glob_match("sphere-*", "sphere-gooch"));
  EXPECT_TRUE(glob_match("*-g?och", "part-gooch"));
  EXPECT_FALSE(glob_match("sphere-*", "part-gooch"));
  EXPECT_TRUE(glob_match("*", ""));
  Suite s;
  for (const char* n : {"d", "a", "c", "b", "e"}) {
    CaseSpec c;
    c.name = n;
    s.cases.push_back(c);
  }
  const auto all = select_cases(s, "");
  EXPECT_EQ(all.size(), 5u);
  EXPECT_EQ(select_cases(s, "a,e").size(), 2u);
  std::vector<std::string> seen;
  for (int i = 1; i <= 2; ++i) {
    for (const CaseSpec* c : shard_cases(all, i, 2)) seen.push_back(c->name);
  }
  EXPECT_EQ(seen, (std::vector<std::string>{"a", "c", "e", "b", "d"}));
  EXPECT_THROW(shard_cases(all, 3, 2), Error);
}

TEST(SuiteFile, ThePaperSuiteParses) {
  const Suite s = load_suite(fs::path(GOOCH_SOURCE_DIR) / "references" / "paper");
  EXPECT_GE(s.cases.size(), 27u);  // the comparison set on three models
  EXPECT_FALSE(s.figures.empty());
}

}  // namespace
}  // namespace gooch::suite
