#include "flowcert/apps/svg_canvas.h"

#include "flowcert/io/decimal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace flowcert::app {

namespace {

constexpr double kTitleBand = 46, kMargin = 12, kLegendWidth = 330, kLegendRow = 20, kCaptionRow = 16;

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  return buffer;
}

/// A round tick step for `span`: 1, 2 or 5 times a power of ten, at most `intervals` of them.
double tick_step(double span, int intervals) {
  const double unit = std::pow(10, std::floor(std::log10(span / intervals)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (span / (m * unit) <= intervals) return m * unit;
  return 10 * unit;
}

std::string tick_label(double v) {
  char label[32];
  std::snprintf(label, sizeof label, "%.3g", v);
  return label;
}

}  // namespace

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

void Frame::include(double x, double y) {
  lo[0] = std::min(lo[0], x), hi[0] = std::max(hi[0], x);
  lo[1] = std::min(lo[1], y), hi[1] = std::max(hi[1], y);
}

bool Frame::contains(double x, double y) const { return x >= lo[0] && x <= hi[0] && y >= lo[1] && y <= hi[1]; }

Frame Frame::padded(double fraction) const {
  Frame f = *this;
  const double pad = fraction * std::max({width(), height(), 1e-12});
  for (int a = 0; a < 2; ++a) f.lo[a] -= pad, f.hi[a] += pad;
  return f;
}

MarkerShape marker_for_index(int index) {
  switch (index) {
    case 0: return MarkerShape::Circle;
    case 1: return MarkerShape::Diamond;
    case 2: return MarkerShape::Triangle;
    default: return MarkerShape::Square;
  }
}

std::string marker_svg(const MarkerStyle& s, double px, double py, const std::string& attributes) {
  const std::string paint = " fill=\"" + s.fill + "\" stroke=\"" + s.stroke + "\" stroke-width=\"" +
                            num(s.stroke_width) + "\"" + (attributes.empty() ? "" : " " + attributes) + "/>";
  const double r = s.size;
  switch (s.shape) {
    case MarkerShape::Circle:
      return "<circle cx=\"" + num(px) + "\" cy=\"" + num(py) + "\" r=\"" + num(r) + "\"" + paint;
    case MarkerShape::Square:
      return "<rect x=\"" + num(px - r) + "\" y=\"" + num(py - r) + "\" width=\"" + num(2 * r) + "\" height=\"" +
             num(2 * r) + "\"" + paint;
    case MarkerShape::Triangle: {
      const double h = 1.25 * r;
      return "<polygon points=\"" + num(px) + "," + num(py - h) + " " + num(px - h) + "," + num(py + 0.8 * h) + " " +
             num(px + h) + "," + num(py + 0.8 * h) + "\"" + paint;
    }
    case MarkerShape::Diamond: {
      const double h = 1.3 * r;
      return "<polygon points=\"" + num(px) + "," + num(py - h) + " " + num(px + h) + "," + num(py) + " " + num(px) +
             "," + num(py + h) + " " + num(px - h) + "," + num(py) + "\"" + paint;
    }
    case MarkerShape::Cross: {
      const double h = 1.2 * r;
      return "<path d=\"M" + num(px - h) + "," + num(py - h) + " L" + num(px + h) + "," + num(py + h) + " M" +
             num(px - h) + "," + num(py + h) + " L" + num(px + h) + "," + num(py - h) + "\" fill=\"none\" stroke=\"" +
             (s.stroke == "none" ? s.fill : s.stroke) + "\" stroke-width=\"" + num(std::max(2.0, s.stroke_width)) +
             "\"" + (attributes.empty() ? "" : " " + attributes) + "/>";
    }
  }
  return "";
}

SvgCanvas::SvgCanvas(const Frame& frame, double plot_size, std::string title)
    : frame_(frame), title_(std::move(title)) {
  const double w = std::max(frame.width(), 1e-12), h = std::max(frame.height(), 1e-12);
  scale_ = plot_size / std::max(w, h);
  plot_w_ = w * scale_, plot_h_ = h * scale_;
}

double SvgCanvas::x(double world_x) const { return kMargin + (world_x - frame_.lo[0]) * scale_; }
double SvgCanvas::y(double world_y) const { return kTitleBand + (frame_.hi[1] - world_y) * scale_; }

void SvgCanvas::legend_marker(const MarkerStyle& style, const std::string& label) {
  legend_.push_back({marker_svg(style, 15, 0), label});
}

void SvgCanvas::legend_line(const std::string& stroke, double width, const std::string& dash,
                            const std::string& label) {
  legend_.push_back({"<line x1=\"2\" y1=\"0\" x2=\"28\" y2=\"0\" stroke=\"" + stroke + "\" stroke-width=\"" + num(width) +
                         "\"" + (dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\"") + "/>",
                     label});
}

void SvgCanvas::legend_patch(const std::string& fill, double opacity, const std::string& label) {
  legend_.push_back({"<rect x=\"4\" y=\"-6\" width=\"22\" height=\"12\" fill=\"" + fill + "\" fill-opacity=\"" +
                         num(opacity) + "\" stroke=\"" + fill + "\"/>",
                     label});
}

void SvgCanvas::legend_note(const std::string& text) { legend_.push_back({"", text}); }

std::string SvgCanvas::document(bool xml_declaration) const {
  const double legend_x = kMargin + plot_w_ + 20;
  const double legend_h = 28 + kLegendRow * static_cast<double>(legend_.size());
  const double body_h = std::max(plot_h_, legend_h);
  const double width = legend_x + kLegendWidth;
  const double height = kTitleBand + body_h + 10 + kCaptionRow * static_cast<double>(captions_.size()) + 8;
  std::ostringstream out;
  if (xml_declaration) out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(width) << "\" height=\""
      << num(height) << "\" viewBox=\"0 0 " << num(width) << " " << num(height)
      << "\" font-family=\"Helvetica, Arial, sans-serif\">\n"
      << "<title>" << xml_escape(title_) << "</title>\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text class=\"figure-title\" x=\"" << num(kMargin) << "\" y=\"28\" font-size=\"17\" font-weight=\"bold\">"
      << xml_escape(title_) << "</text>\n";
  const std::string clip = id_ + "-clip";
  out << "<defs><clipPath id=\"" << clip << "\"><rect x=\"" << num(kMargin) << "\" y=\"" << num(kTitleBand)
      << "\" width=\"" << num(plot_w_) << "\" height=\"" << num(plot_h_) << "\"/></clipPath></defs>\n"
      << "<rect class=\"plot-area\" x=\"" << num(kMargin) << "\" y=\"" << num(kTitleBand) << "\" width=\""
      << num(plot_w_) << "\" height=\"" << num(plot_h_) << "\" fill=\"none\" stroke=\"#bbbbbb\"/>\n"
      << "<g class=\"plot\" clip-path=\"url(#" << clip << ")\">\n"
      << plot_.str() << "</g>\n";
  out << "<g class=\"legend\" transform=\"translate(" << num(legend_x) << "," << num(kTitleBand) << ")\">\n"
      << "<rect x=\"0\" y=\"0\" width=\"" << num(kLegendWidth - 12) << "\" height=\"" << num(legend_h)
      << "\" fill=\"#fafafa\" stroke=\"#cccccc\"/>\n"
      << "<text x=\"8\" y=\"18\" font-size=\"13\" font-weight=\"bold\">Legend</text>\n";
  for (std::size_t i = 0; i < legend_.size(); ++i) {
    const double row_y = 36 + kLegendRow * static_cast<double>(i);
    out << "<g class=\"legend-entry\" transform=\"translate(6," << num(row_y) << ")\">" << legend_[i].sample_svg
        << "<text x=\"" << (legend_[i].sample_svg.empty() ? 4 : 34) << "\" y=\"4\" font-size=\"12\">"
        << xml_escape(legend_[i].label) << "</text></g>\n";
  }
  out << "</g>\n";
  for (std::size_t i = 0; i < captions_.size(); ++i)
    out << "<text class=\"caption\" x=\"" << num(kMargin) << "\" y=\""
        << num(kTitleBand + body_h + 22 + kCaptionRow * static_cast<double>(i)) << "\" font-size=\"11\" fill=\"#444444\">"
        << xml_escape(captions_[i]) << "</text>\n";
  out << "</svg>\n";
  return out.str();
}

std::string line_chart_svg(const std::string& title, const std::string& x_label, const std::string& y_label,
                           const std::vector<ChartSeries>& series, bool xml_declaration) {
  double x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
  for (const ChartSeries& s : series)
    for (const auto& [px, py] : s.points)
      if (std::isfinite(py) && std::isfinite(px)) {
        x_hi = std::max(x_hi, px);
        y_lo = std::min(y_lo, py), y_hi = std::max(y_hi, py);
      }
  if (y_lo > y_hi) x_hi = 1, y_lo = 0.1, y_hi = 1;  // nothing to draw: an empty frame
  const double x_lo = 0;  // the ε axis starts at 0
  if (!(x_hi > x_lo)) x_hi = x_lo + 1;
  // round ticks: a step of 1, 2 or 5 times a power of ten, at most 7 intervals
  double x_step = std::pow(10, std::floor(std::log10(x_hi / 7)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (x_hi / (m * std::pow(10, std::floor(std::log10(x_hi / 7)))) <= 7) {
      x_step = m * std::pow(10, std::floor(std::log10(x_hi / 7)));
      break;
    }
  const int x_ticks = static_cast<int>(std::ceil(x_hi / x_step - 1e-9));
  x_hi = x_step * x_ticks;
  const bool log_y = y_lo > 0;
  double t_lo, t_hi;  // axis range: decades (log) or values (linear)
  if (log_y) {
    t_lo = std::floor(std::log10(y_lo)), t_hi = std::max(std::ceil(std::log10(y_hi)), t_lo + 1);
  } else {
    const double pad = 0.05 * std::max(y_hi - y_lo, 1e-12);
    t_lo = y_lo - pad, t_hi = y_hi + pad;
  }
  const double left = 78, top = 46, w = 520, h = 340, legend_x = left + w + 24, width = legend_x + 330;
  const double height = top + h + 56;
  auto X = [&](double v) { return left + (v - x_lo) / (x_hi - x_lo) * w; };
  auto Y = [&](double v) { return top + (t_hi - (log_y ? std::log10(v) : v)) / (t_hi - t_lo) * h; };
  auto drawable = [&](double px, double py) { return std::isfinite(px) && std::isfinite(py) && (!log_y || py > 0); };
  std::ostringstream out;
  if (xml_declaration) out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(width) << "\" height=\""
      << num(height) << "\" viewBox=\"0 0 " << num(width) << " " << num(height)
      << "\" font-family=\"Helvetica, Arial, sans-serif\">\n<title>" << xml_escape(title) << "</title>\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text class=\"figure-title\" x=\"12\" y=\"28\" font-size=\"16\" font-weight=\"bold\">" << xml_escape(title)
      << "</text>\n<g class=\"axes\" font-size=\"11\">\n"
      << "<rect x=\"" << num(left) << "\" y=\"" << num(top) << "\" width=\"" << num(w) << "\" height=\"" << num(h)
      << "\" fill=\"none\" stroke=\"#888888\"/>\n";
  const int y_ticks = log_y ? static_cast<int>(t_hi - t_lo) : 6;
  for (int i = 0; i <= y_ticks; ++i) {
    const double t = t_lo + (t_hi - t_lo) * i / y_ticks;
    const double v = log_y ? std::pow(10, t) : t;
    char label[32];
    if (log_y)
      std::snprintf(label, sizeof label, "1e%d", static_cast<int>(std::lround(t)));
    else
      std::snprintf(label, sizeof label, "%.3g", v);
    out << "<line x1=\"" << num(left) << "\" y1=\"" << num(Y(v)) << "\" x2=\"" << num(left + w) << "\" y2=\""
        << num(Y(v)) << "\" stroke=\"#e4e4e4\"/>\n<text x=\"" << num(left - 6) << "\" y=\"" << num(Y(v) + 4)
        << "\" text-anchor=\"end\">" << label << "</text>\n";
  }
  for (int i = 0; i <= x_ticks; ++i) {
    const double v = x_lo + x_step * i;
    char label[32];
    std::snprintf(label, sizeof label, "%.3g", v);
    out << "<line x1=\"" << num(X(v)) << "\" y1=\"" << num(top + h) << "\" x2=\"" << num(X(v)) << "\" y2=\""
        << num(top + h + 5) << "\" stroke=\"#888888\"/>\n<text x=\"" << num(X(v)) << "\" y=\"" << num(top + h + 18)
        << "\" text-anchor=\"middle\">" << label << "</text>\n";
  }
  out << "<text x=\"" << num(left + w / 2) << "\" y=\"" << num(top + h + 38) << "\" text-anchor=\"middle\">"
      << xml_escape(x_label) << "</text>\n<text transform=\"translate(16," << num(top + h / 2)
      << ") rotate(-90)\" text-anchor=\"middle\">" << xml_escape(y_label + (log_y ? " (log scale)" : ""))
      << "</text>\n</g>\n";
  for (std::size_t k = 0; k < series.size(); ++k) {
    const ChartSeries& s = series[k];
    out << "<g class=\"series\" data-label=\"" << xml_escape(s.label) << "\">\n<polyline fill=\"none\" stroke=\""
        << s.colour << "\" stroke-width=\"2\"" << (s.dash.empty() ? "" : " stroke-dasharray=\"" + s.dash + "\"")
        << " points=\"";
    for (const auto& [px, py] : s.points)
      if (drawable(px, py)) out << num(X(px)) << "," << num(Y(py)) << " ";
    out << "\"/>\n";
    if (s.markers)
      for (const auto& [px, py] : s.points)
        if (drawable(px, py)) {
          char data[128];
          std::snprintf(data, sizeof data, "class=\"data-point\" data-x=\"%s\" data-y=\"%s\"",
                        shortest_decimal(px).c_str(), shortest_decimal(py).c_str());
          out << marker_svg({MarkerShape::Circle, 3.5, s.colour, "white", 1}, X(px), Y(py), data) << "\n";
        }
    out << "</g>\n";
    const double ly = top + 14 + 22 * static_cast<double>(k);
    out << "<g class=\"legend-entry\"><line x1=\"" << num(legend_x) << "\" y1=\"" << num(ly) << "\" x2=\""
        << num(legend_x + 28) << "\" y2=\"" << num(ly) << "\" stroke=\"" << s.colour << "\" stroke-width=\"2\""
        << (s.dash.empty() ? "" : " stroke-dasharray=\"" + s.dash + "\"") << "/>";
    if (s.markers) out << marker_svg({MarkerShape::Circle, 3.5, s.colour, "white", 1}, legend_x + 14, ly);
    out << "<text x=\"" << num(legend_x + 36) << "\" y=\"" << num(ly + 4) << "\" font-size=\"12\">"
        << xml_escape(s.label) << "</text></g>\n";
  }
  out << "</svg>\n";
  return out.str();
}

std::string scatter_chart_svg(const std::string& title, const std::string& x_label, const std::string& y_label,
                              const std::vector<ScatterPoint>& points, double width, double height) {
  double x_hi = 0, y_lo = 0, y_hi = 0;  // 0 is always on both axes
  for (const ScatterPoint& p : points)
    if (std::isfinite(p.x) && std::isfinite(p.y)) {
      x_hi = std::max(x_hi, p.x);
      y_lo = std::min(y_lo, p.y), y_hi = std::max(y_hi, p.y);
    }
  if (!(x_hi > 0)) x_hi = 1;
  if (!(y_hi > y_lo)) y_hi = y_lo + 1;
  const double x_step = tick_step(x_hi, 4);
  x_hi = x_step * std::ceil(x_hi / x_step - 1e-9);
  const double y_step = tick_step(y_hi - y_lo, 4);
  y_lo = y_step * std::floor(y_lo / y_step + 1e-9), y_hi = y_step * std::ceil(y_hi / y_step - 1e-9);
  const double left = 58, top = 30, right = 12, bottom = 40;
  const double w = width - left - right, h = height - top - bottom;
  auto X = [&](double v) { return left + v / x_hi * w; };
  auto Y = [&](double v) { return top + (y_hi - v) / (y_hi - y_lo) * h; };
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(width) << "\" height=\""
      << num(height) << "\" viewBox=\"0 0 " << num(width) << " " << num(height)
      << "\" font-family=\"Helvetica, Arial, sans-serif\">\n<title>" << xml_escape(title) << "</title>\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text class=\"figure-title\" x=\"8\" y=\"18\" font-size=\"13\" font-weight=\"bold\">" << xml_escape(title)
      << "</text>\n<g class=\"axes\" font-size=\"10\">\n<rect x=\"" << num(left) << "\" y=\"" << num(top)
      << "\" width=\"" << num(w) << "\" height=\"" << num(h) << "\" fill=\"none\" stroke=\"#888888\"/>\n";
  const long y_first = std::lround(y_lo / y_step), y_last = std::lround(y_hi / y_step);
  for (long k = y_first; k <= y_last; ++k) {
    const double t = static_cast<double>(k) * y_step;  // k = 0 is an exact 0
    out << "<line x1=\"" << num(left) << "\" y1=\"" << num(Y(t)) << "\" x2=\"" << num(left + w) << "\" y2=\""
        << num(Y(t)) << "\" stroke=\"#e4e4e4\"/>\n<text x=\"" << num(left - 4) << "\" y=\"" << num(Y(t) + 3.5)
        << "\" text-anchor=\"end\">" << tick_label(t) << "</text>\n";
  }
  const long x_last = std::lround(x_hi / x_step);
  for (long k = 0; k <= x_last; ++k) {
    const double v = static_cast<double>(k) * x_step;
    out << "<line x1=\"" << num(X(v)) << "\" y1=\"" << num(top + h) << "\" x2=\"" << num(X(v)) << "\" y2=\""
        << num(top + h + 4) << "\" stroke=\"#888888\"/>\n<text x=\"" << num(X(v)) << "\" y=\"" << num(top + h + 15)
        << "\" text-anchor=\"middle\">" << tick_label(v) << "</text>\n";
  }
  out << "<text x=\"" << num(left + w / 2) << "\" y=\"" << num(top + h + 32) << "\" text-anchor=\"middle\">"
      << xml_escape(x_label) << "</text>\n<text transform=\"translate(13," << num(top + h / 2)
      << ") rotate(-90)\" text-anchor=\"middle\">" << xml_escape(y_label) << "</text>\n</g>\n"
      << "<line class=\"zero-line\" x1=\"" << num(left) << "\" y1=\"" << num(Y(0)) << "\" x2=\"" << num(left + w)
      << "\" y2=\"" << num(Y(0)) << "\" stroke=\"#333333\" stroke-width=\"1.2\"/>\n";
  for (const ScatterPoint& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    out << "<g" << (p.attributes.empty() ? "" : " " + p.attributes) << ">";
    if (!p.href.empty()) out << "<a href=\"" << xml_escape(p.href) << "\">";
    if (!p.tooltip.empty()) out << "<title>" << xml_escape(p.tooltip) << "</title>";
    out << marker_svg(p.style, X(p.x), Y(p.y));
    if (!p.href.empty()) out << "</a>";
    out << "</g>\n";
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace flowcert::app
