#include <cstdio>
#include <filesystem>
#include <pkmfe/io/output/output.hpp>
#include <pkmfe/io/output/results_csv.hpp>

namespace pkmfe {

namespace {

std::string row6(const Vec6& v) {
  std::string s;
  for (int i = 0; i < 6; ++i) s += "," + format_exact(v(i));
  return s;
}

}  // namespace

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::vector<std::pair<std::string, std::string>> csv_tables(const SolveReport& r) {
  std::vector<std::pair<std::string, std::string>> out;
  if (r.modal) {
    std::string t = "mode,frequency_hz,eigenvalue_rad2_s2\n";
    for (std::size_t k = 0; k < r.modal->frequencies_hz.size(); ++k)
      t += std::to_string(k + 1) + "," + format_exact(r.modal->frequencies_hz[k]) + "," +
           format_exact(k < r.modal->eigenvalues.size() ? r.modal->eigenvalues[k] : 0.0) + "\n";
    out.emplace_back("frequencies.csv", t);
  }
  if (!r.statics.empty()) {
    std::string d = "load_case,kind,name,ux,uy,uz,rx,ry,rz\n";
    std::string re = "load_case,name,Fx,Fy,Fz,Mx,My,Mz\n";
    std::string jt = "load_case,joint,coordinate,value\n";
    for (const auto& c : r.statics) {
      const std::string lc = csv_field(c.name);
      for (const auto& n : c.displacements)
        d += lc + ",node," + csv_field(n.name) + row6(n.value) + "\n";
      for (const auto& b : c.bodies) d += lc + ",body," + csv_field(b.name) + row6(b.value) + "\n";
      for (const auto& x : c.reactions) re += lc + "," + csv_field(x.name) + row6(x.value) + "\n";
      for (const auto& [name, theta] : c.joints)
        for (std::size_t k = 0; k < theta.size(); ++k)
          jt += lc + "," + csv_field(name) + "," + std::to_string(k + 1) + "," +
                format_exact(theta[k]) + "\n";
    }
    out.emplace_back("displacements.csv", d);
    out.emplace_back("reactions.csv", re);
    out.emplace_back("joints.csv", jt);
  }
  return out;
}

std::vector<std::string> write_csv(const SolveReport& report, const std::string& dir) {
  std::vector<std::string> paths;
  for (const auto& [name, text] : csv_tables(report)) {
    const std::string path = (std::filesystem::path(dir) / name).string();
    write_file_atomic(path, text);
    paths.push_back(path);
  }
  return paths;
}

}  // namespace pkmfe
