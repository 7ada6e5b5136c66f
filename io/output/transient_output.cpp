#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <pkmfe/io/output/output.hpp>
#include <pkmfe/io/output/png.hpp>
#include <pkmfe/io/output/results_csv.hpp>
#include <pkmfe/io/output/transient_output.hpp>
#include <pkmfe/io/output/vtk.hpp>
#include <set>

namespace pkmfe {

namespace {

std::string fmt(double v, const char* f = "%.6g") {
  char buf[40];
  std::snprintf(buf, sizeof buf, f, std::isfinite(v) ? v : 0.0);
  return buf;
}

/// 1, 2 or 5 times a power of ten, about range / target.
double nice_step(double range, int target) {
  const double raw = range / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

/// Tick label: a short number, "0" for values that are zero to round-off.
std::string tick_label(double v, double step) {
  if (std::abs(v) < 1e-9 * step) return "0";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

/// A few curves against time: the transient plots (ux, uy, uz of an output) and the trajectory
/// plot (the platform's deviation, with the stop marked).
struct TimePlot {
  std::string title, y_label;
  const std::vector<double>* time = nullptr;
  std::size_t n = 0;                              ///< points (at most time->size())
  std::vector<std::string> labels;                ///< one per curve (at most 3, the colours below)
  std::function<double(int, std::size_t)> value;  ///< curve d at point i
  std::vector<std::pair<double, std::string>> markers;  ///< vertical dashed lines (t, label)
};

/// Axis ranges: t over the record, y over the values (0 included), rounded out to the 1-2-5
/// tick steps.
struct PlotRange {
  double t0 = 0.0, t1 = 1.0, y0 = 0.0, y1 = 0.0, tstep = 0.1, ystep = 0.1;
};

PlotRange plot_range(const TimePlot& p) {
  PlotRange g;
  const std::size_t n = p.n;
  g.t0 = n ? p.time->front() : 0.0;
  g.t1 = n ? (*p.time)[n - 1] : 1.0;
  if (!(g.t1 > g.t0)) g.t1 = g.t0 + 1.0;
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < static_cast<int>(p.labels.size()); ++d) {
      const double v = p.value(d, i);
      if (std::isfinite(v)) {
        g.y0 = std::min(g.y0, v);
        g.y1 = std::max(g.y1, v);
      }
    }
  if (!(g.y1 > g.y0)) {
    const double a = std::max(std::abs(g.y0), 1e-12);
    g.y0 -= a;
    g.y1 += a;
  }
  g.ystep = nice_step(g.y1 - g.y0, 6);
  g.y0 = std::floor(g.y0 / g.ystep) * g.ystep;
  g.y1 = std::ceil(g.y1 / g.ystep) * g.ystep;
  g.tstep = nice_step(g.t1 - g.t0, 8);
  return g;
}

const char* const kSvgColour[3] = {"#d62728", "#2ca02c", "#1f77b4"};

/// The frame of an SVG time plot: the plot area (px) and the axis ranges and steps.
struct SvgFrame {
  double W = 760, H = 440, left = 90, right = 110, top = 44, bottom = 56;
  double pw = W - left - right, ph = H - top - bottom;
  double t0 = 0.0, t1 = 1.0, y0 = 0.0, y1 = 1.0, ystep = 1.0, tstep = 1.0;
  double X(double t) const { return left + (t - t0) / (t1 - t0) * pw; }
  double Y(double v) const { return top + (y1 - v) / (y1 - y0) * ph; }
};

/// Grid lines, ticks and tick values of both axes.
void svg_ticks(std::string& s, const SvgFrame& fr) {
  const double left = fr.left, top = fr.top, pw = fr.pw, ph = fr.ph;
  const double t0 = fr.t0, t1 = fr.t1, y0 = fr.y0, y1 = fr.y1, ystep = fr.ystep, tstep = fr.tstep;
  auto X = [&](double t) { return fr.X(t); };
  auto Y = [&](double v) { return fr.Y(v); };
  s += "<g class=\"ticks\" font-size=\"11\" stroke-width=\"1\">\n";
  for (double v = y0; v <= y1 + 0.5 * ystep; v += ystep) {
    const double y = Y(v);
    s += "<line x1=\"" + fmt(left) + "\" y1=\"" + fmt(y) + "\" x2=\"" + fmt(left + pw) +
         "\" y2=\"" + fmt(y) + "\" stroke=\"#e0e0e0\"/>\n";
    s += "<line x1=\"" + fmt(left - 5) + "\" y1=\"" + fmt(y) + "\" x2=\"" + fmt(left) + "\" y2=\"" +
         fmt(y) + "\" stroke=\"black\"/>\n";
    s += "<text x=\"" + fmt(left - 8) + "\" y=\"" + fmt(y + 4) + "\" text-anchor=\"end\">" +
         tick_label(v, ystep) + "</text>\n";
  }
  for (double t = std::ceil(t0 / tstep - 1e-9) * tstep; t <= t1 + 1e-9 * tstep; t += tstep) {
    const double x = X(t);
    s += "<line x1=\"" + fmt(x) + "\" y1=\"" + fmt(top) + "\" x2=\"" + fmt(x) + "\" y2=\"" +
         fmt(top + ph) + "\" stroke=\"#e0e0e0\"/>\n";
    s += "<line x1=\"" + fmt(x) + "\" y1=\"" + fmt(top + ph) + "\" x2=\"" + fmt(x) + "\" y2=\"" +
         fmt(top + ph + 5) + "\" stroke=\"black\"/>\n";
    s += "<text x=\"" + fmt(x) + "\" y=\"" + fmt(top + ph + 18) + "\" text-anchor=\"middle\">" +
         tick_label(t, tstep) + "</text>\n";
  }
  s += "</g>\n";
}

/// The plot's border, the zero line, and the axis labels.
void svg_axes(std::string& s, const SvgFrame& fr, const std::string& y_label) {
  const double left = fr.left, top = fr.top, pw = fr.pw, ph = fr.ph, H = fr.H;
  const double y0 = fr.y0, y1 = fr.y1;
  auto Y = [&](double v) { return fr.Y(v); };
  s += "<rect x=\"" + fmt(left) + "\" y=\"" + fmt(top) + "\" width=\"" + fmt(pw) + "\" height=\"" +
       fmt(ph) + "\" fill=\"none\" stroke=\"black\"/>\n";
  if (y0 < 0.0 && y1 > 0.0)
    s += "<line x1=\"" + fmt(left) + "\" y1=\"" + fmt(Y(0.0)) + "\" x2=\"" + fmt(left + pw) +
         "\" y2=\"" + fmt(Y(0.0)) + "\" stroke=\"#808080\"/>\n";
  s += "<text x=\"" + fmt(left + pw / 2) + "\" y=\"" + fmt(H - 14) +
       "\" font-size=\"13\" text-anchor=\"middle\">t (s)</text>\n";
  s += "<text x=\"20\" y=\"" + fmt(top + ph / 2) +
       "\" font-size=\"13\" text-anchor=\"middle\" transform=\"rotate(-90 20 " + fmt(top + ph / 2) +
       ")\">" + xml_escape(y_label) + "</text>\n";
}

/// The "x,y x,y ..." points of curve d: at most about two points per pixel column (min and
/// max of each column, in order).
std::string svg_curve_points(const TimePlot& p, int d, const SvgFrame& fr) {
  const std::size_t n = p.n;
  const std::vector<double>& time = *p.time;
  const std::size_t columns = static_cast<std::size_t>(fr.pw);
  auto X = [&](double t) { return fr.X(t); };
  auto Y = [&](double v) { return fr.Y(v); };
  std::string pts;
  auto add = [&](std::size_t i) {
    const double v = p.value(d, i);
    pts += fmt(X(time[i]), "%.2f") + "," + fmt(Y(std::isfinite(v) ? v : 0.0), "%.2f") + " ";
  };
  if (n <= 2 * columns) {
    for (std::size_t i = 0; i < n; ++i) add(i);
  } else {
    std::size_t i = 0;
    for (std::size_t c = 0; c < columns && i < n; ++c) {
      const std::size_t end = std::min(n, (c + 1) * n / columns);
      std::size_t lo = i, hi = i;
      for (std::size_t k = i; k < end; ++k) {
        if (p.value(d, k) < p.value(d, lo)) lo = k;
        if (p.value(d, k) > p.value(d, hi)) hi = k;
      }
      add(std::min(lo, hi));
      if (lo != hi) add(std::max(lo, hi));
      i = end;
    }
  }
  if (!pts.empty()) pts.pop_back();
  return pts;
}

/// Markers: a dashed vertical line with its label at the top.
void svg_markers(std::string& s, const TimePlot& p, const SvgFrame& fr) {
  const double top = fr.top, ph = fr.ph, t0 = fr.t0, t1 = fr.t1;
  auto X = [&](double t) { return fr.X(t); };
  for (const auto& [tm, label] : p.markers) {
    if (!(tm >= t0 && tm <= t1)) continue;
    const double x = X(tm);
    s += "<line class=\"marker\" x1=\"" + fmt(x) + "\" y1=\"" + fmt(top) + "\" x2=\"" + fmt(x) +
         "\" y2=\"" + fmt(top + ph) +
         "\" stroke=\"#404040\" stroke-width=\"1.2\" stroke-dasharray=\"6 4\"/>\n";
    s += "<text class=\"marker\" x=\"" + fmt(x + 4) + "\" y=\"" + fmt(top + 14) +
         "\" font-size=\"12\" fill=\"#404040\">" + xml_escape(label) + "</text>\n";
  }
}

/// The legend right of the plot: a line of each curve's colour and its label.
void svg_legend(std::string& s, const TimePlot& p, int curves, const SvgFrame& fr) {
  const double left = fr.left, top = fr.top, pw = fr.pw;
  const double lx = left + pw + 16, ly = top + 10;
  s += "<g class=\"legend\" font-size=\"13\">\n";
  for (int d = 0; d < curves; ++d) {
    const double y = ly + 22 * d;
    s += "<line x1=\"" + fmt(lx) + "\" y1=\"" + fmt(y) + "\" x2=\"" + fmt(lx + 26) + "\" y2=\"" +
         fmt(y) + "\" stroke=\"" + kSvgColour[d] + "\" stroke-width=\"2\"/>\n";
    s += "<text x=\"" + fmt(lx + 32) + "\" y=\"" + fmt(y + 4) + "\">" + xml_escape(p.labels[d]) +
         "</text>\n";
  }
  s += "</g>\n";
}

std::string plot_svg(const TimePlot& p) {
  SvgFrame fr;
  const PlotRange g = plot_range(p);
  fr.t0 = g.t0;
  fr.t1 = g.t1;
  fr.y0 = g.y0;
  fr.y1 = g.y1;
  fr.ystep = g.ystep;
  fr.tstep = g.tstep;
  const double W = fr.W, H = fr.H, left = fr.left, pw = fr.pw;

  std::string s;
  s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt(W) + "\" height=\"" + fmt(H) +
       "\" viewBox=\"0 0 " + fmt(W) + " " + fmt(H) + "\" font-family=\"sans-serif\">\n";
  s +=
      "<rect x=\"0\" y=\"0\" width=\"" + fmt(W) + "\" height=\"" + fmt(H) + "\" fill=\"white\"/>\n";
  s += "<text x=\"" + fmt(left + pw / 2) + "\" y=\"24\" font-size=\"15\" text-anchor=\"middle\">" +
       xml_escape(p.title) + "</text>\n";
  svg_ticks(s, fr);
  svg_axes(s, fr, p.y_label);
  const int curves = static_cast<int>(std::min<std::size_t>(p.labels.size(), 3));
  for (int d = 0; d < curves; ++d)
    s += "<polyline class=\"" + xml_escape(p.labels[d]) + "\" fill=\"none\" stroke=\"" +
         kSvgColour[d] + "\" stroke-width=\"1.5\" points=\"" + svg_curve_points(p, d, fr) +
         "\"/>\n";
  svg_markers(s, p, fr);
  svg_legend(s, p, curves, fr);
  s += "</svg>\n";
  return s;
}

std::string plot_png(const TimePlot& p) {
  const int W = 760, H = 440, left = 90, right = 110, top = 44, bottom = 56;
  const int pw = W - left - right, ph = H - top - bottom;
  Canvas c(W, H);
  const Rgb black{0, 0, 0}, grid{224, 224, 224}, grey{128, 128, 128}, dark{64, 64, 64};
  const Rgb colour[3] = {{214, 39, 40}, {44, 160, 44}, {31, 119, 180}};
  const std::size_t n = p.n;
  const std::vector<double>& time = *p.time;
  const PlotRange g = plot_range(p);
  auto X = [&](double t) {
    return left + static_cast<int>(std::lround((t - g.t0) / (g.t1 - g.t0) * pw));
  };
  auto Y = [&](double v) {
    return top + static_cast<int>(std::lround((g.y1 - v) / (g.y1 - g.y0) * ph));
  };
  c.text((W - Canvas::text_width(p.title, 2)) / 2, 10, p.title, black, 2);
  for (double v = g.y0; v <= g.y1 + 0.5 * g.ystep; v += g.ystep) {
    const int y = Y(v);
    c.line(left, y, left + pw, y, grid);
    c.line(left - 5, y, left, y, black);
    const std::string l = tick_label(v, g.ystep);
    c.text(left - 8 - Canvas::text_width(l), y - Canvas::text_height() / 2, l, black);
  }
  for (double t = std::ceil(g.t0 / g.tstep - 1e-9) * g.tstep; t <= g.t1 + 1e-9 * g.tstep;
       t += g.tstep) {
    const int x = X(t);
    c.line(x, top, x, top + ph, grid);
    c.line(x, top + ph, x, top + ph + 5, black);
    const std::string l = tick_label(t, g.tstep);
    c.text(x - Canvas::text_width(l) / 2, top + ph + 8, l, black);
  }
  if (g.y0 < 0.0 && g.y1 > 0.0) c.line(left, Y(0.0), left + pw, Y(0.0), grey);
  c.outline_rect(left, top, pw + 1, ph + 1, black);
  c.text(left + (pw - Canvas::text_width("t (s)")) / 2, H - 22, "t (s)", black);
  c.text(4, top - 16, p.y_label, black);
  const int curves = static_cast<int>(std::min<std::size_t>(p.labels.size(), 3));
  for (int d = 0; d < curves; ++d) {
    for (std::size_t i = 1; i < n; ++i) {
      const double a = p.value(d, i - 1), b = p.value(d, i);
      if (std::isfinite(a) && std::isfinite(b))
        c.line(X(time[i - 1]), Y(a), X(time[i]), Y(b), colour[d]);
    }
    const int y = top + 10 + 22 * d;
    c.fill_rect(left + pw + 16, y - 1, 26, 3, colour[d]);
    c.text(left + pw + 48, y - Canvas::text_height() / 2, p.labels[d], black, 1);
  }
  for (const auto& [tm, label] : p.markers) {
    if (!(tm >= g.t0 && tm <= g.t1)) continue;
    const int x = X(tm);
    for (int y = top; y < top + ph; y += 10) c.line(x, y, x, std::min(y + 5, top + ph), dark);
    c.text(x + 4, top + 4, label, dark);
  }
  return encode_png(c);
}

/// The plot of ux, uy, uz of transient output `index`.
TimePlot transient_plot(const TransientReport& r, std::size_t index, const std::string& title) {
  TimePlot p;
  p.title = title;
  p.y_label = "displacement (m)";
  p.time = &r.time_s;
  const TransientReport::Output* o = index < r.outputs.size() ? &r.outputs[index] : nullptr;
  p.n = o ? std::min(o->displacement.size(), r.time_s.size()) : 0;
  p.labels = {"ux", "uy", "uz"};
  p.value = [o](int d, std::size_t i) { return o->displacement[i](d); };
  return p;
}

/// The plot of the platform's deviation ux, uy, uz along a trajectory, the stop marked.
TimePlot trajectory_plot(const TrajectoryReport& r, const std::string& title) {
  TimePlot p;
  p.title = title;
  p.y_label = "deviation (m)";
  p.time = &r.time_s;
  p.n = std::min(r.deviation.size(), r.time_s.size());
  p.labels = {"ux", "uy", "uz"};
  p.value = [&r](int d, std::size_t i) { return r.deviation[i](d); };
  p.markers.emplace_back(r.move_end, "stop");
  return p;
}

}  // namespace

std::string transient_csv(const TransientReport& r) {
  static const char* comp[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  std::string s = "t";
  for (const auto& o : r.outputs)
    for (const char* c : comp) s += "," + csv_field(o.name + "_" + c);
  s += ",kinetic,strain\n";
  for (std::size_t i = 0; i < r.time_s.size(); ++i) {
    s += format_exact(r.time_s[i]);
    for (const auto& o : r.outputs)
      for (int d = 0; d < 6; ++d)
        s += "," + format_exact(i < o.displacement.size() ? o.displacement[i](d) : 0.0);
    s += "," + format_exact(i < r.kinetic.size() ? r.kinetic[i] : 0.0);
    s += "," + format_exact(i < r.strain.size() ? r.strain[i] : 0.0);
    s += "\n";
  }
  return s;
}

std::string transient_svg(const TransientReport& r, std::size_t index, const std::string& title) {
  return plot_svg(transient_plot(r, index, title));
}

std::string transient_png(const TransientReport& r, std::size_t index, const std::string& title) {
  return plot_png(transient_plot(r, index, title));
}

std::string trajectory_csv(const TrajectoryReport& r) {
  std::string s = "t,x,y,z,ux,uy,uz,rx,ry,rz,kinetic,strain\n";
  for (std::size_t i = 0; i < r.time_s.size(); ++i) {
    s += format_exact(r.time_s[i]);
    const Vec3 x = i < r.path.size() ? r.path[i] : Vec3::Zero();
    for (int d = 0; d < 3; ++d) s += "," + format_exact(x(d));
    const Vec6 u = i < r.deviation.size() ? r.deviation[i] : Vec6::Zero();
    for (int d = 0; d < 6; ++d) s += "," + format_exact(u(d));
    s += "," + format_exact(i < r.kinetic.size() ? r.kinetic[i] : 0.0);
    s += "," + format_exact(i < r.strain.size() ? r.strain[i] : 0.0);
    s += "\n";
  }
  return s;
}

std::string trajectory_svg(const TrajectoryReport& r, const std::string& title) {
  return plot_svg(trajectory_plot(r, title));
}

std::string trajectory_png(const TrajectoryReport& r, const std::string& title) {
  return plot_png(trajectory_plot(r, title));
}

std::vector<std::string> write_transient(const Model& model, const SolveReport& report,
                                         const std::string& dir, bool csv, bool plots, bool vtk) {
  namespace fs = std::filesystem;
  std::vector<std::string> paths;
  auto put = [&](const std::string& name, const std::string& text) {
    const std::string path = (fs::path(dir) / name).string();
    write_file_atomic(path, text);
    paths.push_back(path);
  };
  if (report.trajectory) {
    const TrajectoryReport& t = *report.trajectory;
    if (csv) put("trajectory.csv", trajectory_csv(t));
    if (plots) {
      const std::string title =
          model.name + ": platform deviation from the path (" + t.method + ")";
      put("trajectory.svg", trajectory_svg(t, title));
      put("trajectory.png", trajectory_png(t, title));
    }
  }
  if (report.trajectory && vtk && !report.trajectory->snapshots.empty()) {
    // The robot moving along the path: points at the rigid configuration of each time, the
    // elastic deflection as point data (ParaView's Warp By Vector magnifies it alone).
    const TrajectoryReport& t = *report.trajectory;
    remove_series(dir, "trajectory_", ".vtu");  // an earlier, longer series
    std::vector<std::pair<double, std::string>> sets;
    for (std::size_t k = 0; k < t.snapshots.size(); ++k) {
      char name[40];
      std::snprintf(name, sizeof name, "trajectory_%05zu.vtu", k);
      put(name, vtu_string(t.snapshot_models[k], t.snapshots[k].nodes, t.snapshots[k].bodies));
      sets.emplace_back(t.snapshot_time[k], name);
    }
    put("trajectory.pvd", pvd_string(sets));
  }
  if (!report.transient) return paths;
  const TransientReport& r = *report.transient;
  if (csv) put("transient.csv", transient_csv(r));
  if (plots) {
    std::set<std::string> used;
    for (std::size_t k = 0; k < r.outputs.size(); ++k) {
      std::string name = "transient_" + file_safe_name(r.outputs[k].name);
      if (!used.insert(name).second) name += "_" + std::to_string(k + 1);
      const std::string title = model.name + ": " + (r.outputs[k].body ? "body " : "node ") +
                                r.outputs[k].name + " (" + r.method + ")";
      put(name + ".svg", transient_svg(r, k, title));
      put(name + ".png", transient_png(r, k, title));
    }
  }
  if (vtk && !r.snapshots.empty()) {
    remove_series(dir, "transient_", ".vtu");  // an earlier, longer series
    std::vector<std::pair<double, std::string>> sets;
    for (std::size_t k = 0; k < r.snapshots.size(); ++k) {
      char name[40];
      std::snprintf(name, sizeof name, "transient_%05zu.vtu", k);
      put(name, vtu_string(model, r.snapshots[k].nodes, r.snapshots[k].bodies));
      sets.emplace_back(k < r.snapshot_time.size() ? r.snapshot_time[k] : 0.0, name);
    }
    put("transient.pvd", pvd_string(sets));
  }
  return paths;
}

}  // namespace pkmfe
