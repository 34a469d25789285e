// See wrap_unstable.h.
#include "algorithms/wrap_unstable.h"

#include "algorithms/exact_convex.h"
#include "algorithms/wrap_flow_trace.h"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

namespace flowcert {

namespace {

using Bary = std::vector<Rational>;  // barycentric coordinates in a simplex (they sum to 1)

std::string simplex_text(const Simplex& s) {
  std::string t = "{";
  for (int i = 0; i < s.size(); ++i) t += (i ? "," : "") + std::to_string(s[i].value());
  return t + "}";
}

std::vector<Bary> extreme_points(std::vector<Bary> pts) { return planar_extreme_points(std::move(pts)); }

/// The position of each vertex of `face` in `simplex` (face ⊆ simplex, both sorted).
std::vector<std::size_t> positions(const Simplex& face, const Simplex& simplex) {
  std::vector<std::size_t> at;
  for (int i = 0; i < face.size(); ++i) {
    int k = 0;
    while (k < simplex.size() && simplex[k] != face[i]) ++k;
    if (k == simplex.size()) throw std::logic_error("wrap_unstable: a face that is not in its coface");
    at.push_back(static_cast<std::size_t>(k));
  }
  return at;
}


}  // namespace


WrapUnstableSweep::WrapUnstableSweep(const Kernel& kernel, const WrapFlow& flow) : kernel_(kernel), flow_(flow) {
  if (kernel.sites().weighted()) throw std::invalid_argument("WrapUnstableSweep: unweighted sites only");
}

const std::vector<Rational>& WrapUnstableSweep::driver_coordinates(WrapSimplexId face) {
  auto it = driver_coordinates_.find(face.value());
  if (it == driver_coordinates_.end())
    it = driver_coordinates_
             .emplace(face.value(), barycentric_coordinates(kernel_.sites(), flow_.simplex(face), flow_.driver_point(face)))
             .first;
  return it->second;
}

WrapUnstableResult WrapUnstableSweep::unstable_union(const std::vector<WrapSimplexId>& critical,
                                                     const WrapUnstableOptions& options) {
  const PointSet& sites = kernel_.sites();
  WrapUnstableResult result;
  result.critical = critical;
  std::set<std::pair<std::uint32_t, std::vector<Bary>>> seen;
  // Driver faces swept whole (a swept piece that is the closed simplex): every ray of h_Q's flow
  // in them is followed already, so an item driven into one adds nothing (the flow is a function).
  std::vector<bool> swept_whole(flow_.size(), false);
  auto is_whole = [](const std::vector<Bary>& pts, std::size_t k) {  // every vertex of the simplex is a point
    std::size_t vertices = 0;
    for (const Bary& p : pts)
      if (std::count_if(p.begin(), p.end(), [](const Rational& x) { return sgn(x) != 0; }) == 1) ++vertices;
    return vertices == k;
  };

  std::vector<std::pair<WrapSimplexId, std::vector<Bary>>> work;
  std::set<std::string> events;
  auto emit = [&](WrapSimplexId carrier, const std::vector<Bary>& pts, bool holds_driver) {
    const Simplex& s = flow_.simplex(carrier);
    WrapUnstablePiece piece;
    piece.carrier = carrier;
    for (const Bary& b : pts) {
      ExactPoint x(static_cast<std::size_t>(sites.dimension()), Rational(0));
      for (int i = 0; i < s.size(); ++i) {
        if (sgn(b[static_cast<std::size_t>(i)]) == 0) continue;
        const ExactPoint p = sites.exact_point(s[i]);
        for (std::size_t a = 0; a < x.size(); ++a) x[a] += b[static_cast<std::size_t>(i)] * p[a];
      }
      piece.points.push_back(std::move(x));
    }
    piece.coordinates = pts;
    piece.holds_driver = holds_driver;
    result.pieces.push_back(std::move(piece));
  };
  auto facet = [&](WrapSimplexId face, std::size_t drop) {
    const Simplex& s = flow_.simplex(face);
    std::vector<SiteId> v;
    for (int i = 0; i < s.size(); ++i)
      if (static_cast<std::size_t>(i) != drop) v.push_back(s[i]);
    const std::optional<WrapSimplexId> id = flow_.find(Simplex(v));
    if (!id) throw std::logic_error("wrap_unstable: a facet of a Delaunay simplex is missing");
    return *id;
  };
  // Per face, the sets queued so far: a set inside one of them adds nothing (the flow of a subset
  // is a subset of the flow).
  std::map<std::uint32_t, std::vector<std::vector<Bary>>> queued;
  auto push = [&](WrapSimplexId face, std::vector<Bary> pts) {
    if (pts.empty()) return;
    std::sort(pts.begin(), pts.end());
    if (seen.size() >= options.max_items) {
      result.work_limit = true;
      return;
    }
    if (!seen.emplace(face.value(), pts).second) return;
    std::vector<std::vector<Bary>>& before = queued[face.value()];
    for (const std::vector<Bary>& earlier : before)
      if (std::all_of(pts.begin(), pts.end(), [&](const Bary& p) { return convex_hull_contains(earlier, p); })) return;
    before.push_back(pts);
    work.emplace_back(face, std::move(pts));
  };

  for (WrapSimplexId c : critical) {
    if (flow_.type(c) != WrapFlowType::Centred)
      throw std::invalid_argument("WrapUnstableSweep: " + simplex_text(flow_.simplex(c)) + " is not a centred simplex");
    const std::size_t size = static_cast<std::size_t>(flow_.simplex(c).size());
    std::vector<Bary> whole;
    for (std::size_t i = 0; i < size; ++i) {
      Bary e(size, Rational(0));
      e[i] = 1;
      whole.push_back(std::move(e));
    }
    emit(c, whole, true);  // V_Q(c) = σ
    swept_whole[c.value()] = true;
    if (size > 1)
      for (std::size_t j = 0; j < size; ++j) push(facet(c, j), points_on_facet(whole, j));
  }

  while (!work.empty()) {
    auto [face, pts] = std::move(work.back());
    work.pop_back();
    const Simplex& h = flow_.simplex(face);
    const std::size_t size = static_cast<std::size_t>(h.size());
    if (size == 1) {  // a site: a maximum of h_Q
      emit(face, pts, true);
      continue;
    }
    // rel int A lies in rel int F for the face F of H spanned by the coordinates A uses
    std::vector<SiteId> support;
    for (std::size_t i = 0; i < size; ++i)
      if (std::any_of(pts.begin(), pts.end(), [&](const Bary& p) { return sgn(p[i]) != 0; })) support.push_back(h[static_cast<int>(i)]);
    if (support.size() < size) {
      const std::optional<WrapSimplexId> lower = flow_.find(Simplex(support));
      if (!lower) throw std::logic_error("wrap_unstable: a face of a Delaunay simplex is missing");
      const std::vector<std::size_t> at = positions(Simplex(support), h);
      std::vector<Bary> restricted;
      for (const Bary& p : pts) {
        Bary q;
        for (std::size_t i : at) q.push_back(p[i]);
        restricted.push_back(std::move(q));
      }
      push(*lower, std::move(restricted));
      continue;
    }
    const WrapSimplexId sigma_id = flow_.driver_face(face);
    if (swept_whole[sigma_id.value()]) continue;
    const Simplex& sigma = flow_.simplex(sigma_id);
    const std::size_t k = static_cast<std::size_t>(sigma.size());
    const Bary& d = driver_coordinates(sigma_id);
    std::vector<Bary> a;  // A in σ's coordinates
    const std::vector<std::size_t> at = positions(h, sigma);
    for (const Bary& p : pts) {
      Bary q(k, Rational(0));
      for (std::size_t i = 0; i < size; ++i) q[at[i]] = p[i];
      a.push_back(std::move(q));
    }
    std::vector<bool> in_h(k, false);
    for (std::size_t i : at) in_h[i] = true;
    for (std::size_t i = 0; i < k; ++i)
      if (!in_h[i]) {
        if (sgn(d[i]) > 0)
          throw std::logic_error("wrap_unstable: the flow of " + simplex_text(h) + " does not enter its driver face " +
                                 simplex_text(sigma));
        if (sgn(d[i]) == 0)
          events.insert("the flow of " + simplex_text(h) + " runs on a face of its driver face " + simplex_text(sigma) +
                        " (a zero barycentric coordinate of z" + simplex_text(sigma) + ", Assumption 2.17)");
      }
    for (std::size_t j = 0; j < k; ++j)
      if (sgn(d[j]) == 0 && in_h[j] && sigma_id == face)
        events.insert("z" + simplex_text(sigma) + " lies on the plane of a facet of " + simplex_text(sigma) +
                      " (a zero barycentric coordinate: no exit there, Assumption 2.17)");
    // The rays from d through A. If d ∈ A (A holds the critical point z(σ): the flow passes
    // through it), they are the rays through the facets of A that miss d.
    std::vector<std::vector<Bary>> sources;
    const bool holds_driver = convex_hull_contains(a, d);
    if (!holds_driver) {
      sources.push_back(a);
    } else {
      const std::vector<Bary> hull = extreme_points(a);
      if (hull.size() == 2) {
        sources = {{hull[0]}, {hull[1]}};
      } else if (hull.size() > 2) {
        for (std::size_t v = 0; v < hull.size(); ++v) sources.push_back({hull[v], hull[(v + 1) % hull.size()]});
      }
      sources.erase(std::remove_if(sources.begin(), sources.end(), [&](const std::vector<Bary>& f) { return convex_hull_contains(f, d); }),
                    sources.end());
    }
    std::vector<Bary> swept = a;
    std::vector<std::vector<Bary>> exits(k);
    for (std::size_t j = 0; j < k; ++j) {
      if (sgn(d[j]) <= 0) continue;
      std::vector<Bary> exit;
      for (const std::vector<Bary>& source : sources) {
        std::vector<Bary> aj = source;
        for (std::size_t i = 0; i < k && !aj.empty(); ++i) {
          if (i == j) continue;
          aj = clip_convex(aj, [&](const Bary& p) -> Rational { return d[j] * p[i] - p[j] * d[i]; });
        }
        for (const Bary& p : aj) {
          const Rational w = d[j] - p[j];
          if (sgn(w) <= 0) throw std::logic_error("wrap_unstable: an exit point at the horizon of " + simplex_text(sigma));
          Bary y(k);
          for (std::size_t i = 0; i < k; ++i) y[i] = (d[j] * p[i] - p[j] * d[i]) / w;
          exit.push_back(std::move(y));
        }
      }
      if (exit.empty()) continue;
      exit = extreme_points(std::move(exit));
      swept.insert(swept.end(), exit.begin(), exit.end());
      exits[j] = std::move(exit);
    }
    // The exit sets of the largest dimension go on. The others lie in their closure (the exit
    // boundary is the image of A's rays, the closure of its part of top dimension), and so, the
    // flow being continuous (Thm 2.11), do their flow lines: Um is closed.
    int top = -1;
    for (const auto& x : exits)
      if (!x.empty()) top = std::max(top, affine_dimension(x));
    for (std::size_t j = 0; j < k; ++j)
      if (!exits[j].empty() && affine_dimension(exits[j]) == top) push(facet(sigma_id, j), points_on_facet(exits[j], j));
    std::vector<Bary> piece = extreme_points(std::move(swept));
    if (is_whole(piece, k)) swept_whole[sigma_id.value()] = true;
    emit(sigma_id, piece, holds_driver);
  }
  result.items = seen.size();
  result.degeneracies.assign(events.begin(), events.end());
  return result;
}

}  // namespace flowcert
