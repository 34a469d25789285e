#include "flowcert/apps/shard_merge.h"

#include "flowcert/io/input_error.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace flowcert::app {

using json = nlohmann::json;
using checks::ShardSpec;
using checks::SuiteSample;

json run_description(const checks::SuiteDefinition& suite, const std::vector<const checks::Check*>& checks) {
  json run{{"flowcert", FLOWCERT_VERSION}, {"suite", suite.name}};
  run["options"] = {{"probes", suite.options.probes},
                    {"boundary_probes", suite.options.boundary_probes},
                    {"traced_lines", suite.options.traced_lines},
                    {"inflow_budget", suite.options.inflow_budget}};
  run["checks"] = json::array();
  for (const checks::Check* c : checks) run["checks"].push_back(c->id);
  run["samples"] = json::array();
  for (const SuiteSample& s : suite.samples)
    run["samples"].push_back({{"surface", s.surface}, {"eps", s.eps}, {"seed", s.seed}, {"delta_ratio", s.delta_ratio}, {"exact", s.exact}});
  return run;
}

std::string run_fingerprint(const json& run) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64
  for (unsigned char c : run.dump()) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

std::vector<SuiteSample> run_samples(const json& run) {
  std::vector<SuiteSample> samples;
  for (const json& s : run.at("samples"))
    samples.push_back({s.at("surface").get<std::string>(), s.at("eps").get<double>(), s.at("seed").get<std::uint64_t>(),
                       s.at("delta_ratio").get<double>(), s.value("exact", false)});
  return samples;
}

json shard_header(const json& run, const ShardSpec& spec) {
  return {{"index", spec.index},
          {"count", spec.count},
          {"jobs", checks::shard_jobs(run_samples(run), spec.index, spec.count)},
          {"fingerprint", run_fingerprint(run)},
          {"run", run}};
}

ShardPart read_shard_part(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("merge: cannot read " + file);
  std::stringstream text;
  text << in.rdbuf();
  // a shard document nests about six levels (witnesses); refuse absurd depths before building them
  constexpr int kMaxDepth = 64;
  try {
    json doc = json::parse(text.str(), [&](int depth, json::parse_event_t, json&) {
      if (depth > kMaxDepth) throw InputError("merge: " + file + " nests deeper than " + std::to_string(kMaxDepth) + " levels");
      return true;
    });
    return {file, std::move(doc)};
  } catch (const json::parse_error& e) {
    throw InputError("merge: " + file + " is not JSON (" + e.what() + ")");
  }
}

namespace {

struct Shard {
  const ShardPart* part;
  ShardSpec spec;
  std::vector<std::size_t> jobs;
  std::string fingerprint;
  const json* run;
};

std::string shard_name(std::size_t index, std::size_t count) {
  return std::to_string(index) + "/" + std::to_string(count);
}

std::string list_text(const std::vector<std::size_t>& values) {
  std::string s;
  for (std::size_t v : values) s += (s.empty() ? "" : ", ") + std::to_string(v);
  return s.empty() ? "none" : s;
}

Shard read_header(const ShardPart& part) {
  const json& doc = part.document;
  if (!doc.is_object() || !doc.contains("shard"))
    throw InputError("merge: " + part.file + " has no \"shard\" header (write shards with flowcert check ... --shard i/N --json FILE)");
  try {
    const json& h = doc.at("shard");
    Shard s{&part, {h.at("index").get<std::size_t>(), h.at("count").get<std::size_t>()},
            h.at("jobs").get<std::vector<std::size_t>>(), h.at("fingerprint").get<std::string>(), &h.at("run")};
    if (s.spec.count < 1 || s.spec.index < 1 || s.spec.index > s.spec.count)
      throw InputError("merge: " + part.file + ": shard " + shard_name(s.spec.index, s.spec.count) + " is not i/N with 1 <= i <= N");
    if (!doc.at("verdicts").is_array() || !doc.at("seconds").is_number() || !doc.at("triangulations_built").is_number())
      throw InputError("merge: " + part.file + ": \"verdicts\", \"seconds\" or \"triangulations_built\" malformed");
    if (run_fingerprint(*s.run) != s.fingerprint)
      throw InputError("merge: " + part.file + ": its run description does not match its fingerprint " + s.fingerprint +
                       " (the file was edited)");
    return s;
  } catch (const json::exception& e) {
    throw InputError("merge: " + part.file + ": malformed \"shard\" header (" + e.what() + ")");
  }
}

/// What differs between run `a` and run `b`, for the message ("suite quick vs smoke, its checks differ").
std::string run_difference(const json& a, const json& b) {
  std::string what;
  for (const char* key : {"flowcert", "suite", "options", "checks", "samples"}) {
    const json x = a.value(key, json()), y = b.value(key, json());
    if (x == y) continue;
    what += what.empty() ? "" : ", ";
    if (x.is_string() && y.is_string())
      what += std::string(key) + " " + x.get<std::string>() + " vs " + y.get<std::string>();
    else
      what += std::string("its ") + key + " differ";
  }
  return what.empty() ? "their run descriptions differ" : what;
}

MergedRun merge_checked(const std::vector<ShardPart>& parts) {
  if (parts.empty()) throw InputError("merge: no shard documents given");
  std::vector<Shard> shards;
  for (const ShardPart& p : parts) shards.push_back(read_header(p));
  const Shard& first = shards.front();
  const std::size_t count = first.spec.count;
  // one run: same fingerprint, same N
  for (const Shard& s : shards) {
    if (s.fingerprint != first.fingerprint)
      throw InputError("merge: " + s.part->file + " is a shard of a different run than " + first.part->file + " (" +
                       run_difference(*s.run, *first.run) + "; fingerprint " + s.fingerprint + " vs " +
                       first.fingerprint + ")");
    if (s.spec.count != count)
      throw InputError("merge: " + s.part->file + " is shard " + shard_name(s.spec.index, s.spec.count) + " but " +
                       first.part->file + " is shard " + shard_name(first.spec.index, count) +
                       ": shards of one run have the same N");
  }
  // each of 1..N exactly once
  std::vector<const Shard*> by_index(count + 1, nullptr);
  for (const Shard& s : shards) {
    if (by_index[s.spec.index])
      throw InputError("merge: shard " + shard_name(s.spec.index, count) + " is given twice: " +
                       by_index[s.spec.index]->part->file + " and " + s.part->file);
    by_index[s.spec.index] = &s;
  }
  std::vector<std::size_t> missing;
  for (std::size_t i = 1; i <= count; ++i)
    if (!by_index[i]) missing.push_back(i);
  if (!missing.empty()) {
    std::string names;
    for (std::size_t i : missing) names += (names.empty() ? "" : ", ") + shard_name(i, count);
    throw InputError("merge: missing shard" + std::string(missing.size() > 1 ? "s " : " ") + names + " of run " +
                     first.fingerprint + " (" + std::to_string(shards.size()) + " of " + std::to_string(count) +
                     " given)");
  }
  // untouched: the jobs the rule gives, one verdict per check and job, in check order
  const json& run = *first.run;
  const std::vector<SuiteSample> samples = run_samples(run);
  const std::vector<std::string> check_ids = run.at("checks").get<std::vector<std::string>>();
  const std::vector<std::size_t> shard_of = checks::assign_shards(samples, count);
  for (std::size_t i = 1; i <= count; ++i) {
    const Shard& s = *by_index[i];
    const std::vector<std::size_t> expected = checks::shard_jobs(samples, i, count);
    if (s.jobs != expected)
      throw InputError("merge: " + s.part->file + ": shard " + shard_name(i, count) + " ran samples " +
                       list_text(s.jobs) + ", but the rule gives " + list_text(expected));
    const json& verdicts = s.part->document.at("verdicts");
    if (verdicts.size() != s.jobs.size() * check_ids.size())
      throw InputError("merge: " + s.part->file + ": " + std::to_string(verdicts.size()) +
                       " verdicts, expected " + std::to_string(s.jobs.size() * check_ids.size()) + " (" +
                       std::to_string(s.jobs.size()) + " samples x " + std::to_string(check_ids.size()) + " checks)");
    for (std::size_t k = 0; k < verdicts.size(); ++k)
      if (verdicts[k].value("id", json()) != check_ids[k % check_ids.size()])
        throw InputError("merge: " + s.part->file + ": verdict " + std::to_string(k + 1) + " is " +
                         verdicts[k].value("id", json()).dump() + ", expected \"" + check_ids[k % check_ids.size()] + "\"");
  }
  // the single run's order: sample by sample, each sample's verdicts from the shard that ran it
  MergedRun merged;
  merged.run = run;
  merged.count = count;
  json all = json::array();
  std::vector<std::size_t> taken(count + 1, 0);  // samples of each shard consumed so far
  for (std::size_t j = 0; j < samples.size(); ++j) {
    const std::size_t i = shard_of[j];
    const json& verdicts = by_index[i]->part->document.at("verdicts");
    const std::size_t t = taken[i]++;
    for (std::size_t c = 0; c < check_ids.size(); ++c) all.push_back(verdicts[t * check_ids.size() + c]);
  }
  double seconds = 0;
  std::size_t triangulations = 0;
  for (std::size_t i = 1; i <= count; ++i) {
    const json& doc = by_index[i]->part->document;
    seconds += doc.value("seconds", 0.0);
    triangulations += doc.value("triangulations_built", std::size_t(0));
    merged.samples_per_shard.push_back(by_index[i]->jobs.size());
  }
  std::map<std::string, std::size_t> counts;
  for (const json& v : all) counts[v.value("status", std::string("?"))] += 1;
  merged.document = {{"suite", run.at("suite")},        {"seconds", seconds},
                     {"verdicts", std::move(all)},      {"status_counts", counts},
                     {"triangulations_built", triangulations}};
  return merged;
}

}  // namespace

MergedRun merge_shards(const std::vector<ShardPart>& parts) {
  try {
    return merge_checked(parts);
  } catch (const json::exception& e) {  // a run description or verdict list of the wrong shape
    throw InputError(std::string("merge: malformed shard document (") + e.what() + ")");
  }
}

}  // namespace flowcert::app
