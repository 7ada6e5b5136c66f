// libFuzzer target of the model-file reader (io/input/model_reader.hpp): CMake target
// pkmfe_model_reader_fuzz, built by .ci/fuzz.sh in the sanitized clang++ build of
// .ci/clang-build.sh (-fsanitize=fuzzer,address,undefined,float-cast-overflow
// -fno-sanitize-recover=all) and run there.
//
// Properties checked beyond "no crash, hang, leak or undefined behaviour":
// - the reader throws nothing but pkmfe::InputError (anything else escapes and is reported);
// - every error message is one line starting with "fuzz.yaml:LINE: ".
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 65536) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const pkmfe::ModelFile f = pkmfe::read_model_string(text, "fuzz.yaml");
    if (f.sha256.size() != 64) std::abort();
  } catch (const pkmfe::InputError& e) {
    const char* msg = e.what();
    if (std::strchr(msg, '\n') != nullptr) std::abort();
    if (std::strncmp(msg, "fuzz.yaml:", 10) != 0) std::abort();
    const char* p = msg + 10;
    if (*p < '1' || *p > '9') std::abort();  // a 1-based line number
  }
  return 0;
}
