#include "algorithms/wrap_flow.h"

#include <algorithm>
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
  std::vector<SiteId> v;
  for (int i = 0; i < s.size(); ++i)
    if (i != skip) v.push_back(s[i]);
  return Simplex(v);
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
  const int n = dimension_;
  const int arity = n + 1;

  // All faces of the finite cells, sorted by dimension then vertices.
  for (const DelaunayComplex::Cell& c : complex.finite_cells()) {
    for (unsigned mask = 1; mask < (1u << arity); ++mask) {
      std::vector<SiteId> v;
      for (int i = 0; i < arity; ++i)
        if (mask & (1u << i)) v.emplace_back(c[static_cast<std::size_t>(i)]);
      simplices_.emplace_back(v);
    }
  }
  std::sort(simplices_.begin(), simplices_.end());
  simplices_.erase(std::unique(simplices_.begin(), simplices_.end()), simplices_.end());
  offsets_.assign(static_cast<std::size_t>(n) + 2, 0);
  for (const Simplex& s : simplices_) ++offsets_[static_cast<std::size_t>(s.dimension()) + 1];
  for (int d = 0; d <= n; ++d) offsets_[static_cast<std::size_t>(d) + 1] += offsets_[static_cast<std::size_t>(d)];

  const std::size_t m = simplices_.size();
  // Cofacets (CSR), from each simplex's facets.
  std::vector<std::size_t> cof_begin(m + 1, 0);
  std::vector<std::uint32_t> facet_ids;  // per simplex of dim ≥ 1, its facets, in order
  facet_ids.reserve(m * 3);
  std::vector<std::size_t> facet_begin(m + 1, 0);
  for (std::uint32_t i = 0; i < m; ++i) {
    const Simplex& s = simplices_[i];
    facet_begin[i] = facet_ids.size();
    if (s.dimension() == 0) continue;
    for (int k = 0; k < s.size(); ++k) {
      const auto f = find(without(s, k));
      if (!f) throw std::logic_error("wrap: a facet of a Delaunay simplex is missing");
      facet_ids.push_back(f->value());
      ++cof_begin[f->value() + 1];
    }
  }
  facet_begin[m] = facet_ids.size();
  for (std::size_t i = 0; i < m; ++i) cof_begin[i + 1] += cof_begin[i];
  std::vector<std::uint32_t> cofacets(cof_begin[m]);
  {
    std::vector<std::size_t> fill(cof_begin.begin(), cof_begin.end() - 1);
    for (std::uint32_t i = 0; i < m; ++i)
      for (std::size_t k = facet_begin[i]; k < facet_begin[i + 1]; ++k) cofacets[fill[facet_ids[k]]++] = i;
  }

  // Hull: (n−1)-simplices with one cofacet, and their faces.
  hull_.assign(m, false);
  for (std::uint32_t i = first(n - 1); i < first(n); ++i) {
    if (cof_begin[i + 1] - cof_begin[i] != 1) continue;
    const Simplex& s = simplices_[i];
    const int k = s.size();
    for (unsigned mask = 1; mask < (1u << k); ++mask) {
      std::vector<SiteId> v;
      for (int j = 0; j < k; ++j)
        if (mask & (1u << j)) v.push_back(s[j]);
      hull_[find(Simplex(v))->value()] = true;
    }
  }

  type_.assign(m, WrapFlowType::Confident);
  driver_.assign(m, 0);
  alpha_.assign(m, Rational(0));
  std::vector<BarycentricSigns> signs(m);  // of z(τ) in τ, for tangential τ of dim ≥ 1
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
        if (d > 0) alpha_[i] = kernel.circumcenter_power(tau);
        if (on_sphere) {
          WrapDegeneracy g;
          g.assumption = "2.2";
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
        signs[i] = circumcenter_signs(kernel, tau);
        type_[i] = signs[i].all_positive() ? WrapFlowType::Centred : WrapFlowType::Confident;
        if (signs[i].any_zero()) {
          WrapDegeneracy g;
          g.assumption = "2.2";
          g.simplices = {tau};
          g.detail = "z(τ) lies on the relative boundary of τ (a zero barycentric coordinate): flow lines run "
                     "inside a facet-parallel plane; no precedence across that coordinate";
          degeneracies_.push_back(std::move(g));
        }
        continue;
      }
      // Not Gabriel: the driver is the best cofacet's.
      type_[i] = WrapFlowType::Equivocal;
      std::uint32_t best = std::numeric_limits<std::uint32_t>::max();
      for (std::size_t k = cof_begin[i]; k < cof_begin[i + 1]; ++k) {
        const std::uint32_t candidate = driver_[cofacets[k]];
        if (best == std::numeric_limits<std::uint32_t>::max()) {
          best = candidate;
          continue;
        }
        if (candidate == best) continue;
        const int c = cmp(alpha_[candidate], alpha_[best]);
        if (c == 0) {
          WrapDegeneracy g;
          g.assumption = "1.3";
          g.simplices = {tau, simplices_[best], simplices_[candidate]};
          g.detail = "two cofaces of τ carry distinct drivers with equal α: the closest point of V(τ) to z(τ) "
                     "is not unique (cospherical sites); the lower simplex id is taken";
          degeneracies_.push_back(std::move(g));
          if (candidate < best) best = candidate;
        } else if (c < 0) {
          best = candidate;
        }
      }
      driver_[i] = best;
    }
  }

  // Precedence, CSR.
  std::vector<std::vector<std::uint32_t>> next(m);
  for (std::uint32_t i = 0; i < m; ++i) {
    const Simplex& tau = simplices_[i];
    if (tau.dimension() == 0) continue;
    if (type_[i] == WrapFlowType::Equivocal) {
      next[i].push_back(driver_[i]);
      continue;
    }
    const BarycentricSigns& b = signs[i];
    const int k = tau.size();
    for (unsigned mask = 1; mask + 1 < (1u << k); ++mask) {  // proper faces G (bits = vertices of G)
      bool reached = true;
      for (int j = 0; j < k; ++j)
        if (!(mask & (1u << j)) && b.signs[static_cast<std::size_t>(j)] != CGAL::POSITIVE) reached = false;
      if (!reached) continue;
      std::vector<SiteId> v;
      for (int j = 0; j < k; ++j)
        if (mask & (1u << j)) v.push_back(tau[j]);
      next[i].push_back(find(Simplex(v))->value());
    }
  }
  successor_begin_.assign(m + 1, 0);
  for (std::size_t i = 0; i < m; ++i) {
    std::sort(next[i].begin(), next[i].end());
    successor_begin_[i + 1] = successor_begin_[i] + next[i].size();
  }
  successor_.reserve(successor_begin_[m]);
  for (const auto& list : next) successor_.insert(successor_.end(), list.begin(), list.end());
}

std::optional<WrapSimplexId> WrapFlow::find(const Simplex& sigma) const {
  const int d = sigma.dimension();
  if (d < 0 || d > dimension_) return std::nullopt;
  const auto begin = simplices_.begin() + first(d), end = simplices_.begin() + first(d + 1);
  const auto it = std::lower_bound(begin, end, sigma);
  if (it == end || !(*it == sigma)) return std::nullopt;
  return WrapSimplexId(static_cast<std::uint32_t>(it - simplices_.begin()));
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
