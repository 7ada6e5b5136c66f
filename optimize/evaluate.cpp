#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/pipelines/solve.hpp>
#include <pkmfe/models/kinematic_indices.hpp>
#include <pkmfe/optimize/evaluate.hpp>
#include <pkmfe/studies/sweep.hpp>
#include <pkmfe/studies/sweep_kinematics.hpp>

namespace pkmfe {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// K of a quantity "fK" (0 when it is not one).
int frequency_index(const std::string& q) {
  if (q.size() < 2 || q[0] != 'f' || q.find_first_not_of("0123456789", 1) != std::string::npos)
    return 0;
  return std::atoi(q.c_str() + 1);
}

bool is_kinematic(const std::string& q) {
  for (const auto& f : kinematic_measure_fields())
    if (q == f.name) return true;
  return false;
}

bool is_sweep_only(const std::string& q) {
  return q == "omega_1" || q == "omega_k" || q == "gdi" || q == "dexterity_uniformity" ||
         q == "workspace_volume" || q == "reachable_fraction";
}

/// Why `file` does not compute `q` ("" when it does).
std::string missing_reason(const std::string& q, const ModelFile& file) {
  const bool sweep = file.family && file.family->has_sweep;
  const AnalysisSettings& a = file.analysis;
  const int modes = sweep ? (a.run_modal ? a.modal.modes : 3) : (a.run_modal ? a.modal.modes : 0);
  if (const int k = frequency_index(q); k > 0) {
    if (modes == 0) return "needs analysis.modal (or a sweep grid)";
    if (k > modes)
      return "needs at least " + std::to_string(k) + " modes (analysis.modal.modes is " +
             std::to_string(modes) + ")";
    return "";
  }
  if (q == "k_min" && !sweep && !a.run_cartesian)
    return "needs analysis.cartesian_stiffness (or a sweep grid)";
  if (is_sweep_only(q) && !sweep) return "is a global index of a sweep: needs a 'sweep' grid";
  if (q == "workspace_volume")
    if (const std::string why = sweep_rotation_problem(file.family->sweep); !why.empty())
      return "needs a step of the rotation: " + why;
  if (is_kinematic(q) && !file.family)
    return "is a kinematic index: needs a family or mechanism file";
  return "";
}

/// The quantities of a single-pose design from its solve report.
void pose_quantities(const SolveReport& rep, const std::vector<std::string>& names,
                     DesignEvaluation& e) {
  for (const auto& q : names) {
    double v = kNaN;
    if (const int k = frequency_index(q); k > 0) {
      if (rep.modal && static_cast<int>(rep.modal->frequencies_hz.size()) >= k)
        v = rep.modal->frequencies_hz[k - 1];
    } else if (q == "k_min" && rep.cartesian) {
      const Mat3 ktt = rep.cartesian->K.topLeftCorner<3, 3>();
      v = Eigen::SelfAdjointEigenSolver<Mat3>(0.5 * (ktt + ktt.transpose()), Eigen::EigenvaluesOnly)
              .eigenvalues()(0);
    } else if (is_kinematic(q) && rep.kinematics && rep.kinematics->ok()) {
      for (const auto& f : kinematic_measure_fields())
        if (q == f.name) v = rep.kinematics->measures.*f.value;
    }
    if (q != "mass") e.quantities[q] = v;
  }
}

/// The quantities of a sweep design: worst pose (f, k_min, local kinematic indices) and the
/// global indices.
void sweep_quantities(const SweepResult& r, const std::vector<std::string>& names,
                      DesignEvaluation& e) {
  const SweepKinematicSummary ks = sweep_kinematic_summary(r);
  for (const auto& q : names) {
    double v = kNaN;
    if (const int k = frequency_index(q); k > 0) {
      for (const auto& p : r.points)
        if (p.valid() && p.frequencies_hz.size() >= k)
          v = std::isnan(v) ? p.frequencies_hz(k - 1) : std::min(v, p.frequencies_hz(k - 1));
    } else if (q == "k_min") {
      for (const auto& p : r.points)
        if (p.valid() && !std::isnan(p.kmin)) v = std::isnan(v) ? p.kmin : std::min(v, p.kmin);
    } else if (q == "omega_1") {
      v = global_index_f1(r);
    } else if (q == "omega_k") {
      v = global_index_kmin(r);
    } else if (q == "gdi") {
      v = ks.gdi;
    } else if (q == "dexterity_uniformity") {
      v = ks.uniformity;
    } else if (q == "workspace_volume") {
      v = r.reachable * sweep_cell_measure(r.grid);
    } else if (q == "reachable_fraction") {
      v = static_cast<double>(r.reachable) / r.grid.size();
    } else {
      for (const auto& s : ks.indices)
        if (s.name == q) v = s.worst;
    }
    if (q != "mass") e.quantities[q] = v;
  }
}

/// The weighted-sum objectives' values sum_i w_i Q_i from their terms' quantities and weights
/// (a weight parameter's value in the design's file `f`; NaN when a term is missing).
void weighted_sums(const OptimizeSpec& spec, const ModelFile& f, DesignEvaluation& e) {
  for (const auto& o : spec.objectives) {
    if (o.terms.empty()) continue;
    double v = 0.0;
    for (const auto& t : o.terms) {
      double w = t.weight;
      if (!t.weight_parameter.empty()) {
        const auto p = std::find_if(f.parameters.begin(), f.parameters.end(),
                                    [&](const auto& q) { return q.first == t.weight_parameter; });
        w = p == f.parameters.end() ? kNaN : p->second;
      }
      const auto it = e.quantities.find(t.quantity);
      v += w * (it == e.quantities.end() ? kNaN : it->second);
    }
    e.quantities[o.quantity] = v;
  }
}

/// The constraints' violations and feasibility of an analysed design.
void judge(const OptimizeSpec& spec, DesignEvaluation& e) {
  e.violations.clear();
  e.feasible = e.ok();
  for (const auto& c : spec.constraints) {
    const auto it = e.quantities.find(c.quantity);
    const double v = it == e.quantities.end() ? kNaN : it->second;
    const double scale = c.bound != 0.0 ? std::abs(c.bound) : 1.0;
    const double g = c.lower ? (c.bound - v) / scale : (v - c.bound) / scale;
    const double viol = e.ok() && std::isfinite(g) ? std::max(0.0, g) : 1.0;
    e.violations.push_back(viol);
    if (viol > 0.0) e.feasible = false;
  }
}

}  // namespace

SweepGrid refined_grid(const SweepGrid& grid, int k) {
  if (k <= 1) return grid;
  SweepGrid g = grid;
  for (SweepRange* r : {&g.x, &g.y, &g.z})
    if (r->count() > 1) r->step /= k;
  std::vector<double> rz;
  for (std::size_t i = 0; i < grid.rotations_z.size(); ++i) {
    rz.push_back(grid.rotations_z[i]);
    if (i + 1 == grid.rotations_z.size()) break;
    const double a = grid.rotations_z[i], b = grid.rotations_z[i + 1];
    for (int j = 1; j < k; ++j) rz.push_back(a + (b - a) * j / k);
  }
  g.rotations_z = rz;
  return g;
}

double sweep_cell_measure(const SweepGrid& grid) {
  double w = grid.cell_volume(0);
  if (grid.nr() > 1) w *= (grid.rotations_z.back() - grid.rotations_z.front()) / (grid.nr() - 1);
  return w;
}

std::string sweep_cell_unit(const SweepGrid& grid) {
  int lengths = 0;
  for (const SweepRange* r : {&grid.x, &grid.y, &grid.z})
    if (r->count() > 1) ++lengths;
  std::string u = lengths == 0 ? "" : lengths == 1 ? "m" : "m^" + std::to_string(lengths);
  if (grid.nr() > 1) u += u.empty() ? "rad" : " rad";
  return u.empty() ? "-" : u;
}

std::string sweep_rotation_problem(const SweepGrid& grid) {
  const std::vector<double>& r = grid.rotations_z;
  if (r.size() < 2) return "";
  const double step = (r.back() - r.front()) / (r.size() - 1);
  char text[256];
  for (std::size_t k = 1; k < r.size(); ++k)
    if (!(std::abs(r[k] - r[k - 1] - step) <= 1e-9 * std::abs(r.back() - r.front())) ||
        !(step > 0.0)) {
      std::snprintf(text, sizeof text,
                    "sweep.rotation_z must be evenly spaced and increasing (values %zu and %zu "
                    "are %.6g rad apart, the mean step is %.6g rad)",
                    k - 1, k, r[k] - r[k - 1], step);
      return text;
    }
  return "";
}

double model_mass(const Model& model) {
  double m = 0.0;
  for (const auto& b : model.beams()) {
    const double len = (model.nodes()[b.node_b].x - model.nodes()[b.node_a].x).norm();
    m += b.material.rho * b.section.A * len;
  }
  for (const auto& b : model.bodies())
    if (!b.fixed) m += b.mass;
  for (const auto& p : model.point_masses()) m += p.m;
  for (const auto& j : model.joints()) m += j.mass_a.m + j.mass_b.m;
  return m;
}

DesignEvaluator::DesignEvaluator(std::string yaml, std::string source, const ModelFile& file,
                                 OptimizeSpec spec)
    : yaml_(std::move(yaml)), source_(std::move(source)), spec_(std::move(spec)) {
  for (const auto& o : file.overrides) base_set_.emplace_back(o.name, o.value);
  sweep_ = file.family && file.family->has_sweep;
  auto add = [&](const std::string& q, const std::string& where) {
    if (const std::string why = missing_reason(q, file); !why.empty())
      throw InputError(where + ": '" + q + "' " + why + ": the file's analyses do not compute it");
    if (std::find(names_.begin(), names_.end(), q) == names_.end()) names_.push_back(q);
  };
  for (const auto& o : spec_.objectives) {
    if (o.terms.empty()) add(o.quantity, o.where);
    for (const auto& t : o.terms) add(t.quantity, o.where + "." + t.quantity);
  }
  for (const auto& c : spec_.constraints) add(c.quantity, c.where);
  for (const auto& o : spec_.objectives)
    if (!o.terms.empty() && std::find(names_.begin(), names_.end(), o.quantity) == names_.end())
      names_.push_back(o.quantity);
}

DesignEvaluation DesignEvaluator::evaluate(const std::vector<double>& x, int sweep_threads,
                                           int refine) const {
  DesignEvaluation e;
  e.x = x;
  ReadOptions read;
  for (const auto& [n, v] : base_set_) read.set.push_back({n, v});
  for (std::size_t i = 0; i < x.size() && i < spec_.variables.size(); ++i) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", x[i]);
    read.set.push_back({spec_.variables[i].name, text});
  }
  try {
    const ModelFile f = read_model_string(yaml_, source_, read);
    e.quantities["mass"] = model_mass(f.model);
    if (sweep_) {
      SweepOptions so;
      so.threads = std::max(1, sweep_threads);
      so.modes = f.analysis.run_modal ? f.analysis.modal.modes : 3;
      so.shift = f.analysis.modal.shift;  // analysis.modal.shift, as `pkmfe sweep`
      so.reuse_stiffness_factor = f.analysis.modal.reuse_stiffness_factor;
      so.system = f.analysis.system;
      const SweepGrid grid = refined_grid(f.family->sweep, refine);
      const SweepResult r = run_sweep(*f.family->family, grid, so);
      if (r.failed > 0 || r.reachable == 0)
        throw NumericalError(r.reachable == 0 ? "no pose of the sweep grid is reachable"
                                              : std::to_string(r.failed) +
                                                    " reachable poses could not be analysed");
      sweep_quantities(r, names_, e);
    } else {
      pose_quantities(run_analyses(f), names_, e);
    }
    weighted_sums(spec_, f, e);
    e.status = Status::ok;
    for (const auto& [q, v] : e.quantities)
      if (!std::isfinite(v)) {
        e.status = Status::failed;
        e.message = q + " is not defined for this design";
      }
  } catch (const ResultError& err) {
    e.status = err.status();
    e.message = err.what();
  } catch (const InputError& err) {
    e.status = Status::invalid_input;
    e.message = err.what();
  } catch (const std::exception& err) {
    e.status = Status::failed;
    e.message = err.what();
  }
  judge(spec_, e);
  return e;
}

}  // namespace pkmfe
