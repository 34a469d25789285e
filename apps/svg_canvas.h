// A small SVG writer for FlowCert's figures and plots: world coordinates (y up) mapped onto a
// plot area, a title, a legend, and markers whose shape says a critical point's index. Figures
// are computed exactly elsewhere; only drawing happens here, in doubles (DESIGN.md "Exactness
// contract": plotting is I/O). The output is a self-contained, well-formed SVG 1.1 document.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace flowcert::app {

/// Escapes & < > " ' for XML text and attribute values.
std::string xml_escape(const std::string& text);

/// An axis-aligned box of world coordinates.
struct Frame {
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  void include(double x, double y);
  bool contains(double x, double y) const;
  bool empty() const { return lo[0] > hi[0]; }
  double width() const { return hi[0] - lo[0]; }
  double height() const { return hi[1] - lo[1]; }
  /// Enlarged by `fraction` of the larger side on every side.
  Frame padded(double fraction) const;
};

/// Marker shapes: by the index of a critical point (thesis Fig. 3.2 style).
enum class MarkerShape { Circle, Square, Triangle, Diamond, Cross };
/// Circle for index 0, diamond for 1, triangle for 2, square for 3.
MarkerShape marker_for_index(int index);

/// A cross is drawn in `stroke` (or `fill` when the stroke is "none"), at least 2 px wide.
struct MarkerStyle {
  MarkerShape shape = MarkerShape::Circle;
  double size = 3;              ///< radius-like half extent, in pixels
  std::string fill = "black";   ///< "none" for hollow markers
  std::string stroke = "none";
  double stroke_width = 1;
};

/// SVG text of one marker centred at pixel (px, py); `attributes` is inserted verbatim
/// (e.g. `class="critical" data-index="1"`).
std::string marker_svg(const MarkerStyle& style, double px, double py, const std::string& attributes = "");

class SvgCanvas {
 public:
  /// World `frame` drawn with equal scales on both axes, its longer side `plot_size` pixels.
  SvgCanvas(const Frame& frame, double plot_size, std::string title);

  double x(double world_x) const;
  double y(double world_y) const;
  bool visible(double world_x, double world_y) const { return frame_.contains(world_x, world_y); }
  const Frame& frame() const { return frame_; }

  /// Elements drawn in the plot area (clipped to it), in pixel coordinates from x()/y().
  std::ostringstream& plot() { return plot_; }
  /// A legend line: a marker or a line sample, and its label.
  void legend_marker(const MarkerStyle& style, const std::string& label);
  void legend_line(const std::string& stroke, double width, const std::string& dash, const std::string& label);
  void legend_patch(const std::string& fill, double opacity, const std::string& label);
  void legend_note(const std::string& text);
  /// Lines of small print under the plot (what was computed, how).
  void caption(const std::string& text) { captions_.push_back(text); }

  /// Prefix of element ids (distinct per figure when several are inlined in one HTML page).
  void set_id(const std::string& id) { id_ = id; }

  /// The complete document (with or without the XML declaration, for inlining in HTML).
  std::string document(bool xml_declaration = true) const;

 private:
  struct LegendEntry {
    std::string sample_svg;  // drawn in a 30 px box whose centre is (15, 0)
    std::string label;
  };
  Frame frame_;
  double scale_ = 1, plot_w_ = 0, plot_h_ = 0;
  std::string title_, id_ = "figure";
  std::ostringstream plot_;
  std::vector<LegendEntry> legend_;
  std::vector<std::string> captions_;
};

/// A line chart (bound plots): series of (x, y) points, each drawn as a polyline with markers
/// ("measured") or a plain curve ("bound"); the y axis is logarithmic when every y is positive.
struct ChartSeries {
  std::string label, colour, dash;  ///< dash "" = solid
  bool markers = true;
  std::vector<std::pair<double, double>> points;  ///< non-finite values are skipped
};
std::string line_chart_svg(const std::string& title, const std::string& x_label, const std::string& y_label,
                          const std::vector<ChartSeries>& series, bool xml_declaration = true);

/// A small scatter chart (the report's margin plots, issue 26): linear axes, x from 0 to the
/// largest x, y over the points' range and always 0, which is drawn as a solid line; every point
/// its own marker, tooltip and link; no legend box (the page around it has one).
struct ScatterPoint {
  double x = 0, y = 0;      ///< non-finite points are skipped
  MarkerStyle style;
  std::string tooltip;      ///< the point's <title> (escaped here)
  std::string href;         ///< a link around the marker when not empty (escaped here)
  std::string attributes;   ///< inserted verbatim into the point's <g> (e.g. `class="margin-point"`)
};
std::string scatter_chart_svg(const std::string& title, const std::string& x_label, const std::string& y_label,
                              const std::vector<ScatterPoint>& points, double width, double height);

}  // namespace flowcert::app
