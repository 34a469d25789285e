// Branch and bound on certified intervals: proves, refutes or gives up on a `Claim`.
//
// Guarantees. `certified`: every box of a list covering the domain (checked exactly, with
// rationals) has a certified lower bound of some form of each component on the right side of 0.
// `refuted`: at an exact rational point of the domain, an `equivalent` form of a component has a
// certified enclosure on the wrong side of 0. `inconclusive`: the box budget ran out; the
// undecided boxes are reported. Nothing is decided by a floating-point comparison.
#pragma once

#include "flowcert/proofs/claims/claim.h"

#include <nlohmann/json.hpp>

#include <optional>

namespace flowcert::claims {

enum class Status { Certified, Refuted, Inconclusive };
std::string to_string(Status status);

struct ProverOptions {
  std::size_t budget = 20000;    ///< boxes examined per component before giving up
  long precision = 128;          ///< MPFI precision (bits) of box evaluations
  int shrink_steps = 16;         ///< bisection steps of the largest-valid-sub-domain search
};

struct ProvenBox {
  Box box;
  std::string form;
  Rational bound;  ///< certified lower bound of the form on the box
};

struct ComponentResult {
  Status status = Status::Inconclusive;
  std::vector<ProvenBox> proven;
  std::vector<Box> undecided;
  std::size_t examined = 0;
  std::optional<std::vector<Rational>> counterexample;
  std::string counterexample_form, counterexample_value;
};

struct SubdomainResult {
  bool found = false;
  Box domain;                  ///< certified sub-domain of the statement's form
  Rational bound, refuted_at;  ///< the certified bound, and where the claim fails beyond it
  bool refuted_at_certified = false;  ///< true: a counterexample exists at refuted_at
  std::vector<ComponentResult> components;
};

struct ClaimResult {
  std::string id;
  Status status = Status::Inconclusive;
  Box domain;
  std::vector<ComponentResult> components;
  double time_s = 0;
  std::optional<std::size_t> refuted_component;
  std::optional<SubdomainResult> subdomain;
  std::size_t boxes() const;
};

/// Certified lower bound of `form` on `box` (natural extension, mean-value form, monotonicity);
/// nullopt when the form is not certainly defined on the box.
std::optional<Rational> form_lower_bound(const Form& form, const Box& box);
/// High-precision enclosure of `form` at an exact point (throws IntervalDomainError if undefined).
Ival evaluate_at(const Form& form, const std::vector<Rational>& point, long precision = 256);

ComponentResult prove_component(const Component& component, const Box& domain,
                                const ProverOptions& options);
/// Proves `claim` on `domain` (defaults to the claim's own); no sub-domain search.
ClaimResult prove_on(const Claim& claim, const Box& domain, const ProverOptions& options);
/// Proves the claim on its domain; if refuted, searches the largest valid sub-domain.
ClaimResult prove(const Claim& claim, const ProverOptions& options);

/// Exact check that the union of `boxes` covers `domain`.
bool boxes_cover(const Box& domain, const std::vector<Box>& boxes);

nlohmann::json box_to_json(const Box& box);
Box box_from_json(const nlohmann::json& j);
nlohmann::json result_to_json(const Claim& claim, const ClaimResult& result);
/// Certificate of a certified result (of the claim's domain, or of a sub-domain result).
nlohmann::json make_certificate(const Claim& claim, const Box& domain,
                                const std::vector<ComponentResult>& components, long precision);

struct RecheckResult {
  bool valid = false;
  bool full_domain = false;  ///< the certificate's domain is the claim's whole domain
  std::string claim_id, message;
  std::size_t boxes = 0;
};
/// Re-verifies a certificate with interval evaluation on its listed boxes only, plus an exact
/// coverage check. `claims` is the registry the certificate's claim id is looked up in.
RecheckResult recheck_certificate(const nlohmann::json& certificate,
                                  const std::vector<Claim>& claims);

}  // namespace flowcert::claims
