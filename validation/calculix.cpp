/// \file calculix.cpp
/// CalculiX deck generator, runner and .dat parser (see calculix.hpp).
#include "calculix.hpp"

#include <stdlib.h>  // mkdtemp
#include <unistd.h>  // access

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "elements/beam.hpp"
#include "elements/error.hpp"

namespace pkmfe::validation {

namespace fs = std::filesystem;

std::optional<std::string> find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / program;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate.string();
  }
  return std::nullopt;
}

std::string calculix_frequency_deck(const Model& model,
                                    const std::map<std::string, RectangleDims>& sections,
                                    int modes) {
  if (!model.joints().empty() || !model.bodies().empty() || !model.springs().empty() ||
      !model.point_masses().empty())
    throw InputError("calculix deck: only frames of beams and supports are translated");
  if (modes < 1) throw InputError("calculix deck: modes must be positive");
  std::ostringstream os;
  os << std::setprecision(15);
  os << "*HEADING\npkmfe validation: " << model.name << " (generated)\n";
  os << "*NODE, NSET=NALL\n";
  for (std::size_t i = 0; i < model.nodes().size(); ++i) {
    const Vec3& x = model.nodes()[i].x;
    os << i + 1 << ", " << x.x() << ", " << x.y() << ", " << x.z() << "\n";
  }

  // One element set, material and section per member, in order of first appearance.
  std::vector<std::string> members;
  std::map<std::string, int> member_index;
  for (const BeamElement& e : model.beams())
    if (member_index.emplace(e.member, static_cast<int>(members.size())).second)
      members.push_back(e.member);
  for (std::size_t k = 0; k < members.size(); ++k) {
    os << "*ELEMENT, TYPE=B31, ELSET=M" << k + 1 << "\n";
    for (std::size_t i = 0; i < model.beams().size(); ++i) {
      const BeamElement& e = model.beams()[i];
      if (e.member == members[k])
        os << i + 1 << ", " << e.node_a + 1 << ", " << e.node_b + 1 << "\n";
    }
  }
  for (std::size_t k = 0; k < members.size(); ++k) {
    const auto dims = sections.find(members[k]);
    if (dims == sections.end())
      throw InputError("calculix deck: no rectangle given for member '" + members[k] + "'");
    // The first element of the member gives its material and orientation (a member is straight
    // and uniform).
    const BeamElement* first = nullptr;
    for (const BeamElement& e : model.beams())
      if (e.member == members[k]) {
        first = &e;
        break;
      }
    const Material& mat = first->material;
    const double nu = mat.E / (2.0 * mat.G) - 1.0;
    os << "*MATERIAL, NAME=MAT" << k + 1 << "\n*ELASTIC\n"
       << mat.E << ", " << nu << "\n*DENSITY\n"
       << mat.rho << "\n";
    const Mat3 R = beam_frame(model.nodes()[first->node_a].x, model.nodes()[first->node_b].x,
                              first->orientation);
    const Vec3 y = R.row(1).transpose();  // ccx's section 1-direction
    os << "*BEAM SECTION, ELSET=M" << k + 1 << ", MATERIAL=MAT" << k + 1 << ", SECTION=RECT\n"
       << dims->second.b << ", " << dims->second.h << "\n"
       << y.x() << ", " << y.y() << ", " << y.z() << "\n";
  }
  os << "*BOUNDARY\n";
  for (const Support& s : model.supports())
    for (int d = 0; d < 6; ++d)
      if (s.fixed[d]) os << s.node + 1 << ", " << d + 1 << ", " << d + 1 << "\n";
  os << "*STEP\n*FREQUENCY\n" << modes << "\n*END STEP\n";
  return os.str();
}

std::vector<double> parse_calculix_frequencies(const std::string& dat) {
  std::vector<double> hz;
  const std::string marker = "E I G E N V A L U E   O U T P U T";
  const std::size_t start = dat.find(marker);
  if (start == std::string::npos) return hz;
  std::istringstream in(dat.substr(start + marker.size()));
  std::string line;
  bool in_table = false;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    int mode = 0;
    double eigenvalue = 0.0, rad = 0.0, cycles = 0.0, imaginary = 0.0;
    if (ls >> mode >> eigenvalue >> rad >> cycles >> imaginary) {
      if (mode != static_cast<int>(hz.size()) + 1) break;
      hz.push_back(cycles);
      in_table = true;
    } else if (in_table) {
      break;  // the first non-numeric line after the table ends it
    }
  }
  return hz;
}

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string tail(const std::string& s, std::size_t n) {
  return s.size() <= n ? s : "..." + s.substr(s.size() - n);
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

CalculixRun run_calculix(const std::string& ccx, const std::string& deck) {
  CalculixRun run;
  std::string templ = (fs::temp_directory_path() / "pkmfe_ccx_XXXXXX").string();
  if (!::mkdtemp(templ.data())) {
    run.message = "cannot create a temporary directory";
    return run;
  }
  const fs::path dir(templ);
  {
    std::ofstream out(dir / "frame.inp");
    out << deck;
  }
  const std::string cd = "cd " + shell_quote(dir.string()) + " && ";
  const std::string env = "OMP_NUM_THREADS=1 CCX_NPROC_EQUATION_SOLVER=1 ";
  // ccx -v prints "This is Version 2.20".
  const int version_status =
      std::system((cd + shell_quote(ccx) + " -v > version.txt 2>&1").c_str());
  (void)version_status;  // the version is informative only
  {
    const std::string v = read_text(dir / "version.txt");
    const std::size_t p = v.find("Version");
    if (p != std::string::npos) {
      std::istringstream vs(v.substr(p + 7));
      vs >> run.version;
    }
  }
  const int status =
      std::system((cd + env + shell_quote(ccx) + " -i frame > ccx.log 2>&1").c_str());
  const std::string log = read_text(dir / "ccx.log");
  run.frequencies_hz = parse_calculix_frequencies(read_text(dir / "frame.dat"));
  if (status != 0 || run.frequencies_hz.empty() || log.find("*ERROR") != std::string::npos) {
    run.message = "ccx failed (status " + std::to_string(status) + "): " + tail(log, 1500);
  } else {
    run.ok = true;
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return run;
}

}  // namespace pkmfe::validation
