// Parameters, expressions and --set in model files (docs/model-format.md "Parameters and
// expressions").
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/output/results_json.hpp>
#include <pkmfe/io/pipelines/solve.hpp>
#include <string>

namespace pkmfe {
namespace {

const std::string kExamples = std::string(PKMFE_SOURCE_DIR) + "/examples/";

// A parametric cantilever; the tests replace its `parameters` block (lines 2-5) or a line.
const char* kParam =
    "pkmfe: 1\n"                                                                         // 1
    "parameters:\n"                                                                      // 2
    "  L: 1.2\n"                                                                         // 3
    "  h: 0.01\n"                                                                        // 4
    "  n: 12\n"                                                                          // 5
    "materials:\n"                                                                       // 6
    "  steel: {E: 210e9, nu: 0.3, rho: 7850}\n"                                          // 7
    "nodes:\n"                                                                           // 8
    "  root: [0, 0, 0]\n"                                                                // 9
    "  tip: [\"L\", 0, 0]\n"                                                             // 10
    "sections:\n"                                                                        // 11
    "  sq: {shape: rectangle, b: \"h\", h: \"h\"}\n"                                     // 12
    "beams:\n"                                                                           // 13
    "  - {name: beam, nodes: [root, tip], section: sq, material: steel, elements: n}\n"  // 14
    "supports:\n"                                                                        // 15
    "  root: fixed\n"                                                                    // 16
    "loads:\n"                                                                           // 17
    "  - {name: lc1, forces: [{node: tip, F: [0, 0, \"-10*L\"]}]}\n"                     // 18
    "analysis:\n"                                                                        // 19
    "  static: {}\n";                                                                    // 20

std::string replace_line(const std::string& text, int line, const std::string& by) {
  std::string out;
  std::size_t at = 0;
  for (int i = 1; at < text.size(); ++i) {
    const std::size_t end = text.find('\n', at);
    out += (i == line ? by : text.substr(at, end - at)) + "\n";
    at = end + 1;
  }
  return out;
}

std::string error_of(const std::string& yaml, const ReadOptions& o = {}) {
  try {
    read_model_string(yaml, "p.yaml", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

/// Expects the error of `yaml` to start with "p.yaml:LINE: KEY: " and to contain `what`.
void expect_error(const std::string& yaml, int line, const std::string& key,
                  const std::string& what, const ReadOptions& o = {}) {
  const std::string msg = error_of(yaml, o);
  EXPECT_EQ(msg.rfind("p.yaml:" + std::to_string(line) + ": " + key + ": ", 0), 0u) << msg;
  EXPECT_NE(msg.find(what), std::string::npos) << "'" << what << "' not in: " << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

/// The tip deflection uz of the only load case, m.
double tip_uz(const ModelFile& f) {
  const SolveReport r = run_analyses(f);
  const nlohmann::json j = nlohmann::json::parse(results_json(r));
  return j["static"]["lc1"]["displacements"]["tip"][2].get<double>();
}

TEST(ReaderParametersTest, ParametricModelIsTheLiteralOne) {
  const ModelFile p = read_model_string(kParam, "p.yaml");
  EXPECT_EQ(p.model.nodes()[*p.model.find_node("tip")].x.x(), 1.2);
  const std::string literal = replace_line(
      replace_line(replace_line(replace_line(kParam, 10, "  tip: [1.2, 0, 0]"), 12,
                                "  sq: {shape: rectangle, b: 0.01, h: 0.01}"),
                   14,
                   "  - {name: beam, nodes: [root, tip], section: sq, material: steel, elements: "
                   "12}"),
      18, "  - {name: lc1, forces: [{node: tip, F: [0, 0, -12]}]}");
  const ModelFile l = read_model_string(literal, "l.yaml");
  ASSERT_EQ(p.model.nodes().size(), l.model.nodes().size());
  for (std::size_t i = 0; i < p.model.nodes().size(); ++i)
    EXPECT_EQ(p.model.nodes()[i].x, l.model.nodes()[i].x);
  EXPECT_EQ(tip_uz(p), tip_uz(l));
  // The closed form w = F L^3 / (3 E I), F = 10 L: 12 N, I = h^4 / 12.
  const double I = std::pow(0.01, 4) / 12.0;
  EXPECT_NEAR(tip_uz(p), -12.0 * std::pow(1.2, 3) / (3 * 210e9 * I), 1e-12);
  ASSERT_EQ(p.parameters.size(), 3u);
  EXPECT_EQ(p.parameters[0], (std::pair<std::string, double>{"L", 1.2}));
  EXPECT_EQ(p.parameters[2], (std::pair<std::string, double>{"n", 12.0}));
}

TEST(ReaderParametersTest, ExampleEqualsCantilever) {
  const ModelFile p = read_model_file(kExamples + "param_cantilever.yaml");
  const ModelFile c = read_model_file(kExamples + "cantilever.yaml");
  nlohmann::json jp = nlohmann::json::parse(results_json(run_analyses(p)));
  nlohmann::json jc = nlohmann::json::parse(results_json(run_analyses(c)));
  EXPECT_EQ(jp["meta"]["parameters"]["L"], 1.0);
  jp.erase("meta");
  jc.erase("meta");
  jp["model"].erase("name");
  jc["model"].erase("name");
  EXPECT_EQ(jp, jc);
}

TEST(ReaderParametersTest, SetFollowsTheClosedForm) {
  // w ~ F L^3 with F = 10 L: doubling L multiplies the deflection by 16.
  const double w1 = tip_uz(read_model_string(kParam, "p.yaml"));
  const double w2 = tip_uz(read_model_string(kParam, "p.yaml", {{{"L", "2.4"}}}));
  EXPECT_NEAR(w2 / w1, 16.0, 1e-9);
  // A --set value is an expression over the parameters; the later --set of a name wins.
  const ModelFile f =
      read_model_string(kParam, "p.yaml", {{{"h", "L/60"}, {"L", "3"}, {"L", "0.6"}}});
  EXPECT_DOUBLE_EQ(f.parameters[1].second, 0.01);
  EXPECT_EQ(f.overrides.size(), 3u);
  // I ~ h^4: h = L/60 = 0.01 at L = 0.6; w ~ L^4 at fixed h.
  EXPECT_NEAR(tip_uz(f) / w1, std::pow(0.5, 4), 1e-9);
}

TEST(ReaderParametersTest, DependencyOrderIsFree) {
  const std::string yaml = replace_line(
      replace_line(replace_line(kParam, 3, "  L: 120*h"), 4, "  h: n/1200"), 5, "  n: 12");
  const ModelFile f = read_model_string(yaml, "p.yaml");
  EXPECT_DOUBLE_EQ(f.parameters[0].second, 1.2);
}

TEST(ReaderParametersTest, ParameterErrors) {
  expect_error(replace_line(kParam, 3, "  L: 1.2*"), 3, "parameters.L",
               "expression '1.2*': Unexpected end of expression");
  expect_error(replace_line(kParam, 3, "  L: 2*hh"), 3, "parameters.L",
               "expression '2*hh': unknown name 'hh' (did you mean 'h'?)");
  expect_error(replace_line(replace_line(kParam, 3, "  L: h*2"), 4, "  h: L/2"), 3, "parameters.L",
               "cycle: L -> h -> L");
  expect_error(replace_line(kParam, 3, "  L: L"), 3, "parameters.L", "cycle: L -> L");
  expect_error(replace_line(kParam, 3, "  L: log(0)"), 3, "parameters.L", "not finite");
  expect_error(replace_line(kParam, 3, "  L: .nan"), 3, "parameters.L", "finite number");
  expect_error(replace_line(kParam, 3, "  L: 0x10"), 3, "parameters.L", "hexadecimal");
  expect_error(replace_line(kParam, 3, "  pi: 3"), 3, "parameters.pi", "built-in");
  expect_error(replace_line(kParam, 3, "  2L: 3"), 3, "parameters.2L", "identifier");
  expect_error(replace_line(kParam, 3, "  L: [1, 2]"), 3, "parameters.L",
               "expected a number or an expression, got a list of 2");
  expect_error(replace_line(kParam, 3, "  h: 1"), 4, "parameters.h", "duplicate parameter");
}

TEST(ReaderParametersTest, UseErrors) {
  // Non-integer where an integer is needed.
  expect_error(replace_line(kParam, 5, "  n: 12.5"), 14, "beams[0].elements",
               "expression 'n': expected an integer, the value is 12.5");
  // A plain non-integer keeps its message.
  expect_error(replace_line(kParam, 14,
                            "  - {name: beam, nodes: [root, tip], section: sq, material: steel, "
                            "elements: 2.5}"),
               14, "beams[0].elements", "expected an integer, got '2.5'");
  expect_error(replace_line(kParam, 10, "  tip: [\"Lx\", 0, 0]"), 10, "nodes.tip[0]",
               "expected a number, got 'Lx': unknown name 'Lx' (did you mean 'L'?)");
  expect_error(replace_line(kParam, 10, "  tip: [\"L*2+\", 0, 0]"), 10, "nodes.tip[0]",
               "expression 'L*2+': Unexpected end of expression");
  expect_error(replace_line(kParam, 10, "  tip: [L/(h-h), 0, 0]"), 10, "nodes.tip[0]",
               "expression 'L/(h-h)': the value is not finite");
  expect_error(replace_line(kParam, 12, "  sq: {shape: rectangle, b: -h, h: h}"), 12,
               "sections.sq.b", "must be positive, got '-h' = -0.01");
}

TEST(ReaderParametersTest, SetErrors) {
  // An unknown name is a command-line error: no line of the file is at fault.
  EXPECT_EQ(error_of(kParam, {{{"Lx", "2"}}})
                .rfind("p.yaml: --set Lx: unknown parameter 'Lx' (did you mean 'L'?)", 0),
            0u)
      << error_of(kParam, {{{"Lx", "2"}}});
  // A bad value comes from the command line: no line of the file, the option as given.
  EXPECT_EQ(error_of(kParam, {{{"L", "2*"}}})
                .rfind("p.yaml: --set L=2*: expression '2*': Unexpected end", 0),
            0u)
      << error_of(kParam, {{{"L", "2*"}}});
  EXPECT_EQ(error_of(kParam, {{{"h", "L/(L-L)"}}})
                .rfind("p.yaml: --set h=L/(L-L): expression 'L/(L-L)': the value is not finite", 0),
            0u);
  EXPECT_EQ(error_of(kParam, {{{"h", "Lx"}}})
                .rfind("p.yaml: --set h=Lx: expected a number, got 'Lx': unknown name 'Lx' (did "
                       "you mean 'L'?)",
                       0),
            0u);
  // A cycle through a --set value names it; an error in the file's own value names its line.
  EXPECT_NE(error_of(kParam, {{{"L", "h*100"}, {"h", "L/100"}}}).find("cycle"), std::string::npos);
  expect_error(replace_line(kParam, 4, "  h: L*"), 4, "parameters.h", "expression 'L*'",
               {{{"L", "2"}}});
  const std::string no_params =
      replace_line(replace_line(replace_line(replace_line(kParam, 2, ""), 3, ""), 4, ""), 5, "");
  EXPECT_NE(error_of(no_params, {{{"L", "1"}}}).find("the file has no parameters"),
            std::string::npos);
  EXPECT_THROW(parse_parameter_override("L"), InputError);
  EXPECT_THROW(parse_parameter_override("=2"), InputError);
  EXPECT_THROW(parse_parameter_override("L="), InputError);
  const ParameterOverride o = parse_parameter_override("h=L/100=x");
  EXPECT_EQ(o.name, "h");
  EXPECT_EQ(o.value, "L/100=x");
}

TEST(ReaderParametersTest, ExpressionsEverywhere) {
  // Integers and numbers of the analysis block, and a family file's parameters, pose, sweep.
  const std::string yaml = replace_line(kParam, 20, "  modal: {modes: n/2}");
  const ModelFile f = read_model_string(yaml, "p.yaml");
  EXPECT_EQ(f.analysis.modal.modes, 6);
  const std::string family =
      "pkmfe: 1\n"
      "family: schonflies_4leg\n"
      "variables:\n"
      "  z0: -0.7\n"
      "parameters:\n"
      "  arm_length: coupler_length/2\n"
      "pose: {position: [0, 0, z0], rotation_z: 10*deg}\n"
      "sweep: {x: [-0.1, 0.1, 0.1], rotation_z: [0, 5*deg]}\n";
  const ModelFile g = read_model_string(family, "f.yaml");
  ASSERT_TRUE(g.family);
  EXPECT_DOUBLE_EQ(g.family->pose.position.z(), -0.7);
  EXPECT_DOUBLE_EQ(g.family->pose.rotation_z(), 10 * std::acos(-1.0) / 180);
  EXPECT_EQ(g.family->sweep.rotations_z.size(), 2u);
  double upper = 0, lower = 0;
  for (const auto& q : g.family->family->parameters()) {
    if (q.name == "arm_length") upper = q.value;
    if (q.name == "coupler_length") lower = q.value;
  }
  EXPECT_DOUBLE_EQ(upper, lower / 2);
  // --set overrides a family parameter the file does not write, and a variable.
  const ModelFile h =
      read_model_string(family, "f.yaml", {{{"coupler_length", "0.72"}, {"z0", "-0.65"}}});
  for (const auto& q : h.family->family->parameters())
    if (q.name == "arm_length") {
      EXPECT_DOUBLE_EQ(q.value, 0.36);
    }
  EXPECT_DOUBLE_EQ(h.family->pose.position.z(), -0.65);
  EXPECT_NE(error_of(family, {{{"coupler_lenght", "1"}}}).find("did you mean 'coupler_length'"),
            std::string::npos);
}

}  // namespace
}  // namespace pkmfe
