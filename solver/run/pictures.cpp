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

std::string rgb(double r, double g, double b) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(std::clamp(r, 0.0, 255.0)),
                static_cast<int>(std::clamp(g, 0.0, 255.0)), static_cast<int>(std::clamp(b, 0.0, 255.0)));
  return buf;
}

// Light to dark blue as t goes 0 -> 1 (early trials light, late dark).
std::string blues(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return rgb(222 + (8 - 222) * t, 235 + (48 - 235) * t, 247 + (107 - 247) * t);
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

namespace {

struct View {
  // Camera from the front-left, above: screen axes in world coordinates.
  Eigen::Vector3d right, up;
  View() {
    const double az = 35.0 * M_PI / 180.0, el = 22.0 * M_PI / 180.0;
    right = Eigen::Vector3d(-std::sin(az), std::cos(az), 0.0);
    up = Eigen::Vector3d(-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el));
  }
  Eigen::Vector2d project(const Eigen::Vector3d& p) const { return {p.dot(right), p.dot(up)}; }
};

// One scale for every panel: the view's centre (cu, cv) and metres to pixels.
struct Framing {
  double cu = 0, cv = 0, scale = 1;
};

// The framing of the targets, the root and every shown pose's frames in panels of `panel` px.
Framing frame(const View& view, const model::Chain& chain, const problems::Problem& problem,
              const std::vector<std::vector<model::ModuleFrames>>& poses, double panel) {
  double umin = 1e9, umax = -1e9, vmin = 1e9, vmax = -1e9;
  auto grow = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d q = view.project(p);
    umin = std::min(umin, q.x()), umax = std::max(umax, q.x());
    vmin = std::min(vmin, q.y()), vmax = std::max(vmax, q.y());
  };
  grow(chain.X_WB().translation());
  for (const auto& t : problem.targets) grow(t.X_WT.translation());
  for (const auto& pose : poses) {
    for (const auto& f : pose) grow(f.distal.translation()), grow(f.joint.translation());
  }
  const double span = std::max({umax - umin, vmax - vmin, 0.2}) * 1.15;
  return {0.5 * (umin + umax), 0.5 * (vmin + vmax), (panel - 16) / span};
}

// One panel of a robot picture, its top left at (ox, oy): the projection into
// it and what it draws.
class Panel {
 public:
  Panel(Svg& s, const View& view, const Framing& f, double ox, double oy, double size)
      : s_(s), view_(view), f_(f), ox_(ox), oy_(oy), size_(size) {}

  Eigen::Vector2d at(const Eigen::Vector3d& p) const {
    const Eigen::Vector2d q = view_.project(p);
    return {ox_ + size_ / 2 + (q.x() - f_.cu) * f_.scale, oy_ + size_ / 2 - (q.y() - f_.cv) * f_.scale};
  }

  void triad(const Eigen::Isometry3d& X, double len, double width, double opacity) {
    const Eigen::Vector2d o = at(X.translation());
    const char* colours[3] = {"#d62728", "#2ca02c", "#1f77b4"};
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d e = at(X.translation() + len * X.linear().col(k));
      s_.line(o.x(), o.y(), e.x(), e.y(), colours[k], width,
              "stroke-linecap=\"round\" stroke-opacity=\"" + Svg::num(opacity) + "\"");
    }
  }

  // A target as what it asks for: a pose its frame, a position a ring, an axis target a ring and its axis (blue).
  void mark(const problems::Target& target, double len, double width, double opacity) {
    if (target.kind == model::TargetKind::kPose) return triad(target.X_WT, len, width, opacity);
    const Eigen::Vector2d o = at(target.X_WT.translation());
    s_.circle(o.x(), o.y(), 2 * width, "none", "#d62728", width, "stroke-opacity=\"" + Svg::num(opacity) + "\"");
    if (target.kind == model::TargetKind::kAxis) {
      const Eigen::Vector2d e = at(target.X_WT.translation() + len * target.axis);
      s_.line(o.x(), o.y(), e.x(), e.y(), "#1f77b4", width,
              "stroke-linecap=\"round\" stroke-opacity=\"" + Svg::num(opacity) + "\"");
    }
  }

  // The targets other than t: faint marks; past the panels' count, grey dots
  // as one path of zero-length round-capped segments (a 729-target picture
  // was 1.1 MB as a circle each), one per 1.5-px cell: the 3.2-px dots cover
  // their neighbours, and 100,000 targets draw as a few thousand.
  void other_targets(const problems::Problem& problem, std::size_t t, bool all_shown) {
    std::string dots;
    std::set<std::pair<long, long>> cells;
    for (std::size_t o = 0; o < problem.targets.size(); ++o) {
      if (o == t) continue;
      if (all_shown) {
        mark(problem.targets[o], 0.05, 1.2, 0.35);
      } else {
        const Eigen::Vector2d c = at(problem.targets[o].X_WT.translation());
        if (!cells.insert({std::lround(c.x() / 1.5), std::lround(c.y() / 1.5)}).second) continue;
        dots += "M" + Svg::num(c.x()) + " " + Svg::num(c.y()) + "h0";
      }
    }
    if (!dots.empty()) {
      s_.raw("<path class=\"other-targets\" d=\"" + dots +
             "\" fill=\"none\" stroke=\"#888\" stroke-width=\"3.2\" stroke-linecap=\"round\"/>\n");
    }
  }

  // Links root -> joint -> distal of every module, thick grey; joints coloured
  // by type, a module whose last joint slides drawn as a block on its sliding
  // part; the root.
  void robot(const model::Chain& chain, const std::vector<model::ModuleFrames>& frames) {
    const Eigen::Vector2d root = at(chain.X_WB().translation());
    std::string path = Svg::num(root.x()) + "," + Svg::num(root.y()) + " ";
    for (const auto& f : frames) {
      const Eigen::Vector2d a = at(f.joint.translation()), b = at(f.distal.translation());
      path += Svg::num(a.x()) + "," + Svg::num(a.y()) + " " + Svg::num(b.x()) + "," + Svg::num(b.y()) + " ";
    }
    s_.polyline(path, "#6d6d6d", 7, "stroke-linecap=\"round\" stroke-linejoin=\"round\"");
    s_.polyline(path, "#d9d9d9", 4, "stroke-linecap=\"round\" stroke-linejoin=\"round\"");
    for (std::size_t m = 0; m < frames.size(); ++m) {
      const model::ModuleSpec& spec = chain.module(static_cast<int>(m));
      const std::string colour = model::module_colour(chain.catalog(), chain.types()[m]);
      const auto& f = frames[m];
      if (spec.dof() == 0) continue;
      if (!spec.is_revolute(spec.dof() - 1)) {
        const Eigen::Vector2d a = at(f.joint.translation()), b = at(f.distal.translation());
        s_.line(a.x(), a.y(), b.x(), b.y(), colour, 8, "stroke-linecap=\"butt\"");
        s_.circle(a.x(), a.y(), 4.5, colour, "white", 1);
      } else {
        const Eigen::Vector2d a = at(f.joint.translation());
        s_.circle(a.x(), a.y(), 5.5, colour, "white", 1.2);
      }
    }
    s_.rect(root.x() - 6, root.y() - 6, 12, 12, "#444", "white", 1.5);
  }

  // The panel's number (target t) and its error.
  void caption(std::size_t t, double error) {
    s_.circle(ox_ + size_ - 16, oy_ + size_ - 16, 11, "white", "#333", 1.2);
    s_.text(ox_ + size_ - 16, oy_ + size_ - 12, std::to_string(t + 1), 12, "#111", "middle");
    s_.text(ox_ + 8, oy_ + size_ - 8, "|e| " + model::fixed(error, 4), 11, "#333");
  }

 private:
  Svg& s_;
  const View& view_;
  const Framing& f_;
  double ox_, oy_, size_;
};

constexpr const char* kLegendNote = "target: bold x/y/z = red/green/blue, end effector: thin";

// The legend's one row (a type 92 px, the root 60 px, then the note at ~0.6
// em a character): its width.
double legend_width(const problems::Problem& problem) {
  double legend = 60 + 0.6 * 11 * static_cast<double>(std::string(kLegendNote).size());
  for (model::ModuleType type : problem.types) legend += (*problem.catalog)[type].dof() == 0 ? 0 : 92;
  return legend;
}

void legend(Svg& s, const problems::Problem& problem, double lx, double ly) {
  for (model::ModuleType type : problem.types) {
    const model::ModuleSpec& spec = (*problem.catalog)[type];
    if (spec.dof() == 0) continue;
    s.circle(lx + 5, ly - 4, 5, model::module_colour(*problem.catalog, type));
    s.text(lx + 14, ly, spec.name + (spec.description.empty() ? "" : " " + spec.description), 11, "#333");
    lx += 92;
  }
  s.rect(lx, ly - 9, 10, 10, "#444");
  s.text(lx + 14, ly, "root", 11, "#333");
  s.text(lx + 60, ly, kLegendNote, 11, "#333");
}

}  // namespace

std::vector<std::size_t> panel_targets(std::size_t targets, std::size_t max_panels) {
  std::vector<std::size_t> out;
  if (targets <= max_panels) {
    for (std::size_t t = 0; t < targets; ++t) out.push_back(t);
  } else if (max_panels == 1) {
    out.push_back(0);
  } else {
    // Rounded k (T - 1) / (M - 1): strictly increasing, as T > M.
    for (std::size_t k = 0; k < max_panels; ++k) {
      out.push_back((k * (targets - 1) + (max_panels - 1) / 2) / (max_panels - 1));
    }
  }
  return out;
}

std::string robot_svg(const problems::Problem& problem, const DesignResult& d, const std::string& label, double panel,
                      std::size_t max_panels) {
  const model::Chain chain = problem.make_chain(d.design);
  const View view;
  const std::size_t T = problem.targets.size();
  const std::vector<std::size_t> shown = panel_targets(std::min(T, d.targets.size()), max_panels);
  const bool all_shown = shown.size() == T;
  std::vector<std::vector<model::ModuleFrames>> poses;
  for (std::size_t t : shown) poses.push_back(model::module_frames(chain, d.targets[t].q));
  const Framing framing = frame(view, chain, problem, poses, panel);
  const double head = 34, gap = 8, labelw = 150;
  // With few targets the panels alone are narrower than the legend.
  const double W = std::max(labelw + shown.size() * (panel + gap), labelw + legend_width(problem) + 8);
  const double H = head + panel + 40;
  Svg s(W, H);
  s.rect(0, 0, W, H, "white");
  s.text(8, head + panel / 2 - 6, label, 20, "#c00", "start", "font-weight=\"bold\"");
  s.text(8, head + panel / 2 + 16, problem.format(d.design.types), 14, "#c00", "start", "font-weight=\"bold\"");
  s.text(8, head + panel / 2 + 36, "E_task " + model::fixed(d.e_task, 3), 12, "#333");
  s.text(8, head + panel / 2 + 52, "E_design " + model::fixed(d.e_design, 3), 12, "#333");
  if (!all_shown) {
    s.text(8, head + panel / 2 + 68, std::to_string(shown.size()) + " of " + std::to_string(T) + " targets shown", 12,
           "#333");
  }
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const std::size_t t = shown[k];
    const double ox = labelw + k * (panel + gap), oy = head;
    s.rect(ox, oy, panel, panel, "#f1f1ee", "#ccc", 1, "rx=\"3\"");
    Panel p(s, view, framing, ox, oy, panel);
    p.other_targets(problem, t, all_shown);
    p.mark(problem.targets[t], 0.07, 2.4, 1.0);
    p.robot(chain, poses[k]);
    p.triad(Eigen::Isometry3d(model::end_effector_pose(chain, d.targets[t].q)), 0.045, 1.3, 0.9);
    p.caption(t, d.targets[t].error);
  }
  legend(s, problem, labelw, H - 14);
  return s.str();
}

}  // namespace rdopt::solver
