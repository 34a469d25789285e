// `flowcert report` end to end on the smoke suite: the HTML is well-formed XML (libxml2, strict),
// self-contained (no scripts, no external resources), has one table row and one <details> per
// verdict in the order and with the statuses of verdicts.json, the bound plots with one data
// point per sweep sample, the critical figure, and the environment; and bad usage exits 2.
// A headless Chromium render to a non-blank PNG runs separately ([chromium], see CMakeLists).
#include "support/cli_run.h"
#include "support/xml.h"

#include <CGAL/version.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <png.h>

#include <cstdlib>
#include <filesystem>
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

// Hidden from the default run; ctest runs it as its own test, reported as skipped when chromium
// is not installed (SKIP_REGULAR_EXPRESSION in tests/CMakeLists.txt).
TEST_CASE("a headless Chromium renders the report to a PNG that is not blank", "[.][chromium]") {
  if (std::system("command -v chromium >/dev/null 2>&1") != 0) {
    WARN("SKIPPED: chromium is not installed (Debian package chromium)");
    return;
  }
  const fs::path dir = smoke_report("render");
  const fs::path png = scratch_dir() / "report.png";
  const std::string command = "chromium --headless --no-sandbox --disable-gpu --disable-background-networking "
                              "--window-size=1280,2400 --screenshot=" + png.string() + " file://" +
                              fs::absolute(dir / "index.html").string() + " >" + (scratch_dir() / "chromium.log").string() +
                              " 2>&1";
  REQUIRE(std::system(command.c_str()) == 0);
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
  INFO(colours.size() << " colours, " << non_white << " non-white pixels");
  REQUIRE(colours.size() > 50);
  REQUIRE(non_white > 20000);
  // the holds colour of the table (#d6f0d6) is on the page
  REQUIRE(colours.count(0xd6f0d6) == 1);
}
