// What a point sample in R³ says about its own sampling, with no ground truth: a user bringing a
// scan gets, for each sample point p, an estimate of its local sampling ratio, certified necessary
// conditions that a noise-free ε-sample must meet at p, the regions where the sample is too sparse
// for the thesis's statements, and whether the whole sample looks noisy rather than sparse in
// places. (The thesis assumes P ⊂ Σ, lines 1882-1883; ε-sampling is Def. 1.9's relative one.)
//
// Estimates — floating point, labelled as estimates, never deciding a verdict (poles approximate
// the medial axis, Amenta–Bern; thesis Sec. 3.2):
//   f̂(p) = the distance from p to the nearest pole of any sample point (an estimate of f(p));
//   r(p)  = p's covering radius in its estimated tangent plane: the farthest point of
//           V_p ∩ (p + (ν⁺_p)^⊥) from p; ∞ when that polygon is unbounded (a hole, or the rim of
//           an open scan);
//   ε̂(p) = r(p)/f̂(p): points of Σ near p are within r(p) of P, and ε-sampling asks ≤ ε f.
// Necessary conditions — certified enclosures (MPFI); if P ⊂ Σ is an ε-sample of a smooth closed
// surface Σ, then ε ≥ each of them at every p:
//   poles:   Cor. 3.6 puts the lines of ν⁺_p and ν⁻_p within 2 arcsin(ε/(1 − ε)) of n_p, so the
//            acute angle θ between them is at most 4 arcsin(ε/(1 − ε)): ε ≥ s/(1 + s), s = sin(θ/4);
//   spacing: a bounded V_p holds the centres of both medial balls at p, so ‖p − p⁺‖ ≥ f(p); a
//            point x ∈ Σ at distance t > εf(p)/(1 − ε) from p has a sample point q ≠ p within
//            εf(x) ≤ ε(f(p) + t), so the nearest neighbour distance nn(p) ≤ 2εf(p)/(1 − ε):
//            ε ≥ nn/(nn + 2‖p − p⁺‖).
// The largest of them over P is a certified statement about the whole sample: P is not a
// noise-free ε-sample of any smooth closed surface for any smaller ε.
#pragma once

#include "flowcert/proofs/checks/sample_context.h"

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace flowcert::checks {

struct SiteSampling {
  double feature_size = 0;       ///< f̂(p)
  double covering_radius = std::numeric_limits<double>::infinity();  ///< r(p)
  double epsilon_estimate = std::numeric_limits<double>::infinity();  ///< ε̂(p) = r(p)/f̂(p)
  /// Certified necessary conditions (absent where they do not apply: no negative pole; V_p unbounded).
  std::optional<Ival> epsilon_from_poles, epsilon_from_spacing;
  /// The larger certified lower end of the two (0 when neither applies).
  Rational epsilon_necessary = 0;
};

/// A sampling ratio a group of the thesis's statements assumes.
struct SamplingThreshold {
  Rational epsilon;
  std::string text;        ///< "1/5"
  std::string statements;  ///< what needs it
};
/// 1/5 (the pole classifier, Cor. 3.9/3.11), 0.14 (Separate's inner/outer split and S̃ ≃ S,
/// Lemmas 3.17-3.21, Thm 4.23, Ch. 5), 0.05 (Lemmas 4.3-4.6), 0.01 (Thms 4.1, 4.19 with ρ ≥ 1/3).
const std::vector<SamplingThreshold>& sampling_thresholds();

/// A connected set (Delaunay edges) of sample points whose ε̂ exceeds a threshold.
struct SparseRegion {
  std::vector<SiteId> sites;
  std::array<double, 3> centroid{};
  double worst_estimate = 0;  ///< the largest ε̂ in it (∞: a hole)
  std::size_t unbounded = 0;  ///< sites whose tangent polygon is unbounded
};

struct ThresholdReport {
  SamplingThreshold threshold;
  std::size_t estimated_beyond = 0;  ///< sites with ε̂ > ε
  std::size_t certified_beyond = 0;  ///< sites whose necessary condition certainly exceeds ε
  std::vector<SparseRegion> regions;  ///< components of the sites with ε̂ > ε, largest first
};

enum class SamplingVerdict {
  WithinEstimate,  ///< every ε̂ ≤ 1/5 and no necessary condition exceeds 1/5
  LocallySparse,   ///< ε̂ > 1/5 at fewer than half of the points (a map says where)
  Sparse,          ///< ε̂ > 1/5 at half of the points or more
  NoisyOrUnresolved  ///< the necessary condition fails ε ≤ 1/5 at a large share of points all over
};
std::string to_string(SamplingVerdict verdict);

struct SamplingDiagnosis {
  std::vector<SiteSampling> sites;
  std::vector<ThresholdReport> thresholds;  ///< one per sampling_thresholds()
  Rational epsilon_necessary = 0;  ///< max over P: P is no noise-free ε-sample for smaller ε
  SiteId epsilon_necessary_at{0};  ///< where that maximum is attained
  std::array<double, 5> estimate_quantiles{};  ///< ε̂ at 50, 90, 99, 99.9, 100 %
  double certified_share_beyond_fifth = 0;  ///< share of sites whose necessary ε certainly > 1/5
  SamplingVerdict verdict = SamplingVerdict::WithinEstimate;
};

/// Share of sites (with the necessary condition certainly above 1/5) from which on the sample is
/// called noisy or unresolved rather than locally sparse.
inline constexpr double kNoisyShare = 0.25;

/// Unweighted samples in R³ (throws std::invalid_argument otherwise).
SamplingDiagnosis diagnose_sampling(SampleContext& sample);

/// The components (Delaunay edges) of the sites whose ε̂ exceeds `threshold`, largest first —
/// where a sample is worst, at a level of the user's choosing.
std::vector<SparseRegion> sparse_regions(SampleContext& sample, const SamplingDiagnosis& diagnosis, double threshold);

}  // namespace flowcert::checks
