// Internal to solver/run. Small SVG writer for rdopt's plots and robot pictures (no dependencies).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace rdopt::solver {

class Svg {
 public:
  Svg(double width, double height);
  /// The document; `standalone` adds the XML prolog (inline SVG in HTML omits it).
  std::string str(bool standalone = true) const;

  void line(double x1, double y1, double x2, double y2, const std::string& stroke, double width,
            const std::string& extra = "");
  void circle(double cx, double cy, double r, const std::string& fill, const std::string& stroke = "none",
              double stroke_width = 0, const std::string& extra = "");
  void rect(double x, double y, double w, double h, const std::string& fill, const std::string& stroke = "none",
            double stroke_width = 0, const std::string& extra = "");
  void text(double x, double y, const std::string& s, double size, const std::string& fill = "#222",
            const std::string& anchor = "start", const std::string& extra = "");
  void polyline(const std::string& points, const std::string& stroke, double width, const std::string& extra = "");
  /// Dots of radius r at `centres` (x, y), all in one path of zero-length
  /// round-capped strokes: some 15 bytes a dot where a circle takes 110 (a
  /// front plot draws tens of thousands).
  void dots(const std::vector<std::pair<double, double>>& centres, double r, const std::string& colour,
            const std::string& extra = "");
  void raw(const std::string& s) { body_ += s; }

  static std::string escape(const std::string& s);
  /// "#rrggbb" of components 0-255 (clamped).
  static std::string rgb(double r, double g, double b);
  static std::string num(double x);

 private:
  double width_, height_;
  std::string body_;
};

}  // namespace rdopt::solver
