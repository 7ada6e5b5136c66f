#include <algorithm>
#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/elements/section.hpp>
#include <sstream>

namespace pkmfe {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Poisson's ratio used in Cowper's shear coefficients (steel/aluminium-like; the coefficients
/// vary by a few per cent over 0.25 <= nu <= 0.35).
constexpr double kCowperNu = 0.3;

void require_positive(double value, const char* what, const std::string& context) {
  if (value > 0.0 && std::isfinite(value)) return;
  std::ostringstream os;
  os << (context.empty() ? std::string("section") : context) << ": " << what
     << " must be positive and finite (got " << value << ")";
  throw InputError(os.str());
}

void require_non_negative(double value, const char* what, const std::string& context) {
  if (value >= 0.0 && std::isfinite(value)) return;
  std::ostringstream os;
  os << (context.empty() ? std::string("section") : context) << ": " << what
     << " must be non-negative and finite (got " << value << ")";
  throw InputError(os.str());
}

/// Cowper's shear coefficient of a hollow circle with m = d_inner / d_outer (G. R. Cowper,
/// "The shear coefficient in Timoshenko's beam theory", J. Appl. Mech. 33(2), 1966, 335-340,
/// Table 1): k = 6 (1 + nu) (1 + m^2)^2 / ((7 + 6 nu) (1 + m^2)^2 + (20 + 12 nu) m^2).
/// m = 0 gives the solid circle, k = 6 (1 + nu) / (7 + 6 nu).
double cowper_hollow_circle(double m) {
  const double nu = kCowperNu;
  const double m2 = m * m;
  const double p = (1.0 + m2) * (1.0 + m2);
  return 6.0 * (1.0 + nu) * p / ((7.0 + 6.0 * nu) * p + (20.0 + 12.0 * nu) * m2);
}

/// Saint-Venant torsional constant of a solid rectangle with sides a >= c (Timoshenko & Goodier,
/// Theory of Elasticity, 3rd ed., 1970, ch. 10, torsion of rectangular bars; written for the
/// full side lengths):
///   J = (a c^3 / 3) [1 - (192 / pi^5) (c / a) sum_{n = 1,3,5,...} tanh(n pi a / (2 c)) / n^5].
/// Summed until a term is below 1e-15 of the sum; the neglected tail (< n term / 8 for terms
/// ~ 1/n^5) is then below 1e-12 relative.
double rectangle_torsion_constant(double b, double h) {
  const double a = std::max(b, h);
  const double c = std::min(b, h);
  double sum = 0.0;
  for (int n = 1; n < 100000; n += 2) {
    const double dn = static_cast<double>(n);
    const double term = std::tanh(dn * kPi * a / (2.0 * c)) / (dn * dn * dn * dn * dn);
    sum += term;
    if (term < 1e-15 * sum) break;
  }
  return a * c * c * c / 3.0 * (1.0 - 192.0 / std::pow(kPi, 5) * (c / a) * sum);
}

}  // namespace

/// Solid circle: A = pi d^2 / 4, Iy = Iz = pi d^4 / 64, J = Ip = pi d^4 / 32; shear areas
/// k A with Cowper's k = 6 (1 + nu) / (7 + 6 nu) (Cowper 1966, Table 1; nu = 0.3 -> 0.8857).
Section Section::circle(double d) {
  require_positive(d, "circle diameter", "section");
  Section s;
  s.A = kPi * d * d / 4.0;
  s.Iy = s.Iz = kPi * d * d * d * d / 64.0;
  s.J = kPi * d * d * d * d / 32.0;
  s.Asy = s.Asz = cowper_hollow_circle(0.0) * s.A;
  return s;
}

/// Circular tube, outer diameter d, wall t, inner diameter di = d - 2 t: A = pi (d^2 - di^2) / 4,
/// Iy = Iz = pi (d^4 - di^4) / 64, J = pi (d^4 - di^4) / 32; shear areas k A with Cowper's hollow
/// circle coefficient at m = di / d (Cowper 1966, Table 1). t = d / 2 is the solid circle.
Section Section::tube(double d, double t) {
  require_positive(d, "tube outer diameter", "section");
  if (!(t > 0.0 && t <= 0.5 * d)) {
    std::ostringstream os;
    os << "section: tube wall thickness must satisfy 0 < t <= d/2 (got t = " << t << ", d = " << d
       << ")";
    throw InputError(os.str());
  }
  const double di = std::max(0.0, d - 2.0 * t);
  const double d4 = d * d * d * d - di * di * di * di;
  Section s;
  s.A = kPi * (d * d - di * di) / 4.0;
  s.Iy = s.Iz = kPi * d4 / 64.0;
  s.J = kPi * d4 / 32.0;
  s.Asy = s.Asz = cowper_hollow_circle(di / d) * s.A;
  return s;
}

/// Solid rectangle, b along local y, h along local z: A = b h, Iy = b h^3 / 12, Iz = h b^3 / 12,
/// J from the Saint-Venant series (rectangle_torsion_constant), shear areas k A with Cowper's
/// k = 10 (1 + nu) / (12 + 11 nu) (Cowper 1966, Table 1; nu = 0.3 -> 0.8497).
Section Section::rectangle(double b, double h) {
  require_positive(b, "rectangle width b", "section");
  require_positive(h, "rectangle height h", "section");
  const double nu = kCowperNu;
  Section s;
  s.A = b * h;
  s.Iy = b * h * h * h / 12.0;
  s.Iz = h * b * b * b / 12.0;
  s.J = rectangle_torsion_constant(b, h);
  s.Asy = s.Asz = 10.0 * (1.0 + nu) / (12.0 + 11.0 * nu) * s.A;
  return s;
}

void Section::validate(const std::string& context) const {
  require_positive(A, "A", context);
  require_positive(Iy, "Iy", context);
  require_positive(Iz, "Iz", context);
  require_positive(J, "J", context);
  require_non_negative(Asy, "Asy", context);
  require_non_negative(Asz, "Asz", context);
}

}  // namespace pkmfe
