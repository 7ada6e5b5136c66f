#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/output/output.hpp>
#include <pkmfe/optimize/checkpoint.hpp>

namespace pkmfe {

namespace {

using nlohmann::json;

/// What a resumed run must share with the stopped one.
json identity(const ModelFile& file, const OptimizeSpec& spec) {
  json id;
  id["input_sha256"] = file.sha256;
  id["overrides"] = json::array();
  for (const auto& o : file.overrides) id["overrides"].push_back(o.name + "=" + o.value);
  const AlgorithmSpec& a = spec.algorithm;
  id["algorithm"] = {{"name", a.name},
                     {"population", a.population},
                     {"generations", a.generations},
                     {"seed", a.seed},
                     {"penalty", a.penalty}};
  for (const auto& v : spec.variables)
    id["variables"].push_back(v.discrete() ? json{v.name, v.values} : json{v.name, v.min, v.max});
  for (const auto& o : spec.objectives) id["objectives"].push_back({o.quantity, o.maximize});
  id["constraints"] = json::array();
  for (const auto& c : spec.constraints)
    id["constraints"].push_back({c.quantity, c.lower, c.bound});
  return id;
}

double number_or_nan(const json& j) {
  return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

std::string checkpoint_path(const std::string& dir) {
  return (std::filesystem::path(dir) / "optimize.checkpoint.json").string();
}

void write_checkpoint(const std::string& path, const ModelFile& file, const OptimizeSpec& spec,
                      const std::vector<DesignEvaluation>& history) {
  json j;
  j["identity"] = identity(file, spec);
  j["evaluations"] = json::array();
  for (const auto& e : history) {
    json q = json::object();
    for (const auto& [name, v] : e.quantities) q[name] = v;
    j["evaluations"].push_back({{"x", e.x},
                                {"status", to_string(e.status)},
                                {"message", e.message},
                                {"quantities", q},
                                {"violations", e.violations},
                                {"feasible", e.feasible}});
  }
  write_file_atomic(path, j.dump() + "\n");
}

std::vector<DesignEvaluation> read_checkpoint(const std::string& path, const ModelFile& file,
                                              const OptimizeSpec& spec) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the checkpoint");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(path + ": not a checkpoint of pkmfe optimize (" + e.what() + ")");
  }
  const json want = identity(file, spec);
  if (!j.contains("identity") || !j.contains("evaluations"))
    throw InputError(path + ": not a checkpoint of pkmfe optimize");
  for (const auto& [key, value] : want.items())
    if (!j["identity"].contains(key) || j["identity"][key] != value)
      throw InputError(path + ": the checkpoint was made for another " +
                       (key == "input_sha256" ? std::string("input file")
                        : key == "overrides"  ? std::string("set of --set options")
                                              : "optimize block (" + key + " differs)") +
                       "; remove it or run without --resume");
  std::vector<DesignEvaluation> out;
  try {
    for (const auto& r : j["evaluations"]) {
      DesignEvaluation e;
      e.x = r.at("x").get<std::vector<double>>();
      const auto st = parse_status(r.at("status").get<std::string>());
      e.status = st ? *st : Status::failed;
      e.message = r.at("message").get<std::string>();
      for (const auto& [name, v] : r.at("quantities").items())
        e.quantities[name] = number_or_nan(v);
      for (const auto& v : r.at("violations")) e.violations.push_back(number_or_nan(v));
      e.feasible = r.at("feasible").get<bool>();
      out.push_back(std::move(e));
    }
  } catch (const json::exception& e) {
    throw InputError(path + ": damaged checkpoint (" + e.what() + ")");
  }
  return out;
}

}  // namespace pkmfe
