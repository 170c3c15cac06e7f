#include "rdopt/solver/run/pictures.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <cstdio>
#include <limits>

#include "rdopt/solver/run/run_folder.hpp"
#include "rdopt/solver/run/svg.hpp"
#include "rdopt/model/format.hpp"
#include "rdopt/model/kinematics.hpp"
#include "rdopt/model/robot_model.hpp"
#include "rdopt/solver/front/representatives.hpp"

namespace rdopt::solver {

namespace {

// Light to dark blue as t goes 0 -> 1 (early trials light, late dark).
std::string blues(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return Svg::rgb(222 + (8 - 222) * t, 235 + (48 - 235) * t, 247 + (107 - 247) * t);
}

double nice_step(double range, int ticks) {
  const double raw = range / ticks;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10 * p;
}

constexpr int kShades = 50;  // of the evaluated points, first to last

// A representative: its label box at (bx, by) and, if it is in view, a ring
// at (px, py) on the plot with a line to the box.
void representative_box(Svg& s, std::size_t k, const DesignResult& d, const model::Catalog& catalog, bool in_view,
                        double px, double py, double bx, double by, double bw, double bh) {
  if (in_view) {
    s.circle(px, py, 7, "none", "#d62728", 2);
    s.line(px + 7, py, bx, by + bh / 2 - 4, "#d62728", 1.2);
  }
  s.rect(bx, by, bw, bh - 8, "white", "#d62728", 1.5, "rx=\"4\"");
  const std::string label = "(" + representative_label(k) + ")";
  s.text(bx + 8, by + 18, label + "  " + catalog.format(d.design.types), 13, "#b00", "start", "font-weight=\"bold\"");
  s.text(bx + 8, by + 35, "E_task " + model::fixed(d.e_task, 3) + "   E_design " + model::fixed(d.e_design, 3), 12,
         "#333");
}

// The key of the evaluated points' shades, first to last, and of the front.
void colour_key(Svg& s, double kx, double ky) {
  s.rect(kx - 44, ky - 16, 360, 22, "white", "#ccc", 1, "fill-opacity=\"0.9\"");
  for (int i = 0; i < kShades; ++i) s.rect(kx + i * 3, ky - 10, 3, 8, blues(0.15 + 0.85 * i / (kShades - 1.0)));
  s.text(kx - 6, ky - 2, "first", 11, "#444", "end");
  s.text(kx + 156, ky - 2, "last evaluated", 11, "#444");
  s.circle(kx + 250, ky - 6, 3, "#d62728");
  s.text(kx + 258, ky - 2, "front", 11, "#444");
}

// The front plot's frame: its ranges (the reference box, narrowed to where
// the front and the marks are) and the map from objectives to the page.
struct PlotFrame {
  static constexpr double W = 900, H = 580, left = 70, right = 300, top = 44, bottom = 56;
  static constexpr double pw = W - left - right, ph = H - top - bottom;
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;

  PlotFrame(const RunResult& front, const FrontPlotOptions& o) {
    const auto in_box = [&](const DesignResult& d) {
      return d.e_task < front.reference_point[0] && d.e_design < front.reference_point[1];
    };
    double x = 0.0;
    for (const auto& d : front.designs) x = in_box(d) ? std::max(x, d.e_task) : x;
    for (const PlotMark& m : o.marks) x = std::max(x, m.e_task);
    const auto in_twin_box = [&](const TwinDesign& d) {
      return d.e_task < front.reference_point[0] && d.e_design < front.reference_point[1];
    };
    if (o.twin) {
      for (const TwinDesign& d : o.twin->designs) x = in_twin_box(d) ? std::max(x, d.e_task) : x;
    }
    xmax = o.e_task_max ? *o.e_task_max : std::min(front.reference_point[0], std::max(1.0, 1.25 * x + 0.2));
    // E_design over what is in view.
    double lo = front.reference_point[1], hi = 0.0;
    for (const auto& d : front.designs) {
      if (!in_box(d) || d.e_task > xmax) continue;
      lo = std::min(lo, d.e_design);
      hi = std::max(hi, d.e_design);
    }
    for (const PlotMark& m : o.marks) lo = std::min(lo, m.e_design), hi = std::max(hi, m.e_design);
    if (o.twin) {
      for (const TwinDesign& d : o.twin->designs) {
        if (in_twin_box(d) && d.e_task <= xmax) lo = std::min(lo, d.e_design), hi = std::max(hi, d.e_design);
      }
    }
    ymin = std::max(0.0, std::floor(lo - 0.5));
    ymax = std::min(front.reference_point[1], std::ceil(hi + 1.0));
    xmin = -0.05 * xmax;
  }
  double X(double v) const { return left + (v - xmin) / (xmax - xmin) * pw; }
  double Y(double v) const { return top + ph - (v - ymin) / (ymax - ymin) * ph; }
  bool inside(double e_task, double e_design) const { return e_task <= xmax && e_design <= ymax && e_design >= ymin; }
};

// Decimals a tick label needs to show multiples of `step` exactly (0.25: 2).
int tick_digits(double step) {
  int d = 0;
  for (double m = step; d < 6 && std::abs(m - std::round(m)) > 1e-9 * std::max(1.0, m); m *= 10) ++d;
  return d;
}

void axes(Svg& s, const PlotFrame& f, const std::string& title) {
  const double left = f.left, top = f.top, pw = f.pw, ph = f.ph;
  s.rect(0, 0, f.W, f.H, "white");
  s.text(left, 26, title, 15, "#111", "start", "font-weight=\"bold\"");
  s.rect(left, top, pw, ph, "#fafafa", "#999", 1);
  const double xs = nice_step(f.xmax - f.xmin, 6), ys = nice_step(f.ymax - f.ymin, 6);
  for (double v = 0; v <= f.xmax + 1e-9; v += xs) {
    s.line(f.X(v), top, f.X(v), top + ph, "#e6e6e6", 1);
    s.text(f.X(v), top + ph + 18, model::fixed(v, tick_digits(xs)), 12, "#333", "middle");
  }
  for (double v = std::ceil(f.ymin / ys) * ys; v <= f.ymax + 1e-9; v += ys) {
    s.line(left, f.Y(v), left + pw, f.Y(v), "#e6e6e6", 1);
    s.text(left - 8, f.Y(v) + 4, model::fixed(v, tick_digits(ys)), 12, "#333", "end");
  }
  s.text(left + pw / 2, f.H - 14, "E_task (sum of pose errors)", 14, "#111", "middle");
  s.text(20, top + ph / 2, "E_design (DOF + total length)", 14, "#111", "middle",
         "transform=\"rotate(-90 20 " + Svg::num(top + ph / 2) + ")\"");
}

// Every evaluated point, faint, thinned evenly to max_points, in the key's
// 50 shades from first to last (a path of dots per shade, in order).
void evaluated_points(Svg& s, const PlotFrame& f, const std::vector<TrialRecord>& trials, std::size_t max_points) {
  const std::size_t n = trials.size();
  const std::size_t stride = std::max<std::size_t>(1, (n + max_points - 1) / std::max<std::size_t>(1, max_points));
  std::vector<std::vector<std::pair<double, double>>> shade(kShades);
  for (std::size_t i = 0; i < n; i += stride) {
    const auto& t = trials[i];
    if (!f.inside(t.e_task, t.e_design)) continue;
    shade[static_cast<std::size_t>(i * kShades / n)].emplace_back(f.X(t.e_task), f.Y(t.e_design));
  }
  for (int k = 0; k < kShades; ++k)
    s.dots(shade[k], 1.6, blues(0.15 + 0.85 * k / (kShades - 1.0)), "stroke-opacity=\"0.55\"");
}

// The front: red points joined by its staircase.
void front_points(Svg& s, const PlotFrame& f, const RunResult& front) {
  std::vector<const DesignResult*> fr;
  for (const auto& d : front.designs) {
    if (f.inside(d.e_task, d.e_design)) fr.push_back(&d);
  }
  std::sort(fr.begin(), fr.end(), [](auto* a, auto* b) { return a->e_task < b->e_task; });
  std::string stair;
  for (std::size_t i = 0; i < fr.size(); ++i) {
    if (i > 0) stair += Svg::num(f.X(fr[i]->e_task)) + "," + Svg::num(f.Y(fr[i - 1]->e_design)) + " ";
    stair += Svg::num(f.X(fr[i]->e_task)) + "," + Svg::num(f.Y(fr[i]->e_design)) + " ";
  }
  if (!stair.empty()) s.polyline(stair, "#d62728", 1.0, "stroke-opacity=\"0.7\"");
  std::vector<std::pair<double, double>> dots;
  for (const auto* d : fr) dots.emplace_back(f.X(d->e_task), f.Y(d->e_design));
  s.dots(dots, 2.6, "#d62728");
}

// The marks: a black cross and its label each.
void marks(Svg& s, const PlotFrame& f, const std::vector<PlotMark>& marks) {
  for (const PlotMark& m : marks) {
    const double x = f.X(m.e_task), y = f.Y(m.e_design);
    s.line(x - 5, y - 5, x + 5, y + 5, "#000", 2);
    s.line(x - 5, y + 5, x + 5, y - 5, "#000", 2);
    s.text(x + 7, y - 5, m.label, 10, "#000");
  }
}

// The other front: grey dots where this problem's limits hold at its joint
// vectors, dark crosses where they break; and their key.
void twin_points(Svg& s, const PlotFrame& f, const TwinFront& twin) {
  std::vector<std::pair<double, double>> holds;
  for (const TwinDesign& d : twin.designs) {
    if (!f.inside(d.e_task, d.e_design)) continue;
    const double x = f.X(d.e_task), y = f.Y(d.e_design);
    if (!d.breaks()) {
      holds.emplace_back(x, y);
      continue;
    }
    s.line(x - 3.5, y - 3.5, x + 3.5, y + 3.5, "#5b2c00", 1.4);
    s.line(x - 3.5, y + 3.5, x + 3.5, y - 3.5, "#5b2c00", 1.4);
  }
  s.dots(holds, 2.4, "#8c8c8c", "stroke-opacity=\"0.8\"");
  const double kx = f.left + 10, ky = f.top + f.ph - 12;
  s.rect(kx - 4, ky - 30, 430, 40, "white", "#ccc", 1, "fill-opacity=\"0.9\"");
  s.circle(kx + 6, ky - 20, 2.4, "#8c8c8c");
  s.text(kx + 14, ky - 16, twin.label + ": holds this problem's limits", 11, "#444");
  s.line(kx + 2.5, ky - 3.5, kx + 9.5, ky + 3.5, "#5b2c00", 1.4);
  s.line(kx + 2.5, ky + 3.5, kx + 9.5, ky - 3.5, "#5b2c00", 1.4);
  s.text(kx + 14, ky + 4,
         twin.label + ": breaks them (" + std::to_string(twin.breaking()) + " of " +
             std::to_string(twin.designs.size()) + ")",
         11, "#444");
}

}  // namespace

std::string front_plot_svg(const problems::Problem& /*problem*/, const std::vector<TrialRecord>& trials,
                           const RunResult& front, const std::vector<std::size_t>& reps, const std::string& title,
                           const FrontPlotOptions& options) {
  const PlotFrame f(front, options);
  Svg s(f.W, f.H);
  axes(s, f, title);
  evaluated_points(s, f, trials, options.max_points);
  if (options.twin) twin_points(s, f, *options.twin);
  front_points(s, f, front);
  // Representatives: a ring on the plot and a label box on the right.
  const double bx = f.left + f.pw + 24, bw = f.W - bx - 10;
  const double bh = std::min(58.0, (f.ph - 10) / std::max<std::size_t>(1, reps.size()));
  for (std::size_t k = 0; k < reps.size(); ++k) {
    const auto& d = front.designs[reps[k]];
    representative_box(s, k, d, *front.catalog, f.inside(d.e_task, d.e_design), f.X(d.e_task), f.Y(d.e_design), bx,
                       f.top + 4 + k * bh, bw, bh);
  }
  marks(s, f, options.marks);
  if (!trials.empty()) colour_key(s, f.left + f.pw - 318, f.top + 20);
  return s.str();
}

}  // namespace rdopt::solver
