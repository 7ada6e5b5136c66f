/// \file model_reader.cpp
/// The facade of the model reader: the YAML parse, the root of the file, and read_model_file /
/// read_model_string. The reader's parts are in
/// detail/reader.hpp.
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/detail/reader.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/input/sha256.hpp>
#include <utility>

namespace pkmfe {

namespace detail {

ModelFile Reader::read(const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    const int line = e.mark.line >= 0 ? e.mark.line + 1 : 1;
    throw InputError(file() + ":" + std::to_string(line) +
                     ": yaml: the nesting is too deep: lists and maps more than " +
                     std::to_string(kMaxYamlDepth) +
                     " levels inside each other (the parser's limit; a model file needs fewer "
                     "than 10)");
  } catch (const YAML::Exception& e) {
    const int line = e.mark.line >= 0 ? e.mark.line + 1 : 1;
    const std::string col =
        e.mark.column >= 0 ? " (column " + std::to_string(e.mark.column + 1) + ")" : "";
    throw InputError(file() + ":" + std::to_string(line) +
                     ": yaml: malformed YAML: " + one_line(e.msg) + col);
  }
  try {
    read_root(root);
  } catch (const YAML::Exception& e) {
    // Backstop: yaml-cpp conversion errors that the checks above did not anticipate.
    const int line = e.mark.line >= 0 ? e.mark.line + 1 : 1;
    throw InputError(file() + ":" + std::to_string(line) + ": yaml: " + one_line(e.msg));
  }
  out_.source = file();
  out_.overrides = options_.set;
  out_.sha256 = sha256_hex(text);
  out_.warnings = std::move(warnings());
  return std::move(out_);
}

void Reader::read_root(const YAML::Node& root) {
  if (!root.IsMap())
    fail(root, "pkmfe",
         "a model file is a map with at least the key 'pkmfe: 1', got " + describe(root));
  const YAML::Node version = root["pkmfe"];
  if (!version.IsDefined())
    fail(root, "pkmfe", "missing required key 'pkmfe' (the format version, 'pkmfe: 1')");
  const long v = integer(version, "pkmfe");
  if (v != 1)
    fail(version, "pkmfe",
         "unsupported format version " + std::to_string(v) + " (this pkmfe reads version 1)");
  if (root["family"].IsDefined()) {
    read_family_file(root);
  } else {
    read_structure_file(root);
  }
}

}  // namespace detail

ModelFile read_model_string(const std::string& yaml, const std::string& name_for_errors) {
  return read_model_string(yaml, name_for_errors, ReadOptions{});
}

ModelFile read_model_string(const std::string& yaml, const std::string& name_for_errors,
                            const ReadOptions& options) {
  detail::Reader reader(name_for_errors, options);
  return reader.read(yaml);
}

ParameterOverride parse_parameter_override(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError("--set: expected NAME=VALUE, got " + detail::quoted_excerpt(text));
  return {text.substr(0, eq), text.substr(eq + 1)};
}

namespace {

[[noreturn]] void too_large(const std::string& path, std::uintmax_t bytes) {
  throw InputError(path + ": " + std::to_string(bytes) + " bytes, larger than the " +
                   std::to_string(kMaxModelFileBytes >> 20) + " MiB (" +
                   std::to_string(kMaxModelFileBytes) + " bytes) limit for model files");
}

/// The bytes of a regular file of at most kMaxModelFileBytes (a file that grows while it is
/// read is cut at the limit and refused).
std::string read_bounded(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::is_directory(st)) throw InputError(path + ": cannot read model file: it is a directory");
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw InputError(path + ": cannot read model file: not a regular file");
  if (fs::is_regular_file(st)) {
    const std::uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > static_cast<std::uintmax_t>(kMaxModelFileBytes)) too_large(path, size);
  }
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(path + ": cannot read model file: " + std::strerror(errno));
  std::string data;
  char buffer[65536];
  std::size_t n = 0;
  while (data.size() <= static_cast<std::size_t>(kMaxModelFileBytes) &&
         (n = std::fread(buffer, 1, sizeof buffer, f)) > 0)
    data.append(buffer, n);
  const bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) throw InputError(path + ": cannot read model file: read error");
  if (data.size() > static_cast<std::size_t>(kMaxModelFileBytes)) too_large(path, data.size());
  return data;
}

}  // namespace

ModelFile read_model_file(const std::string& path) { return read_model_file(path, ReadOptions{}); }

ModelFile read_model_file(const std::string& path, const ReadOptions& options) {
  return read_model_string(read_bounded(path), path, options);
}

}  // namespace pkmfe
