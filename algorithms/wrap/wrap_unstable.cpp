// See wrap_unstable.h.
#include "flowcert/algorithms/wrap/wrap_unstable.h"

#include "flowcert/algorithms/geometry/exact_convex.h"
#include "flowcert/algorithms/geometry/triangle_union.h"
#include "flowcert/algorithms/wrap/wrap_flow_trace.h"

#include <algorithm>
#include <map>
#include <optional>
#include <queue>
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
  // Driver faces swept whole (a swept piece that is the closed simplex): every ray of h_Q's flow
  // in them is followed already, so a set driven into one adds nothing (the flow is a function).
  std::vector<bool> swept_whole(flow_.size(), false);
  auto is_whole = [](const std::vector<Bary>& pts, std::size_t k) {  // every vertex of the simplex is a point
    std::size_t vertices = 0;
    for (const Bary& p : pts)
      if (std::count_if(p.begin(), p.end(), [](const Rational& x) { return sgn(x) != 0; }) == 1) ++vertices;
    return vertices == k;
  };
  auto whole_simplex = [](std::size_t size) {
    std::vector<Bary> whole;
    for (std::size_t i = 0; i < size; ++i) {
      Bary e(size, Rational(0));
      e[i] = 1;
      whole.push_back(std::move(e));
    }
    return whole;
  };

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

  // The order faces are swept in: a topological order of the precedence ≺ (acyclic, WrapFlow)
  // from the critical simplices, so the sets every predecessor carries onto a face are joined
  // before the face is swept. (A set arriving later is swept as what it adds: correct in any
  // order, only slower.)
  std::vector<std::uint32_t> rank(flow_.size(), 0);
  {
    std::vector<std::uint8_t> state(flow_.size(), 0);  // 0 unvisited, 1 open, 2 done
    std::vector<std::uint32_t> postorder;
    for (WrapSimplexId c : critical) {
      if (state[c.value()]) continue;
      std::vector<std::pair<std::uint32_t, std::size_t>> stack{{c.value(), 0}};
      state[c.value()] = 1;
      while (!stack.empty()) {
        auto& [node, next] = stack.back();
        const WrapFlow::Range succ = flow_.successors(WrapSimplexId(node));
        if (next < succ.size()) {
          const std::uint32_t to = succ.begin()[next++];
          if (!state[to]) {
            state[to] = 1;
            stack.emplace_back(to, 0);
          }
          continue;
        }
        state[node] = 2;
        postorder.push_back(node);
        stack.pop_back();
      }
    }
    for (std::size_t i = 0; i < postorder.size(); ++i)
      rank[postorder[i]] = static_cast<std::uint32_t>(postorder.size() - 1 - i);
  }

  // Per face, what the flow has carried onto it: the full-dimensional part as one union
  // (intervals on an edge, a TriangleUnion on a triangle, the site itself), the lower-dimensional
  // sets (a flow line's segment across a triangle, say) one by one; pending until the face is
  // swept, then swept.
  struct Content {
    std::vector<std::pair<Rational, Rational>> pending_intervals, swept_intervals;  // edges: b1 ranges
    TriangleUnion pending_area, swept_area;                                          // triangles
    bool pending_point = false, swept_point = false;                                 // sites
    std::vector<std::vector<Bary>> pending_low, swept_low;
    bool queued = false;
    bool swept_whole_face = false;  // the swept part is the whole closed face (it only grows: kept once true)
  };
  std::map<std::uint32_t, Content> content;
  using Entry = std::pair<std::uint32_t, std::uint32_t>;  // (rank, face)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  std::size_t arrivals = 0;
  auto push = [&](WrapSimplexId face, std::vector<Bary> pts) {
    if (pts.empty()) return;
    if (arrivals >= options.max_items) {
      result.work_limit = true;
      return;
    }
    ++arrivals;
    const Simplex& h = flow_.simplex(face);
    const std::size_t size = static_cast<std::size_t>(h.size());
    // rel int conv(pts) lies in rel int F for the face F of H spanned by the coordinates used
    std::vector<SiteId> support;
    std::vector<std::size_t> used;
    for (std::size_t i = 0; i < size; ++i)
      if (std::any_of(pts.begin(), pts.end(), [&](const Bary& p) { return sgn(p[i]) != 0; })) {
        support.push_back(h[static_cast<int>(i)]);
        used.push_back(i);
      }
    if (support.size() < size) {
      const std::optional<WrapSimplexId> lower = flow_.find(Simplex(support));
      if (!lower) throw std::logic_error("wrap_unstable: a face of a Delaunay simplex is missing");
      for (Bary& p : pts) {
        Bary q;
        for (std::size_t i : used) q.push_back(p[i]);
        p = std::move(q);
      }
      face = *lower;
    }
    const std::size_t k = support.size();
    Content& c = content[face.value()];
    const int dimension = affine_dimension(pts);
    const bool full = options.merge_unions && dimension == static_cast<int>(k) - 1;
    if (k == 1) {
      c.pending_point = true;
    } else if (full && k == 2) {
      Rational lo = pts[0][1], hi = pts[0][1];
      for (const Bary& p : pts) lo = std::min(lo, p[1]), hi = std::max(hi, p[1]);
      c.pending_intervals.emplace_back(lo, hi);
    } else if (full && k == 3) {
      c.pending_area.add(pts);
    } else {
      std::sort(pts.begin(), pts.end());
      c.pending_low.push_back(extreme_points(std::move(pts)));
    }
    if (!c.queued) {
      c.queued = true;
      queue.emplace(rank[face.value()], face.value());
    }
  };

  // The sets of the closed face `face` (its barycentric points) carried by the flow: to its driver
  // face σ, then along the rays from z(σ) to the facets of σ they leave through.
  auto sweep = [&](WrapSimplexId face, const std::vector<Bary>& pts) {
    const Simplex& h = flow_.simplex(face);
    const std::size_t size = static_cast<std::size_t>(h.size());
    const WrapSimplexId sigma_id = flow_.driver_face(face);
    if (swept_whole[sigma_id.value()]) return;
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
  };

  // σ is swept whole once every facet it is entered through (β_j(z(σ)) < 0: the rays from z(σ)
  // cross it into σ) is a face whose flow enters σ and is in the union whole: every point of σ is
  // then on such a ray, or a limit of points on them (Um is closed).
  auto face_whole = [&](std::uint32_t face) {
    const auto it = content.find(face);
    if (it == content.end()) return false;
    const std::size_t size = static_cast<std::size_t>(flow_.simplex(WrapSimplexId(face)).size());
    if (size == 1) return it->second.swept_point;
    if (size == 2) {
      const auto& iv = it->second.swept_intervals;
      return iv.size() == 1 && sgn(iv[0].first) == 0 && iv[0].second == 1;
    }
    if (size == 3) {
      if (!it->second.swept_whole_face) it->second.swept_whole_face = it->second.swept_area.whole();
      return it->second.swept_whole_face;
    }
    return false;
  };
  auto check_entered_whole = [&](WrapSimplexId sigma_id) {
    if (swept_whole[sigma_id.value()] || flow_.type(sigma_id) == WrapFlowType::Equivocal) return;
    const std::size_t k = static_cast<std::size_t>(flow_.simplex(sigma_id).size());
    if (k < 2) return;
    const Bary& d = driver_coordinates(sigma_id);
    bool entered = false;
    for (std::size_t j = 0; j < k; ++j) {
      if (sgn(d[j]) >= 0) continue;
      const WrapSimplexId f = facet(sigma_id, j);
      if (flow_.driver_face(f) != sigma_id || !face_whole(f.value())) return;
      entered = true;
    }
    if (!entered) return;
    swept_whole[sigma_id.value()] = true;
    emit(sigma_id, whole_simplex(k), false);
  };

  for (WrapSimplexId c : critical) {
    if (flow_.type(c) != WrapFlowType::Centred)
      throw std::invalid_argument("WrapUnstableSweep: " + simplex_text(flow_.simplex(c)) + " is not a centred simplex");
    const std::size_t size = static_cast<std::size_t>(flow_.simplex(c).size());
    const std::vector<Bary> whole = whole_simplex(size);
    emit(c, whole, true);  // V_Q(c) = σ
    swept_whole[c.value()] = true;
    if (size > 1)
      for (std::size_t j = 0; j < size; ++j) push(facet(c, j), points_on_facet(whole, j));
  }

  while (!queue.empty()) {
    const WrapSimplexId face(queue.top().second);
    queue.pop();
    Content& c = content[face.value()];
    c.queued = false;
    const std::size_t size = static_cast<std::size_t>(flow_.simplex(face).size());
    std::vector<std::vector<Bary>> pieces;
    if (c.pending_point && !c.swept_point) {  // a site: a maximum of h_Q
      emit(face, {Bary{Rational(1)}}, true);
      c.swept_point = true;
    }
    c.pending_point = false;
    if (!c.pending_intervals.empty()) {
      auto merge = [](std::vector<std::pair<Rational, Rational>> intervals) {
        std::sort(intervals.begin(), intervals.end());
        std::vector<std::pair<Rational, Rational>> merged;
        for (const auto& iv : intervals) {
          if (!merged.empty() && iv.first <= merged.back().second) merged.back().second = std::max(merged.back().second, iv.second);
          else merged.push_back(iv);
        }
        return merged;
      };
      // what the arrived intervals add to the swept ones (both disjoint and sorted)
      for (const auto& [lo, hi] : merge(c.pending_intervals)) {
        Rational from = lo;
        for (const auto& [slo, shi] : c.swept_intervals) {
          if (shi <= from || slo >= hi) continue;
          if (slo > from) pieces.push_back({Bary{1 - from, from}, Bary{1 - slo, slo}});
          from = std::max(from, shi);
        }
        if (from < hi) pieces.push_back({Bary{1 - from, from}, Bary{1 - hi, hi}});
      }
      c.pending_intervals.insert(c.pending_intervals.end(), c.swept_intervals.begin(), c.swept_intervals.end());
      c.swept_intervals = merge(std::move(c.pending_intervals));
      c.pending_intervals.clear();
    }
    if (!c.pending_area.empty()) {
      for (std::vector<Bary>& piece : c.pending_area.convex_pieces_minus(c.swept_area)) pieces.push_back(std::move(piece));
      c.swept_area.join(c.pending_area);
      c.pending_area = TriangleUnion();
    }
    for (std::vector<Bary>& low : c.pending_low) {
      const bool known = std::any_of(c.swept_low.begin(), c.swept_low.end(), [&](const std::vector<Bary>& earlier) {
        return std::all_of(low.begin(), low.end(), [&](const Bary& p) { return convex_hull_contains(earlier, p); });
      });
      if (known) continue;
      c.swept_low.push_back(low);
      pieces.push_back(std::move(low));
    }
    c.pending_low.clear();
    if (size == 1) continue;
    for (const std::vector<Bary>& piece : pieces) sweep(face, piece);
    if (options.merge_unions && flow_.driver_face(face) != face) check_entered_whole(flow_.driver_face(face));
  }
  result.items = arrivals;
  result.degeneracies.assign(events.begin(), events.end());
  return result;
}

}  // namespace flowcert
