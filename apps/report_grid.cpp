#include "flowcert/apps/report_grid.h"

#include "flowcert/apps/svg_canvas.h"
#include "flowcert/io/decimal.h"
#include "flowcert/proofs/checks/check.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>

namespace flowcert::app {

using checks::Status;
using checks::Verdict;

namespace {

/// How a status looks: grid cell background, cell symbol, plot marker. Severity is the order
/// of kLooks: a cell with several verdicts shows the first status here that it holds.
struct StatusLook {
  Status status;
  const char* cell;    ///< grid background
  const char* symbol;  ///< grid text (XML character reference), so colour is not the only cue
  const char* ink;     ///< plot marker colour
  MarkerShape shape;
};

const StatusLook kLooks[] = {
    {Status::Violated, "#ef8a8a", "&#10007;", "#d62728", MarkerShape::Cross},
    {Status::Inconclusive, "#f6e27a", "?", "#b8960b", MarkerShape::Diamond},
    {Status::Degenerate, "#f5b461", "&#9671;", "#e07b00", MarkerShape::Triangle},
    {Status::HypothesisUnmet, "#d2d2d2", "&#8709;", "#777777", MarkerShape::Square},
    {Status::Holds, "#a9dca9", "&#10003;", "#2e7d32", MarkerShape::Circle},
};

const StatusLook& look(Status s) {
  for (const StatusLook& l : kLooks)
    if (l.status == s) return l;
  return kLooks[0];
}

/// The plot marker: filled in the status's ink, hollow for hypothesis-unmet, a larger cross for violated.
MarkerStyle point_style(const StatusLook& l) {
  if (l.status == Status::HypothesisUnmet) return {l.shape, 4, "white", l.ink, 1.5};
  if (l.shape == MarkerShape::Cross) return {l.shape, 5, l.ink, l.ink, 2.5};
  return {l.shape, 4, l.ink, "white", 1};
}

std::size_t severity(Status s) {
  for (std::size_t i = 0; i < std::size(kLooks); ++i)
    if (kLooks[i].status == s) return i;
  return 0;
}

/// measured.sample.epsilon_upper, the sample's certified ε, when the document has it.
std::optional<double> certified_epsilon(const Verdict& v) {
  const nlohmann::json& m = v.measured;
  if (!m.is_object() || !m.contains("sample") || !m["sample"].is_object()) return std::nullopt;
  const nlohmann::json& s = m["sample"];
  if (!s.contains("epsilon_upper") || !s["epsilon_upper"].is_number()) return std::nullopt;
  return s["epsilon_upper"].get<double>();
}

std::string relation_text(checks::Bound b) {
  switch (b) {
    case checks::Bound::AtMost: return "\u2264";
    case checks::Bound::Below: return "<";
    case checks::Bound::AtLeast: return "\u2265";
    case checks::Bound::Above: return ">";
  }
  return "?";
}

/// "thm-3.3 on SAMPLE: holds; worst 0.01 ≤ bound 0.04, margin ≥ 0.03" (plain text, unescaped).
std::string verdict_summary(const Verdict& v) {
  std::string text = v.id + " on " + v.sample + ": " + to_string(v.status);
  if (v.worst || v.bound)
    text += "; worst " + worst_text(v) + " " + relation_text(v.direction) + " bound " + bound_text(v);
  if (v.margin()) text += ", margin \u2265 " + margin_text(v);
  return text;
}

}  // namespace

VerdictGrid verdict_grid(const std::vector<Verdict>& verdicts) {
  VerdictGrid grid;
  std::vector<std::string> unknown;
  for (const Verdict& v : verdicts) {
    if (std::find(grid.samples.begin(), grid.samples.end(), v.sample) == grid.samples.end())
      grid.samples.push_back(v.sample);
    if (!checks::find_check(v.id) && std::find(unknown.begin(), unknown.end(), v.id) == unknown.end())
      unknown.push_back(v.id);
  }
  for (const checks::Check& c : checks::registry())
    if (std::any_of(verdicts.begin(), verdicts.end(), [&](const Verdict& v) { return v.id == c.id; }))
      grid.statements.push_back(c.id);
  grid.statements.insert(grid.statements.end(), unknown.begin(), unknown.end());
  std::map<std::string, std::size_t> row, column;
  for (std::size_t i = 0; i < grid.statements.size(); ++i) row[grid.statements[i]] = i;
  for (std::size_t i = 0; i < grid.samples.size(); ++i) column[grid.samples[i]] = i;
  grid.cells.assign(grid.statements.size(), std::vector<std::vector<std::size_t>>(grid.samples.size()));
  for (std::size_t i = 0; i < verdicts.size(); ++i)
    grid.cells[row.at(verdicts[i].id)][column.at(verdicts[i].sample)].push_back(i);
  return grid;
}

std::string verdict_row_id(std::size_t index) { return "v-" + std::to_string(index + 1); }

std::string verdict_grid_css() {
  std::ostringstream css;
  css << "table.grid { border-collapse: collapse; font-size: 0.8em; }\n"
         "table.grid th.grid-sample { font-weight: normal; white-space: normal; overflow-wrap: anywhere; "
         "max-width: 10em; min-width: 4em; text-align: center; vertical-align: bottom; }\n"
         "table.grid th.grid-statement { white-space: normal; max-width: 24em; font-weight: normal; }\n"
         "table.grid td.grid-cell { text-align: center; padding: 0; min-width: 2.4em; height: 1.6em; "
         "font-size: 1.15em; }\n"
         "table.grid td.grid-cell a { display: block; color: #111; text-decoration: none; padding: 1px 4px; }\n"
         "table.grid td.grid-cell a + a { border-top: 1px solid rgba(0,0,0,0.25); }\n"
         "table.grid td.grid-empty { background: repeating-linear-gradient(45deg, #ffffff 0 4px, #e8e8e8 4px 8px); }\n"
         ".grid-legend span { display: inline-block; margin-right: 1.2em; }\n"
         ".grid-legend b { display: inline-block; min-width: 1.6em; text-align: center; border: 1px solid #d0d0d0; "
         "margin-right: 0.3em; }\n"
         ".grid-scroll { overflow-x: auto; }\n"
         ".margin-plots { display: flex; flex-wrap: wrap; gap: 6px 12px; }\n"
         ".margin-plots figure { margin: 0; width: 290px; }\n"
         ".margin-plots figcaption { font-size: 0.75em; }\n";
  for (const StatusLook& l : kLooks)
    css << "table.grid td.status-" << to_string(l.status) << ", .grid-legend b.status-" << to_string(l.status)
        << " { background: " << l.cell << "; }\n";
  css << ".grid-legend b.grid-empty { background: repeating-linear-gradient(45deg, #ffffff 0 4px, #e8e8e8 4px 8px); }\n";
  return css.str();
}

std::string verdict_grid_html(const VerdictGrid& grid, const std::vector<Verdict>& verdicts) {
  std::ostringstream out;
  out << "<p class=\"grid-legend\">";
  for (const StatusLook& l : kLooks)
    out << "<span><b class=\"status-" << to_string(l.status) << "\">" << l.symbol << "</b>" << to_string(l.status)
        << "</span>";
  out << "<span><b class=\"grid-empty\">&#160;</b>no verdict</span></p>\n<div class=\"grid-scroll\">\n"
      << "<table class=\"grid\" data-statements=\"" << grid.statements.size() << "\" data-samples=\""
      << grid.samples.size() << "\">\n<thead><tr><th>statement</th>";
  for (const std::string& s : grid.samples) out << "<th class=\"grid-sample\" scope=\"col\">" << xml_escape(s) << "</th>";
  out << "</tr></thead>\n<tbody>\n";
  for (std::size_t r = 0; r < grid.statements.size(); ++r) {
    const std::string& id = grid.statements[r];
    const checks::Check* check = checks::find_check(id);
    out << "<tr class=\"grid-row\"><th class=\"grid-statement\" scope=\"row\"><a href=\"#check-" << xml_escape(id)
        << "\">" << xml_escape(id) << "</a>" << (check ? " " + xml_escape(check->reference) : "") << "</th>";
    for (std::size_t c = 0; c < grid.samples.size(); ++c) {
      const std::vector<std::size_t>& cell = grid.cells[r][c];
      if (cell.empty()) {
        out << "<td class=\"grid-cell grid-empty\" title=\"" << xml_escape(id + " on " + grid.samples[c])
            << ": no verdict\"></td>";
        continue;
      }
      Status shown = verdicts[cell.front()].status;
      for (std::size_t i : cell)
        if (severity(verdicts[i].status) < severity(shown)) shown = verdicts[i].status;
      out << "<td class=\"grid-cell status-" << to_string(shown) << "\" data-status=\"" << to_string(shown) << "\">";
      for (std::size_t i : cell)
        out << "<a href=\"#" << verdict_row_id(i) << "\" title=\"" << xml_escape(verdict_summary(verdicts[i])) << "\">"
            << look(verdicts[i].status).symbol << "</a>";
      out << "</td>";
    }
    out << "</tr>\n";
  }
  out << "</tbody>\n</table>\n</div>\n";
  return out.str();
}

std::string margin_plots_html(const VerdictGrid& grid, const std::vector<Verdict>& verdicts) {
  std::ostringstream out;
  std::vector<std::string> without;  // statements with no plottable margin
  std::size_t no_epsilon = 0;
  out << "<p class=\"grid-legend\">";
  for (const StatusLook& l : kLooks) {
    out << "<span><svg xmlns=\"http://www.w3.org/2000/svg\" width=\"14\" height=\"14\" viewBox=\"0 0 14 14\">"
        << marker_svg(point_style(l), 7, 7) << "</svg> " << to_string(l.status) << "</span>";
  }
  out << "<span>solid line: margin 0</span></p>\n<div class=\"margin-plots\">\n";
  for (std::size_t r = 0; r < grid.statements.size(); ++r) {
    std::vector<ScatterPoint> points;
    std::string quantity;
    for (const auto& cell : grid.cells[r])
      for (std::size_t i : cell) {
        const Verdict& v = verdicts[i];
        const auto margin = v.margin();
        if (!margin || !std::isfinite(*margin)) continue;
        const auto eps = certified_epsilon(v);
        if (!eps) {
          ++no_epsilon;
          continue;
        }
        if (quantity.empty()) quantity = v.quantity;
        const StatusLook& l = look(v.status);
        ScatterPoint p;
        p.x = *eps, p.y = *margin;
        p.style = point_style(l);
        p.tooltip = verdict_summary(v) + " (certified \u03b5 \u2264 " + rounded_decimal(*eps, 4, Rounding::Up) + ")";
        p.href = "#" + verdict_row_id(i);
        p.attributes = "class=\"margin-point status-" + to_string(v.status) + "\" data-verdict=\"" +
                       std::to_string(i + 1) + "\" data-eps=\"" + shortest_decimal(*eps) + "\" data-margin=\"" +
                       shortest_decimal(*margin) + "\"";
        points.push_back(std::move(p));
      }
    const std::string& id = grid.statements[r];
    if (points.empty()) {
      without.push_back(id);
      continue;
    }
    const checks::Check* check = checks::find_check(id);
    out << "<figure class=\"margin-plot\" data-statement=\"" << xml_escape(id) << "\">\n"
        << scatter_chart_svg(id, "certified \u03b5", "margin", points, 290, 190) << "<figcaption>"
        << (check ? "<b>" + xml_escape(check->reference) + "</b>: " : "") << xml_escape(quantity)
        << "</figcaption></figure>\n";
  }
  out << "</div>\n";
  if (!without.empty()) {
    out << "<p class=\"note\">No numeric margin: ";
    for (std::size_t i = 0; i < without.size(); ++i) out << (i ? ", " : "") << xml_escape(without[i]);
    out << ".</p>\n";
  }
  if (no_epsilon)
    out << "<p class=\"note\">" << no_epsilon << " margins of samples without a certified \u03b5 are not plotted.</p>\n";
  return out.str();
}

}  // namespace flowcert::app
