#include "flowcert/apps/figures.h"

#include "flowcert/io/decimal.h"

#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/algorithms/manifolds/stable_manifold_2.h"
#include "flowcert/apps/svg_canvas.h"
#include "flowcert/io/point_io.h"
#include "flowcert/proofs/checks/pole_classifier.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

namespace flowcert::app {

using checks::CriticalPoint;
using checks::SampleContext;

namespace {

struct ClassStyle {
  const char* name;
  const char* colour;
  const char* legend;
};

// Fig. 3.2's palette: surface critical points blue, medial-axis ones red.
const std::vector<ClassStyle>& class_styles() {
  static const std::vector<ClassStyle> styles = {
      {"surface", "#1f5fbf", "surface"},
      {"inner-medial", "#d62728", "inner medial axis"},
      {"outer-medial", "#8c3fc0", "outer medial axis"},
      {"medial-axis", "#d62728", "medial axis"},
      {"neither", "#ff7f0e", "neither (contradicts Cor. 3.4)"},
      {"undecided", "#8a8a8a", "undecided (enclosure straddles)"}};
  return styles;
}

const ClassStyle& style_of(const std::string& name) {
  for (const ClassStyle& s : class_styles())
    if (name == s.name) return s;
  return class_styles().back();
}

const char* index_name(int index) {
  switch (index) {
    case 0: return "index 0 (sample point, minimum)";
    case 1: return "index 1 (saddle)";
    case 2: return "index 2 (maximum)";
    default: return "index 3";
  }
}

double approx(const Rational& q) { return nearest_double(q); }

void require_planar(SampleContext& sample) {
  if (sample.points().dimension() != 2)
    throw InputError("figures are planar: this sample lives in R^" + std::to_string(sample.points().dimension()) +
                     " (use flowcert export for 3D viewers)");
}

/// The sample's bounding box, plus the critical points not too far from it (outer medial axis
/// points of nearly flat hull triangles can lie far away), padded.
Frame figure_frame(SampleContext& sample) {
  Frame box;
  const PointSet& p = sample.points();
  for (std::uint32_t i = 0; i < p.size(); ++i) box.include(p.approx(SiteId(i), 0), p.approx(SiteId(i), 1));
  const double cx = 0.5 * (box.lo[0] + box.hi[0]), cy = 0.5 * (box.lo[1] + box.hi[1]);
  const double reach = 0.75 * std::max(box.width(), box.height());
  Frame frame = box;
  for (const CriticalPoint& c : sample.critical_points()) {
    const double x = approx(c.location[0]), y = approx(c.location[1]);
    if (std::abs(x - cx) <= reach && std::abs(y - cy) <= reach) frame.include(x, y);
  }
  return frame.padded(0.05);
}

/// The true curve Σ: X(u) at 720 parameters per patch (a patch's parameter range, e.g. one side
/// or cap of a stadium; a closed curve is one patch whose ends meet).
void draw_curve(SvgCanvas& canvas, const surfaces::Surface& surface) {
  std::map<int, std::pair<double, double>> ranges;
  for (const surfaces::ParamBox& b : surface.parameter_domain()) {
    auto it = ranges.find(b.patch);
    if (it == ranges.end())
      ranges[b.patch] = {b.lo[0], b.hi[0]};
    else
      it->second = {std::min(it->second.first, b.lo[0]), std::max(it->second.second, b.hi[0])};
  }
  for (const auto& [patch, range] : ranges) {
    canvas.plot() << "<path class=\"true-curve\" fill=\"none\" stroke=\"#555555\" stroke-width=\"1.2\" d=\"";
    const int steps = 720;
    for (int k = 0; k <= steps; ++k) {
      const double u = range.first + (range.second - range.first) * k / steps;
      const auto xy = surface.point_double(patch, &u);
      char buffer[64];
      std::snprintf(buffer, sizeof buffer, "%s%.2f %.2f ", k == 0 ? "M" : "L", canvas.x(xy[0]), canvas.y(xy[1]));
      canvas.plot() << buffer;
    }
    canvas.plot() << "\"/>\n";
  }
  canvas.legend_line("#555555", 1.2, "", "the curve (" + surface.spec() + ")");
}

void draw_sites(SvgCanvas& canvas, SampleContext& sample, double radius) {
  const PointSet& p = sample.points();
  canvas.plot() << "<g class=\"sites\">\n";
  for (std::uint32_t i = 0; i < p.size(); ++i)
    canvas.plot() << marker_svg({MarkerShape::Circle, radius, "black", "none", 0}, canvas.x(p.approx(SiteId(i), 0)),
                                canvas.y(p.approx(SiteId(i), 1)), "class=\"site\"")
                  << "\n";
  canvas.plot() << "</g>\n";
}

std::string sample_caption(SampleContext& sample) {
  std::string text = std::to_string(sample.points().size()) + " sample points";
  if (sample.epsilon()) {
    text += ", certified ε in [" + rounded_decimal(sample.epsilon()->lower, 4, Rounding::Down) + ", " +
            rounded_decimal(sample.epsilon()->upper, 4, Rounding::Up) + "]";
  }
  return text + "; computed exactly (rational arithmetic), drawn in doubles";
}

std::string figure_title(const std::string& what, const FigureOptions& options) {
  return what + (options.subtitle.empty() ? "" : " - " + options.subtitle);
}

/// Critical point markers (Fig. 3.2): index 0 solid black, index 1 hollow diamonds, index 2
/// filled triangles, coloured by class.
MarkerStyle critical_style(int index, const std::string& colour) {
  if (index == 0) return {MarkerShape::Circle, 2.6, "black", "none", 0};
  if (index == 1) return {MarkerShape::Diamond, 3.6, "white", colour, 1.6};
  return {marker_for_index(index), 4.2, colour, "black", 0.5};
}

}  // namespace

CriticalLabels label_critical_points(SampleContext& sample) {
  CriticalLabels out;
  if (sample.surface()) {
    out.source = "ground truth";
    for (const checks::CriticalTruth& t : sample.critical_truth()) out.names.push_back(to_string(t.kind));
  } else {
    out.source = "pole classifier";
    for (checks::PoleLabel l : checks::classify_by_poles(sample).labels) out.names.push_back(to_string(l));
  }
  return out;
}

std::string critical_figure(SampleContext& sample, const FigureOptions& options) {
  require_planar(sample);
  const auto& critical = sample.critical_points();
  const CriticalLabels labels = label_critical_points(sample);
  SvgCanvas canvas(figure_frame(sample), 720, figure_title("Critical points of the distance function", options));
  canvas.set_id(options.id);
  if (sample.surface()) draw_curve(canvas, *sample.surface());
  // counts per (index, class) for the legend; draw minima first so saddles and maxima stay visible
  std::map<std::pair<int, std::string>, std::size_t> counts;
  std::size_t outside = 0;
  canvas.plot() << "<g class=\"critical-points\" data-count=\"" << critical.size() << "\" data-labels=\""
                << labels.source << "\">\n";
  for (int index = 0; index <= 2; ++index)
    for (std::size_t i = 0; i < critical.size(); ++i) {
      if (critical[i].index != index) continue;
      const std::string& name = labels.names[i];
      counts[{index, name}] += 1;
      const double x = approx(critical[i].location[0]), y = approx(critical[i].location[1]);
      if (!canvas.visible(x, y)) ++outside;
      canvas.plot() << marker_svg(critical_style(index, style_of(name).colour), canvas.x(x), canvas.y(y),
                                  "class=\"critical\" data-index=\"" + std::to_string(index) + "\" data-class=\"" +
                                      name + "\"")
                    << "\n";
    }
  canvas.plot() << "</g>\n";
  canvas.legend_note("shape: index; colour: class (" + labels.source + ")");
  for (int index = 0; index <= 2; ++index) {
    std::size_t n = 0;
    for (const auto& [key, count] : counts)
      if (key.first == index) n += count;
    canvas.legend_marker(critical_style(index, "#444444"), std::string(index_name(index)) + ": " + std::to_string(n));
  }
  std::map<std::string, std::size_t> per_class;
  for (const auto& [key, count] : counts)
    if (key.first > 0) per_class[key.second] += count;
  for (const ClassStyle& s : class_styles())
    if (per_class.count(s.name))
      canvas.legend_patch(s.colour, 1, std::string(s.legend) + ", index ≥ 1: " + std::to_string(per_class[s.name]));
  if (outside > 0) canvas.legend_note(std::to_string(outside) + " critical points outside the frame");
  canvas.caption(sample_caption(sample));
  canvas.caption(sample.surface() ? "Classes (thesis Cor. 3.4): surface if s(c) ≤ ε² f(ĉ), medial axis if "
                                    "m(c) ≤ 2ε² f(ĉ), decided on certified enclosures"
                                  : "Classes by pole angles (thesis Sec. 3.2, Cor. 3.9/3.11): no ground truth used");
  return canvas.document();
}

std::string flow_figure(SampleContext& sample, const FigureOptions& options) {
  require_planar(sample);
  const Frame frame = figure_frame(sample);
  SvgCanvas canvas(frame, 720, figure_title("Flow lines of the distance function", options));
  canvas.set_id(options.id);
  if (sample.surface()) draw_curve(canvas, *sample.surface());
  // start points: exact rationals (the doubles of a lattice or of uniform random draws)
  std::vector<std::array<double, 2>> starts;
  if (options.random_starts > 0) {
    std::mt19937_64 random(options.seed);
    std::uniform_real_distribution<double> ux(frame.lo[0], frame.hi[0]), uy(frame.lo[1], frame.hi[1]);
    for (std::size_t i = 0; i < options.random_starts; ++i) starts.push_back({ux(random), uy(random)});
  } else {
    const std::size_t g = std::max<std::size_t>(options.grid, 1);
    for (std::size_t i = 0; i < g; ++i)
      for (std::size_t j = 0; j < g; ++j)
        starts.push_back({frame.lo[0] + frame.width() * (static_cast<double>(i) + 0.5) / static_cast<double>(g),
                          frame.lo[1] + frame.height() * (static_cast<double>(j) + 0.5) / static_cast<double>(g)});
  }
  const double far = 4 * std::max(frame.width(), frame.height());
  std::map<std::string, std::size_t> ends;
  canvas.plot() << "<g class=\"flow-lines\" data-count=\"" << starts.size() << "\">\n";
  for (const auto& s : starts) {
    const ExactPoint start{Rational(s[0]), Rational(s[1])};
    const FlowLine line = trace_flow(sample.kernel(), sample.complex(), start, 5000);
    const char* end = line.end == FlowEnd::CriticalPoint ? "critical-point"
                      : line.end == FlowEnd::Infinity    ? "infinity"
                                                         : "piece-limit";
    ends[end] += 1;
    canvas.plot() << "<polyline class=\"flow-line\" data-end=\"" << end << "\" data-pieces=\"" << line.pieces.size()
                  << "\" fill=\"none\" stroke=\"#2a7ab0\" stroke-width=\"1\" stroke-opacity=\"0.8\" points=\"";
    char buffer[64];
    auto emit = [&](double x, double y) {
      std::snprintf(buffer, sizeof buffer, "%.2f,%.2f ", canvas.x(x), canvas.y(y));
      canvas.plot() << buffer;
    };
    emit(s[0], s[1]);
    for (const FlowPiece& p : line.pieces) {
      if (!p.end.empty()) {
        emit(approx(p.end[0]), approx(p.end[1]));
      } else {  // to infinity, away from the driver: draw it well past the frame
        const double dx = approx(p.start[0]) - approx(p.driver[0]), dy = approx(p.start[1]) - approx(p.driver[1]);
        const double n = std::hypot(dx, dy);
        if (n > 0) emit(approx(p.start[0]) + far * dx / n, approx(p.start[1]) + far * dy / n);
      }
    }
    canvas.plot() << "\"/>\n"
                  << marker_svg({MarkerShape::Circle, 1.8, "#2a7ab0", "none", 0}, canvas.x(s[0]), canvas.y(s[1]),
                                "class=\"flow-start\"")
                  << "\n";
  }
  canvas.plot() << "</g>\n";
  draw_sites(canvas, sample, 2.2);
  // critical points of index >= 1 (Fig. 2.1: saddles red)
  std::size_t saddles = 0, maxima = 0;
  canvas.plot() << "<g class=\"critical-points\">\n";
  for (const CriticalPoint& c : sample.critical_points()) {
    if (c.index == 0) continue;
    (c.index == 1 ? saddles : maxima) += 1;
    canvas.plot() << marker_svg(critical_style(c.index, c.index == 1 ? "#d62728" : "#1b9e4b"),
                                canvas.x(approx(c.location[0])), canvas.y(approx(c.location[1])),
                                "class=\"critical\" data-index=\"" + std::to_string(c.index) + "\"")
                  << "\n";
  }
  canvas.plot() << "</g>\n";
  canvas.legend_line("#2a7ab0", 1, "", "exact flow line of v_P (" + std::to_string(starts.size()) + ")");
  canvas.legend_marker({MarkerShape::Circle, 1.8, "#2a7ab0", "none", 0}, "start point");
  canvas.legend_marker({MarkerShape::Circle, 2.2, "black", "none", 0}, "sample point (minimum)");
  canvas.legend_marker(critical_style(1, "#d62728"), "index 1 (saddle): " + std::to_string(saddles));
  canvas.legend_marker(critical_style(2, "#1b9e4b"), "index 2 (maximum): " + std::to_string(maxima));
  for (const auto& [end, n] : ends) canvas.legend_note("lines ending at " + end + ": " + std::to_string(n));
  canvas.caption(sample_caption(sample));
  canvas.caption("Each piece moves straight away from its driver (thesis Lemma 2.6); breakpoints are exact rationals");
  return canvas.document();
}

std::string stable_figure(SampleContext& sample, const FigureOptions& options) {
  require_planar(sample);
  SvgCanvas canvas(figure_frame(sample), 720, figure_title("Stable manifolds of the maxima", options));
  canvas.set_id(options.id);
  const auto& critical = sample.critical_points();
  const CriticalLabels labels = label_critical_points(sample);
  static const char* palette[] = {"#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f", "#edc948", "#b07aa1", "#ff9da7"};
  std::size_t manifolds = 0, triangles = 0, degeneracies = 0;
  std::map<std::string, std::size_t> per_class;
  for (std::size_t i = 0; i < critical.size(); ++i) {
    if (critical[i].index != 2) continue;
    const StableManifold2 sm = stable_manifold_2(sample.kernel(), sample.complex(), critical[i].simplex);
    const char* colour = palette[manifolds % 8];
    canvas.plot() << "<g class=\"stable-manifold\" data-class=\"" << labels.names[i] << "\" data-triangles=\""
                  << sm.triangles.size() << "\">\n";
    for (const auto& t : sm.triangles) {
      canvas.plot() << "<polygon fill=\"" << colour << "\" fill-opacity=\"0.5\" stroke=\"" << colour
                    << "\" stroke-width=\"0.3\" points=\"";
      for (const ExactPoint& v : t) {
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, "%.2f,%.2f ", canvas.x(approx(v[0])), canvas.y(approx(v[1])));
        canvas.plot() << buffer;
      }
      canvas.plot() << "\"/>\n";
    }
    canvas.plot() << "</g>\n";
    ++manifolds;
    triangles += sm.triangles.size();
    degeneracies += sm.degeneracies.size();
    per_class[labels.names[i]] += 1;
  }
  if (sample.surface()) draw_curve(canvas, *sample.surface());
  draw_sites(canvas, sample, 2.2);
  canvas.plot() << "<g class=\"critical-points\">\n";
  for (std::size_t i = 0; i < critical.size(); ++i)
    if (critical[i].index == 2)
      canvas.plot() << marker_svg(critical_style(2, style_of(labels.names[i]).colour),
                                  canvas.x(approx(critical[i].location[0])), canvas.y(approx(critical[i].location[1])),
                                  "class=\"critical\" data-index=\"2\" data-class=\"" + labels.names[i] + "\"")
                    << "\n";
  canvas.plot() << "</g>\n";
  canvas.legend_patch(palette[0], 0.5, "stable manifold (one colour each): " + std::to_string(manifolds));
  canvas.legend_marker({MarkerShape::Circle, 2.2, "black", "none", 0}, "sample point");
  for (const ClassStyle& s : class_styles())
    if (per_class.count(s.name))
      canvas.legend_marker(critical_style(2, s.colour),
                           "maximum, " + std::string(s.legend) + ": " + std::to_string(per_class[s.name]));
  canvas.legend_note(std::to_string(triangles) + " exact triangles (Inflow, thesis Prop. 2.14)");
  if (degeneracies > 0) canvas.legend_note(std::to_string(degeneracies) + " Assumption 2.17 events (see flowcert stable)");
  canvas.caption(sample_caption(sample));
  canvas.caption("Class of each maximum: " + labels.source);
  return canvas.document();
}

const std::vector<FigureKind>& figure_kinds() {
  static const std::vector<FigureKind> kinds = {
      {"critical", "sample and critical points by class and index (thesis Fig. 3.2)", 0, critical_figure},
      {"flow", "exact flow lines from a grid or random start points (thesis Fig. 2.1)", 0, flow_figure},
      {"stable", "stable manifolds of the maxima (Inflow, thesis Fig. 2.2, Prop. 2.14)", 0, stable_figure},
      {"reconstruct", "Reconstruct (thesis Fig. 4.2)", 9, {}},
      {"core", "the medial-axis core (thesis Fig. 5.1)", 9, {}},
      {"wrap", "Wrap (thesis Fig. 6.3)", 10, {}},
  };
  return kinds;
}

const FigureKind* find_figure_kind(const std::string& name) {
  for (const FigureKind& k : figure_kinds())
    if (k.name == name) return &k;
  return nullptr;
}

}  // namespace flowcert::app
