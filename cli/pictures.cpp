#include "cli/pictures.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <cstdio>
#include <limits>

#include "cli/common.hpp"
#include "cli/svg.hpp"
#include "rdopt/model/kinematics.hpp"
#include "rdopt/model/robot_model.hpp"
#include "rdopt/solver/front/representatives.hpp"

namespace rdopt::cli {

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

}  // namespace

std::string front_plot_svg(const problems::Problem& /*problem*/, const std::vector<solver::TrialRecord>& trials,
                           const solver::RunResult& front, const std::vector<std::size_t>& reps,
                           const std::string& title, std::size_t max_points) {
  const double W = 900, H = 580, left = 70, right = 300, top = 44, bottom = 56;
  const double pw = W - left - right, ph = H - top - bottom;
  // Ranges: the reference box, narrowed to where the front is.
  double xmax = 0.0, ymin = front.reference_point[1], ymax = 0.0;
  for (const auto& d : front.designs) {
    if (d.e_task >= front.reference_point[0] || d.e_design >= front.reference_point[1]) continue;
    xmax = std::max(xmax, d.e_task);
    ymin = std::min(ymin, d.e_design);
    ymax = std::max(ymax, d.e_design);
  }
  xmax = std::min(front.reference_point[0], std::max(1.0, 1.25 * xmax + 0.2));
  ymin = std::max(0.0, std::floor(ymin - 0.5));
  ymax = std::min(front.reference_point[1], std::ceil(ymax + 1.0));
  const double xmin = -0.05 * xmax;
  auto X = [&](double v) { return left + (v - xmin) / (xmax - xmin) * pw; };
  auto Y = [&](double v) { return top + ph - (v - ymin) / (ymax - ymin) * ph; };
  Svg s(W, H);
  s.rect(0, 0, W, H, "white");
  s.text(left, 26, title, 15, "#111", "start", "font-weight=\"bold\"");
  s.rect(left, top, pw, ph, "#fafafa", "#999", 1);
  // Grid and ticks.
  const double xs = nice_step(xmax - xmin, 6), ys = nice_step(ymax - ymin, 6);
  for (double v = 0; v <= xmax + 1e-9; v += xs) {
    s.line(X(v), top, X(v), top + ph, "#e6e6e6", 1);
    s.text(X(v), top + ph + 18, fixed(v, xs < 1 ? 1 : 0), 12, "#333", "middle");
  }
  for (double v = std::ceil(ymin / ys) * ys; v <= ymax + 1e-9; v += ys) {
    s.line(left, Y(v), left + pw, Y(v), "#e6e6e6", 1);
    s.text(left - 8, Y(v) + 4, fixed(v, ys < 1 ? 1 : 0), 12, "#333", "end");
  }
  s.text(left + pw / 2, H - 14, "E_task (sum of pose errors)", 14, "#111", "middle");
  s.text(20, top + ph / 2, "E_design (DOF + total length)", 14, "#111", "middle",
         "transform=\"rotate(-90 20 " + Svg::num(top + ph / 2) + ")\"");
  // Every evaluated point, faint, thinned evenly to max_points, in the key's
  // 50 shades from first to last (a path of dots per shade, in order).
  const std::size_t n = trials.size();
  const std::size_t stride = std::max<std::size_t>(1, (n + max_points - 1) / std::max<std::size_t>(1, max_points));
  constexpr int kShades = 50;
  std::vector<std::vector<std::pair<double, double>>> shade(kShades);
  for (std::size_t i = 0; i < n; i += stride) {
    const auto& t = trials[i];
    if (t.e_task > xmax || t.e_design > ymax || t.e_design < ymin) continue;
    shade[static_cast<std::size_t>(i * kShades / n)].emplace_back(X(t.e_task), Y(t.e_design));
  }
  for (int k = 0; k < kShades; ++k) s.dots(shade[k], 1.6, blues(0.15 + 0.85 * k / (kShades - 1.0)), "stroke-opacity=\"0.55\"");
  // The front: red points joined by its staircase.
  std::vector<const solver::DesignResult*> fr;
  for (const auto& d : front.designs) {
    if (d.e_task <= xmax && d.e_design <= ymax && d.e_design >= ymin) fr.push_back(&d);
  }
  std::sort(fr.begin(), fr.end(), [](auto* a, auto* b) { return a->e_task < b->e_task; });
  std::string stair;
  for (std::size_t i = 0; i < fr.size(); ++i) {
    if (i > 0) stair += Svg::num(X(fr[i]->e_task)) + "," + Svg::num(Y(fr[i - 1]->e_design)) + " ";
    stair += Svg::num(X(fr[i]->e_task)) + "," + Svg::num(Y(fr[i]->e_design)) + " ";
  }
  if (!stair.empty()) s.polyline(stair, "#d62728", 1.0, "stroke-opacity=\"0.7\"");
  std::vector<std::pair<double, double>> front_dots;
  for (const auto* d : fr) front_dots.emplace_back(X(d->e_task), Y(d->e_design));
  s.dots(front_dots, 2.6, "#d62728");
  // Representatives: a ring on the plot and a label box on the right.
  const double bx = left + pw + 24, bw = W - bx - 10;
  const double bh = std::min(58.0, (ph - 10) / std::max<std::size_t>(1, reps.size()));
  for (std::size_t k = 0; k < reps.size(); ++k) {
    const auto& d = front.designs[reps[k]];
    const double px = X(d.e_task), py = Y(d.e_design);
    const double by = top + 4 + k * bh;
    s.circle(px, py, 7, "none", "#d62728", 2);
    s.line(px + 7, py, bx, by + bh / 2 - 4, "#d62728", 1.2);
    s.rect(bx, by, bw, bh - 8, "white", "#d62728", 1.5, "rx=\"4\"");
    const std::string label = "(" + solver::representative_label(k) + ")";
    s.text(bx + 8, by + 18, label + "  " + front.catalog->format(d.design.types), 13, "#b00", "start",
           "font-weight=\"bold\"");
    s.text(bx + 8, by + 35, "E_task " + fixed(d.e_task, 3) + "   E_design " + fixed(d.e_design, 3), 12, "#333");
  }
  // Colour key.
  if (n > 0) {
    const double ky = top + 20, kx = left + pw - 318;
    s.rect(kx - 44, ky - 16, 360, 22, "white", "#ccc", 1, "fill-opacity=\"0.9\"");
    for (int i = 0; i < kShades; ++i) s.rect(kx + i * 3, ky - 10, 3, 8, blues(0.15 + 0.85 * i / (kShades - 1.0)));
    s.text(kx - 6, ky - 2, "first", 11, "#444", "end");
    s.text(kx + 156, ky - 2, "last evaluated", 11, "#444");
    s.circle(kx + 250, ky - 6, 3, "#d62728");
    s.text(kx + 258, ky - 2, "front", 11, "#444");
  }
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

std::string robot_svg(const problems::Problem& problem, const solver::DesignResult& d, const std::string& label,
                      double panel, std::size_t max_panels) {
  const model::Chain chain = problem.make_chain(d.design);
  const View view;
  const std::size_t T = problem.targets.size();
  const std::vector<std::size_t> shown = panel_targets(std::min(T, d.targets.size()), max_panels);
  const bool all_shown = shown.size() == T;
  // One scale for every panel: the targets, the root and every pose's frames.
  std::vector<std::vector<model::ModuleFrames>> poses;
  double umin = 1e9, umax = -1e9, vmin = 1e9, vmax = -1e9;
  auto grow = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d q = view.project(p);
    umin = std::min(umin, q.x()), umax = std::max(umax, q.x());
    vmin = std::min(vmin, q.y()), vmax = std::max(vmax, q.y());
  };
  grow(chain.X_WB().translation());
  for (const auto& t : problem.targets) grow(t.X_WT.translation());
  for (std::size_t t : shown) {
    poses.push_back(model::module_frames(chain, d.targets[t].q));
    for (const auto& f : poses.back()) grow(f.distal.translation()), grow(f.joint.translation());
  }
  const double span = std::max({umax - umin, vmax - vmin, 0.2}) * 1.15;
  const double cu = 0.5 * (umin + umax), cv = 0.5 * (vmin + vmax);
  const double scale = (panel - 16) / span;
  const double head = 34, gap = 8, labelw = 150;
  // The legend's one row (a type 92 px, the root 60 px, then the note at
  // ~0.6 em a character) sets the least width: with few targets the panels
  // alone are narrower than it.
  const std::string note = "target: bold x/y/z = red/green/blue, end effector: thin";
  double legend = 60 + 0.6 * 11 * static_cast<double>(note.size());
  for (model::ModuleType type : problem.types) legend += (*problem.catalog)[type].dof() == 0 ? 0 : 92;
  const double W = std::max(labelw + shown.size() * (panel + gap), labelw + legend + 8), H = head + panel + 40;
  Svg s(W, H);
  s.rect(0, 0, W, H, "white");
  s.text(8, head + panel / 2 - 6, label, 20, "#c00", "start", "font-weight=\"bold\"");
  s.text(8, head + panel / 2 + 16, problem.format(d.design.types), 14, "#c00", "start", "font-weight=\"bold\"");
  s.text(8, head + panel / 2 + 36, "E_task " + fixed(d.e_task, 3), 12, "#333");
  s.text(8, head + panel / 2 + 52, "E_design " + fixed(d.e_design, 3), 12, "#333");
  if (!all_shown) {
    s.text(8, head + panel / 2 + 68, std::to_string(shown.size()) + " of " + std::to_string(T) + " targets shown", 12,
           "#333");
  }
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const std::size_t t = shown[k];
    const double ox = labelw + k * (panel + gap), oy = head;
    auto P = [&](const Eigen::Vector3d& p) {
      const Eigen::Vector2d q = view.project(p);
      return Eigen::Vector2d(ox + panel / 2 + (q.x() - cu) * scale, oy + panel / 2 - (q.y() - cv) * scale);
    };
    s.rect(ox, oy, panel, panel, "#f1f1ee", "#ccc", 1, "rx=\"3\"");
    auto triad = [&](const Eigen::Isometry3d& X, double len, double width, double opacity) {
      const Eigen::Vector2d o = P(X.translation());
      const char* colours[3] = {"#d62728", "#2ca02c", "#1f77b4"};
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector2d e = P(X.translation() + len * X.linear().col(k));
        s.line(o.x(), o.y(), e.x(), e.y(), colours[k], width,
               "stroke-linecap=\"round\" stroke-opacity=\"" + Svg::num(opacity) + "\"");
      }
    };
    // A target as what it asks for: a pose its frame, a position a ring, an axis target a ring and its axis (blue).
    auto mark = [&](const problems::Target& target, double len, double width, double opacity) {
      if (target.kind == model::TargetKind::kPose) return triad(target.X_WT, len, width, opacity);
      const Eigen::Vector2d o = P(target.X_WT.translation());
      s.circle(o.x(), o.y(), 2 * width, "none", "#d62728", width, "stroke-opacity=\"" + Svg::num(opacity) + "\"");
      if (target.kind == model::TargetKind::kAxis) {
        const Eigen::Vector2d e = P(target.X_WT.translation() + len * target.axis);
        s.line(o.x(), o.y(), e.x(), e.y(), "#1f77b4", width,
               "stroke-linecap=\"round\" stroke-opacity=\"" + Svg::num(opacity) + "\"");
      }
    };
    // The other targets: faint marks; past the panels' count, grey dots as
    // one path of zero-length round-capped segments (a 729-target picture was
    // 1.1 MB as a circle each), one per 1.5-px cell: the 3.2-px dots cover
    // their neighbours, and 100,000 targets draw as a few thousand.
    std::string dots;
    std::set<std::pair<long, long>> cells;
    for (std::size_t o = 0; o < T; ++o) {
      if (o == t) continue;
      if (all_shown) {
        mark(problem.targets[o], 0.05, 1.2, 0.35);
      } else {
        const Eigen::Vector2d c = P(problem.targets[o].X_WT.translation());
        if (!cells.insert({std::lround(c.x() / 1.5), std::lround(c.y() / 1.5)}).second) continue;
        dots += "M" + Svg::num(c.x()) + " " + Svg::num(c.y()) + "h0";
      }
    }
    if (!dots.empty()) {
      s.raw("<path class=\"other-targets\" d=\"" + dots +
            "\" fill=\"none\" stroke=\"#888\" stroke-width=\"3.2\" stroke-linecap=\"round\"/>\n");
    }
    mark(problem.targets[t], 0.07, 2.4, 1.0);
    // Links: root -> joint -> distal of every module, thick grey.
    const Eigen::Vector2d root = P(chain.X_WB().translation());
    std::string path = Svg::num(root.x()) + "," + Svg::num(root.y()) + " ";
    for (const auto& f : poses[k]) {
      const Eigen::Vector2d a = P(f.joint.translation()), b = P(f.distal.translation());
      path += Svg::num(a.x()) + "," + Svg::num(a.y()) + " " + Svg::num(b.x()) + "," + Svg::num(b.y()) + " ";
    }
    s.polyline(path, "#6d6d6d", 7, "stroke-linecap=\"round\" stroke-linejoin=\"round\"");
    s.polyline(path, "#d9d9d9", 4, "stroke-linecap=\"round\" stroke-linejoin=\"round\"");
    // Joints, coloured by type; a module whose last joint slides drawn as a block on its sliding part.
    for (std::size_t m = 0; m < poses[k].size(); ++m) {
      const model::ModuleSpec& spec = chain.module(static_cast<int>(m));
      const std::string colour = model::module_colour(chain.catalog(), chain.types()[m]);
      const auto& f = poses[k][m];
      if (spec.dof() == 0) continue;
      if (!spec.is_revolute(spec.dof() - 1)) {
        const Eigen::Vector2d a = P(f.joint.translation()), b = P(f.distal.translation());
        s.line(a.x(), a.y(), b.x(), b.y(), colour, 8, "stroke-linecap=\"butt\"");
        s.circle(a.x(), a.y(), 4.5, colour, "white", 1);
      } else {
        const Eigen::Vector2d a = P(f.joint.translation());
        s.circle(a.x(), a.y(), 5.5, colour, "white", 1.2);
      }
    }
    s.rect(root.x() - 6, root.y() - 6, 12, 12, "#444", "white", 1.5);  // the root
    triad(Eigen::Isometry3d(model::end_effector_pose(chain, d.targets[t].q)), 0.045, 1.3, 0.9);
    // Panel number and this target's error.
    s.circle(ox + panel - 16, oy + panel - 16, 11, "white", "#333", 1.2);
    s.text(ox + panel - 16, oy + panel - 12, std::to_string(t + 1), 12, "#111", "middle");
    s.text(ox + 8, oy + panel - 8, "|e| " + fixed(d.targets[t].error, 4), 11, "#333");
  }
  // Legend.
  double lx = labelw, ly = H - 14;
  for (model::ModuleType type : problem.types) {
    const model::ModuleSpec& spec = (*problem.catalog)[type];
    if (spec.dof() == 0) continue;
    s.circle(lx + 5, ly - 4, 5, model::module_colour(*problem.catalog, type));
    s.text(lx + 14, ly, spec.name + (spec.description.empty() ? "" : " " + spec.description), 11, "#333");
    lx += 92;
  }
  s.rect(lx, ly - 9, 10, 10, "#444");
  s.text(lx + 14, ly, "root", 11, "#333");
  s.text(lx + 60, ly, note, 11, "#333");
  return s.str();
}

}  // namespace rdopt::cli
