// flowcert prove (--all | ID...) [--json FILE] [--budget N] [--certificate-dir DIR]
// flowcert prove --list
// flowcert prove --recheck FILE...
//
// Certified interval branch and bound on the thesis's numeric claims (proofs/claims/).
#include "flowcert/apps/commands.h"
#include "flowcert/apps/option_checks.h"
#include "flowcert/apps/output.h"
#include "flowcert/apps/progress.h"
#include "flowcert/io/point_io.h"
#include "flowcert/proofs/claims/prover.h"
#include "flowcert/proofs/claims/thesis_claims.h"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace flowcert::app {

namespace {

using namespace flowcert::certified;
using namespace flowcert::claims;

struct ProveArguments {
  std::vector<std::string> ids, recheck;
  std::string json, certificate_dir;
  std::size_t budget = ProverOptions{}.budget;
  bool all = false, list = false, quiet = false;
};

std::string box_text(const Claim& claim, const Box& box) {
  std::ostringstream out;
  for (std::size_t i = 0; i < box.dimension(); ++i) {
    if (i) out << ", ";
    out << claim.variables[i] << " in [" << to_exact_string(box.lo[i]) << ", "
        << to_exact_string(box.hi[i]) << "]";
  }
  return out.str();
}

std::string point_text(const Claim& claim, const std::vector<Rational>& p) {
  std::ostringstream out;
  for (std::size_t i = 0; i < p.size(); ++i)
    out << (i ? ", " : "") << claim.variables[i] << "=" << to_exact_string(p[i]);
  return out.str();
}

/// A claim's name in the tables: a corrected statement is indented under the printed one.
std::string row_name(const Claim& c) { return c.corrects.empty() ? c.id : "  " + c.id; }

constexpr int kIdWidth = 32;
constexpr int kFindingColumn = kIdWidth + 31;

int run_list() {
  for (const Claim& c : thesis_claims())
    std::cout << std::left << std::setw(kIdWidth) << row_name(c) << std::setw(24) << c.reference
              << "lines " << std::setw(14) << c.lines << c.statement << "  [" << c.domain_text
              << "]\n";
  return 0;
}

int run_recheck(const ProveArguments& args) {
  int exit_code = 0;
  for (const std::string& path : args.recheck) {
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open certificate");
    nlohmann::json cert;
    try {
      in >> cert;
    } catch (const nlohmann::json::exception& e) {
      throw InputError(path + ": not JSON: " + e.what());
    }
    RecheckResult r;
    try {
      r = recheck_certificate(cert, thesis_claims());
    } catch (const std::exception& e) {
      throw InputError(path + ": " + e.what());
    }
    std::cout << path << ": " << (r.valid ? "VALID" : "REJECTED") << " (" << r.claim_id << ", "
              << r.boxes << " boxes): " << r.message << "\n";
    if (!r.valid) exit_code = 2;
  }
  return exit_code;
}

void write_certificate(const std::string& dir, const std::string& name, const nlohmann::json& j) {
  prepare_output_directory(dir);
  write_output((std::filesystem::path(dir) / name).string(),
               [&](std::ostream& out) { out << j.dump(1) << "\n"; });
}

int run_prove(const ProveArguments& args) {
  std::vector<const Claim*> selected;
  if (args.all == !args.ids.empty()) throw InputError("give --all or claim ids (see --list)");
  if (args.all)
    for (const Claim& c : thesis_claims()) selected.push_back(&c);
  for (const std::string& id : args.ids) {
    const Claim* c = find_claim(id);
    if (!c) throw InputError("unknown claim id '" + id + "' (see flowcert prove --list)");
    selected.push_back(c);
  }
  if (args.budget == 0) throw InputError("--budget must be positive");
  ProverOptions options;
  options.budget = args.budget;

  const bool quiet = args.json == "-";
  nlohmann::json doc = {{"claims", nlohmann::json::array()}};
  if (!quiet)
    std::cout << std::left << std::setw(kIdWidth) << "claim (indented: corrected)"
              << std::setw(14) << "status"
              << std::setw(8) << "boxes" << std::setw(9) << "time_s" << "domain / finding\n";
  ProgressLine progress(args.quiet);
  for (std::size_t k = 0; k < selected.size(); ++k) {
    const Claim* claim = selected[k];
    progress.update(claim->id, k, selected.size());
    const ClaimResult r = prove(*claim, options);
    progress.clear();
    doc["claims"].push_back(result_to_json(*claim, r));
    if (!args.certificate_dir.empty()) {
      if (r.status == Status::Certified)
        write_certificate(args.certificate_dir, claim->id + ".json",
                          make_certificate(*claim, r.domain, r.components, options.precision));
      if (r.subdomain && r.subdomain->found)
        write_certificate(args.certificate_dir, claim->id + ".subdomain.json",
                          make_certificate(*claim, r.subdomain->domain, r.subdomain->components,
                                           options.precision));
    }
    if (quiet) continue;
    std::ostringstream time;
    time << std::fixed << std::setprecision(2) << r.time_s;
    std::cout << std::left << std::setw(kIdWidth) << row_name(*claim) << std::setw(14)
              << to_string(r.status)
              << std::setw(8) << r.boxes() << std::setw(9) << time.str() << claim->domain_text;
    if (!claim->substitution.empty()) std::cout << " {" << claim->substitution << "}";
    std::cout << "\n";
    if (!claim->corrects.empty())
      std::cout << std::setw(kFindingColumn) << "" << "corrects " << claim->corrects << ": "
                << claim->correction << "\n";
    if (r.refuted_component) {
      const ComponentResult& c = r.components[*r.refuted_component];
      std::cout << std::setw(kFindingColumn) << "" << "counterexample (" << claim->components[*r.refuted_component].name
                << "): " << point_text(*claim, *c.counterexample) << ", value in "
                << c.counterexample_value << "\n";
    }
    if (r.subdomain) {
      const SubdomainResult& s = *r.subdomain;
      const std::string& var = claim->variables[claim->shrink.variable];
      std::cout << std::setw(kFindingColumn) << "";
      if (s.found)
        std::cout << "holds (certified) for " << var << (claim->shrink.upper ? " <= " : " >= ")
                  << to_exact_string(s.bound) << ": " << box_text(*claim, s.domain);
      else
        std::cout << "no certified sub-domain of the form " << var
                  << (claim->shrink.upper ? " <= b" : " >= b") << " found";
      std::cout << "; fails at " << var << " = " << to_exact_string(s.refuted_at)
                << (s.refuted_at_certified ? " (counterexample)" : " (undecided)") << "\n";
    }
    for (std::size_t i = 0; i < r.components.size(); ++i)
      if (r.components[i].status == Status::Inconclusive)
        std::cout << std::setw(kFindingColumn) << "" << "undecided: '" << claim->components[i].name << "', "
                  << r.components[i].undecided.size() << " boxes, e.g. "
                  << box_text(*claim, r.components[i].undecided.front()) << "\n";
  }
  if (!args.json.empty())
    write_output(args.json, [&](std::ostream& out) { out << doc.dump(2) << "\n"; });
  return 0;
}

}  // namespace

Command register_prove(CLI::App& app) {
  auto args = std::make_shared<ProveArguments>();
  CLI::App* sub = app.add_subcommand(
      "prove", "Certify or refute the thesis's numeric claims by interval branch and bound");
  sub->add_option("ID", args->ids, "Claim ids (see --list)");
  sub->add_flag("--all", args->all, "Every claim");
  sub->add_flag("--list", args->list, "List the claims");
  add_output_option(sub, "--json", args->json, "Write the results as JSON ('-' = stdout)");
  sub->add_option("--budget", args->budget, "Boxes examined per claim component")->check(within(1L, 100000000L));
  add_output_directory_option(sub, "--certificate-dir", args->certificate_dir,
                  "Write a certificate (box list) per certified claim or sub-domain");
  sub->add_flag("--quiet", args->quiet, "no progress on stderr");
  sub->add_option("--recheck", args->recheck, "Re-verify certificate files")->expected(1, -1);
  return [args]() {
    if (args->list) return run_list();
    if (!args->recheck.empty()) return run_recheck(*args);
    return run_prove(*args);
  };
}

}  // namespace flowcert::app
