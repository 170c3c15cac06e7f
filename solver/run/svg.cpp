#include "rdopt/solver/run/svg.hpp"

#include <algorithm>
#include <cstdio>

#include "rdopt/model/format.hpp"

namespace rdopt::solver {

Svg::Svg(double width, double height) : width_(width), height_(height) {}

std::string Svg::num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  return buf;
}

std::string Svg::escape(const std::string& s) { return model::xml_escape(s); }

std::string Svg::rgb(double r, double g, double b) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(std::clamp(r, 0.0, 255.0)),
                static_cast<int>(std::clamp(g, 0.0, 255.0)), static_cast<int>(std::clamp(b, 0.0, 255.0)));
  return buf;
}

std::string Svg::str(bool standalone) const {
  std::string head = standalone ? "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" : "";
  head += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width_) + "\" height=\"" + num(height_) +
          "\" viewBox=\"0 0 " + num(width_) + " " + num(height_) +
          "\" font-family=\"DejaVu Sans, Arial, sans-serif\">\n";
  return head + body_ + "</svg>\n";
}

void Svg::line(double x1, double y1, double x2, double y2, const std::string& stroke, double width,
               const std::string& extra) {
  body_ += "<line x1=\"" + num(x1) + "\" y1=\"" + num(y1) + "\" x2=\"" + num(x2) + "\" y2=\"" + num(y2) +
           "\" stroke=\"" + stroke + "\" stroke-width=\"" + num(width) + "\" " + extra + "/>\n";
}

void Svg::circle(double cx, double cy, double r, const std::string& fill, const std::string& stroke,
                 double stroke_width, const std::string& extra) {
  body_ += "<circle cx=\"" + num(cx) + "\" cy=\"" + num(cy) + "\" r=\"" + num(r) + "\" fill=\"" + fill +
           "\" stroke=\"" + stroke + "\" stroke-width=\"" + num(stroke_width) + "\" " + extra + "/>\n";
}

void Svg::rect(double x, double y, double w, double h, const std::string& fill, const std::string& stroke,
               double stroke_width, const std::string& extra) {
  body_ += "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) + "\" height=\"" + num(h) +
           "\" fill=\"" + fill + "\" stroke=\"" + stroke + "\" stroke-width=\"" + num(stroke_width) + "\" " + extra +
           "/>\n";
}

void Svg::text(double x, double y, const std::string& s, double size, const std::string& fill,
               const std::string& anchor, const std::string& extra) {
  body_ += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" font-size=\"" + num(size) + "\" fill=\"" + fill +
           "\" text-anchor=\"" + anchor + "\" " + extra + ">" + escape(s) + "</text>\n";
}

void Svg::dots(const std::vector<std::pair<double, double>>& centres, double r, const std::string& colour,
               const std::string& extra) {
  if (centres.empty()) return;
  body_ += "<path d=\"";
  for (const auto& [x, y] : centres) body_ += "M" + num(x) + " " + num(y) + "h0";
  body_ += "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"" + num(2 * r) + "\" stroke-linecap=\"round\" " +
           extra + "/>\n";
}

void Svg::polyline(const std::string& points, const std::string& stroke, double width, const std::string& extra) {
  body_ += "<polyline points=\"" + points + "\" fill=\"none\" stroke=\"" + stroke + "\" stroke-width=\"" + num(width) +
           "\" " + extra + "/>\n";
}

}  // namespace rdopt::solver
