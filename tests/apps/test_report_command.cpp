// `flowcert report` end to end on the smoke suite: the HTML is well-formed XML (libxml2, strict),
// self-contained (no scripts, no external resources), has one table row and one <details> per
// verdict in the order and with the statuses of verdicts.json, the bound plots with one data
// point per sweep sample, the critical figure, and the environment; and bad usage exits 2.
// On a constructed `check --json` document (--document) with known statuses: the statement ×
// sample grid, cell by cell, its links and their targets, and the margin plots point by point.
// A headless Chromium render to a non-blank PNG whose DOM holds the grid's cells runs separately
// ([chromium], see CMakeLists).
#include "support/cli_run.h"
#include "support/exact_text.h"
#include "support/xml.h"

#include "flowcert/io/decimal.h"
#include "flowcert/kernel/arithmetic.h"

#include <CGAL/version.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <set>

using namespace flowcert::testing;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

#define STRINGIFY_(x) #x
#define STRINGIFY(x) STRINGIFY_(x)

/// A small report: the smoke suite, a two-sample bound sweep, the critical figure at ε 0.2.
fs::path smoke_report(const std::string& name) {
  const fs::path dir = scratch_dir() / name;
  const Run r = run_flowcert("report --suite smoke --bound-range 0.1:0.2:2 --figure-eps 0.2 --quiet -o " + dir.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  REQUIRE(r.out.find("index.html") != std::string::npos);
  REQUIRE(r.err.empty());  // --quiet (and stderr is not a terminal anyway)
  return dir;
}

}  // namespace

TEST_CASE("report writes a well-formed self-contained page with a row per verdict", "[report]") {
  const fs::path dir = smoke_report("smoke");
  const std::string html = slurp(dir / "index.html");
  const json verdicts = json::parse(slurp(dir / "verdicts.json")).at("verdicts");
  REQUIRE(verdicts.size() > 10);
  const XmlDocument doc(html);
  INFO(doc.error());
  REQUIRE(doc.ok());
  REQUIRE(doc.root_name() == "html");
  // one row and one collapsible detail per verdict, same order, coloured by the same status
  const auto rows = doc.values(with_class("tr", "verdict") + "/@class");
  REQUIRE(rows.size() == verdicts.size());
  REQUIRE(doc.count(with_class("details", "verdict-detail")) == verdicts.size());
  const auto ids = doc.values(with_class("tr", "verdict") + "/*[local-name()='td'][2]");
  for (std::size_t i = 0; i < verdicts.size(); ++i) {
    INFO("verdict " << i);
    REQUIRE(ids[i] == verdicts[i]["id"].get<std::string>());
    REQUIRE(rows[i] == "verdict status-" + verdicts[i]["status"].get<std::string>());
  }
  // the two refuted statements (docs/errata.md) show up as violated, with witnesses
  std::set<std::string> violated;
  for (const auto& v : verdicts)
    if (v["status"] == "violated") violated.insert(v["id"].get<std::string>());
  REQUIRE(violated.count("thm-3.12") == 1);
  REQUIRE(doc.count(with_class("details", "status-violated") + "//*[local-name()='h4' and .='witness']") >= 2);
  // bound plots: the worst-vs-ε plot and the separation plot, one marker per sample and series
  REQUIRE(doc.count(with_class("figure", "bound-plot")) == 2);
  REQUIRE(doc.count("(" + with_class("figure", "bound-plot") + ")[2]" + with_class("*", "data-point")) == 4);
  REQUIRE(doc.count(with_class("table", "bound-rows") + "/*[local-name()='tbody']/*[local-name()='tr']") == 2);
  // the critical figure, inline, with markers
  REQUIRE(doc.count(with_class("figure", "critical-figure") + "//*[local-name()='svg']") == 1);
  REQUIRE(doc.count(with_class("*", "critical")) > 20);
  // environment
  const auto env = doc.values(with_class("table", "environment") + "//*[local-name()='th']");
  for (const char* key : {"flowcert", "CGAL", "GMP", "MPFR", "MPFI", "arithmetic", "date (UTC)", "elapsed", "host"})
    REQUIRE(std::find(env.begin(), env.end(), key) != env.end());
  REQUIRE(html.find(std::string("<th>CGAL</th><td>") + STRINGIFY(CGAL_VERSION) + "</td>") != std::string::npos);
  // self-contained: no scripts, no external references (the xmlns URIs are names, not fetches)
  REQUIRE(doc.count("//*[local-name()='script' or local-name()='link' or local-name()='img' or local-name()='iframe']") == 0);
  for (const std::string& ref : doc.values("//@href | //@src"))
    REQUIRE(ref.rfind("#", 0) == 0);
  REQUIRE(html.find("url(http") == std::string::npos);
  REQUIRE(html.find("@import") == std::string::npos);
}

namespace {

/// One verdict of a `check --json` document, as to_json writes it.
json verdict_json(const std::string& id, const std::string& sample, const std::string& status,
                  const std::string& relation, json worst, json bound, double eps) {
  return {{"id", id},
          {"reference", id == "thm-3.3" ? "Theorem 3.3" : id == "cor-3.4" ? "Corollary 3.4" : "Custom <statement>"},
          {"statement", "the statement of " + id},
          {"sample", sample},
          {"hypotheses", json::array({{{"name", "eps <= 1/5"}, {"required", "epsilon_upper <= 0.2"},
                                       {"actual", "0.19"}, {"met", status != "hypothesis-unmet"}}})},
          {"quantity", "max s(c)/f(c^) & <friends>"},
          {"relation", relation},
          {"worst", worst},
          {"bound", bound},
          {"margin", nullptr},  // recomputed by the report from worst and bound
          {"status", status},
          {"detail", "why: " + status},
          {"measured", {{"sample", {{"points", 100}, {"epsilon_upper", eps}}}}},
          {"witness", nullptr}};
}

struct GridCase {
  std::string id, sample, status;
  std::string relation;
  json worst, bound;
  double eps;
};

}  // namespace

// A constructed document with known statuses: three statements (one the registry does not
// know, with markup in its name) on three samples (one with markup in its name), one violated
// verdict and one missing cell, listed sample by sample and not in thesis order.
TEST_CASE("report --document opens on a statement x sample grid linking each cell to its verdict row", "[report]") {
  const std::string s1 = "ellipse:a=2,b=1 eps<=0.2 seed 1", s2 = "torus:R=2,r=0.7 eps<=0.12 seed 1",
                    s3 = "odd <sample> & \"quotes\" 'x'";
  const std::string custom = "x-custom<1>";
  const std::vector<GridCase> cases = {
      {"cor-3.4", s1, "holds", "<=", 0.01, 0.04, 0.19},
      {"thm-3.3", s1, "holds", "<=", 0.02, 0.04, 0.19},
      {custom, s1, "degenerate", "<=", nullptr, nullptr, 0.19},
      {"thm-3.3", s2, "violated", "<=", 0.05, 0.0144, 0.118},
      {"cor-3.4", s2, "inconclusive", "<=", 0.0288, 0.0288, 0.118},
      {custom, s2, "hypothesis-unmet", "<=", nullptr, nullptr, 0.118},
      {"thm-3.3", s3, "hypothesis-unmet", ">=", 0.3, 0.1, 0.25},
      {custom, s3, "holds", ">", 2.5, 1.0, 0.3},
      // cor-3.4 on s3: no verdict
  };
  json doc{{"suite", "constructed"}, {"seconds", 1.5}, {"verdicts", json::array()}};
  for (const GridCase& c : cases)
    doc["verdicts"].push_back(verdict_json(c.id, c.sample, c.status, c.relation, c.worst, c.bound, c.eps));
  const fs::path input = write_file("grid-document.json", doc.dump(2));
  const fs::path dir = scratch_dir() / "grid";
  const Run r = run_flowcert("report --document " + input.string() +
                             " --bounds none --figure-surface none --quiet -o " + dir.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string html = slurp(dir / "index.html");
  const XmlDocument page(html);
  INFO(page.error());
  REQUIRE(page.ok());
  // everything from the document is escaped
  REQUIRE(html.find("odd <sample>") == std::string::npos);
  REQUIRE(html.find("x-custom<1>") == std::string::npos);

  // the grid comes first, then the margins, then the table
  REQUIRE(html.find("class=\"grid\"") < html.find("class=\"margin-plots\""));
  REQUIRE(html.find("class=\"margin-plots\"") < html.find("class=\"verdicts\""));

  const std::vector<std::string> statements = {"thm-3.3", "cor-3.4", custom};  // thesis order, unknown last
  const std::vector<std::string> samples = {s1, s2, s3};                       // document order
  REQUIRE(page.values(with_class("th", "grid-statement") + "/*[local-name()='a']") == statements);
  for (const std::string& id : statements) {  // a row's statement links to its section of details
    const std::string link = with_class("th", "grid-statement") + "/*[local-name()='a' and .='" + id + "']/@href";
    REQUIRE(page.values(link) == std::vector<std::string>{"#check-" + id});
    REQUIRE(page.count("//*[local-name()='section' and @id='check-" + id + "']") == 1);
  }
  REQUIRE(page.values(with_class("th", "grid-sample")) == samples);
  REQUIRE(page.count(with_class("tr", "grid-row")) == statements.size());
  REQUIRE(page.count(with_class("td", "grid-cell")) == statements.size() * samples.size());
  // expected cell contents: the verdict (1-based document index) of each statement on each sample
  std::map<std::pair<std::string, std::string>, std::size_t> expected;
  for (std::size_t i = 0; i < cases.size(); ++i) expected[{cases[i].id, cases[i].sample}] = i + 1;
  std::size_t violated = 0, empty = 0;
  for (std::size_t row = 0; row < statements.size(); ++row)
    for (std::size_t col = 0; col < samples.size(); ++col) {
      const std::string cell = "(" + with_class("tr", "grid-row") + ")[" + std::to_string(row + 1) +
                               "]/*[local-name()='td'][" + std::to_string(col + 1) + "]";
      INFO("cell " << statements[row] << " x " << samples[col]);
      const auto classes = page.values(cell + "/@class");
      REQUIRE(classes.size() == 1);
      const auto links = page.values(cell + "/*[local-name()='a']/@href");
      const auto it = expected.find({statements[row], samples[col]});
      if (it == expected.end()) {
        REQUIRE(classes[0] == "grid-cell grid-empty");
        REQUIRE(links.empty());
        REQUIRE(page.values(cell)[0].empty());
        ++empty;
        continue;
      }
      const GridCase& c = cases[it->second - 1];
      REQUIRE(classes[0] == "grid-cell status-" + c.status);
      violated += c.status == "violated";
      // a symbol, not only a colour
      REQUIRE(!page.values(cell)[0].empty());
      // the link's target is the verdict's row in the table: same statement, same sample, same status
      REQUIRE(links == std::vector<std::string>{"#v-" + std::to_string(it->second)});
      const std::string target = "//*[@id='" + links[0].substr(1) + "']";
      REQUIRE(page.count(target) == 1);
      REQUIRE(page.values(target + "/@class") == std::vector<std::string>{"verdict status-" + c.status});
      REQUIRE(page.values(target + "/*[local-name()='td'][2]")[0] == c.id);
      REQUIRE(page.values(target + "/*[local-name()='td'][4]")[0] == c.sample);
    }
  REQUIRE(violated == 1);
  REQUIRE(empty == 1);
  // a legend names every status
  const auto legend = page.values("(" + with_class("p", "grid-legend") + ")[1]/*[local-name()='span']");
  for (const char* status : {"holds", "violated", "hypothesis-unmet", "degenerate", "inconclusive", "no verdict"})
    REQUIRE(std::count_if(legend.begin(), legend.end(),
                          [&](const std::string& s) { return s.find(status) != std::string::npos; }) >= 1);

  // margin plots: one per statement with a numeric margin, one point per such verdict, at its
  // certified ε, with the margin bound − worst (upper) / worst − bound (lower) rounded down
  std::size_t points = 0;
  for (const std::string& id : statements) {
    const std::string figure = "//*[local-name()='figure' and @data-statement='" + id + "']";
    std::size_t with_margin = 0;
    for (const GridCase& c : cases) with_margin += c.id == id && c.worst.is_number();
    REQUIRE(page.count(figure) == 1);
    REQUIRE(page.count(figure + with_class("*", "zero-line")) == 1);
    REQUIRE(page.count(figure + with_class("*", "margin-point")) == with_margin);
    points += with_margin;
  }
  REQUIRE(points == 6);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const GridCase& c = cases[i];
    const std::string point = with_class("*", "margin-point") + "[@data-verdict='" + std::to_string(i + 1) + "']";
    INFO("verdict " << i + 1);
    if (!c.worst.is_number()) {
      REQUIRE(page.count(point) == 0);
      continue;
    }
    REQUIRE(page.count(point) == 1);
    REQUIRE(page.values(point + "/@class")[0] == "margin-point status-" + c.status);
    REQUIRE(page.values(point + "/@data-eps")[0] == flowcert::shortest_decimal(c.eps));
    const flowcert::Rational worst(c.worst.get<double>()), bound(c.bound.get<double>());
    const flowcert::Rational margin = c.relation == "<=" || c.relation == "<" ? bound - worst : worst - bound;
    // the exact margin rounded down to a double: never more room than certified, and no less
    // than the next double allows
    const std::string plotted_text = page.values(point + "/@data-margin")[0];
    const double plotted = std::stod(plotted_text);
    REQUIRE(flowcert::shortest_decimal(plotted) == plotted_text);
    REQUIRE(flowcert::Rational(plotted) <= margin);
    REQUIRE(flowcert::Rational(std::nextafter(plotted, INFINITY)) > margin);
    REQUIRE((c.status == "violated") == (plotted < 0));
    // the tooltip prints the margin rounded down and links to the verdict's row
    std::smatch m;
    const std::string tooltip = page.values(point + "//*[local-name()='title']")[0];
    REQUIRE(std::regex_search(tooltip, m, std::regex("margin \u2265 (\\S+)")));
    REQUIRE(exact_value_of(m[1].str()) <= margin);
    REQUIRE(page.values(point + "//*[local-name()='a']/@href")[0] == "#v-" + std::to_string(i + 1));
  }
  // the violated point is a cross
  REQUIRE(page.count(with_class("*", "margin-point") + "[@data-verdict='4']/*[local-name()='a']/*[local-name()='path']") == 1);
}

TEST_CASE("report --document refuses what is not a check document, with exit 2", "[report]") {
  const fs::path dir = scratch_dir() / "bad-document";
  const json good = verdict_json("thm-3.3", "s", "holds", "<=", 0.1, 0.2, 0.1);
  json unknown_status = good, missing = good, bad_relation = good;
  unknown_status["status"] = "fine";
  missing.erase("sample");
  bad_relation["relation"] = "~";
  for (const std::string& text :
       {std::string("not json"), std::string("[1, 2]"), std::string("{\"verdicts\": 3}"),
        json{{"verdicts", {unknown_status}}}.dump(), json{{"verdicts", {missing}}}.dump(),
        json{{"verdicts", {bad_relation}}}.dump(), std::string(100, '[') + std::string(100, ']')}) {
    const fs::path input = write_file("bad-document.json", text);
    const Run r = run_flowcert("report --document " + input.string() + " --bounds none --figure-surface none --quiet -o " +
                               dir.string());
    INFO(text.substr(0, 80) << " -> " << r.err);
    REQUIRE(r.status == 2);
    REQUIRE(!fs::exists(dir / "index.html"));
  }
  const Run both = run_flowcert("report --suite smoke --document " + write_file("d.json", "{}").string() + " --quiet -o " +
                                dir.string());
  REQUIRE(both.status == 2);
}

TEST_CASE("report with --surface and --eps runs the chosen checks only", "[report]") {
  const fs::path dir = scratch_dir() / "custom";
  const Run r = run_flowcert("report --surface ellipse:a=2,b=1 --eps 0.2,0.15 --theorem cor-3.4,lem-3.7 --probes 100 "
                             "--bounds none --figure-surface none --quiet -o " + dir.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  const XmlDocument doc(slurp(dir / "index.html"));
  REQUIRE(doc.ok());
  REQUIRE(doc.count(with_class("tr", "verdict")) == 4);
  REQUIRE(doc.count(with_class("figure", "bound-plot")) == 0);
  REQUIRE(doc.count(with_class("figure", "critical-figure")) == 0);
  REQUIRE(doc.count(with_class("section", "check")) == 2);
}

TEST_CASE("report rejects bad usage with exit 2 and writes nothing", "[report]") {
  const fs::path dir = scratch_dir() / "bad-report";
  for (const char* args : {"report --suite nope", "report", "report --suite smoke --surface ellipse:a=2,b=1 --eps 0.2",
                           "report --surface ellipse:a=2,b=1", "report --suite smoke --theorem thm-9.9",
                           "report --suite smoke --bound-range 0.3:0.1:2", "report --suite smoke --bound-range x",
                           "report --suite smoke --figure-surface torus:R=2,r=0.7",
                           "report --suite smoke --figure-eps 2"}) {
    const Run r = run_flowcert(std::string(args) + " --quiet -o " + dir.string());
    INFO(args << " -> " << r.err);
    REQUIRE(r.status == 2);
    REQUIRE(!fs::exists(dir / "index.html"));
  }
}

namespace {

/// Runs a headless Chromium on `page` with `arguments` in a fresh profile; its output goes to
/// `output`. Returns the exit status.
int headless_chromium(const std::string& arguments, const fs::path& page, const fs::path& output) {
  static int runs = 0;
  const fs::path profile = scratch_dir() / ("chromium-profile-" + std::to_string(++runs));
  fs::remove_all(profile);
  fs::create_directories(profile);
  const std::string command = "chromium --headless --no-sandbox --disable-gpu --disable-background-networking "
                              "--disable-component-update --disable-sync --no-first-run --user-data-dir=" +
                              profile.string() + " " + arguments + " file://" + fs::absolute(page).string() + " >" +
                              output.string() + " 2>" + (scratch_dir() / "chromium.log").string();
  return std::system(command.c_str());
}

}  // namespace

// Hidden from the default run; ctest runs it as its own test, reported as skipped when chromium
// is not installed (SKIP_REGULAR_EXPRESSION in tests/CMakeLists.txt).
TEST_CASE("a headless Chromium renders the report to a PNG that is not blank", "[.][chromium]") {
  if (std::system("command -v chromium >/dev/null 2>&1") != 0) {
    WARN("SKIPPED: chromium is not installed (Debian package chromium)");
    return;
  }
  const fs::path dir = smoke_report("render");
  const fs::path png = scratch_dir() / "report.png";
  REQUIRE(headless_chromium("--window-size=1280,2400 --screenshot=" + png.string(), dir / "index.html",
                            scratch_dir() / "chromium.out") == 0);
  REQUIRE(fs::exists(png));
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  REQUIRE(png_image_begin_read_from_file(&image, png.c_str()) != 0);
  image.format = PNG_FORMAT_RGB;
  std::vector<png_byte> pixels(PNG_IMAGE_SIZE(image));
  REQUIRE(png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr) != 0);
  REQUIRE(image.width == 1280);
  // not blank: many distinct colours (text, status colours, plots), and a good share of non-white pixels
  std::set<std::uint32_t> colours;
  std::size_t non_white = 0;
  for (std::size_t i = 0; i + 2 < pixels.size(); i += 3) {
    colours.insert(pixels[i] << 16 | pixels[i + 1] << 8 | pixels[i + 2]);
    non_white += pixels[i] < 250 || pixels[i + 1] < 250 || pixels[i + 2] < 250;
  }
  const std::size_t total = pixels.size() / 3;
  INFO(colours.size() << " colours, " << non_white << " non-white pixels of " << total);
  REQUIRE(colours.size() > 50);
  REQUIRE(non_white * 20 > total);  // more than 5% of the page is ink or colour
  // the page opens on the grid: its holds and violated cell colours are in the screenshot
  REQUIRE(colours.count(0xa9dca9) == 1);
  REQUIRE(colours.count(0xef8a8a) == 1);

  // the rendered DOM has the grid's #statements x #samples cells
  const json verdicts = json::parse(slurp(dir / "verdicts.json")).at("verdicts");
  std::set<std::string> statements, samples;
  for (const auto& v : verdicts) statements.insert(v["id"].get<std::string>()), samples.insert(v["sample"].get<std::string>());
  const fs::path dom = scratch_dir() / "report-dom.html";
  REQUIRE(headless_chromium("--dump-dom", dir / "index.html", dom) == 0);
  const std::string text = slurp(dom);
  const std::regex cell(R"(<td class="grid-cell( |"))");
  const auto cells = std::distance(std::sregex_iterator(text.begin(), text.end(), cell), std::sregex_iterator());
  INFO(statements.size() << " statements, " << samples.size() << " samples");
  REQUIRE(statements.size() > 10);
  REQUIRE(samples.size() == 2);
  REQUIRE(static_cast<std::size_t>(cells) == statements.size() * samples.size());
}
