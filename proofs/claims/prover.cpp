#include "flowcert/proofs/claims/prover.h"

#include <algorithm>
#include <chrono>
#include <deque>

namespace flowcert::claims {

namespace {

struct PrecisionGuard {
  long saved;
  explicit PrecisionGuard(long bits) : saved(Ival::precision()) { Ival::set_precision(bits); }
  ~PrecisionGuard() { Ival::set_precision(saved); }
};

std::vector<Ival> box_intervals(const Box& box) {
  std::vector<Ival> x;
  for (std::size_t i = 0; i < box.dimension(); ++i) x.emplace_back(box.lo[i], box.hi[i]);
  return x;
}

std::vector<Rational> midpoint(const Box& box) {
  std::vector<Rational> m;
  for (std::size_t i = 0; i < box.dimension(); ++i) m.push_back((box.lo[i] + box.hi[i]) / 2);
  return m;
}

bool proves(Relation relation, const Rational& lower) {
  return relation == Relation::NonNegative ? sgn(lower) >= 0 : sgn(lower) > 0;
}
bool refutes(Relation relation, const Rational& upper) {
  return relation == Relation::NonNegative ? sgn(upper) < 0 : sgn(upper) <= 0;
}

// Splits along the variable that is widest relative to the domain.
std::pair<Box, Box> split(const Box& box, const Box& domain) {
  std::size_t best = 0;
  Rational best_width = -1;
  for (std::size_t i = 0; i < box.dimension(); ++i) {
    const Rational full = domain.hi[i] - domain.lo[i];
    if (sgn(full) == 0) continue;
    const Rational w = (box.hi[i] - box.lo[i]) / full;
    if (w > best_width) best_width = w, best = i;
  }
  Box a = box, b = box;
  const Rational m = (box.lo[best] + box.hi[best]) / 2;
  a.hi[best] = m;
  b.lo[best] = m;
  return {a, b};
}


}  // namespace

std::string to_string(Status status) {
  switch (status) {
    case Status::Certified: return "certified";
    case Status::Refuted: return "refuted";
    case Status::Inconclusive: return "inconclusive";
  }
  return "?";
}

std::size_t ClaimResult::boxes() const {
  std::size_t n = 0;
  for (const auto& c : components) n += c.proven.size();
  return n;
}

std::optional<Rational> form_lower_bound(const Form& form, const Box& box) {
  std::optional<Rational> best;
  auto offer = [&](const Rational& q) {
    if (!best || q > *best) best = q;
  };
  try {
    const Ival v = form.eval(box_intervals(box));
    if (v.is_bounded()) offer(v.lower());
  } catch (const IntervalDomainError&) {
    return std::nullopt;  // not certainly defined on the box: nothing is proven here
  }
  const std::size_t n = box.dimension();
  bool degenerate = true;
  for (std::size_t i = 0; i < n; ++i) degenerate = degenerate && box.lo[i] == box.hi[i];
  if (degenerate) return best;
  try {
    std::vector<Ad> x;
    for (std::size_t i = 0; i < n; ++i) x.push_back(Ad::variable(Ival(box.lo[i], box.hi[i]), i, n));
    const Ad r = form.eval_ad(x);
    if (!r.has_gradient) return best;
    // Monotonicity: a partial derivative of constant sign puts the minimum on one face.
    Box face = box;
    bool moved = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (box.lo[i] == box.hi[i]) continue;
      if (i >= r.gradient.size() || sgn(r.gradient[i].lower()) >= 0) {
        face.hi[i] = box.lo[i];
        moved = true;
      } else if (sgn(r.gradient[i].upper()) <= 0) {
        face.lo[i] = box.hi[i];
        moved = true;
      }
    }
    if (moved) {
      if (auto sub = form_lower_bound(form, face)) offer(*sub);
      return best;
    }
    // Mean-value form around the midpoint.
    const std::vector<Rational> c = midpoint(box);
    std::vector<Ival> cx;
    for (const auto& ci : c) cx.emplace_back(ci);
    Ival mv = form.eval(cx);
    for (std::size_t i = 0; i < n && i < r.gradient.size(); ++i)
      mv = mv + r.gradient[i] * (Ival(box.lo[i], box.hi[i]) - Ival(c[i]));
    if (mv.is_bounded()) offer(mv.lower());
  } catch (const IntervalDomainError&) {
  }
  return best;
}

Ival evaluate_at(const Form& form, const std::vector<Rational>& point, long precision) {
  PrecisionGuard guard(precision);
  std::vector<Ival> x;
  for (const auto& p : point) x.emplace_back(p);
  return form.eval(x);
}

ComponentResult prove_component(const Component& component, const Box& domain,
                                const ProverOptions& options) {
  PrecisionGuard guard(options.precision);
  ComponentResult result;
  // Breadth first: a counterexample anywhere is met at a coarse level, and the budget is not
  // spent in one corner where the claim is tight.
  std::deque<Box> work{domain};
  while (!work.empty()) {
    if (result.examined >= options.budget) {
      result.status = Status::Inconclusive;
      result.undecided.assign(work.begin(), work.end());
      return result;
    }
    Box box = std::move(work.front());
    work.pop_front();
    ++result.examined;
    bool done = false;
    for (const Form& form : component.forms) {
      if (auto lb = form_lower_bound(form, box); lb && proves(component.relation, *lb)) {
        result.proven.push_back({box, form.name, *lb});
        done = true;
        break;
      }
    }
    if (done) continue;
    // Look for a counterexample at the box's midpoint (an exact rational point of the domain).
    const std::vector<Rational> m = midpoint(box);
    for (const Form& form : component.forms) {
      if (!form.equivalent) continue;
      try {
        const Ival v = evaluate_at(form, m, 256);
        if (v.is_bounded() && refutes(component.relation, v.upper())) {
          result.status = Status::Refuted;
          result.counterexample = m;
          result.counterexample_form = form.name;
          result.counterexample_value = v.to_string(15);
          return result;
        }
      } catch (const IntervalDomainError&) {
      }
    }
    auto [a, b] = split(box, domain);
    work.push_back(std::move(a));
    work.push_back(std::move(b));
  }
  result.status = Status::Certified;
  return result;
}

ClaimResult prove_on(const Claim& claim, const Box& domain, const ProverOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ClaimResult result;
  result.id = claim.id;
  result.domain = domain;
  bool all_certified = true;
  for (std::size_t i = 0; i < claim.components.size(); ++i) {
    result.components.push_back(prove_component(claim.components[i], domain, options));
    const Status s = result.components.back().status;
    if (s == Status::Refuted && !result.refuted_component) result.refuted_component = i;
    all_certified = all_certified && s == Status::Certified;
  }
  result.status = result.refuted_component ? Status::Refuted
                  : all_certified          ? Status::Certified
                                           : Status::Inconclusive;
  result.time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

ClaimResult prove(const Claim& claim, const ProverOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ClaimResult result = prove_on(claim, claim.domain, options);
  if (result.status == Status::Refuted) {
    // Largest sub-domain of the statement's form: bisection on one bound, on rationals.
    const std::size_t v = claim.shrink.variable;
    const bool upper = claim.shrink.upper;
    const auto& witness = *result.components[*result.refuted_component].counterexample;
    Rational good = upper ? claim.domain.lo[v] : claim.domain.hi[v];
    Rational bad = witness[v];
    bool bad_certified = true;
    SubdomainResult sub;
    ProverOptions inner = options;
    inner.budget = std::max<std::size_t>(1000, options.budget / 4);
    for (int step = 0; step < options.shrink_steps; ++step) {
      const Rational mid = (good + bad) / 2;
      Box d = claim.domain;
      (upper ? d.hi[v] : d.lo[v]) = mid;
      ClaimResult r = prove_on(claim, d, inner);
      if (r.status == Status::Certified) {
        good = mid;
        sub.found = true;
        sub.domain = d;
        sub.components = std::move(r.components);
      } else if (r.status == Status::Refuted) {
        bad = mid;
        bad_certified = true;
      } else {
        bad = mid;
        bad_certified = false;
      }
    }
    sub.bound = good;
    sub.refuted_at = bad;
    sub.refuted_at_certified = bad_certified;
    result.subdomain = std::move(sub);
  }
  result.time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

// ---- exact coverage -----------------------------------------------------------------------

namespace {

bool overlaps(const Box& c, const Box& b) {
  for (std::size_t i = 0; i < b.dimension(); ++i) {
    if (b.lo[i] == b.hi[i]) {
      if (c.lo[i] > b.lo[i] || c.hi[i] < b.lo[i]) return false;
    } else if (!(c.lo[i] < b.hi[i] && c.hi[i] > b.lo[i])) {
      return false;
    }
  }
  return true;
}

bool contains(const Box& c, const Box& b) {
  for (std::size_t i = 0; i < b.dimension(); ++i)
    if (c.lo[i] > b.lo[i] || c.hi[i] < b.hi[i]) return false;
  return true;
}

// The union of closed boxes is closed, so covering `b` up to measure zero covers it.
bool covered(const Box& b, const std::vector<const Box*>& candidates) {
  std::vector<const Box*> inter;
  for (const Box* c : candidates)
    if (overlaps(*c, b)) {
      if (contains(*c, b)) return true;
      inter.push_back(c);
    }
  if (inter.empty()) return false;
  // Prefer cutting at b's midpoint (where a bisection tree cut it), else at any box boundary
  // strictly inside b; one exists since no candidate contains b and all overlap it.
  std::optional<std::pair<std::size_t, Rational>> cut;
  for (std::size_t i = 0; i < b.dimension() && !cut; ++i) {
    const Rational m = (b.lo[i] + b.hi[i]) / 2;
    for (const Box* c : inter)
      if ((c->lo[i] == m || c->hi[i] == m) && b.lo[i] < m && m < b.hi[i]) {
        cut = std::make_pair(i, m);
        break;
      }
  }
  for (const Box* c : inter) {
    if (cut) break;
    for (std::size_t i = 0; i < b.dimension() && !cut; ++i) {
      if (b.lo[i] < c->lo[i] && c->lo[i] < b.hi[i]) cut = std::make_pair(i, c->lo[i]);
      else if (b.lo[i] < c->hi[i] && c->hi[i] < b.hi[i]) cut = std::make_pair(i, c->hi[i]);
    }
  }
  if (!cut) return false;
  Box left = b, right = b;
  left.hi[cut->first] = cut->second;
  right.lo[cut->first] = cut->second;
  return covered(left, inter) && covered(right, inter);
}

}  // namespace

bool boxes_cover(const Box& domain, const std::vector<Box>& boxes) {
  std::vector<const Box*> candidates;
  for (const Box& b : boxes) {
    if (b.dimension() != domain.dimension()) return false;
    candidates.push_back(&b);
  }
  return covered(domain, candidates);
}

// ---- JSON ---------------------------------------------------------------------------------

nlohmann::json box_to_json(const Box& box) {
  nlohmann::json j = nlohmann::json::array();
  for (std::size_t i = 0; i < box.dimension(); ++i)
    j.push_back({to_exact_string(box.lo[i]), to_exact_string(box.hi[i])});
  return j;
}

namespace {
Rational parse_rational(const nlohmann::json& j) {
  if (!j.is_string()) throw std::invalid_argument("certificate: a rational must be a string \"p/q\"");
  Rational q;
  std::string error;
  if (!parse_exact_rational(j.get<std::string>(), q, error))
    throw std::invalid_argument("certificate: bad rational '" + j.get<std::string>() + "': " + error);
  return q;
}
}  // namespace

Box box_from_json(const nlohmann::json& j) {
  if (!j.is_array()) throw std::invalid_argument("certificate: a box must be an array of [lo, hi]");
  Box box;
  for (const auto& side : j) {
    if (!side.is_array() || side.size() != 2)
      throw std::invalid_argument("certificate: a box side must be [lo, hi]");
    box.lo.push_back(parse_rational(side[0]));
    box.hi.push_back(parse_rational(side[1]));
    if (box.hi.back() < box.lo.back()) throw std::invalid_argument("certificate: empty box side");
  }
  return box;
}

namespace {
nlohmann::json point_json(const Claim& claim, const std::vector<Rational>& p) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < p.size(); ++i) j[claim.variables[i]] = to_exact_string(p[i]);
  return j;
}
nlohmann::json components_json(const Claim& claim, const std::vector<ComponentResult>& cs) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < cs.size(); ++i) {
    nlohmann::json c = {{"name", claim.components[i].name},
                        {"status", to_string(cs[i].status)},
                        {"boxes", cs[i].proven.size()},
                        {"examined", cs[i].examined}};
    if (!cs[i].undecided.empty()) {
      c["undecided_boxes"] = cs[i].undecided.size();
      nlohmann::json list = nlohmann::json::array();
      for (std::size_t k = 0; k < cs[i].undecided.size() && k < 10; ++k)
        list.push_back(box_to_json(cs[i].undecided[k]));
      c["undecided_sample"] = list;
    }
    out.push_back(c);
  }
  return out;
}
}  // namespace

nlohmann::json result_to_json(const Claim& claim, const ClaimResult& r) {
  nlohmann::json j = {{"id", claim.id},
                      {"reference", claim.reference},
                      {"thesis_lines", claim.lines},
                      {"statement", claim.statement},
                      {"status", to_string(r.status)},
                      {"domain", {{"statement", claim.domain_text},
                                  {"variables", claim.variables},
                                  {"substitution", claim.substitution},
                                  {"box", box_to_json(r.domain)}}},
                      {"boxes", r.boxes()},
                      {"time_s", r.time_s},
                      {"components", components_json(claim, r.components)}};
  if (!claim.corrects.empty()) {
    j["corrects"] = claim.corrects;
    j["correction"] = claim.correction;
  }
  if (r.refuted_component) {
    const ComponentResult& c = r.components[*r.refuted_component];
    j["counterexample"] = {{"component", claim.components[*r.refuted_component].name},
                           {"point", point_json(claim, *c.counterexample)},
                           {"form", c.counterexample_form},
                           {"value_enclosure", c.counterexample_value}};
  }
  if (r.subdomain) {
    const SubdomainResult& s = *r.subdomain;
    const std::string& var = claim.variables[claim.shrink.variable];
    nlohmann::json sj = {{"variable", var},
                         {"bound_kind", claim.shrink.upper ? "upper" : "lower"},
                         {"found", s.found}};
    if (s.found) {
      sj["bound"] = to_exact_string(s.bound);
      sj["box"] = box_to_json(s.domain);
      std::size_t boxes = 0;
      for (const auto& c : s.components) boxes += c.proven.size();
      sj["boxes"] = boxes;
    }
    sj["fails_at"] = to_exact_string(s.refuted_at);
    sj["fails_at_certified"] = s.refuted_at_certified;
    j["largest_valid_subdomain"] = sj;
  }
  return j;
}

nlohmann::json make_certificate(const Claim& claim, const Box& domain,
                                const std::vector<ComponentResult>& components, long precision) {
  nlohmann::json comps = nlohmann::json::array();
  for (std::size_t i = 0; i < components.size(); ++i) {
    nlohmann::json boxes = nlohmann::json::array();
    for (const ProvenBox& b : components[i].proven)
      boxes.push_back({{"box", box_to_json(b.box)},
                       {"form", b.form},
                       {"lower_bound", to_exact_string(b.bound)}});
    comps.push_back({{"name", claim.components[i].name},
                     {"relation",
                      claim.components[i].relation == Relation::NonNegative ? ">= 0" : "> 0"},
                     {"boxes", boxes}});
  }
  return {{"format", "flowcert-claim-certificate/1"},
          {"claim", claim.id},
          {"reference", claim.reference},
          {"variables", claim.variables},
          {"domain", box_to_json(domain)},
          {"precision", precision},
          {"components", comps}};
}

RecheckResult recheck_certificate(const nlohmann::json& cert, const std::vector<Claim>& claims) {
  RecheckResult out;
  auto fail = [&](const std::string& why) {
    out.valid = false;
    out.message = why;
    return out;
  };
  if (!cert.is_object() || cert.value("format", "") != "flowcert-claim-certificate/1")
    throw std::invalid_argument("not a flowcert claim certificate (format field)");
  out.claim_id = cert.at("claim").get<std::string>();
  const Claim* claim = nullptr;
  for (const Claim& c : claims)
    if (c.id == out.claim_id) claim = &c;
  if (!claim) throw std::invalid_argument("certificate names unknown claim '" + out.claim_id + "'");
  const Box domain = box_from_json(cert.at("domain"));
  if (domain.dimension() != claim->domain.dimension())
    return fail("domain has the wrong number of variables");
  // The certified domain must lie inside the claim's domain; it is the full claim iff equal.
  for (std::size_t i = 0; i < domain.dimension(); ++i)
    if (domain.lo[i] < claim->domain.lo[i] || domain.hi[i] > claim->domain.hi[i])
      return fail("certificate domain is not inside the claim's domain");
  out.full_domain = domain == claim->domain;
  const auto& comps = cert.at("components");
  if (!comps.is_array() || comps.size() != claim->components.size())
    return fail("certificate must list every component of the claim");
  PrecisionGuard guard(cert.at("precision").get<long>());
  for (std::size_t i = 0; i < comps.size(); ++i) {
    const Component& component = claim->components[i];
    if (comps[i].at("name").get<std::string>() != component.name)
      return fail("component " + std::to_string(i) + " is not '" + component.name + "'");
    std::vector<Box> boxes;
    for (const auto& entry : comps[i].at("boxes")) {
      const Box box = box_from_json(entry.at("box"));
      if (box.dimension() != domain.dimension()) return fail("box of the wrong dimension");
      const Rational claimed = parse_rational(entry.at("lower_bound"));
      if (!proves(component.relation, claimed))
        return fail("a box's recorded bound does not prove '" + component.name + "'");
      const std::string form_name = entry.at("form").get<std::string>();
      const Form* form = nullptr;
      for (const Form& f : component.forms)
        if (f.name == form_name) form = &f;
      if (!form) return fail("unknown form '" + form_name + "'");
      const auto lb = form_lower_bound(*form, box);
      if (!lb || *lb < claimed)
        return fail("box " + box_to_json(box).dump() + " of '" + component.name +
                    "': interval evaluation does not reach the recorded bound " +
                    to_exact_string(claimed));
      boxes.push_back(box);
    }
    out.boxes += boxes.size();
    if (!boxes_cover(domain, boxes))
      return fail("the boxes of '" + component.name + "' do not cover the domain");
  }
  out.valid = true;
  out.message = out.full_domain ? "certificate valid on the claim's whole domain"
                                : "certificate valid on a sub-domain " + box_to_json(domain).dump();
  return out;
}

}  // namespace flowcert::claims
