#include "flowcert/apps/report_html.h"

#include "flowcert/io/decimal.h"

#include "flowcert/apps/report_grid.h"
#include "flowcert/apps/svg_canvas.h"

#include <CGAL/version.h>
#include <gmp.h>
#include <mpfi.h>
#include <mpfr.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <sstream>

namespace flowcert::app {

using checks::BoundRow;
using checks::Status;
using checks::Verdict;

namespace {

#define FLOWCERT_STRINGIFY_(x) #x
#define FLOWCERT_STRINGIFY(x) FLOWCERT_STRINGIFY_(x)

/// A certified upper end (4 significant digits, rounded up); "-" when absent.
std::string upper_text(const std::optional<double>& x) {
  return x ? rounded_decimal(*x, 4, Rounding::Up) : std::string("-");
}
std::string upper_text(const Rational& x) { return rounded_decimal(x, 4, Rounding::Up); }

std::string status_class(Status s) { return "status-" + to_string(s); }

const char* relation(checks::Bound b) {
  static const char* rel[] = {"&#8804;", "&lt;", "&#8805;", "&gt;"};
  return rel[static_cast<int>(b)];
}

const char* kStyle = R"(
body { font-family: Helvetica, Arial, sans-serif; margin: 1.5em auto; max-width: 1300px; color: #222; padding: 0 1em; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; } h2 { border-bottom: 1px solid #ccc; padding-bottom: 0.2em; margin-top: 1.6em; }
h3 { margin-bottom: 0.3em; } p.lead { color: #555; margin-top: 0; }
table { border-collapse: collapse; font-size: 0.85em; margin: 0.5em 0; }
th, td { border: 1px solid #d0d0d0; padding: 3px 6px; text-align: left; vertical-align: top; }
th { background: #f0f0f0; } td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr.status-holds td.status, .badge.status-holds { background: #d6f0d6; }
tr.status-violated td.status, .badge.status-violated { background: #f6c9c9; }
tr.status-hypothesis-unmet td.status, .badge.status-hypothesis-unmet { background: #e6e6e6; }
tr.status-degenerate td.status, .badge.status-degenerate { background: #fde2b8; }
tr.status-inconclusive td.status, .badge.status-inconclusive { background: #fff3b0; }
tr.status-violated { background: #fff2f2; } tr.status-inconclusive { background: #fffbe6; }
tr.status-degenerate { background: #fff6ea; }
.badge { display: inline-block; padding: 2px 8px; border-radius: 10px; margin-right: 6px; font-size: 0.9em; }
details { border: 1px solid #ddd; border-radius: 4px; margin: 4px 0; padding: 2px 8px; }
details > summary { cursor: pointer; } details.status-violated { border-left: 5px solid #d64545; }
details.status-holds { border-left: 5px solid #4caf50; } details.status-inconclusive { border-left: 5px solid #e0b800; }
details.status-hypothesis-unmet { border-left: 5px solid #999; } details.status-degenerate { border-left: 5px solid #e08a00; }
pre { background: #f7f7f7; border: 1px solid #e2e2e2; padding: 6px; overflow-x: auto; font-size: 0.8em; max-height: 28em; }
figure { margin: 1em 0; } figcaption { color: #555; font-size: 0.9em; }
nav a { margin-right: 1em; } .note { color: #555; font-size: 0.9em; }
)";

std::string json_block(const nlohmann::json& j) {
  return "<pre>" + xml_escape(j.dump(1)) + "</pre>";
}

void verdict_table(std::ostringstream& out, const std::vector<Verdict>& verdicts) {
  out << "<table class=\"verdicts\">\n<thead><tr><th>#</th><th>statement</th><th>reference</th><th>sample</th>"
         "<th>hypotheses met</th><th>quantity</th><th>worst</th><th>rel.</th><th>bound</th><th>margin</th>"
         "<th>status</th></tr></thead>\n<tbody>\n";
  for (std::size_t i = 0; i < verdicts.size(); ++i) {
    const Verdict& v = verdicts[i];
    out << "<tr class=\"verdict " << status_class(v.status) << "\" id=\"" << verdict_row_id(i) << "\"><td class=\"num\"><a href=\"#d-"
        << i + 1 << "\">" << i + 1 << "</a></td><td>" << xml_escape(v.id) << "</td><td>" << xml_escape(v.reference)
        << "</td><td>" << xml_escape(v.sample) << "</td><td>" << (v.hypotheses_met() ? "yes" : "no") << "</td><td>"
        << xml_escape(v.quantity) << "</td><td class=\"num\">" << worst_text(v) << "</td><td>" << relation(v.direction)
        << "</td><td class=\"num\">" << bound_text(v) << "</td><td class=\"num\">" << margin_text(v)
        << "</td><td class=\"status\">" << to_string(v.status) << "</td></tr>\n";
  }
  out << "</tbody>\n</table>\n";
}

void verdict_details(std::ostringstream& out, const std::vector<Verdict>& verdicts) {
  // grouped by statement, in the registry's order
  std::vector<std::string> order;
  for (const Verdict& v : verdicts)
    if (std::find(order.begin(), order.end(), v.id) == order.end()) order.push_back(v.id);
  for (const std::string& id : order) {
    const checks::Check* check = checks::find_check(id);
    out << "<section class=\"check\" id=\"check-" << xml_escape(id) << "\">\n<h3>" << xml_escape(id);
    if (check) out << " &#8212; " << xml_escape(check->reference) << " (thesis.txt lines " << xml_escape(check->lines) << ")";
    out << "</h3>\n";
    if (check)
      out << "<p><b>Statement.</b> " << xml_escape(check->statement) << "</p>\n<p><b>Measured.</b> "
          << xml_escape(check->measures) << "</p>\n";
    for (std::size_t i = 0; i < verdicts.size(); ++i) {
      const Verdict& v = verdicts[i];
      if (v.id != id) continue;
      out << "<details class=\"verdict-detail " << status_class(v.status) << "\" id=\"d-" << i + 1 << "\"><summary>#"
          << i + 1 << " " << xml_escape(v.sample) << ": <b>" << to_string(v.status) << "</b> &#8212; "
          << xml_escape(v.detail) << "</summary>\n<p>" << xml_escape(v.statement) << "</p>\n";
      out << "<table class=\"hypotheses\"><thead><tr><th>hypothesis</th><th>required</th><th>actual</th><th>met</th>"
             "</tr></thead><tbody>\n";
      for (const checks::Hypothesis& h : v.hypotheses)
        out << "<tr><td>" << xml_escape(h.name) << "</td><td>" << xml_escape(h.required) << "</td><td>"
            << xml_escape(h.actual) << "</td><td>" << (h.met ? "yes" : "no") << "</td></tr>\n";
      out << "</tbody></table>\n<p>" << xml_escape(v.quantity) << ": worst " << worst_text(v, 8) << " "
          << relation(v.direction) << " bound " << bound_text(v, 8) << "</p>\n<h4>measured</h4>\n"
          << json_block(v.measured) << "\n";
      if (!v.witness.is_null()) out << "<h4>witness</h4>\n" << json_block(v.witness) << "\n";
      out << "</details>\n";
    }
    out << "</section>\n";
  }
}

void bound_section(std::ostringstream& out, const BoundPlot& plot, std::size_t k) {
  out << "<section class=\"bound\" id=\"bound-" << k + 1 << "\">\n<h3>" << xml_escape(plot.check->reference) << " ("
      << xml_escape(plot.check->id) << ") on " << xml_escape(plot.surface) << "</h3>\n";
  const std::vector<std::string> svgs = bound_plot_svgs(plot);
  const std::string quantity = plot.rows.empty() ? "" : plot.rows.front().verdict.quantity;
  for (std::size_t i = 0; i < svgs.size(); ++i)
    out << "<figure class=\"bound-plot\">\n" << svgs[i] << "<figcaption>"
        << (i == 0 ? "Measured: " + xml_escape(quantity) + "; dashed: the thesis's bound at each sample's ε."
                   : "Dashed: the separation bounds ε² and 2ε² of Theorem 3.3 / Corollary 3.4 (thesis.txt lines "
                     "3597-3752); points: the measured maxima over each sample's surface and medial-axis critical "
                     "points.")
        << "</figcaption></figure>\n";
  const bool separation = checks::is_separation_check(plot.check->id);
  out << "<table class=\"bound-rows\"><thead><tr><th>target ε</th><th>certified ε</th><th>points</th>"
         "<th>critical points</th><th>worst</th><th>bound</th><th>status</th>";
  if (separation) out << "<th>max s/f (surface)</th><th>ε²</th><th>max m/f (medial)</th><th>2ε²</th>";
  out << "</tr></thead><tbody>\n";
  for (const BoundRow& r : plot.rows) {
    out << "<tr class=\"" << status_class(r.verdict.status) << "\"><td class=\"num\">" << shortest_decimal(r.eps_target)
        << "</td><td class=\"num\">" << upper_text(std::optional<double>(r.epsilon_upper)) << "</td><td class=\"num\">" << r.points
        << "</td><td class=\"num\">" << r.critical_points << "</td><td class=\"num\">" << worst_text(r.verdict)
        << "</td><td class=\"num\">" << bound_text(r.verdict) << "</td><td class=\"status\">"
        << to_string(r.verdict.status) << "</td>";
    if (separation) {
      const double e = r.epsilon_upper;
      out << "<td class=\"num\">" << upper_text(r.max_s_over_f_surface) << "</td><td class=\"num\">"
          << upper_text(Rational(e) * Rational(e)) << "</td><td class=\"num\">" << upper_text(r.max_m_over_f_medial)
          << "</td><td class=\"num\">" << upper_text(2 * Rational(e) * Rational(e)) << "</td>";
    }
    out << "</tr>\n";
  }
  out << "</tbody></table>\n</section>\n";
}

}  // namespace

std::vector<std::string> bound_plot_svgs(const BoundPlot& plot) {
  std::vector<std::string> out;
  ChartSeries worst{"measured worst value", "#1f5fbf", "", true, {}};
  ChartSeries bound{"the thesis's bound", "#d62728", "6,4", true, {}};
  for (const BoundRow& r : plot.rows) {
    worst.points.push_back({r.epsilon_upper, r.verdict.worst ? *r.verdict.worst : NAN});
    bound.points.push_back({r.epsilon_upper, r.verdict.bound ? *r.verdict.bound : NAN});
  }
  out.push_back(line_chart_svg(plot.check->reference + " on " + plot.surface + ": worst measured value vs ε",
                               "ε (certified epsilon_upper of each sample)", "value", {worst, bound}, false));
  if (checks::is_separation_check(plot.check->id)) {
    double e_lo = 1, e_hi = 0;
    for (const BoundRow& r : plot.rows) e_lo = std::min(e_lo, r.epsilon_upper), e_hi = std::max(e_hi, r.epsilon_upper);
    ChartSeries s{"max s(c)/f(ĉ), surface critical points", "#1f5fbf", "", true, {}};
    ChartSeries m{"max m(c)/f(ĉ), medial-axis critical points", "#d62728", "", true, {}};
    ChartSeries eps2{"ε² (bound for surface critical points)", "#1f5fbf", "6,4", false, {}};
    ChartSeries two_eps2{"2ε² (bound for medial-axis ones)", "#d62728", "6,4", false, {}};
    for (const BoundRow& r : plot.rows) {
      s.points.push_back({r.epsilon_upper, r.max_s_over_f_surface.value_or(NAN)});
      m.points.push_back({r.epsilon_upper, r.max_m_over_f_medial.value_or(NAN)});
    }
    for (int k = 0; k <= 60; ++k) {
      const double e = 0.8 * e_lo + (1.1 * e_hi - 0.8 * e_lo) * k / 60.0;
      eps2.points.push_back({e, e * e});
      two_eps2.points.push_back({e, 2 * e * e});
    }
    out.push_back(line_chart_svg("Theorem 3.3 / Cor. 3.4 on " + plot.surface + ": separation of critical points",
                                 "ε (certified epsilon_upper of each sample)", "ratio to f(ĉ)", {s, eps2, m, two_eps2},
                                 false));
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> build_environment() {
  std::vector<std::pair<std::string, std::string>> env;
  env.emplace_back("flowcert", FLOWCERT_VERSION);
  env.emplace_back("CGAL", FLOWCERT_STRINGIFY(CGAL_VERSION));
  env.emplace_back("GMP", gmp_version);
  env.emplace_back("MPFR", mpfr_get_version());
  env.emplace_back("MPFI", mpfi_get_version());
#ifdef __VERSION__
  env.emplace_back("compiler", __VERSION__);
#endif
#ifdef NDEBUG
  env.emplace_back("build", "optimised, assertions off (NDEBUG)");
#else
  env.emplace_back("build", "assertions on");
#endif
  char host[256] = "?";
  gethostname(host, sizeof host - 1);
  struct utsname u {};
  std::string system = "?";
  if (uname(&u) == 0) system = std::string(u.sysname) + " " + u.release + " " + u.machine;
  env.emplace_back("host", std::string(host) + " (" + system + ")");
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  env.emplace_back("date (UTC)", date);
  return env;
}

std::string report_html(const ReportContent& c) {
  std::ostringstream out;
  const std::map<std::string, std::size_t> counts = checks::status_counts(c.verdicts);
  out << "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n"
      << "<title>FlowCert report: " << xml_escape(c.suite) << " suite</title>\n<style>" << kStyle
      << verdict_grid_css() << "</style>\n</head>\n<body>\n<h1>FlowCert report: " << xml_escape(c.suite) << " suite</h1>\n"
      << "<p class=\"lead\">Theorem checks of the thesis (Chapters 2 and 3) on certified samples: every sign exact, every "
         "transcendental quantity a certified enclosure. <code>"
      << xml_escape(c.command) << "</code></p>\n<p class=\"summary\">" << c.verdicts.size() << " verdicts: ";
  for (const char* s : {"holds", "violated", "inconclusive", "degenerate", "hypothesis-unmet"}) {
    const auto it = counts.find(s);
    if (it != counts.end())
      out << "<span class=\"badge status-" << s << "\">" << it->second << " " << s << "</span>";
  }
  out << "</p>\n<p class=\"note\">A <b>violated</b> verdict whose hypotheses hold is a finding about the thesis "
         "(with a witness that reproduces it; see docs/errata.md); <b>inconclusive</b> means an enclosure straddles "
         "the bound; <b>hypothesis-unmet</b> that the sample does not satisfy the statement's premises.</p>\n"
      << "<nav><a href=\"#grid\">Grid</a><a href=\"#margins\">Margins</a>"
      << (c.bounds.empty() ? "" : "<a href=\"#bounds\">Bound reproductions</a>")
      << (c.figure_svg.empty() ? "" : "<a href=\"#figure\">Figure</a>")
      << "<a href=\"#verdicts\">Verdicts</a><a href=\"#details\">Detail and witnesses</a>"
      << "<a href=\"#environment\">Environment</a></nav>\n";
  const VerdictGrid grid = verdict_grid(c.verdicts);
  out << "<h2 id=\"grid\">Statements &#215; samples</h2>\n<p class=\"note\">One row per statement (thesis order), "
         "one column per sample; each cell links to its verdict's row in the <a href=\"#verdicts\">table</a>.</p>\n"
      << verdict_grid_html(grid, c.verdicts);
  out << "<h2 id=\"margins\">Margins against &#949;</h2>\n<p class=\"note\">Per statement, each sample's margin "
         "(bound &#8722; worst for an upper bound, worst &#8722; bound for a lower one; positive is room left) against "
         "its certified &#949; (epsilon_upper). Margins are computed exactly from the certified values and rounded "
         "down; hover a point for its numbers, click it for its row.</p>\n"
      << margin_plots_html(grid, c.verdicts);
  if (!c.bounds.empty()) {
    out << "<h2 id=\"bounds\">Bound reproductions</h2>\n<p class=\"note\">One certified adapted sample per target "
           "ε; the x axis is each sample's certified ε (epsilon_upper). Measured values are upper ends of certified "
           "enclosures.</p>\n";
    for (std::size_t k = 0; k < c.bounds.size(); ++k) bound_section(out, c.bounds[k], k);
  }
  if (!c.figure_svg.empty())
    out << "<h2 id=\"figure\">Figure</h2>\n<figure class=\"critical-figure\">\n" << c.figure_svg << "<figcaption>"
        << xml_escape(c.figure_caption) << "</figcaption>\n</figure>\n";
  out << "<h2 id=\"verdicts\">Verdicts</h2>\n";
  verdict_table(out, c.verdicts);
  out << "<h2 id=\"details\">Detail and witnesses</h2>\n<p class=\"note\">Witness coordinates are exact "
         "(<code>p/q</code>); enclosures are <code>[lo, hi]</code>, rounded outward.</p>\n";
  verdict_details(out, c.verdicts);
  out << "<h2 id=\"environment\">Environment</h2>\n<table class=\"environment\"><tbody>\n";
  for (const auto& [name, value] : c.environment)
    out << "<tr><th>" << xml_escape(name) << "</th><td>" << xml_escape(value) << "</td></tr>\n";
  out << "</tbody></table>\n</body>\n</html>\n";
  return out.str();
}

}  // namespace flowcert::app
