// Minimal SVG writer for track plots and line plots: hand-written so the golden model has no
// plotting dependency; output rounded and decimated so committed/CI artefacts stay small.
#include "golden/svg_plot.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "common/text.hpp"

namespace mppi {
namespace {

constexpr std::size_t kMaxPathPoints = 4000;  // per polyline, after decimation
constexpr double kCorridor = 2.0;             // half-width of the failure corridor, m
constexpr int kStartPoints = 11;
constexpr std::size_t kMarkerLimit = 64;  // series this short also get point markers
constexpr double kFarPx = 1e5;            // pixel coordinates are clamped to +/- this

// Number rounded to 0.01 with trailing zeros dropped; locale-independent (to_chars).
std::string num(double v) {
  if (!std::isfinite(v)) v = 0.0;
  v = std::round(v * 100.0) / 100.0;
  if (v == 0.0) v = 0.0;  // no "-0"
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 2);
  if (res.ec != std::errc()) return "0";
  std::string s(buf, res.ptr);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

struct Box {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
  double x1 = -std::numeric_limits<double>::infinity(), y1 = x1;
  void add(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  bool empty() const { return !(x0 <= x1 && y0 <= y1); }
};

// Every stride-th point plus the last, so long runs stay <= kMaxPathPoints.
std::vector<std::size_t> decimate(std::size_t n) {
  std::vector<std::size_t> idx;
  if (n == 0) return idx;
  const std::size_t stride = (n - 1 + kMaxPathPoints - 2) / (kMaxPathPoints - 1);  // ceil((n-1)/(max-1))
  for (std::size_t i = 0; i < n; i += std::max<std::size_t>(stride, 1)) idx.push_back(i);
  if (idx.back() != n - 1) idx.push_back(n - 1);
  return idx;
}

// Data -> pixel mapping (y up in data, down in SVG).
struct Frame {
  double px0, py0, px1, py1;  // plot area in pixels
  double dx0, dy0, dx1, dy1;  // data range
  bool log_y = false;
  double X(double x) const { return px0 + (x - dx0) / (dx1 - dx0) * (px1 - px0); }
  double Y(double y) const {
    const double v = log_y ? std::log10(y) : y;
    return py1 - (v - dy0) / (dy1 - dy0) * (py1 - py0);
  }
  bool valid(const Eigen::Vector2d& p) const {
    return std::isfinite(p.x()) && std::isfinite(p.y()) && (!log_y || p.y() > 0.0);
  }
};

// Polylines for one series, split wherever a point is unplottable (NaN, or <= 0 on a log axis).
void emit_polylines(std::string& out, const Frame& f, const std::vector<Eigen::Vector2d>& pts, const std::string& style,
                    bool closed = false) {
  const auto idx = decimate(pts.size());
  std::string run;
  std::size_t run_len = 0;
  auto flush = [&](bool close) {
    if (run_len >= 2)
      out += std::string(close ? "<polygon" : "<polyline") + " points=\"" + run + "\" " + style + "/>\n";
    run.clear();
    run_len = 0;
  };
  bool broken = false;
  for (const std::size_t i : idx) {
    const auto& p = pts[i];
    if (!f.valid(p)) {
      flush(false);
      broken = true;
      continue;
    }
    if (run_len) run += ' ';
    // Far off-canvas points (a diverged run) are pulled in to a bounded distance so the numbers
    // stay short; the clip path hides them, only segments crossing the view change slightly.
    run += num(std::clamp(f.X(p.x()), -kFarPx, kFarPx)) + "," + num(std::clamp(f.Y(p.y()), -kFarPx, kFarPx));
    ++run_len;
  }
  flush(closed && !broken);
}

std::string text(double x, double y, const std::string& s, const std::string& attrs = "") {
  return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\"" + (attrs.empty() ? "" : " " + attrs) + ">" + xml_escape(s) +
         "</text>\n";
}

std::string svg_open(double w, double h) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(w) +
         "\" height=\"" + num(h) + "\" viewBox=\"0 0 " + num(w) + " " + num(h) +
         "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
}

// Series colours: explicit ones as given; the rest from a palette, skipping colours already
// taken explicitly so two series never look alike by accident.
std::vector<std::string> series_colors(const std::vector<PlotSeries>& series) {
  static const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                   "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};
  constexpr std::size_t kN = sizeof kPalette / sizeof kPalette[0];
  auto lower = [](std::string c) {
    for (auto& ch : c) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return c;
  };
  std::vector<std::string> taken;
  for (const auto& s : series)
    if (!s.color.empty()) taken.push_back(lower(s.color));
  std::vector<std::string> out;
  std::size_t next = 0;
  for (const auto& s : series) {
    if (!s.color.empty()) {
      out.push_back(xml_escape(s.color));
      continue;
    }
    std::size_t pick = next % kN;  // palette exhausted: reuse it in order
    for (std::size_t k = 0; k < kN; ++k)
      if (std::find(taken.begin(), taken.end(), kPalette[(next + k) % kN]) == taken.end()) {
        pick = (next + k) % kN;
        break;
      }
    const char* c = kPalette[pick];
    next = pick + 1;
    taken.emplace_back(c);
    out.emplace_back(c);
  }
  return out;
}

// Legend rows: a short line sample (or marker) and the label.
struct LegendEntry {
  std::string label, color, dash;
  bool marker = false;
};
void emit_legend(std::string& out, double x, double y, const std::vector<LegendEntry>& entries, bool boxed) {
  if (entries.empty()) return;
  std::size_t longest = 0;
  for (const auto& e : entries) longest = std::max(longest, e.label.size());
  const double w = 36.0 + 7.0 * static_cast<double>(longest), h = 18.0 * static_cast<double>(entries.size()) + 6.0;
  if (boxed)
    out += "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) + "\" height=\"" + num(h) +
           "\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#ccc\"/>\n";
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    const double cy = y + 12.0 + 18.0 * static_cast<double>(i);
    if (e.marker)
      out += "<circle cx=\"" + num(x + 16) + "\" cy=\"" + num(cy) + "\" r=\"3\" fill=\"none\" stroke=\"" + e.color +
             "\"/>\n";
    else
      out += "<line x1=\"" + num(x + 6) + "\" y1=\"" + num(cy) + "\" x2=\"" + num(x + 26) + "\" y2=\"" + num(cy) +
             "\" stroke=\"" + e.color + "\" stroke-width=\"2\"" +
             (e.dash.empty() ? "" : " stroke-dasharray=\"" + e.dash + "\"") + "/>\n";
    out += text(x + 32, cy + 4, e.label);
  }
}

// ~target ticks at 1, 2, 5 x 10^k steps covering [lo, hi].
struct Ticks {
  double lo, hi, step;
};
Ticks nice_ticks(double lo, double hi, int target = 5) {
  if (!(hi > lo)) {
    const double pad = lo == 0.0 ? 1.0 : std::fabs(lo) * 0.1;
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double step = (f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0) * mag;
  const Ticks t{std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step, step};
  // Ranges near the limits of double (overflowing hi - lo) get one interval, or unit axes.
  if (std::isfinite(t.lo) && std::isfinite(t.hi) && std::isfinite(t.step) && t.step > 0 &&
      (t.hi - t.lo) / t.step <= 4.0 * target)
    return t;
  if (std::isfinite(hi - lo) && hi > lo) return {lo, hi, hi - lo};
  return {0.0, 1.0, 1.0};
}

std::string tick_label(double v, double step) {
  if (std::fabs(v) < step * 1e-6) v = 0.0;
  const double a = std::fabs(v);
  char buf[64];
  if (a != 0.0 && (a >= 1e6 || a < 1e-4)) {
    auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific, 2);
    return std::string(buf, res.ptr);
  }
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, std::min(decimals, 12));
  return std::string(buf, res.ptr);
}

std::string decade_label(int k) {
  if (k >= -3 && k <= 3) {
    char buf[32];
    auto res = std::to_chars(buf, buf + sizeof buf, std::pow(10.0, k), std::chars_format::fixed, std::max(0, -k));
    return std::string(buf, res.ptr);
  }
  return "1e" + std::to_string(k);
}

}  // namespace

void write_track_svg(const std::string& path, const Track& track, const std::vector<PlotSeries>& paths,
                     const std::string& title) {
  if (track.wp.empty()) throw std::invalid_argument("write_track_svg: track has no waypoints");
  const std::size_t n = track.wp.size();
  std::vector<Eigen::Vector2d> centre(n), left(n), right(n);
  Box tb;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& w = track.wp[i];
    const Eigen::Vector2d nrm(-std::sin(w[2]), std::cos(w[2]));  // left normal
    centre[i] = w.head<2>();
    left[i] = centre[i] + kCorridor * nrm;
    right[i] = centre[i] - kCorridor * nrm;
    tb.add(left[i].x(), left[i].y());
    tb.add(right[i].x(), right[i].y());
  }
  if (tb.empty()) throw std::invalid_argument("write_track_svg: track has no finite waypoints");
  // Paths widen the view, but only so far: one diverged run must not shrink the track to a dot.
  const double ext = std::max({tb.x1 - tb.x0, tb.y1 - tb.y0, 1.0});
  Box b = tb;
  for (const auto& s : paths)
    for (const auto& p : s.pts)
      b.add(std::clamp(p.x(), tb.x0 - 0.5 * ext, tb.x1 + 0.5 * ext),
            std::clamp(p.y(), tb.y0 - 0.5 * ext, tb.y1 + 0.5 * ext));
  const double pad = 0.03 * std::max(b.x1 - b.x0, b.y1 - b.y0);
  b.x0 -= pad, b.x1 += pad, b.y0 -= pad, b.y1 += pad;

  // Equal aspect: one scale for both axes, the longer side 800 px.
  const double dw = b.x1 - b.x0, dh = b.y1 - b.y0;
  const double scale = 800.0 / std::max(dw, dh);
  std::size_t longest = 0;
  for (const auto& s : paths) longest = std::max(longest, s.label.size());
  const double margin = 20.0, title_h = 36.0, legend_w = std::max(140.0, 48.0 + 7.0 * static_cast<double>(longest));
  const double pw = dw * scale, ph = dh * scale;
  const double W = margin + pw + margin + legend_w, H = title_h + ph + margin;
  const Frame f{margin, title_h, margin + pw, title_h + ph, b.x0, b.y0, b.x1, b.y1, false};

  std::string out = svg_open(W, H);
  out += text(W / 2, 24, title, "text-anchor=\"middle\" font-size=\"16\"");
  out += "<defs><clipPath id=\"plot\"><rect x=\"" + num(f.px0) + "\" y=\"" + num(f.py0) + "\" width=\"" + num(pw) +
         "\" height=\"" + num(ph) + "\"/></clipPath></defs>\n";
  out += "<rect x=\"" + num(f.px0) + "\" y=\"" + num(f.py0) + "\" width=\"" + num(pw) + "\" height=\"" + num(ph) +
         "\" fill=\"none\" stroke=\"#ccc\"/>\n<g clip-path=\"url(#plot)\">\n";
  const std::string corridor_style = "fill=\"none\" stroke=\"#999\" stroke-width=\"0.6\" stroke-dasharray=\"4 3\"";
  emit_polylines(out, f, left, corridor_style, true);
  emit_polylines(out, f, right, corridor_style, true);
  emit_polylines(out, f, centre, "fill=\"none\" stroke=\"#999\" stroke-width=\"1.5\"", true);
  for (int j = 0; j < kStartPoints; ++j) {
    const StartPoint sp = start_point(track, j, kStartPoints);
    out += "<circle cx=\"" + num(f.X(sp.state[0])) + "\" cy=\"" + num(f.Y(sp.state[1])) +
           "\" r=\"2.5\" fill=\"none\" stroke=\"black\" stroke-width=\"0.8\"/>\n";
  }
  std::vector<LegendEntry> legend{{"centreline", "#999", "", false},
                                  {"\u00b12 m corridor", "#999", "4 3", false},
                                  {"start points", "black", "", true}};
  const auto colors = series_colors(paths);
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const std::string& c = colors[i];
    emit_polylines(out, f, paths[i].pts, "fill=\"none\" stroke=\"" + c + "\" stroke-width=\"1.2\"");
    legend.push_back({paths[i].label, c, "", false});
  }
  out += "</g>\n";
  emit_legend(out, f.px1 + margin, f.py0, legend, false);
  // Scale bar: the plot has no axes, so give the reader a length reference.
  const double bar = std::pow(10.0, std::floor(std::log10(std::max(dw, dh) / 4.0)));
  const double bx = f.px1 + margin + 6, by = f.py1 - 10;
  out += "<line x1=\"" + num(bx) + "\" y1=\"" + num(by) + "\" x2=\"" + num(bx + bar * scale) + "\" y2=\"" + num(by) +
         "\" stroke=\"black\" stroke-width=\"2\"/>\n";
  out += text(bx, by - 6, num(bar) + " m");
  out += "</svg>\n";
  write_file_atomic(path, out);
}

void write_line_plot_svg(const std::string& path, const std::string& title, const std::string& xlabel,
                         const std::string& ylabel, const std::vector<PlotSeries>& series, bool log_y) {
  Box b;
  for (const auto& s : series)
    for (const auto& p : s.pts)
      if (!log_y || p.y() > 0.0) b.add(p.x(), log_y ? std::log10(p.y()) : p.y());
  if (b.empty()) b = Box{0.0, 0.0, 1.0, 1.0};  // nothing plottable: unit axes (1..10 on log)

  const Ticks xt = nice_ticks(b.x0, b.x1);
  Ticks yt{};
  if (log_y) {
    int k0 = static_cast<int>(std::floor(b.y0 + 1e-9)), k1 = static_cast<int>(std::ceil(b.y1 - 1e-9));
    if (k1 <= k0) k1 = k0 + 1;
    const int step = std::max(1, (k1 - k0 + 5) / 6);  // at most ~6 labelled decades
    k1 = k0 + ((k1 - k0 + step - 1) / step) * step;
    yt = {static_cast<double>(k0), static_cast<double>(k1), static_cast<double>(step)};
  } else {
    yt = nice_ticks(b.y0, b.y1);
  }

  const double W = 800, H = 500, left = 80, right = 20, top = 40, bottom = 60;
  const Frame f{left, top, W - right, H - bottom, xt.lo, yt.lo, xt.hi, yt.hi, log_y};
  std::string out = svg_open(W, H);
  out += text(W / 2, 24, title, "text-anchor=\"middle\" font-size=\"16\"");

  // Grid, ticks and tick labels.
  const int nx = static_cast<int>(std::llround((xt.hi - xt.lo) / xt.step));
  for (int i = 0; i <= nx; ++i) {
    const double v = xt.lo + i * xt.step, x = f.X(v);
    out += "<line x1=\"" + num(x) + "\" y1=\"" + num(f.py0) + "\" x2=\"" + num(x) + "\" y2=\"" + num(f.py1) +
           "\" stroke=\"#eee\"/>\n";
    out += text(x, f.py1 + 16, tick_label(v, xt.step), "text-anchor=\"middle\"");
  }
  const int ny = static_cast<int>(std::llround((yt.hi - yt.lo) / yt.step));
  for (int i = 0; i <= ny; ++i) {
    const double v = yt.lo + i * yt.step;
    const double y = f.py1 - (v - yt.lo) / (yt.hi - yt.lo) * (f.py1 - f.py0);
    out += "<line x1=\"" + num(f.px0) + "\" y1=\"" + num(y) + "\" x2=\"" + num(f.px1) + "\" y2=\"" + num(y) +
           "\" stroke=\"#eee\"/>\n";
    out += text(f.px0 - 6, y + 4, log_y ? decade_label(static_cast<int>(std::llround(v))) : tick_label(v, yt.step),
                "text-anchor=\"end\"");
  }
  if (log_y && yt.step == 1.0 && ny <= 6) {  // minor ticks at 2..9 x 10^k when decades are few
    for (int i = 0; i < ny; ++i)
      for (int m = 2; m <= 9; ++m) {
        const double y = f.py1 - (i + std::log10(m)) / (yt.hi - yt.lo) * (f.py1 - f.py0);
        out += "<line x1=\"" + num(f.px0) + "\" y1=\"" + num(y) + "\" x2=\"" + num(f.px0 + 4) + "\" y2=\"" + num(y) +
               "\" stroke=\"black\"/>\n";
      }
  }
  out += "<rect x=\"" + num(f.px0) + "\" y=\"" + num(f.py0) + "\" width=\"" + num(f.px1 - f.px0) + "\" height=\"" +
         num(f.py1 - f.py0) + "\" fill=\"none\" stroke=\"black\"/>\n";
  out += text((f.px0 + f.px1) / 2, H - 18, xlabel, "text-anchor=\"middle\"");
  out += "<text x=\"18\" y=\"" + num((f.py0 + f.py1) / 2) + "\" text-anchor=\"middle\" transform=\"rotate(-90 18 " +
         num((f.py0 + f.py1) / 2) + ")\">" + xml_escape(ylabel) + "</text>\n";

  out += "<defs><clipPath id=\"plot\"><rect x=\"" + num(f.px0) + "\" y=\"" + num(f.py0) + "\" width=\"" +
         num(f.px1 - f.px0) + "\" height=\"" + num(f.py1 - f.py0) +
         "\"/></clipPath></defs>\n<g clip-path=\"url(#plot)\">\n";
  std::vector<LegendEntry> legend;
  const auto colors = series_colors(series);
  for (std::size_t i = 0; i < series.size(); ++i) {
    const auto& s = series[i];
    const std::string& c = colors[i];
    emit_polylines(out, f, s.pts, "fill=\"none\" stroke=\"" + c + "\" stroke-width=\"1.5\"");
    if (s.pts.size() <= kMarkerLimit)
      for (const auto& p : s.pts)
        if (f.valid(p))
          out +=
              "<circle cx=\"" + num(f.X(p.x())) + "\" cy=\"" + num(f.Y(p.y())) + "\" r=\"2.5\" fill=\"" + c + "\"/>\n";
    if (!s.label.empty()) legend.push_back({s.label, c, "", false});
  }
  out += "</g>\n";
  std::size_t longest = 0;
  for (const auto& e : legend) longest = std::max(longest, e.label.size());
  emit_legend(out, f.px1 - 46.0 - 7.0 * static_cast<double>(longest), f.py0 + 10, legend, true);
  out += "</svg>\n";
  write_file_atomic(path, out);
}

}  // namespace mppi
