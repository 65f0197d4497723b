// Suite files: a full valid suite, and each kind of error with its message.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/glm.hpp>
#include <sstream>
#include <typeinfo>

#include "harness/core/error.h"
#include "harness/suite/suite_file.h"
#include "harness/compare/tolerance_fields.h"
#include "lighting/models.h"
#include "models/procedural.h"
#include "tests/support/slurp.h"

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

TEST(SuiteFile, TheHighlightVariantIsGivenByNameOrNumber) {
  const auto case_of = [](const std::string& table) {
    return parse_suite("[[case]]\nname = \"c\"\nmodel = \"sphere\"\nlighting = " + table + "\n", "/tmp/x/suite.toml")
        .cases.at(0);
  };
  const suite::CaseSpec plain = case_of("{ model = \"gooch\" }");
  EXPECT_EQ(std::get<lighting::GoochParams>(plain.lighting).highlight, lighting::highlight_white_blend);
  EXPECT_EQ(plain.describe().at("lighting.highlight"), "white_blend");
  const suite::CaseSpec additive = case_of("{ model = \"gooch\", highlight = \"additive\" }");
  EXPECT_EQ(std::get<lighting::GoochParams>(additive.lighting).highlight, lighting::highlight_additive);
  EXPECT_EQ(additive.describe().at("lighting.highlight"), "additive");
  EXPECT_EQ(std::get<lighting::MetalParams>(case_of("{ model = \"metal\", highlight = 2 }").lighting).highlight,
            lighting::highlight_additive_ungated);
  EXPECT_EQ(std::get<lighting::SolidHighlightsParams>(
                case_of("{ model = \"solid_highlights\", highlight = \"additive_ungated\" }").lighting)
                .highlight,
            lighting::highlight_additive_ungated);

  std::string e = error_of("[[case]]\nname = \"c\"\nmodel = \"sphere\"\nlighting = { model = \"gooch\", highlight = \"add\" }\n");
  EXPECT_NE(e.find(":4:"), std::string::npos) << e;
  EXPECT_NE(e.find("highlight: expected one of white_blend, additive, additive_ungated, got \"add\""), std::string::npos)
      << e;
  // Models whose highlight is additive already (phong) or a second GL pass (two_light) have no such field.
  e = error_of("[[case]]\nname = \"c\"\nmodel = \"sphere\"\nlighting = { model = \"phong\", highlight = \"additive\" }\n");
  EXPECT_NE(e.find("highlight"), std::string::npos) << e;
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

TEST(SuiteFile, EdgesMethodChoosesHowSilhouettesAreFound) {
  const auto edges_of = [](const std::string& edges) {
    return parse_suite("[[case]]\nname = \"c\"\nmodel = \"sphere\"\nlighting = { model = \"lambert\" }\nedges = " + edges +
                           "\n",
                       "/tmp/x/suite.toml")
        .cases.at(0);
  };
  EXPECT_EQ(edges_of("true").edges.silhouette_method, scene::SilhouetteMethod::exact);  // the default
  const CaseSpec lines = edges_of("{ silhouettes = true, method = \"backface_lines\" }");
  EXPECT_EQ(lines.edges.silhouette_method, scene::SilhouetteMethod::backface_lines);
  EXPECT_NE(lines.describe().at("edges").find("silhouettes by backface_lines"), std::string::npos);
  // The default adds nothing to the description, so cases of before keep their hashes.
  EXPECT_EQ(edges_of("true").describe().at("edges").find("silhouettes by"), std::string::npos);
  EXPECT_EQ(edges_of("{ method = \"backface_offset\" }").edges.silhouette_method, scene::SilhouetteMethod::backface_offset);
  const std::string e = error_of(std::string(kCase) + "edges = { method = \"stencil\" }\n");
  EXPECT_NE(e.find(":5:"), std::string::npos) << e;
  EXPECT_NE(e.find("method: expected one of exact, backface_lines, backface_offset, got \"stencil\""), std::string::npos) << e;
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

TEST(SuiteFile, RequiredCasesAreTheSelectionOrAUsageErrorNamingOptionPatternAndSuite) {
  Suite s;
  s.name = "tiny";
  for (const char* n : {"sphere-a", "part-b"}) {
    CaseSpec c;
    c.name = n;
    s.cases.push_back(c);
  }
  EXPECT_EQ(require_cases(s, "part-*,sphere-?"), select_cases(s, "part-*,sphere-?"));
  EXPECT_EQ(require_cases(s, "").size(), 2u);
  try {
    (void)require_cases(s, "teapot-*");
    FAIL() << "a pattern that selects nothing must throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::usage);
    EXPECT_STREQ(e.what(), "--case 'teapot-*' matches no case of suite 'tiny'");
  }
}

TEST(SuiteFile, ThePaperSuiteParses) {
  const Suite s = load_suite(fs::path(GOOCH_SOURCE_DIR) / "references" / "paper");
  EXPECT_GE(s.cases.size(), 27u);  // the comparison set on three models
  EXPECT_FALSE(s.figures.empty());
}

std::string with_case(const std::string& model, const std::string& lighting, const std::string& extra = "") {
  return "[[case]]\nname = \"c\"\nmodel = " + model + "\nlighting = " + lighting + "\n" + extra;
}

TEST(SuiteFile, ProceduralNamesLevelsAndOptionsAreCheckedWhenRead) {
  const std::string lambert = "{ model = \"lambert\" }";
  std::string e = error_of(with_case("\"dodecahedron\"", lambert));
  EXPECT_NE(e.find("/tmp/x/suite.toml:3:9: case 'c': model: unknown procedural model 'dodecahedron'"),
            std::string::npos) << e;
  EXPECT_NE(e.find("teapot"), std::string::npos) << e;
  e = error_of(with_case("{ procedural = \"dodecahedron\" }", lambert));
  EXPECT_NE(e.find(":3:24: case 'c': model: procedural: unknown procedural model"), std::string::npos) << e;
  e = error_of(with_case("{ procedural = \"sphere\", radius = 2 }", lambert));
  EXPECT_NE(e.find(":3:43: case 'c': model: radius: not an option of 'sphere'"), std::string::npos) << e;
  e = error_of(with_case("{ procedural = \"cylinder\", minor_radius = 0.2 }", lambert));
  EXPECT_NE(e.find("minor_radius: not an option of 'cylinder' (it takes: procedural, tessellation, radius, height)"),
            std::string::npos) << e;
  e = error_of(with_case("{ procedural = \"torus\", minor_radius = 0 }", lambert));
  EXPECT_NE(e.find("model: minor_radius: expected a number in [0.001, 1000], got 0"), std::string::npos) << e;
  e = error_of(with_case("{ procedural = \"torus\", major_radius = 0.5, minor_radius = 0.5 }", lambert));
  EXPECT_NE(e.find(":3:9: case 'c': model: minor_radius 0.5 must be below major_radius 0.5"), std::string::npos) << e;
  e = error_of(with_case("{ procedural = \"cube\", tessellation = 2.5 }", lambert));
  EXPECT_NE(e.find("tessellation: expected an integer in [1, 64] for 'cube'"), std::string::npos) << e;
  EXPECT_NE(e.find("got a float"), std::string::npos) << e;
  // Every shape: its largest level is accepted, one more is not (the
  // generators' own table, which make_procedural enforces too).
  for (const models::ProceduralShape& shape : models::procedural_shapes()) {
    SCOPED_TRACE(std::string(shape.name));
    const std::string name(shape.name);
    const auto model = [&](int level) {
      return "{ procedural = \"" + name + "\", tessellation = " + std::to_string(level) + " }";
    };
    EXPECT_NO_THROW(parse_suite(with_case(model(shape.max_level), lambert), "/tmp/x/suite.toml"));
    e = error_of(with_case(model(shape.max_level + 1), lambert));
    EXPECT_NE(e.find(":3:"), std::string::npos) << e;
    EXPECT_NE(e.find("tessellation: expected an integer in [1, " + std::to_string(shape.max_level) + "] for '" + name +
                     "'"),
              std::string::npos) << e;
    EXPECT_NE(e.find("got " + std::to_string(shape.max_level + 1)), std::string::npos) << e;
    models::ProceduralParams p;
    p.level = shape.max_level + 1;
    EXPECT_THROW(models::make_procedural(shape.name, p), Error);
  }
}

TEST(SuiteFile, AMeshFileTakesNoTessellationOrShapeOptions) {
  const fs::path dir = fs::temp_directory_path() / ("gooch-suite-file-" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "m.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  try {
    parse_suite(with_case("{ file = \"m.obj\", tessellation = 3 }", "{ model = \"lambert\" }"), dir / "suite.toml");
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::input);
    EXPECT_NE(std::string(e.what()).find(":3:42: case 'c': model: unknown key 'tessellation'"), std::string::npos)
        << e.what();
  }
  // fix_winding belongs to mesh files; it is part of the model's identity (the mesh cache key).
  const Suite s = parse_suite(with_case("{ file = \"m.obj\", fix_winding = true }", "{ model = \"lambert\" }"),
                              dir / "suite.toml");
  EXPECT_TRUE(s.cases[0].model.fix_winding);
  EXPECT_NE(s.cases[0].model.describe().find("fix_winding"), std::string::npos);
  const std::string e = error_of(with_case("{ procedural = \"cube\", fix_winding = true }", "{ model = \"lambert\" }"));
  EXPECT_NE(e.find("fix_winding: not an option of 'cube'"), std::string::npos) << e;
  // normals: automatic unless asked, one of three words, also part of the model's identity.
  EXPECT_EQ(s.cases[0].model.normals, models::NormalsPolicy::automatic);
  std::ofstream(dir / "m.stl") << "solid m\nendsolid m\n";
  const Suite file_normals = parse_suite(with_case("{ file = \"m.stl\", normals = \"file\" }", "{ model = \"lambert\" }"),
                                         dir / "suite.toml");
  EXPECT_EQ(file_normals.cases[0].model.normals, models::NormalsPolicy::file);
  EXPECT_NE(file_normals.cases[0].model.describe().find("(normals = file)"), std::string::npos);
  const Suite generated = parse_suite(with_case("{ file = \"m.obj\", normals = \"generate\" }", "{ model = \"lambert\" }"),
                                      dir / "suite.toml");
  EXPECT_EQ(generated.cases[0].model.normals, models::NormalsPolicy::generate);
  try {
    parse_suite(with_case("{ file = \"m.obj\", normals = \"smooth\" }", "{ model = \"lambert\" }"), dir / "suite.toml");
    ADD_FAILURE() << "accepted";
  } catch (const Error& refused) {
    EXPECT_EQ(refused.code(), ExitCode::input);
    EXPECT_NE(std::string(refused.what()).find("normals: expected one of"), std::string::npos) << refused.what();
  }
  fs::remove_all(dir);
}

// Every field of every lighting model, from the ranges the structs declare:
// just beyond either end is refused, naming the key, the range and the
// value; the ends themselves pass the field's own check.
TEST(SuiteFile, LightingRangesAreTheOnesTheStructsDeclare) {
  int checked = 0;
  for (const lighting::ModelInfo& m : lighting::model_list()) {
    lighting::AnyParams p = lighting::default_params(m.name);
    lighting::visit_fields(p, [&](const char* field, const auto& value, const lighting::FieldRange& range) {
      using T = std::decay_t<decltype(value)>;
      if constexpr (!std::is_same_v<T, bool>) {
        constexpr bool integral = std::is_integral_v<T>;
        const auto text = [](double v) {
          std::ostringstream s;
          s.precision(17);
          s << v;
          return s.str();
        };
        const auto setting = [&](double v) {
          const std::string x = integral ? std::to_string(static_cast<long long>(v)) : text(v);
          const std::string value_text = std::is_same_v<T, glm::dvec3> ? "[" + x + ", " + x + ", " + x + "]" : x;
          return "{ model = \"" + std::string(m.name) + "\", " + field + " = " + value_text + " }";
        };
        const auto range_text = [&]() {
          return integral ? "[" + std::to_string(static_cast<long long>(range.lo)) + ", " +
                                std::to_string(static_cast<long long>(range.hi)) + "]"
                          : "[" + text(range.lo) + ", " + text(range.hi) + "]";
        };
        const double step = integral ? 1.0 : 0.5;
        for (const double bad : {range.lo - step, range.hi + step}) {
          SCOPED_TRACE(std::string(m.name) + "." + field + " = " + text(bad));
          const std::string e = error_of(with_case("\"sphere\"", setting(bad)));
          EXPECT_NE(e.find("/tmp/x/suite.toml:4:"), std::string::npos) << e;
          EXPECT_NE(e.find("case 'c': lighting: " + std::string(field) + ": "), std::string::npos) << e;
          EXPECT_NE(e.find(range_text()), std::string::npos) << e;
          ++checked;
        }
        for (const double end : {range.lo, range.hi}) {
          SCOPED_TRACE(std::string(m.name) + "." + field + " = " + text(end));
          const std::string e = error_of(with_case("\"sphere\"", setting(end)));
          // Accepted, or refused by a rule across fields, never by the field's range.
          EXPECT_EQ(e.find(std::string(field) + ": expected"), std::string::npos) << e;
          EXPECT_EQ(e.find(std::string(field) + ": each element"), std::string::npos) << e;
        }
      }
    });
  }
  EXPECT_GT(checked, 90);
}

TEST(SuiteFile, RulesAcrossLightingFieldsHoldAfterTheDefaultsMerge) {
  std::string e = error_of("[defaults]\nlighting = { model = \"metal\", stripe_min = 0.6 }\n" +
                           with_case("\"sphere\"", "{ stripe_max = 0.5 }"));
  EXPECT_NE(e.find("/tmp/x/suite.toml:6:12: case 'c': lighting: stripe_min = 0.6 is above stripe_max = 0.5"),
            std::string::npos) << e;
  e = error_of(with_case("\"sphere\"", "{ model = \"restricted_phong\", kd = [1, 0.5, 0.5], ka = 0.4 }"));
  EXPECT_NE(e.find("lighting: kd*(1+ka) = 1.4 in channel r exceeds 1"), std::string::npos) << e;
  e = error_of(with_case("\"sphere\"", "{ model = \"tone\", y = 0.1, constant_luminance = 2 }"));
  EXPECT_NE(e.find("lighting: y = 0.1 with constant_luminance = 2"), std::string::npos) << e;
  e = error_of(with_case("\"sphere\"", "{ model = \"metal\", axis = [0.0001, 0, 0] }"));
  EXPECT_NE(e.find("lighting: axis: length 0.0001 is below 0.001"), std::string::npos) << e;
  EXPECT_NO_THROW(parse_suite(with_case("\"sphere\"", "{ model = \"metal\", axis = [0, 0, 0] }"), "/tmp/x/suite.toml"));
}

TEST(SuiteFile, TransformCameraAndResolutionRanges) {
  const std::string lambert = "{ model = \"lambert\" }";
  std::string e = error_of(with_case("\"sphere\"", lambert, "transform = { translate = [0, 2e4, 0] }\n"));
  EXPECT_NE(e.find(":5:13: case 'c': transform: translate 20000 is more than 10000 times scale 1"), std::string::npos)
      << e;
  EXPECT_NO_THROW(parse_suite(with_case("\"sphere\"", lambert, "transform = { translate = [0, 2e4, 0], scale = 2 }\n"),
                              "/tmp/x/suite.toml"));
  e = error_of(with_case("\"sphere\"", lambert, "transform = { scale = 1e-7 }\n"));
  EXPECT_NE(e.find("transform: scale: expected a number in [1e-06, 1e+10], got 1e-07"), std::string::npos) << e;
  e = error_of(with_case("\"sphere\"", lambert, "camera = { up = [0, 0, 0] }\n"));
  EXPECT_NE(e.find(":5:17: case 'c': camera: up: must not be zero"), std::string::npos) << e;
  e = error_of(with_case("\"sphere\"", lambert, "resolution = 9000\n"));
  EXPECT_NE(e.find(":5:14: case 'c': resolution: expected an integer in [1, 8192], got 9000"), std::string::npos)
      << e;
}

// The tables of docs/suite-format.md between "<!-- generated: NAME -->" and
// "<!-- end generated -->" are what the code declares: the lighting fields'
// defaults and ranges beside their structs, the procedural shapes' table.
// With GOOCH_UPDATE_DOCS=1 in the environment the test rewrites the blocks
// in the source tree instead (then review the diff and commit it).
struct GeneratedBlock {
  std::size_t begin = std::string::npos, end = std::string::npos;  // of the text between the markers
};

GeneratedBlock find_block(const std::string& doc, const std::string& name) {
  const std::string open = "<!-- generated: " + name + " -->\n", close = "<!-- end generated -->";
  GeneratedBlock b;
  const std::size_t a = doc.find(open);
  if (a == std::string::npos) return b;
  const std::size_t e = doc.find(close, a);
  if (e == std::string::npos) return b;
  b.begin = a + open.size();
  b.end = e;
  return b;
}

TEST(SuiteFormatDoc, RangeTablesAreTheDeclaredOnes) {
  const fs::path path = fs::path(GOOCH_SOURCE_DIR) / "docs" / "suite-format.md";
  ASSERT_TRUE(fs::is_regular_file(path)) << path;
  std::string doc = testing::slurp(path);
  const std::pair<std::string, std::string> blocks[] = {
      {"lighting::parameter_table_markdown", lighting::parameter_table_markdown()},
      {"models::procedural_table_markdown", models::procedural_table_markdown()},
      {"compare::tolerance_table_markdown", compare::tolerance_table_markdown()},
  };
  const char* update = std::getenv("GOOCH_UPDATE_DOCS");
  for (const auto& [name, expected] : blocks) {
    const GeneratedBlock b = find_block(doc, name);
    ASSERT_NE(b.begin, std::string::npos) << "no closed block '" << name << "' in " << path;
    if (update && std::string(update) == "1") {
      doc.replace(b.begin, b.end - b.begin, expected);
      continue;
    }
    EXPECT_EQ(doc.substr(b.begin, b.end - b.begin), expected)
        << "docs/suite-format.md differs from the declarations; rerun with GOOCH_UPDATE_DOCS=1 to rewrite it";
  }
  if (update && std::string(update) == "1") std::ofstream(path) << doc;
}

// Every key a case takes, with values of every wrong kind (NaN, infinities,
// huge and negative integers, strings, arrays of the wrong length, tables,
// dates, NUL): the reader either accepts the value or throws gooch::Error
// with a documented code; no other exception escapes (it would be exit 10,
// "internal", on user input). The keys come from the tables the reader uses:
// each lighting model's visit() list, each procedural shape's options, the
// tolerance fields, the keys of tolerance_for, requires, shader and
// [[figure]]; every key of the case-key table in docs/suite-format.md must be
// among them.
TEST(SuiteFile, HostileValuesOfEveryKeyAreAcceptedOrGoochErrorsNeverOtherExceptions) {
  const std::vector<std::string> values = {
      "nan", "inf", "-inf", "-1", "0", "2147483648", "9223372036854775807", "-9223372036854775808", "1e308",
      "\"x\"", "\"\"", "[]", "{}", "true", "1.5", "[1,2]", "[nan,nan,nan]", "[0,0,0]", "[1e308,1e308,1e308]",
      "[-1e308,0,0]", "[1,2,3,4,5]", "\"\\u0000\"", "{a=1}", "[[1]]", "1979-05-27", "[\"a\",\"b\",\"c\"]"};
  // key = VALUE lines of a case, with VALUE standing for the value tried.
  std::vector<std::string> lines;
  for (const char* key : {"resolution", "samples", "color_format", "background", "light", "caption", "reference",
                          "model", "lighting", "edges", "tolerance", "truth_tolerance", "camera", "transform", "shader"}) {
    lines.push_back(std::string(key) + " = VALUE");
  }
  for (const char* key : {"view_direction", "up", "projection", "fov", "margin"}) {
    lines.push_back(std::string("camera = { ") + key + " = VALUE }");
  }
  for (const char* key : {"rotate", "scale", "translate"}) lines.push_back(std::string("transform = { ") + key + " = VALUE }");
  for (const char* key : {"silhouettes", "boundaries", "creases", "silhouette_width", "boundary_width", "crease_width",
                          "crease_angle", "color", "method"}) {
    lines.push_back(std::string("edges = { ") + key + " = VALUE }");
  }
  for (const compare::ToleranceField& f : compare::tolerance_fields()) {
    lines.push_back(std::string("tolerance = { ") + f.name + " = VALUE }");
    lines.push_back(std::string("truth_tolerance = { ") + f.name + " = VALUE }");
  }
  for (const lighting::ModelInfo& m : lighting::model_list()) {
    lighting::AnyParams params = lighting::default_params(m.name);
    std::vector<std::string> fields = lighting::field_names(params);
    for (const char* common : {"per_vertex", "srgb_output", "preset", "model"}) fields.push_back(common);
    for (const std::string& field : fields) {
      lines.push_back("lighting = { model = \"" + std::string(m.name) + "\", " + field + " = VALUE }");
    }
  }
  for (const models::ProceduralShape& shape : models::procedural_shapes()) {
    std::vector<std::string> options = {"tessellation", "fix_winding"};
    for (const models::ProceduralOption& o : shape.options) options.emplace_back(o.name);
    for (const std::string& option : options) {
      lines.push_back("model = { procedural = \"" + std::string(shape.name) + "\", " + option + " = VALUE }");
    }
  }
  lines.push_back("model = { file = VALUE }");
  lines.push_back("model = { procedural = VALUE }");
  for (const char* key : {"unsupported", "requires", "tolerance_for"}) lines.push_back(std::string(key) + " = VALUE");
  for (const char* key : {"gl", "extensions"}) lines.push_back(std::string("requires = { ") + key + " = VALUE }");
  lines.push_back("tolerance_for = { llvmpipe = VALUE }");
  lines.push_back("tolerance_for = { VALUE = { threshold = 0.1 } }");
  for (const compare::ToleranceField& f : compare::tolerance_fields()) {
    lines.push_back(std::string("tolerance_for = { softpipe = { ") + f.name + " = VALUE } }");
  }
  // The shader's keys, each beside stages that exist (the paper suite's own
  // user shader folder), so that the key itself is what is read.
  const std::string stages = "vertex = \"" + (fs::path(GOOCH_SOURCE_DIR) / "references/user-shaders/shaders/world/npr.vert").string() +
                             "\", fragment = \"" +
                             (fs::path(GOOCH_SOURCE_DIR) / "references/user-shaders/shaders/world/npr.frag").string() + "\"";
  for (const char* key : {"vertex", "fragment", "include", "attributes", "output", "uniforms"}) {
    lines.push_back(std::string("shader = { ") + key + " = VALUE }");
    if (std::string(key) != "vertex" && std::string(key) != "fragment") {
      lines.push_back("shader = { " + stages + ", " + key + " = VALUE }");
    }
  }
  for (const char* key : {"position", "normal", "texcoord"}) {
    lines.push_back("shader = { " + stages + ", attributes = { " + key + " = VALUE } }");
  }
  lines.push_back("shader = { " + stages + ", uniforms = { u = VALUE } }");
  ASSERT_GT(lines.size(), 100u);

  // Every key of the case-key table in docs/suite-format.md is tried.
  {
    const std::string doc = testing::slurp(fs::path(GOOCH_SOURCE_DIR) / "docs" / "suite-format.md");
    const std::size_t from = doc.find("\n## Case keys");
    ASSERT_NE(from, std::string::npos);
    const std::size_t to = doc.find("\n## ", from + 1);
    std::istringstream table(doc.substr(from, to - from));
    int documented = 0;
    for (std::string row; std::getline(table, row);) {
      if (row.rfind("| `", 0) != 0) continue;
      const std::string key = row.substr(3, row.find('`', 3) - 3);
      if (key == "name") continue;  // every case has one; it is the case's identity, not a value to vary
      ++documented;
      const bool tried = std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.rfind(key + " = ", 0) == 0; });
      EXPECT_TRUE(tried) << "the case key '" << key << "' of docs/suite-format.md is never given a hostile value";
    }
    EXPECT_GT(documented, 15);
  }

  int accepted = 0, refused = 0;
  for (const std::string& line : lines) {
    for (const std::string& value : values) {
      std::string key_line = line;
      key_line.replace(key_line.find("VALUE"), 5, value);
      // The key's own line replaces the default of the same key.
      const std::string key = key_line.substr(0, key_line.find(' '));
      std::string text = "[[case]]\nname = \"c\"\n";
      if (key != "model") text += "model = \"sphere\"\n";
      if (key != "lighting") text += "lighting = { model = \"gooch\" }\n";
      text += key_line + "\n";
      try {
        parse_suite(text, fs::temp_directory_path() / "gooch-hostile-values" / "suite.toml");
        ++accepted;
      } catch (const Error& e) {
        ++refused;
        EXPECT_TRUE(e.code() == ExitCode::input || e.code() == ExitCode::unsupported)
            << key_line << ": exit " << int(e.code()) << ": " << e.what();
        EXPECT_NE(std::string(e.what()).find("suite.toml:"), std::string::npos) << key_line << ": " << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << key_line << ": " << typeid(e).name() << " escaped (exit 10 on user input): " << e.what();
      }
    }
  }
  // A figure's keys, in a suite whose case is sound.
  for (const char* key : {"name", "title", "caption", "measure", "rows"}) {
    for (const std::string& value : values) {
      std::string text = "[[case]]\nname = \"c\"\nmodel = \"sphere\"\nlighting = { model = \"gooch\" }\n[[figure]]\n";
      if (std::string(key) != "name") text += "name = \"f\"\n";
      if (std::string(key) != "rows") text += "rows = [[\"c\"]]\n";
      text += std::string(key) + " = " + value + "\n";
      try {
        parse_suite(text, fs::temp_directory_path() / "gooch-hostile-values" / "suite.toml");
        ++accepted;
      } catch (const Error& e) {
        ++refused;
        EXPECT_EQ(e.code(), ExitCode::input) << "figure " << key << " = " << value << ": " << e.what();
        EXPECT_NE(std::string(e.what()).find("suite.toml:"), std::string::npos) << key << ": " << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << "figure " << key << " = " << value << ": " << typeid(e).name() << " escaped: " << e.what();
      }
    }
  }
  // Most values are wrong for most keys; some fit (0 for a weight, true for a flag).
  EXPECT_GT(refused, 10 * accepted) << accepted << " accepted, " << refused << " refused";
  EXPECT_GT(accepted, 0);
}

}  // namespace
}  // namespace gooch::suite

namespace gooch::suite {
namespace {

TEST(SuiteFile, KeyedTolerancesStartFromTheResolvedToleranceAndKeysAreChecked) {
  const Suite s = parse_suite(
      "[defaults]\ntolerance = { threshold = 0.01, shift_radius = 1 }\n"
      "tolerance_for.softpipe = { max_fraction = 0.02 }\n"
      "[[case]]\nname = \"c\"\nmodel = \"sphere\"\nlighting = { model = \"lambert\" }\n"
      "tolerance_for.\"llvmpipe-128\" = { threshold = 0.03 }\n",
      "/tmp/x/suite.toml");
  const CaseSpec& c = s.cases.at(0);
  ASSERT_EQ(c.tolerance_for.size(), 2u);
  EXPECT_EQ(c.tolerance_for.at("softpipe").max_fraction, 0.02);
  EXPECT_EQ(c.tolerance_for.at("softpipe").threshold, 0.01);  // from the defaults' tolerance
  EXPECT_EQ(c.tolerance_for.at("llvmpipe-128").threshold, 0.03);
  EXPECT_EQ(c.tolerance_for.at("llvmpipe-128").shift_radius, 1);
  EXPECT_EQ(c.tolerance.threshold, 0.01);

  std::string e = error_of(std::string(kCase) + "tolerance_for.\"LLVM pipe\" = { threshold = 0.1 }\n");
  EXPECT_NE(e.find("/tmp/x/suite.toml:5"), std::string::npos) << e;
  EXPECT_NE(e.find("tolerance_for: LLVM pipe: renderer key 'LLVM pipe' holds 'L'"), std::string::npos) << e;
  e = error_of(std::string(kCase) + "tolerance_for.softpipe = 3\n");
  EXPECT_NE(e.find("expected a tolerance table"), std::string::npos) << e;
  e = error_of(std::string(kCase) + "tolerance_for.softpipe = { treshold = 3 }\n");
  EXPECT_NE(e.find("unknown key 'treshold'"), std::string::npos) << e;
}

TEST(SuiteFile, AnExplicitReferenceMayNotHoldTheKeySeparator) {
  const std::string e = error_of(std::string(kCase) + "reference = \"c@softpipe.png\"\n");
  EXPECT_NE(e.find("reference: a reference's file name may not hold '@'"), std::string::npos) << e;
}

}  // namespace
}  // namespace gooch::suite
