#include "flowcert/algorithms/wrap/wrap_flow.h"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

namespace flowcert {

std::string to_string(WrapFlowType type) {
  switch (type) {
    case WrapFlowType::Centred: return "centred";
    case WrapFlowType::Confident: return "confident";
    case WrapFlowType::Equivocal: return "equivocal";
  }
  return "?";
}

namespace {

Simplex without(const Simplex& s, int skip) {
  std::array<SiteId, Simplex::kMaxVertices> v;
  int k = 0;
  for (int i = 0; i < s.size(); ++i)
    if (i != skip) v[static_cast<std::size_t>(k++)] = s[i];
  return Simplex(v.data(), v.data() + k);
}

// The face of s with the vertices in `mask` (bit j: vertex j).
Simplex face(const Simplex& s, unsigned mask) {
  std::array<SiteId, Simplex::kMaxVertices> v;
  int k = 0;
  for (int j = 0; j < s.size(); ++j)
    if (mask & (1u << j)) v[static_cast<std::size_t>(k++)] = s[j];
  return Simplex(v.data(), v.data() + k);
}

// Tangential τ with k vertices flows into its proper face G (bits of `mask`) iff β_j(z(τ)) > 0
// for every vertex j ∉ G (`positive`: bit j set iff β_j > 0).
bool reaches(unsigned mask, unsigned positive, int k) {
  const unsigned all = (1u << k) - 1;
  return (all & ~mask & ~positive) == 0;
}

// Site p against the smallest circumsphere of σ (unweighted): ON_BOUNDED_SIDE means z(σ) ∉ V(σ).
CGAL::Bounded_side link_side(const Kernel& kernel, const Simplex& sigma, SiteId p) {
  if (sigma.dimension() == 1) {
    // Edge ab: p inside / on / outside the diametral sphere iff the angle apb is obtuse / right / acute.
    const CGAL::Sign angle = kernel.angle_sign(sigma[0], p, sigma[1]);
    return angle == CGAL::NEGATIVE ? CGAL::ON_BOUNDED_SIDE
                                   : (angle == CGAL::ZERO ? CGAL::ON_BOUNDARY : CGAL::ON_UNBOUNDED_SIDE);
  }
  return kernel.side_of_orthogonal_sphere(sigma, p);
}

// Barycentric signs of z(σ) in σ (unweighted): a triangle's are the signs of its angles'
// cosines; an edge's midpoint is interior.
BarycentricSigns circumcenter_signs(const Kernel& kernel, const Simplex& sigma) {
  BarycentricSigns signs;
  if (sigma.dimension() == 1) {
    signs.size = 2;
    signs.signs[0] = signs.signs[1] = CGAL::POSITIVE;
    return signs;
  }
  if (sigma.dimension() == 2) {
    signs.size = 3;
    for (int i = 0; i < 3; ++i) signs.signs[i] = kernel.angle_sign(sigma[(i + 1) % 3], sigma[i], sigma[(i + 2) % 3]);
    return signs;
  }
  return kernel.circumcenter_barycentric_signs(sigma);
}

}  // namespace

WrapFlow::WrapFlow(const Kernel& kernel, const DelaunayComplex& complex)
    : dimension_(complex.dimension()), kernel_(kernel) {
  const PointSet& sites = kernel.sites();
  if (sites.weighted()) throw std::invalid_argument("wrap: the sites must be unweighted (Q is derived from P)");
  if (sites.size() >= std::numeric_limits<std::uint32_t>::max()) throw std::length_error("wrap: too many sites");
  site_count_ = static_cast<std::uint32_t>(sites.size());
  const int n = dimension_;
  const int arity = n + 1;
  const auto& cells = complex.finite_cells();
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

  // All faces of the finite cells, sorted by dimension then vertices. One dimension at a time, so
  // that only one dimension's duplicates (each face once per cell) are held at once.
  offsets_.assign(static_cast<std::size_t>(n) + 2, 0);
  {
    std::vector<std::vector<Simplex>> by_dimension(static_cast<std::size_t>(n) + 1);
    std::vector<Simplex> faces;
    std::size_t total = 0;
    for (int d = 0; d <= n; ++d) {
      faces.clear();
      std::size_t per_cell = 0;  // C(n + 1, d + 1)
      for (unsigned mask = 1; mask < (1u << arity); ++mask) per_cell += __builtin_popcount(mask) == d + 1 ? 1 : 0;
      faces.reserve(cells.size() * per_cell);  // exact: no growth by doubling
      for (const DelaunayComplex::Cell& c : cells) {
        std::array<SiteId, Simplex::kMaxVertices> v;
        for (unsigned mask = 1; mask < (1u << arity); ++mask) {
          if (__builtin_popcount(mask) != d + 1) continue;
          int k = 0;
          for (int i = 0; i < arity; ++i)
            if (mask & (1u << i)) v[static_cast<std::size_t>(k++)] = SiteId(c[static_cast<std::size_t>(i)]);
          faces.emplace_back(v.data(), v.data() + k);
        }
      }
      std::sort(faces.begin(), faces.end());
      faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
      by_dimension[static_cast<std::size_t>(d)].assign(faces.begin(), faces.end());  // exact size
      total += faces.size();
      if (total >= kNone) throw std::length_error("wrap: more than 2³² − 1 Delaunay simplices");
      offsets_[static_cast<std::size_t>(d) + 1] = static_cast<std::uint32_t>(total);
    }
    std::vector<Simplex>().swap(faces);
    simplices_.reserve(total);
    for (auto& list : by_dimension) {
      simplices_.insert(simplices_.end(), list.begin(), list.end());
      std::vector<Simplex>().swap(list);
    }
  }
  // find(): per dimension and first vertex, the range of ids.
  by_vertex_.assign(static_cast<std::size_t>(arity) * (site_count_ + std::size_t{1}), 0);
  for (int d = 0; d <= n; ++d) {
    std::uint32_t i = first(d);
    for (std::uint32_t v = 0; v <= site_count_; ++v) {
      while (i < first(d + 1) && simplices_[i][0].value() < v) ++i;
      by_vertex_[static_cast<std::size_t>(d) * (site_count_ + std::size_t{1}) + v] = i;
    }
  }

  const std::uint32_t m = static_cast<std::uint32_t>(simplices_.size());
  // Cofacets (CSR), from each simplex's facets. facet_ids lists the d + 1 facets of every simplex
  // of dimension d ≥ 1 in id order, so it needs no per-simplex offsets.
  std::vector<std::uint32_t> cof_begin(static_cast<std::size_t>(m) + 1, 0);
  std::vector<std::uint32_t> cofacets;
  {
    std::size_t incidences = 0;
    for (int d = 1; d <= n; ++d) incidences += static_cast<std::size_t>(d + 1) * (first(d + 1) - first(d));
    if (incidences >= kNone) throw std::length_error("wrap: more than 2³² − 1 facet incidences");
    std::vector<std::uint32_t> facet_ids(incidences);
    std::size_t at = 0;
    for (std::uint32_t i = first(1); i < m; ++i) {
      const Simplex& s = simplices_[i];
      for (int k = 0; k < s.size(); ++k) {
        const auto f = find(without(s, k));
        if (!f) throw std::logic_error("wrap: a facet of a Delaunay simplex is missing");
        facet_ids[at++] = f->value();
        ++cof_begin[f->value() + 1];
      }
    }
    for (std::size_t i = 0; i < m; ++i) cof_begin[i + 1] += cof_begin[i];
    cofacets.resize(cof_begin[m]);
    std::vector<std::uint32_t> fill(cof_begin.begin(), cof_begin.end() - 1);
    at = 0;
    for (std::uint32_t i = first(1); i < m; ++i)
      for (int k = 0; k < simplices_[i].size(); ++k) cofacets[fill[facet_ids[at++]]++] = i;
  }

  // Hull: (n−1)-simplices with one cofacet, and their faces.
  hull_.assign(m, false);
  for (std::uint32_t i = first(n - 1); i < first(n); ++i) {
    if (cof_begin[i + 1] - cof_begin[i] != 1) continue;
    const Simplex& s = simplices_[i];
    for (unsigned mask = 1; mask < (1u << s.size()); ++mask) hull_[find(face(s, mask))->value()] = true;
  }

  type_.assign(m, WrapFlowType::Confident);
  driver_.assign(m, 0);
  // α of each driver face (so far) as a certified interval; exact values only on overlap.
  std::vector<Interval> power(m, Interval(0));
  std::vector<std::uint8_t> positive(m, 0);  // bit j: β_j(z(τ)) > 0, for tangential τ of dim ≥ 1
  std::vector<SiteId> link;
  for (int d = n; d >= 0; --d) {
    for (std::uint32_t i = first(d); i < first(d + 1); ++i) {
      const Simplex& tau = simplices_[i];
      bool gabriel = true;
      std::optional<SiteId> on_sphere;
      if (d < n && d > 0) {
        link.clear();
        for (std::size_t k = cof_begin[i]; k < cof_begin[i + 1]; ++k)
          for (SiteId p : simplices_[cofacets[k]])
            if (!tau.contains(p)) link.push_back(p);
        for (SiteId p : link) {
          const CGAL::Bounded_side side = link_side(kernel, tau, p);
          if (side == CGAL::ON_BOUNDED_SIDE) {
            gabriel = false;
            break;
          }
          if (side == CGAL::ON_BOUNDARY && !on_sphere) on_sphere = p;
        }
      }
      if (gabriel) {
        driver_[i] = i;
        if (d > 0) power[i] = kernel.circumcenter_power_interval(tau);
        if (on_sphere) {
          WrapDegeneracy g;
          g.assumption = Assumption::CriticalGeneralPosition;
          g.simplices = {tau};
          g.sites = {*on_sphere};
          g.detail = "a link site lies on the smallest circumsphere of this simplex: z(τ) is on the relative "
                     "boundary of V(τ), and α(τ) equals the α of a coface (counted as tangential)";
          degeneracies_.push_back(std::move(g));
        }
        if (d == 0) {
          type_[i] = WrapFlowType::Centred;  // a site: the maximum of h_Q there
          continue;
        }
        const BarycentricSigns signs = circumcenter_signs(kernel, tau);
        for (int j = 0; j < signs.size; ++j)
          if (signs.signs[static_cast<std::size_t>(j)] == CGAL::POSITIVE) positive[i] |= static_cast<std::uint8_t>(1u << j);
        type_[i] = signs.all_positive() ? WrapFlowType::Centred : WrapFlowType::Confident;
        if (signs.any_zero()) {
          WrapDegeneracy g;
          g.assumption = Assumption::CriticalGeneralPosition;
          g.simplices = {tau};
          g.detail = "z(τ) lies on the relative boundary of τ (a zero barycentric coordinate): flow lines run "
                     "inside a facet-parallel plane; no precedence across that coordinate";
          degeneracies_.push_back(std::move(g));
        }
        continue;
      }
      // Not Gabriel: the driver is the best cofacet's.
      type_[i] = WrapFlowType::Equivocal;
      std::uint32_t best = kNone;
      for (std::size_t k = cof_begin[i]; k < cof_begin[i + 1]; ++k) {
        const std::uint32_t candidate = driver_[cofacets[k]];
        if (best == kNone) {
          best = candidate;
          continue;
        }
        if (candidate == best) continue;
        bool exact = false;
        const CGAL::Comparison_result c = kernel.compare_circumcenter_power(
            simplices_[candidate], power[candidate], simplices_[best], power[best], &exact);
        ++alpha_comparisons_.total;
        if (exact) ++alpha_comparisons_.exact;
        if (c == CGAL::EQUAL) {
          WrapDegeneracy g;
          g.assumption = Assumption::VoronoiGeneralPosition;
          g.simplices = {tau, simplices_[best], simplices_[candidate]};
          g.detail = "two cofaces of τ carry distinct drivers with equal α: the closest point of V(τ) to z(τ) "
                     "is not unique (cospherical sites); the lower simplex id is taken";
          degeneracies_.push_back(std::move(g));
          if (candidate < best) best = candidate;
        } else if (c == CGAL::SMALLER) {
          best = candidate;
        }
      }
      driver_[i] = best;
    }
  }
  std::vector<Interval>().swap(power);
  std::vector<std::uint32_t>().swap(cofacets);
  std::vector<std::uint32_t>().swap(cof_begin);

  // Precedence, CSR: count, then fill (each list sorted).
  successor_begin_.assign(static_cast<std::size_t>(m) + 1, 0);
  std::uint64_t total = 0;
  for (std::uint32_t i = 0; i < m; ++i) {
    const int k = simplices_[i].size();
    if (k > 1) {
      if (type_[i] == WrapFlowType::Equivocal) {
        total += 1;
      } else {
        for (unsigned mask = 1; mask + 1 < (1u << k); ++mask) total += reaches(mask, positive[i], k) ? 1 : 0;
      }
    }
    if (total >= kNone) throw std::length_error("wrap: more than 2³² − 1 precedences");
    successor_begin_[i + 1] = static_cast<std::uint32_t>(total);
  }
  successor_.resize(total);
  for (std::uint32_t i = 0; i < m; ++i) {
    const Simplex& tau = simplices_[i];
    std::uint32_t* out = successor_.data() + successor_begin_[i];
    if (tau.dimension() == 0) continue;
    if (type_[i] == WrapFlowType::Equivocal) {
      *out = driver_[i];
      continue;
    }
    const int k = tau.size();
    std::uint32_t* at = out;
    for (unsigned mask = 1; mask + 1 < (1u << k); ++mask)  // proper faces G (bits = vertices of G)
      if (reaches(mask, positive[i], k)) *at++ = find(face(tau, mask))->value();
    std::sort(out, at);
  }
}

std::optional<WrapSimplexId> WrapFlow::find(const Simplex& sigma) const {
  const int d = sigma.dimension();
  if (d < 0 || d > dimension_) return std::nullopt;
  const std::uint32_t v = sigma[0].value();
  if (v >= site_count_) return std::nullopt;
  const std::size_t row = static_cast<std::size_t>(d) * (site_count_ + std::size_t{1}) + v;
  const auto begin = simplices_.begin() + by_vertex_[row], end = simplices_.begin() + by_vertex_[row + 1];
  const auto it = std::lower_bound(begin, end, sigma);
  if (it == end || !(*it == sigma)) return std::nullopt;
  return WrapSimplexId(static_cast<std::uint32_t>(it - simplices_.begin()));
}

Rational WrapFlow::alpha(WrapSimplexId id) const {
  return kernel_.circumcenter_power(simplices_[driver_[id.value()]]);  // a site's: 0
}

CGAL::Comparison_result WrapFlow::compare_alpha(WrapSimplexId a, WrapSimplexId b) const {
  const std::uint32_t fa = driver_[a.value()], fb = driver_[b.value()];
  if (fa == fb) return CGAL::EQUAL;
  const Simplex &sa = simplices_[fa], &sb = simplices_[fb];
  return kernel_.compare_circumcenter_power(sa, kernel_.circumcenter_power_interval(sa), sb,
                                            kernel_.circumcenter_power_interval(sb));
}

ExactPoint WrapFlow::driver_point(WrapSimplexId id) const {
  const Simplex& face = simplices_[driver_[id.value()]];
  if (face.dimension() == 0) return kernel_.sites().exact_point(face[0]);
  return kernel_.weighted_circumcenter(face);
}

bool WrapFlow::precedes(WrapSimplexId tau, WrapSimplexId sigma) const {
  const Range r = successors(tau);
  return std::binary_search(r.begin(), r.end(), sigma.value());
}

std::vector<WrapSimplexId> WrapFlow::centred() const {
  std::vector<WrapSimplexId> out;
  for (std::uint32_t i = 0; i < simplices_.size(); ++i)
    if (type_[i] == WrapFlowType::Centred) out.emplace_back(i);
  return out;
}

std::vector<std::vector<std::size_t>> WrapFlow::type_counts() const {
  std::vector<std::vector<std::size_t>> counts(3, std::vector<std::size_t>(static_cast<std::size_t>(dimension_) + 1, 0));
  for (std::uint32_t i = 0; i < simplices_.size(); ++i)
    ++counts[static_cast<std::size_t>(type_[i])][static_cast<std::size_t>(simplices_[i].dimension())];
  return counts;
}

}  // namespace flowcert
