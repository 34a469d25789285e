// Every thesis line range cited by a theorem check (proofs/checks/) or a numeric claim
// (proofs/claims/thesis_claims.cpp) points at the statement it names (issue [truth]).
//
// A citation is a reference ("Lemma 4.15 (and 4.16)"), a statement and ranges ("5219-5228,
// 5307-5319"). Its labels are every "Kind N.M" in the reference and the statement ("Lemma 4.15",
// "Lemma 4.16"; "Lemma 3.2" for "Lemma 3.2 (1)"; "Prop." read as "Proposition"). A label's
// heading is the one line of thesis.txt that starts with it and goes on with the statement
// ("Lemma 3.17 The closure ..."), not a mention ("Lemma 3.5 implies ..."); its extent runs from the
// heading to the next heading of a numbered statement or section. Every range must lie inside the
// extent of one of the labels (so it cannot start in the previous statement). Then:
//   - a check cites a statement: one range, starting at its heading and reaching the statement's
//     last line before "Proof." (where a proof follows; a cited result without one has no end
//     the text marks);
//   - a claim cites a step: it carries `quotes`, words of the thesis, and each range holds a
//     heading of its labels or one of the quotes, each quote lies in one of the ranges (so no
//     quote outlives its citation). Quotes are compared with all white space collapsed: the
//     extraction breaks lines anywhere, also inside a label or a formula ("π\n2\n− 1.23ε").
//
// The thesis is not part of this repository: FLOWCERT_THESIS_PATH (tests/CMakeLists.txt) points at
// ../shared/thesis/thesis.txt. Without it the thesis tests say SKIPPED (ctest reports them as
// skipped); the checker's own tests on a made-up text always run.
#include "flowcert/proofs/checks/check.h"
#include "flowcert/proofs/claims/thesis_claims.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

namespace {

namespace fs = std::filesystem;

/// White space runs (the extraction's line breaks included) as one blank.
std::string collapse_space(const std::string& text) {
  std::string out;
  bool blank = false;
  for (char ch : text) {
    if (ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r') {
      blank = !out.empty();
    } else {
      if (blank) out += ' ';
      blank = false;
      out += ch;
    }
  }
  return out;
}

/// "Lemma 3.17", "Proposition 2.20", ...: the statements a reference or statement names.
/// A number after "and" or "," inherits the kind before it ("Lemma 4.15 (and 4.16)").
std::vector<std::string> labels_in(const std::string& text) {
  static const std::map<std::string, std::string> kinds = {
      {"Theorem", "Theorem"},         {"Theorems", "Theorem"},   {"Thm.", "Theorem"},
      {"Lemma", "Lemma"},             {"Lemmas", "Lemma"},       {"Lem.", "Lemma"},
      {"Corollary", "Corollary"},     {"Corollaries", "Corollary"}, {"Cor.", "Corollary"},
      {"Proposition", "Proposition"}, {"Propositions", "Proposition"}, {"Prop.", "Proposition"},
      {"Definition", "Definition"},   {"Assumption", "Assumption"},
      {"Figure", "Figure"},           {"Fig.", "Figure"}};
  static const std::regex kind_number(
      R"((Theorems?|Thm\.|Lemmas?|Lem\.|Corollary|Corollaries|Cor\.|Propositions?|Prop\.|)"
      R"(Definition|Assumption|Figure|Fig\.)\s*(\d+\.\d+))"
      R"(((?:(?:\s*(?:,|\(|\)|and|with))+\s*\d+\.\d+)*))");
  static const std::regex number(R"(\d+\.\d+)");
  std::vector<std::string> labels;
  for (std::sregex_iterator m(text.begin(), text.end(), kind_number), end; m != end; ++m) {
    const std::string kind = kinds.at((*m)[1].str());
    labels.push_back(kind + " " + (*m)[2].str());
    const std::string more = (*m)[3].str();
    for (std::sregex_iterator n(more.begin(), more.end(), number); n != end; ++n)
      labels.push_back(kind + " " + n->str());
  }
  return labels;
}

struct Range {
  std::size_t first = 0, last = 0;  ///< 1-based, inclusive
};

/// "3597-3739", "6161", "4848-4851, 4933-4936"; an empty result means malformed.
std::vector<Range> parse_ranges(const std::string& lines) {
  static const std::regex one(R"((\d+)(?:-(\d+))?)");
  std::vector<Range> ranges;
  std::stringstream in(lines);
  std::string part;
  while (std::getline(in, part, ',')) {
    const std::string trimmed = collapse_space(part);
    std::smatch m;
    if (!std::regex_match(trimmed, m, one)) return {};
    Range r;
    r.first = std::stoul(m[1].str());
    r.last = m[2].matched ? std::stoul(m[2].str()) : r.first;
    if (r.first == 0 || r.last < r.first) return {};
    ranges.push_back(r);
  }
  return ranges;
}

/// thesis.txt, one string per line, with each statement's heading and extent.
class Thesis {
 public:
  explicit Thesis(std::vector<std::string> lines) : lines_(std::move(lines)) {
    static const std::regex heading(
        R"(\s*(Theorem|Lemma|Corollary|Proposition|Definition|Assumption|Example|Figure) )"
        R"((\d+\.\d+)(?:$|:| [A-Z(\[]).*)");
    static const std::regex section(
        R"(\s*(\d+\.\d+(\.\d+)*\s+[A-Z][a-z].*|Chapter \d+\s*|Bibliography and Remarks.*))");
    for (std::size_t i = 0; i < lines_.size(); ++i) {
      std::smatch m;
      if (std::regex_match(lines_[i], m, heading)) {
        headings_[m[1].str() + " " + m[2].str()].push_back(i + 1);
        // A figure's caption sits inside a proof; it ends no statement.
        if (m[1].str() != "Figure") boundaries_.push_back(i + 1);
      } else if (std::regex_match(lines_[i], section)) {
        boundaries_.push_back(i + 1);
      }
    }
    boundaries_.push_back(lines_.size() + 1);
  }

  static Thesis read(const fs::path& path) {
    std::ifstream in(path);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return Thesis(std::move(lines));
  }

  std::size_t size() const { return lines_.size(); }

  /// Lines first..last joined, white space collapsed.
  std::string text(const Range& r) const {
    std::string joined;
    for (std::size_t i = r.first; i <= r.last && i <= lines_.size(); ++i)
      joined += lines_[i - 1] + "\n";
    return collapse_space(joined);
  }

  /// The heading lines of `label` (one, in a well-formed text).
  std::vector<std::size_t> headings(const std::string& label) const {
    auto it = headings_.find(label);
    return it == headings_.end() ? std::vector<std::size_t>{} : it->second;
  }

  /// From the heading to the line before the next statement or section.
  Range extent(std::size_t heading) const {
    for (std::size_t b : boundaries_)
      if (b > heading) return {heading, b - 1};
    return {heading, lines_.size()};
  }

  /// The statement's last line: the last line of text before its "Proof." (figure captions
  /// skipped); 0 when no proof follows inside the extent (a cited result, a remark).
  std::size_t statement_end(std::size_t heading) const {
    static const std::regex proof(R"(\s*Proof\b.*)");
    static const std::regex blank_or_caption(R"(\s*(Figure \d+\.\d+:.*)?)");
    const Range e = extent(heading);
    for (std::size_t i = heading + 1; i <= e.last; ++i) {
      if (!std::regex_match(lines_[i - 1], proof)) continue;
      std::size_t end = i - 1;
      while (end > heading && std::regex_match(lines_[end - 1], blank_or_caption)) --end;
      return end;
    }
    return 0;
  }

 private:
  std::vector<std::string> lines_;
  std::map<std::string, std::vector<std::size_t>> headings_;
  std::vector<std::size_t> boundaries_;
};

struct Citation {
  std::string who;  ///< "check thm-3.12", "claim lem-4.10-edge-angle"
  std::string reference, lines, statement;
  std::vector<std::string> quotes;
  /// A check cites a statement: one range, from its heading to at least the statement's end.
  /// A claim cites a step: it quotes the step's words (and may cite several places).
  enum class Kind { Statement, Step } kind = Kind::Statement;
};

/// What is wrong with `c` (empty: nothing).
std::vector<std::string> problems(const Thesis& thesis, const Citation& c) {
  std::vector<std::string> out;
  auto say = [&](const std::string& what) {
    out.push_back(c.who + " (" + c.reference + ", lines " + c.lines + "): " + what);
  };
  const std::vector<Range> ranges = parse_ranges(c.lines);
  if (ranges.empty()) {
    say("the line range does not parse");
    return out;
  }
  std::vector<std::string> labels = labels_in(c.reference);
  if (labels.empty()) {
    say("the reference names no numbered statement");
    return out;
  }
  for (const std::string& l : labels_in(c.statement)) labels.push_back(l);
  std::vector<Range> extents;
  std::vector<std::size_t> heads;
  for (const std::string& label : labels) {
    const std::vector<std::size_t> h = thesis.headings(label);
    if (h.size() != 1) {
      say(label + " has " + std::to_string(h.size()) + " headings in the thesis");
      if (label == labels.front()) return out;
      continue;
    }
    heads.push_back(h[0]);
    extents.push_back(thesis.extent(h[0]));
  }
  if (c.kind == Citation::Kind::Statement) {
    // The statement is the reference's first label; others named in the text do not count.
    const std::size_t head = heads.front();
    const std::size_t end = thesis.statement_end(head);
    extents.resize(1);
    heads.resize(1);
    if (ranges.size() != 1) say("a statement is cited by one range");
    if (!c.quotes.empty()) say("a statement is cited by its heading, not by quotes");
    if (ranges[0].first != head)
      say("the range does not start at the heading of " + labels.front() + " (line " +
          std::to_string(head) + ")");
    if (end != 0 && ranges[0].last < end)
      say("the range stops before the end of the statement (line " + std::to_string(end) + ")");
  } else if (c.quotes.empty()) {
    say("a step is cited with the thesis's words (quotes)");
  }
  std::vector<bool> quote_found(c.quotes.size(), false);
  for (const Range& r : ranges) {
    const std::string where = "lines " + std::to_string(r.first) + "-" + std::to_string(r.last);
    if (r.last > thesis.size()) {
      say(where + " run past the end of the thesis (" + std::to_string(thesis.size()) + " lines)");
      continue;
    }
    bool inside = false, headed = false, quoted = false;
    for (const Range& e : extents) inside = inside || (e.first <= r.first && r.last <= e.last);
    for (std::size_t h : heads) headed = headed || (r.first <= h && h <= r.last);
    const std::string text = thesis.text(r);
    for (std::size_t q = 0; q < c.quotes.size(); ++q)
      if (text.find(collapse_space(c.quotes[q])) != std::string::npos) quoted = quote_found[q] = true;
    if (!inside) {
      std::string spans;
      for (std::size_t i = 0; i < extents.size(); ++i)
        spans += (i ? ", " : "") + std::to_string(extents[i].first) + "-" +
                 std::to_string(extents[i].last);
      say(where + " are not inside the statement's text (" + spans + ")");
    }
    if (!headed && !quoted)
      say(where + " hold neither the heading of " + (labels.empty() ? c.reference : labels.front()) +
          " nor a quote of the citation");
  }
  for (std::size_t q = 0; q < c.quotes.size(); ++q)
    if (!quote_found[q]) say("the quote \"" + c.quotes[q] + "\" is in none of its ranges");
  return out;
}

std::vector<Citation> all_citations() {
  std::vector<Citation> out;
  for (const flowcert::checks::Check& c : flowcert::checks::registry())
    out.push_back({"check " + c.id, c.reference, c.lines, c.statement, {}, Citation::Kind::Statement});
  for (const flowcert::claims::Claim& c : flowcert::claims::thesis_claims())
    out.push_back({"claim " + c.id, c.reference, c.lines, c.statement, c.quotes, Citation::Kind::Step});
  return out;
}

/// The thesis, or nullptr after a visible SKIPPED warning.
const Thesis* thesis_or_skip() {
  // FLOWCERT_THESIS_PATH in the environment overrides the built-in path (e.g. to see the skip).
  const char* override_path = std::getenv("FLOWCERT_THESIS_PATH");
  static const fs::path path = override_path != nullptr ? override_path : FLOWCERT_THESIS_PATH;
  if (!fs::exists(path)) {
    WARN("SKIPPED: thesis.txt not found (" << path.string() << ")");
    return nullptr;
  }
  static const Thesis thesis = Thesis::read(path);
  return &thesis;
}

/// A four-statement stand-in for the thesis, line breaks where the extraction puts them.
Thesis made_up_thesis() {
  return Thesis({
      "3.1 Separation",                                             // 1
      "Lemma 3.1 Let x be a point. Then x is not",                  // 2
      "critical.",                                                  // 3
      "Proof. By Lemma",                                            // 4
      "3.2 the vector points out, as can be checked by plugging",   // 5
      "in the values, which proves Lemma 3.1. \xEF\xBF\xBD",        // 6
      "Lemma 3.2 Every point is regular.",                          // 7
      "Proof. Lemma 3.1 implies it.",                               // 8
      " Figure 3.1: the proof of Lemma 3.2.",                       // 9
      "Proposition 3.3 [7] A flow exists.",                         // 10
      "3.2 Classification",                                         // 11
      "Theorem 3.4 Critical points are of two kinds.",              // 12
  });
}

Citation statement_citation(std::string reference, std::string lines) {
  return {"check", std::move(reference), std::move(lines), "", {}, Citation::Kind::Statement};
}
Citation step_citation(std::string reference, std::string lines, std::vector<std::string> quotes) {
  return {"claim", std::move(reference), std::move(lines), "", std::move(quotes), Citation::Kind::Step};
}

}  // namespace

TEST_CASE("citation checker: labels, headings and extents of a made-up text", "[citations]") {
  REQUIRE(labels_in("Lemma 3.2 (1)") == std::vector<std::string>{"Lemma 3.2"});
  REQUIRE(labels_in("Prop. 2.20 (2)") == std::vector<std::string>{"Proposition 2.20"});
  REQUIRE(labels_in("Lemma 4.15 (and 4.16)") == std::vector<std::string>{"Lemma 4.15", "Lemma 4.16"});
  REQUIRE(labels_in("Lemma 3.17 (with 3.15, 3.16)") ==
          std::vector<std::string>{"Lemma 3.17", "Lemma 3.15", "Lemma 3.16"});
  REQUIRE(labels_in("Lemma 6.3 as used by Corollary 6.6") ==
          std::vector<std::string>{"Lemma 6.3", "Corollary 6.6"});
  REQUIRE(labels_in("pi/2 - 1.23 eps (Lemma 4.8 read as 'at least')") ==
          std::vector<std::string>{"Lemma 4.8"});
  REQUIRE(labels_in("eps <= 0.14, 1.23 eps").empty());
  REQUIRE(parse_ranges("4848-4851, 4933-4936").size() == 2);
  REQUIRE(parse_ranges("6161").size() == 1);
  REQUIRE(parse_ranges("4010-4000").empty());
  REQUIRE(parse_ranges("lines 12").empty());

  const Thesis t = made_up_thesis();
  // "By Lemma\n3.2" and "Lemma 3.1 implies" are mentions, not headings.
  REQUIRE(t.headings("Lemma 3.1") == std::vector<std::size_t>{2});
  REQUIRE(t.headings("Lemma 3.2") == std::vector<std::size_t>{7});
  REQUIRE(t.headings("Proposition 3.3") == std::vector<std::size_t>{10});
  REQUIRE(t.extent(2).last == 6);
  REQUIRE(t.extent(7).last == 9);    // the caption does not end Lemma 3.2
  REQUIRE(t.extent(10).last == 10);  // the section heading does
  REQUIRE(t.statement_end(2) == 3);
  REQUIRE(t.statement_end(7) == 7);
  REQUIRE(t.statement_end(10) == 0);  // no proof: the end is unknown
  REQUIRE(t.text({4, 5}).find("By Lemma 3.2 the vector") != std::string::npos);

  auto ok = [&](const Citation& c) { return problems(t, c).empty(); };
  SECTION("a statement: one range from its heading to its end, inside its text") {
    REQUIRE(ok(statement_citation("Lemma 3.1", "2-6")));
    REQUIRE(ok(statement_citation("Lemma 3.1", "2-3")));
    REQUIRE(ok(statement_citation("Lemma 3.2 (2)", "7-8")));
    REQUIRE(ok(statement_citation("Prop. 3.3", "10")));
    REQUIRE_FALSE(ok(statement_citation("Lemma 3.1", "2")));      // stops inside the statement
    REQUIRE_FALSE(ok(statement_citation("Lemma 3.1", "3-6")));    // misses the heading
    REQUIRE_FALSE(ok(statement_citation("Lemma 3.1", "4-6")));    // the proof, naming it, only
    REQUIRE_FALSE(ok(statement_citation("Lemma 3.2", "5-8")));    // starts in the previous one
    REQUIRE_FALSE(ok(statement_citation("Lemma 3.2", "4-5")));    // a mention elsewhere
    REQUIRE_FALSE(ok(statement_citation("Theorem 3.4", "12-13"))); // past the end
    REQUIRE_FALSE(ok(statement_citation("Theorem 3.5", "12")));   // no such statement
    REQUIRE_FALSE(ok(statement_citation("Theorem 3.4", "12-x")));
    REQUIRE_FALSE(ok(statement_citation("Lemma 3.1 (and 3.2)", "2-3, 7-8")));
    Citation quoted = statement_citation("Lemma 3.1", "2-6");
    quoted.quotes = {"critical."};
    REQUIRE_FALSE(ok(quoted));
  }
  SECTION("a step: each range holds a heading or a quote, each quote is in a range") {
    REQUIRE(ok(step_citation("Lemma 3.1", "5-6", {"as can be checked by plugging in the values"})));
    REQUIRE(ok(step_citation("Lemma 3.1 (and 3.2)", "2-3, 7-8", {"Every point is regular"})));
    REQUIRE_FALSE(ok(step_citation("Lemma 3.1", "2-6", {})));                 // no words
    REQUIRE_FALSE(ok(step_citation("Lemma 3.2", "8", {"as can be checked"})));  // words elsewhere
    REQUIRE_FALSE(ok(step_citation("Lemma 3.1", "2-3", {"plugging in the values"})));
    REQUIRE_FALSE(ok(step_citation("Lemma 3.1", "4-7", {"plugging in the values"})));  // crosses
    REQUIRE_FALSE(ok(step_citation("Lemma 3.1 (and 3.2)", "2-3, 9-10", {"Every point is regular"})));
  }
}

// Hidden from the default run; ctest runs the [thesis-citations] cases as one test, reported as
// skipped without the thesis (SKIP_REGULAR_EXPRESSION in tests/CMakeLists.txt).
TEST_CASE("thesis citations: a wrong range is rejected", "[.][thesis-citations]") {
  const Thesis* thesis = thesis_or_skip();
  if (thesis == nullptr) return;
  auto ok = [&](const Citation& c) { return problems(*thesis, c).empty(); };
  // Theorem 3.12 was once cited at 4000-4010 (the end of Lemma 3.10 and Corollary 3.11).
  REQUIRE_FALSE(ok(statement_citation("Theorem 3.12", "4000-4010")));
  REQUIRE(ok(statement_citation("Theorem 3.12", "4061-4068")));
  // Lemma 3.17's heading is at 4323; 4342 is in Lemma 3.18's proof.
  REQUIRE_FALSE(ok(statement_citation("Lemma 3.17", "4342-4350")));
  REQUIRE(ok(statement_citation("Lemma 3.17", "4323-4328")));
  REQUIRE_FALSE(ok(statement_citation("Lemma 3.17", "4323")));  // half the statement
  // A step needs its words: Lemma 4.10's use of Lemma 4.8 is at 4939-4941, not 4933-4936.
  const std::vector<std::string> words = {"q − p makes an angle of at least π 2 − 1.23ε < θ"};
  REQUIRE(ok(step_citation("Lemma 4.10", "4939-4941", words)));
  REQUIRE_FALSE(ok(step_citation("Lemma 4.10", "4933-4936", words)));
  REQUIRE_FALSE(ok(step_citation("Lemma 4.10", "4939-4941", {})));
}

TEST_CASE("thesis citations: every check's and claim's line range holds its statement",
          "[.][thesis-citations]") {
  const Thesis* thesis = thesis_or_skip();
  if (thesis == nullptr) return;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Citation> citations = all_citations();
  REQUIRE(citations.size() ==
          flowcert::checks::registry().size() + flowcert::claims::thesis_claims().size());
  std::size_t count = 0;
  std::string report;
  for (const Citation& c : citations)
    for (const std::string& p : problems(*thesis, c)) {
      report += p + "\n";
      ++count;
    }
  INFO(citations.size() << " citations, " << count << " problems, "
                        << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
                        << " s\n" << report);
  REQUIRE(count == 0);
}
