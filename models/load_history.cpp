/// \file load_history.cpp
/// Load histories: evaluation, validation, breakpoints and descriptions (see load_history.hpp).
#include <algorithm>
#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/load_history.hpp>
#include <sstream>

namespace pkmfe {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

LoadHistory LoadHistory::make_constant() {
  LoadHistory h;
  h.kind = Kind::constant;
  return h;
}
LoadHistory LoadHistory::make_step(double t0) {
  LoadHistory h;
  h.kind = Kind::step;
  h.t0 = t0;
  return h;
}
LoadHistory LoadHistory::make_ramp(double duration, double t0) {
  LoadHistory h;
  h.kind = Kind::ramp;
  h.duration = duration;
  h.t0 = t0;
  return h;
}
LoadHistory LoadHistory::make_harmonic(double frequency_hz, double phase, double t0) {
  LoadHistory h;
  h.kind = Kind::harmonic;
  h.frequency_hz = frequency_hz;
  h.phase = phase;
  h.t0 = t0;
  return h;
}
LoadHistory LoadHistory::make_impulse(double duration, double t0) {
  LoadHistory h;
  h.kind = Kind::impulse;
  h.duration = duration;
  h.t0 = t0;
  return h;
}
LoadHistory LoadHistory::make_table(std::vector<double> t, std::vector<double> g,
                                    std::string source) {
  LoadHistory h;
  h.kind = Kind::table;
  h.table_t = std::move(t);
  h.table_g = std::move(g);
  h.source = std::move(source);
  return h;
}

double LoadHistory::value(double t) const {
  switch (kind) {
    case Kind::constant:
      return 1.0;
    case Kind::step:
      return t >= t0 ? 1.0 : 0.0;
    case Kind::ramp:
      if (t < t0) return 0.0;
      if (t >= t0 + duration) return 1.0;
      return (t - t0) / duration;
    case Kind::harmonic:
      return t >= t0 ? std::sin(2.0 * kPi * frequency_hz * (t - t0) + phase) : 0.0;
    case Kind::impulse:
      return (t >= t0 && t < t0 + duration) ? 1.0 : 0.0;
    case Kind::table: {
      if (table_t.empty()) return 0.0;
      if (t <= table_t.front()) return table_g.front();
      if (t >= table_t.back()) return table_g.back();
      const auto it = std::upper_bound(table_t.begin(), table_t.end(), t);
      const std::size_t i = static_cast<std::size_t>(it - table_t.begin());
      const double s = (t - table_t[i - 1]) / (table_t[i] - table_t[i - 1]);
      return table_g[i - 1] + s * (table_g[i] - table_g[i - 1]);
    }
  }
  return 0.0;
}

void LoadHistory::validate(const std::string& where) const {
  auto bad = [&](const std::string& what) { throw InputError(where + ": " + what); };
  if (!std::isfinite(t0)) bad("t0 must be finite");
  switch (kind) {
    case Kind::constant:
    case Kind::step:
      break;
    case Kind::ramp:
      if (!(duration > 0.0) || !std::isfinite(duration))
        bad("ramp duration must be > 0 s, got " + fmt(duration));
      break;
    case Kind::impulse:
      if (!(duration > 0.0) || !std::isfinite(duration))
        bad("impulse duration must be > 0 s, got " + fmt(duration));
      break;
    case Kind::harmonic:
      if (!(frequency_hz > 0.0) || !std::isfinite(frequency_hz))
        bad("harmonic f_hz must be > 0, got " + fmt(frequency_hz));
      if (!std::isfinite(phase)) bad("harmonic phase must be finite");
      break;
    case Kind::table:
      if (table_t.empty()) bad("table has no rows");
      if (table_t.size() != table_g.size()) bad("table columns differ in length");
      for (std::size_t i = 0; i < table_t.size(); ++i) {
        if (!std::isfinite(table_t[i]) || !std::isfinite(table_g[i]))
          bad("table row " + std::to_string(i + 1) + " is not finite");
        if (i > 0 && !(table_t[i] > table_t[i - 1]))
          bad("table times must increase strictly (row " + std::to_string(i + 1) + ": " +
              fmt(table_t[i]) + " after " + fmt(table_t[i - 1]) + ")");
      }
      break;
  }
}

std::vector<double> LoadHistory::breakpoints(double t_begin, double t_end) const {
  std::vector<double> b;
  auto add = [&](double t) {
    if (t > t_begin && t < t_end) b.push_back(t);
  };
  switch (kind) {
    case Kind::constant:
      break;
    case Kind::step:
    case Kind::harmonic:
      add(t0);
      break;
    case Kind::ramp:
    case Kind::impulse:
      add(t0);
      add(t0 + duration);
      break;
    case Kind::table:
      for (double t : table_t) add(t);
      break;
  }
  return b;
}

std::string LoadHistory::describe() const {
  switch (kind) {
    case Kind::constant:
      return "constant";
    case Kind::step:
      return "step at " + fmt(t0) + " s";
    case Kind::ramp:
      return "ramp over " + fmt(duration) + " s from " + fmt(t0) + " s";
    case Kind::harmonic:
      return "harmonic " + fmt(frequency_hz) + " Hz, phase " + fmt(phase) + " rad";
    case Kind::impulse:
      return "pulse of " + fmt(duration) + " s at " + fmt(t0) + " s";
    case Kind::table:
      return "table " + source + " (" + std::to_string(table_t.size()) + " rows)";
  }
  return "";
}

}  // namespace pkmfe
