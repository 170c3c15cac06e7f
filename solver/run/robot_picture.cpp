// robot_svg: a design in its target poses, one isometric panel a target
// (pictures.hpp), with the workcell's obstacles behind it.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "rdopt/solver/run/pictures.hpp"
#include "rdopt/solver/run/svg.hpp"
#include "rdopt/model/format.hpp"
#include "rdopt/model/kinematics.hpp"
#include "rdopt/model/obstacle.hpp"
#include "rdopt/model/robot_model.hpp"

namespace rdopt::solver {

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
  /// Towards the viewer: larger is nearer.
  double depth(const Eigen::Vector3d& p) const { return p.dot(right.cross(up)); }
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

// A surface's edges where its faces meet at more than `degrees`, and its
// border (an edge of one face), its vertices one where their positions are
// (an STL repeats them): each as (from, to), once.
std::vector<std::pair<int, int>> feature_edges(const model::SurfaceMesh& m, double degrees) {
  const std::vector<int> same = model::same_position(m.vertices);
  std::map<std::pair<int, int>, std::vector<Eigen::Vector3d>> normals;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    if (n.norm() < 1e-15) continue;
    for (int k = 0; k < 3; ++k) normals[std::minmax(same[t[k]], same[t[(k + 1) % 3]])].push_back(n.normalized());
  }
  const double cos_limit = std::cos(degrees * M_PI / 180.0);
  std::vector<std::pair<int, int>> out;
  for (const auto& [edge, n] : normals) {
    if (n.size() != 2 || n[0].dot(n[1]) < cos_limit) out.push_back(edge);
  }
  return out;
}

// The workcell's obstacles as drawn: a plane as the square of it under
// what the panels frame (the root, the targets, the poses), and a little more.
std::vector<model::SurfaceMesh> obstacle_surfaces(const problems::Problem& problem, const model::Chain& chain,
                                                  const std::vector<std::vector<model::ModuleFrames>>& poses) {
  Eigen::AlignedBox3d box(chain.X_WB().translation());
  for (const auto& t : problem.targets) box.extend(t.X_WT.translation());
  for (const auto& pose : poses) {
    for (const auto& f : pose) box.extend(f.distal.translation()), box.extend(f.joint.translation());
  }
  const double half = std::max(0.2, 0.75 * box.diagonal().norm());
  std::vector<model::SurfaceMesh> out;
  for (const model::Obstacle& o : problem.workcell.obstacles) out.push_back(model::surface_mesh(o, box.center(), half));
  return out;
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

  // SVG path pieces: "x y" and "Mx yLx y".
  std::string point(const Eigen::Vector3d& p) const {
    const Eigen::Vector2d q = at(p);
    return Svg::num(q.x()) + " " + Svg::num(q.y());
  }
  std::string segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    return "M" + point(a) + "L" + point(b);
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

  // The obstacles, a translucent slate behind the robot, clipped to the
  // panel: faint faces (a closed solid's turned to the viewer, a plane's
  // square or a mesh's every face) farthest first, shaded by their slope to
  // the light, and their feature edges (where faces meet at more than 25
  // degrees, and a surface's border) drawn over them.
  void obstacles(const std::vector<model::SurfaceMesh>& surfaces, const std::string& clip_id) {
    if (surfaces.empty()) return;
    struct Face {
      double depth;
      const model::SurfaceMesh* mesh;
      std::array<int, 3> t;
      double shade;
    };
    std::vector<Face> faces;
    std::string edges;
    const Eigen::Vector3d toward = view_.right.cross(view_.up), light = Eigen::Vector3d(0.3, -0.4, 1.0).normalized();
    for (const model::SurfaceMesh& m : surfaces) {
      for (const auto& t : m.triangles) {
        const Eigen::Vector3d &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
        const Eigen::Vector3d n = (b - a).cross(c - a);
        if (n.norm() < 1e-15 || (m.closed && n.dot(toward) <= 0)) continue;
        faces.push_back({view_.depth((a + b + c) / 3.0), &m, t, std::abs(n.normalized().dot(light))});
      }
      for (const auto& [from, to] : feature_edges(m, 25.0)) edges += segment(m.vertices[from], m.vertices[to]);
    }
    std::sort(faces.begin(), faces.end(), [](const Face& x, const Face& y) { return x.depth < y.depth; });
    s_.raw("<clipPath id=\"" + clip_id + "\"><rect x=\"" + Svg::num(ox_) + "\" y=\"" + Svg::num(oy_) + "\" width=\"" +
           Svg::num(size_) + "\" height=\"" + Svg::num(size_) + "\"/></clipPath>\n");
    s_.raw("<g class=\"obstacles\" clip-path=\"url(#" + clip_id + ")\">\n");
    for (const Face& f : faces) {
      const Eigen::Vector3d &a = f.mesh->vertices[f.t[0]], &b = f.mesh->vertices[f.t[1]], &c = f.mesh->vertices[f.t[2]];
      const double g = 0.6 + 0.4 * f.shade;
      s_.raw("<path d=\"" + segment(a, b) + "L" + point(c) + "Z\" fill=\"" + Svg::rgb(112 * g, 128 * g, 150 * g) +
             "\" fill-opacity=\"0.22\"/>\n");
    }
    if (!edges.empty())
      s_.raw("<path d=\"" + edges + "\" fill=\"none\" stroke=\"#46506a\" stroke-opacity=\"0.55\"/>\n");
    s_.raw("</g>\n");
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

  // The panel's number (target t), its error and, in a workcell, the
  // distance of its closest pair.
  void caption(std::size_t t, const TargetResult& result) {
    s_.circle(ox_ + size_ - 16, oy_ + size_ - 16, 11, "white", "#333", 1.2);
    s_.text(ox_ + size_ - 16, oy_ + size_ - 12, std::to_string(t + 1), 12, "#111", "middle");
    s_.text(ox_ + 8, oy_ + size_ - 8, "|e| " + model::fixed(result.error, 4), 11, "#333");
    if (result.closest) {
      s_.text(ox_ + 8, oy_ + size_ - 22, "closest " + model::fixed(1000 * result.closest->distance, 1) + " mm", 11,
              "#333");
    }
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
  return legend + (problem.workcell.obstacles.empty() ? 0 : 80);
}

void legend(Svg& s, const problems::Problem& problem, double lx, double ly) {
  for (model::ModuleType type : problem.types) {
    const model::ModuleSpec& spec = (*problem.catalog)[type];
    if (spec.dof() == 0) continue;
    s.circle(lx + 5, ly - 4, 5, model::module_colour(*problem.catalog, type));
    s.text(lx + 14, ly, spec.name + (spec.description.empty() ? "" : " " + spec.description), 11, "#333");
    lx += 92;
  }
  if (!problem.workcell.obstacles.empty()) {
    s.rect(lx, ly - 9, 10, 10, "#7080a0", "none", 0, "fill-opacity=\"0.45\"");
    s.text(lx + 14, ly, "obstacle", 11, "#333");
    lx += 80;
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
  const std::vector<model::SurfaceMesh> surfaces = obstacle_surfaces(problem, chain, poses);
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
    p.obstacles(surfaces, "panel-" + std::to_string(k));
    p.other_targets(problem, t, all_shown);
    p.mark(problem.targets[t], 0.07, 2.4, 1.0);
    p.robot(chain, poses[k]);
    p.triad(Eigen::Isometry3d(model::end_effector_pose(chain, d.targets[t].q)), 0.045, 1.3, 0.9);
    p.caption(t, d.targets[t]);
  }
  legend(s, problem, labelw, H - 14);
  return s.str();
}

}  // namespace rdopt::solver
