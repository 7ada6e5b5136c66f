#pragma once
/// \file system.hpp
/// The computational state of a Model: DOF map, exact constraint elimination
/// x = T z, sparsity patterns, element scatter, and the reduced stiffness and mass matrices.
///
/// Full unknowns x: 6 per node, 6 per rigid body (its reference at the centre of mass), m per
/// joint (its free coordinates theta). Constraints C x = 0: supports, fixed bodies, rigid
/// attachments u_P = G_P u_G (Ch.5 eq 7), joints u_a - u_b - H theta = 0 (eqs 1-3), locked joint
/// coordinates. They are eliminated exactly by sparse Gaussian elimination with threshold
/// pivoting and rank detection (redundant rows are detected and dropped), giving x = T z with
/// independent coordinates z; K_z = T' K T and M_z = T' M T are assembled element by element
/// into a pattern computed once. No penalty, no Lagrange multipliers.
///
/// Build once per structure; refill() for new numbers (a new pose, new section properties) with
/// the same topology reuses the DOF map, the pivot sequence, the patterns and the scatter map.
#include <memory>
#include <optional>
#include <pkmfe/elements/beam.hpp>
#include <pkmfe/models/model.hpp>
#include <pkmfe/solver/cholmod_factor.hpp>
#include <string>
#include <utility>
#include <vector>

namespace pkmfe {

namespace detail {
struct SystemImpl;
}

/// exact: constraints eliminated exactly, joint coordinates kept as unknowns (default).
/// seed: Ch.5's reduction on top of it: the joint coordinates (and, where a joint couples two
/// flexible links, the joint node) are condensed out by minimising the strain energy, and the
/// same maps carry the mass (a static, Guyan-type condensation; see solver/seed.cpp).
enum class Formulation { exact, seed };

/// Model-file spelling (analysis.formulation): "exact", "seed".
const char* to_string(Formulation formulation);
/// The Formulation spelled `name` (to_string's inverse); empty for an unknown name.
std::optional<Formulation> parse_formulation(const std::string& name);

/// How a System is built: the formulation, the element models and the elimination's
/// tolerances.
struct SystemOptions {
  Formulation formulation = Formulation::exact;
  MassModel mass = MassModel::consistent;
  BeamTheory beam = BeamTheory::euler_bernoulli;
  /// A constraint row whose largest coefficient after elimination is below this times its
  /// original largest coefficient is redundant (dependent on earlier rows).
  double rank_tolerance = 1e-9;
  /// Threshold partial pivoting: a pivot candidate must be at least this fraction of the row's
  /// largest coefficient (preferring node dofs over body dofs over joint coordinates).
  double pivot_threshold = 0.5;

  /// Throws InputError("<field>: <what is wrong> (got <value>)") for a rank_tolerance outside
  /// (0, 1e-3) or a pivot_threshold outside (0, 1].
  void validate() const;
};

/// What an independent or eliminated unknown is.
struct DofInfo {
  enum class Kind { node, body, joint } kind = Kind::node;
  int index = -1;  ///< node, body or joint index
  int local = 0;   ///< 0..5 for nodes/bodies (ux uy uz rx ry rz), coordinate for joints
};

struct ConstraintSummary {
  int rows = 0;                             ///< constraint equations
  int redundant = 0;                        ///< dependent rows dropped (overconstraint)
  int eliminated = 0;                       ///< = rows - redundant = full dofs - reduced dofs
  std::vector<std::string> redundant_rows;  ///< descriptions of the dropped rows
};

/// One constraint equation sum_k c_k x_k = 0 over the full unknowns x, as written by the
/// System (supports, fixed bodies, locked joint coordinates, rigid attachments, joints). Its
/// Lagrange multiplier is the constraint force along the row: a support or fixed-body reaction
/// component (N or N m, global axes), or a joint wrench component in the joint's own frame.
struct ConstraintRow {
  enum class Kind { support, fixed_body, locked, attachment, joint } kind = Kind::support;
  int owner = -1;    ///< support entry, body, joint or node index
  int local = 0;     ///< dof (0..5: ux uy uz rx ry rz) or joint coordinate or joint row (t1..r3)
  std::string what;  ///< e.g. "support of node p1 uz"
  std::vector<std::pair<int, double>> terms;  ///< (full index in x, coefficient c_k)
  bool independent = true;                    ///< false: redundant (dropped by the elimination)
};

class System {
 public:
  /// Builds the DOF map, eliminates the constraints, computes the patterns and fills K and M.
  /// Throws InputError for a model that is invalid (Model::validate()).
  explicit System(const Model& model, const SystemOptions& options = {});
  ~System();
  System(System&&) noexcept;
  System& operator=(System&&) noexcept;

  /// New numeric values for a model of the same structure (same nodes, elements, joints and
  /// supports, possibly at other positions, axes and properties). Throws InputError if the
  /// structure differs. Element matrices and the reduced scatter allocate nothing.
  void refill(const Model& model);

  const SystemOptions& options() const;
  int full_dofs() const;
  int reduced_dofs() const;
  const ConstraintSummary& constraints() const;

  /// Reduced stiffness and mass (full symmetric storage) and x = T z, of the formulation in
  /// options() (exact, or seed: the exact ones condensed).
  const SparseMat& K() const;
  const SparseMat& M() const;
  const SparseMat& T() const;  ///< full_dofs x reduced_dofs
  /// Unreduced stiffness and mass over x (assembled on demand, for checks and reactions).
  SparseMat K_full() const;
  SparseMat M_full() const;

  /// Index in x of dof d (0..5) of a node or body, and of coordinate k of joint j.
  int dof(const DofOwner& owner, int d) const;
  int joint_dof(int joint, int k) const;
  int joint_dof_count(int joint) const;
  const DofInfo& dof_info(int full_index) const;
  /// "node p1 uz", "body platform rx", "joint hinge rot1".
  std::string describe(int full_index) const;
  /// describe() of the full unknown behind reduced unknown j (0 <= j < reduced_dofs(), K()'s
  /// numbering, e.g. a CholmodFactor's failed_dof()); "" when j is out of range.
  std::string describe_reduced(int j) const;

  /// Full load vector f (over x) of a load case: point loads plus gravity M_full g.
  VecX load_vector(const LoadCase& load_case) const;
  /// Reduced load vector T' f.
  VecX reduce(const VecX& f_full) const;
  /// Full displacement x = T z.
  VecX expand(const VecX& z) const;

  /// Static response x (full unknowns) to full load vectors (columns of F), on the cached
  /// factorisation of K (which must be usable: see solve_static). For the seed formulation it
  /// adds the response of the condensed coordinates to their own loads, so that statics are
  /// exact in both formulations.
  MatX static_response(const MatX& F_full);

  /// Cached CHOLMOD factorisation of K (analysed once, factorised after each refill when
  /// asked). Returns nullptr-equivalent state through ok() == false if K is not positive
  /// definite.
  CholmodFactor& stiffness_factor();
  /// A-posteriori estimate of the relative forward error of solves with stiffness_factor():
  /// ||K \ (K v) - v|| / ||v|| for a fixed pseudo-random v (one extra solve, computed once per
  /// factorisation). +inf when K cannot be factorised. Above about 1e-6 the results computed
  /// with this factor are unreliable (ill_conditioned).
  double stiffness_solve_error();
  /// The likely cause of an ill-conditioned K, for messages: "beam 'arm' (member length /
  /// shortest element length 1e+04, ...)"; empty for a model without beams.
  const std::string& conditioning_hint() const;
  /// Workspace factorisation of K - sigma M kept across modal solves (symbolic reuse).
  CholmodFactor& shifted_factor();

  /// The model last built or refilled from. The System keeps a pointer to it: the model must
  /// outlive the System (or the next refill()).
  const Model& model() const;

  /// Numerical warnings found while building (e.g. a member cut into so many elements that the
  /// stiffness is ill-conditioned), one sentence each.
  const std::vector<std::string>& warnings() const;

  /// Number of times refill() had to redo the symbolic work (pivots or pattern changed).
  int rebuilds() const;

  // ---- The exact elimination, whatever the formulation --------------------------------------

  /// Number of independent unknowns z of the exact elimination x = T_exact z (full_dofs minus
  /// the independent constraint rows). Equals reduced_dofs() in the exact formulation; larger in
  /// the seed formulation, whose condensed coordinates it still counts.
  int exact_dofs() const;
  /// The exact elimination x = T_exact z (full_dofs x exact_dofs), whatever the formulation
  /// (T() is T_exact Psi in the seed formulation).
  const SparseMat& exact_T() const;
  /// Full index in x of exact independent unknown j (0 <= j < exact_dofs()); the unknowns z are
  /// the masters of the elimination, numbered in increasing full index. Linear in full_dofs.
  int full_index_of_exact(int j) const;
  /// Unit-stiffness Gram matrix over the exact unknowns z (exact_dofs x exact_dofs, full
  /// symmetric storage, K's exact pattern), assembled on demand: each stiffness block
  /// contributes T' B'B T with B'B of unit scale and the null space of the element stiffness
  /// (for a beam, its relative deformation over its whole member's length). Its null space is
  /// the mobility of the structure.
  SparseMat gram_matrix() const;
  /// Every constraint row C x = 0 as written (before elimination), in the order supports,
  /// fixed bodies, locked coordinates, attachments, joints; each marked independent or
  /// redundant, with its coefficients at the current pose. The independent rows have full row
  /// rank: their multipliers are the constraint forces (C' lambda = K_full x - f).
  const std::vector<ConstraintRow>& constraint_rows() const;

 private:
  using Impl = detail::SystemImpl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pkmfe
