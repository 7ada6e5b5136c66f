// A consumer of pkmfe::io: reads a model file, runs the analyses it asks for and writes
// results.json, as `pkmfe solve` does.   consumer_io MODEL.yaml OUTDIR
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/output/results_json.hpp>
#include <pkmfe/io/pipelines/solve.hpp>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: consumer_io MODEL.yaml OUTDIR\n");
    return 2;
  }
  try {
    const pkmfe::ModelFile file = pkmfe::read_model_file(argv[1]);
    const pkmfe::SolveReport report = pkmfe::run_analyses(file);
    std::filesystem::create_directories(argv[2]);
    const std::string path = pkmfe::write_results_json(report, argv[2]);
    if (report.statics.empty() || report.statics[0].loaded.empty()) {
      std::fprintf(stderr, "%s: no loaded point in the first load case\n", argv[1]);
      return 1;
    }
    std::printf("io: %s written; %s uz %.6e m\n", path.c_str(),
                report.statics[0].loaded[0].name.c_str(), report.statics[0].loaded[0].value(2));
    return std::ifstream(path).good() ? 0 : 1;
  } catch (const pkmfe::InputError& e) {
    std::fprintf(stderr, "bad input: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "failed: %s\n", e.what());
    return 1;
  }
}
