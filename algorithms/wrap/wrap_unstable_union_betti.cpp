// WrapUnstableSweep::union_betti (wrap_unstable.h): the Betti numbers of a union of unstable
// manifold pieces by their exact nerve.
#include "flowcert/algorithms/topology/betti_numbers.h"
#include "flowcert/algorithms/topology/convex_nerve_2.h"
#include "flowcert/algorithms/geometry/exact_convex.h"
#include "flowcert/algorithms/wrap/wrap_unstable.h"

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>

namespace flowcert {

namespace {

using Bary = std::vector<Rational>;

/// A piece restricted to a face F of its carrier: the hull of its points in F, in F's
/// barycentric coordinates (F's vertices in increasing order).
std::vector<Bary> restrict_to(const WrapUnstablePiece& piece, const Simplex& carrier, const Simplex& face) {
  std::vector<std::size_t> at;  // position in the carrier of each vertex of the face
  std::vector<bool> in_face(static_cast<std::size_t>(carrier.size()), false);
  for (int i = 0; i < face.size(); ++i) {
    int k = 0;
    while (carrier[k] != face[i]) ++k;
    at.push_back(static_cast<std::size_t>(k));
    in_face[static_cast<std::size_t>(k)] = true;
  }
  std::vector<Bary> out;
  for (const Bary& b : piece.coordinates) {
    bool inside = true;
    for (std::size_t k = 0; k < b.size() && inside; ++k) inside = in_face[k] || sgn(b[k]) == 0;
    if (!inside) continue;
    Bary r;
    for (std::size_t k : at) r.push_back(b[k]);
    out.push_back(std::move(r));
  }
  return out;
}

/// Whether the hulls of point sets in a face of at most 3 vertices (barycentric in it) have a
/// common point: a site, intervals in the first coordinate, exact planar clipping.
bool hulls_meet_in_face(std::size_t face_size, const std::vector<std::vector<Bary>>& s) {
  for (const auto& set : s)
    if (set.empty()) return false;
  if (face_size == 1) return true;
  if (face_size == 2) {
    Rational lo = -1, hi = 2;
    for (const auto& set : s) {
      Rational a = set[0][0], b = set[0][0];
      for (const Bary& p : set) {
        a = std::min(a, p[0]);
        b = std::max(b, p[0]);
      }
      lo = std::max(lo, a);
      hi = std::min(hi, b);
    }
    return lo <= hi;
  }
  if (face_size == 3) {  // the affine chart (β₁, β₂) of the triangle
    std::vector<std::vector<ExactPoint>> planar;
    for (const auto& set : s) {
      planar.emplace_back();
      for (const Bary& p : planar_extreme_points(set)) planar.back().push_back({p[1], p[2]});
    }
    return topology::convex_pieces_meet_2(planar);
  }
  throw std::logic_error("hulls_meet_in_face: a face of more than 3 vertices");
}

/// The vertices the carriers of all pieces of a family share (their common face), sorted.
std::vector<SiteId> common_carrier_vertices(const WrapFlow& flow, const std::vector<const WrapUnstablePiece*>& family) {
  std::vector<SiteId> common = flow.simplex(family.front()->carrier).vertices();
  for (std::size_t f = 1; f < family.size() && !common.empty(); ++f) {
    const Simplex& c = flow.simplex(family[f]->carrier);
    common.erase(std::remove_if(common.begin(), common.end(), [&](SiteId v) { return !c.contains(v); }), common.end());
  }
  return common;
}

}  // namespace

bool WrapUnstableSweep::pieces_meet(const std::vector<const WrapUnstablePiece*>& family) {
  if (family.empty()) return true;
  const std::vector<SiteId> common = common_carrier_vertices(flow_, family);
  if (common.empty()) return false;
  const Simplex face(common);
  std::vector<std::vector<Bary>> sets;
  for (const WrapUnstablePiece* piece : family) {
    sets.push_back(restrict_to(*piece, flow_.simplex(piece->carrier), face));
    if (sets.back().empty()) return false;
  }
  // decide for sets in the face F (barycentric in F); `driver`: every set is swept from z(F)
  std::function<bool(const Simplex&, const std::vector<std::vector<Bary>>&, const std::vector<bool>*)> decide;
  decide = [&](const Simplex& f, const std::vector<std::vector<Bary>>& s, const std::vector<bool>* holds) -> bool {
    if (f.size() <= 3) return hulls_meet_in_face(static_cast<std::size_t>(f.size()), s);
    // a tetrahedron: every set is a piece swept in it from d = z(F)
    if (holds && std::all_of(holds->begin(), holds->end(), [](bool h) { return h; })) return true;
    const std::optional<WrapSimplexId> id = flow_.find(f);
    if (!id) throw std::logic_error("union_betti: a carrier that is no simplex");
    const Bary& d = driver_coordinates(*id);
    for (std::size_t j = 0; j < 4; ++j) {
      if (sgn(d[j]) <= 0) continue;
      std::vector<SiteId> g;
      for (int i = 0; i < 4; ++i)
        if (static_cast<std::size_t>(i) != j) g.push_back(f[i]);
      std::vector<std::vector<Bary>> on_exit;
      for (const auto& set : s) on_exit.push_back(points_on_facet(set, j));
      if (decide(Simplex(g), on_exit, nullptr)) return true;
    }
    return false;
  };
  std::vector<bool> holds;
  for (const WrapUnstablePiece* piece : family) holds.push_back(piece->holds_driver);
  return decide(face, sets, &holds);
}

WrapUnionBetti WrapUnstableSweep::union_betti(const std::vector<WrapUnstablePiece>& input, std::size_t max_simplices) {
  const int n = flow_.dimension();
  WrapUnionBetti out;
  out.pieces = input.size();
  // Drop duplicates and pieces inside a piece that is a whole closed simplex.
  auto whole = [](const WrapUnstablePiece& p) {  // its points are the carrier's vertices
    const std::size_t k = p.coordinates.empty() ? 0 : p.coordinates.front().size();
    std::set<std::size_t> vertices;
    for (const Bary& b : p.coordinates) {
      if (std::count_if(b.begin(), b.end(), [](const Rational& x) { return sgn(x) != 0; }) != 1) return false;
      vertices.insert(static_cast<std::size_t>(std::find_if(b.begin(), b.end(), [](const Rational& x) { return sgn(x) != 0; }) - b.begin()));
    }
    return k > 0 && vertices.size() == k;
  };
  std::map<Simplex, int> covered;  // a face → the largest dimension of a whole piece holding it
  for (const WrapUnstablePiece& p : input) {
    if (!whole(p)) continue;
    const Simplex& s = flow_.simplex(p.carrier);
    const std::size_t k = static_cast<std::size_t>(s.size());
    for (std::uint32_t mask = 1; mask < (1u << k); ++mask) {
      std::vector<SiteId> f;
      for (std::size_t i = 0; i < k; ++i)
        if (mask & (1u << i)) f.push_back(s[static_cast<int>(i)]);
      int& d = covered[Simplex(f)];
      d = std::max(d, s.dimension() + 1);  // stored +1 so that 0 means "not covered"
    }
  }
  std::vector<const WrapUnstablePiece*> pieces;
  std::set<std::pair<std::uint32_t, std::vector<Bary>>> seen;
  std::set<std::uint32_t> whole_kept;
  for (const WrapUnstablePiece& p : input) {
    const Simplex& s = flow_.simplex(p.carrier);
    const auto it = covered.find(s);
    if (it != covered.end()) {
      if (it->second > s.dimension() + 1 || !whole(p)) continue;  // inside a larger whole piece, or in its own
      if (!whole_kept.insert(p.carrier.value()).second) continue;
    }
    std::vector<Bary> key = p.coordinates;
    std::sort(key.begin(), key.end());
    if (!seen.emplace(p.carrier.value(), std::move(key)).second) continue;
    pieces.push_back(&p);
  }
  // The cover the nerve is built on (wrap_unstable.h, union_betti): the pieces cut away from the
  // Delaunay vertices, and for each vertex v in the union the corner D_v; a piece that is the site
  // itself lies in its corner.
  std::vector<std::vector<SiteId>> vertices_held;  // per piece: the Delaunay vertices it holds
  std::vector<const WrapUnstablePiece*> cut;
  std::map<SiteId, std::size_t> corner;  // v → its nerve vertex (numbered after the pieces)
  for (const WrapUnstablePiece* p : pieces) {
    const Simplex& s = flow_.simplex(p->carrier);
    std::vector<SiteId> held;
    bool only_vertices = true;
    for (const Bary& b : p->coordinates) {
      const auto nonzero = std::count_if(b.begin(), b.end(), [](const Rational& x) { return sgn(x) != 0; });
      if (nonzero != 1) {
        only_vertices = false;
        continue;
      }
      held.push_back(s[static_cast<int>(std::find_if(b.begin(), b.end(), [](const Rational& x) { return sgn(x) != 0; }) - b.begin())]);
    }
    std::sort(held.begin(), held.end());
    held.erase(std::unique(held.begin(), held.end()), held.end());
    for (SiteId v : held) corner.emplace(v, 0);
    if (only_vertices && held.size() == 1) continue;  // the site itself
    cut.push_back(p);
    vertices_held.push_back(std::move(held));
  }
  pieces = std::move(cut);
  out.kept = pieces.size();
  out.corners = corner.size();
  {
    std::size_t next = pieces.size();
    for (auto& [v, id] : corner) id = next++;
  }

  // ∩ of the family's pieces near v (all hold v) is more than v: their radial projections from v
  // onto the face of the common carrier face G opposite v meet (near v each piece is the cone at
  // v over its points, p ↦ (β_w(p) / (1 − β_v(p)))_{w ≠ v}).
  auto link_meets = [&](SiteId v, const std::vector<std::size_t>& family) {
    std::vector<const WrapUnstablePiece*> members;
    for (std::size_t i : family) members.push_back(pieces[i]);
    const std::vector<SiteId> common = common_carrier_vertices(flow_, members);
    if (common.size() < 2 || std::find(common.begin(), common.end(), v) == common.end()) return false;
    const Simplex g(common);
    const std::size_t at_v = static_cast<std::size_t>(std::find(common.begin(), common.end(), v) - common.begin());
    std::vector<std::vector<Bary>> projected;
    for (std::size_t i : family) {
      std::vector<Bary> link;
      for (const Bary& p : restrict_to(*pieces[i], flow_.simplex(pieces[i]->carrier), g)) {
        const Rational rest = 1 - p[at_v];
        if (sgn(rest) == 0) continue;
        Bary q;
        for (std::size_t w = 0; w < p.size(); ++w)
          if (w != at_v) q.push_back(p[w] / rest);
        link.push_back(std::move(q));
      }
      if (link.empty()) return false;
      projected.push_back(std::move(link));
    }
    return hulls_meet_in_face(common.size() - 1, projected);
  };
  // The cut pieces of a family meet iff the pieces meet in more than one Delaunay vertex.
  auto meet = [&](const std::vector<std::size_t>& family) {
    std::vector<const WrapUnstablePiece*> f;
    for (std::size_t i : family) f.push_back(pieces[i]);
    if (!pieces_meet(f)) return false;
    std::vector<SiteId> common = vertices_held[family[0]];
    for (std::size_t k = 1; k < family.size(); ++k) {
      std::vector<SiteId> both;
      std::set_intersection(common.begin(), common.end(), vertices_held[family[k]].begin(), vertices_held[family[k]].end(),
                            std::back_inserter(both));
      common = std::move(both);
    }
    return common.size() != 1 || link_meets(common[0], family);
  };

  // pairs among pieces whose carriers share a vertex
  std::map<SiteId, std::vector<std::size_t>> at_site;
  for (std::size_t i = 0; i < pieces.size(); ++i)
    for (SiteId v : flow_.simplex(pieces[i]->carrier)) at_site[v].push_back(i);
  std::vector<std::vector<std::size_t>> nb(pieces.size());
  std::size_t total = 0;
  for (std::size_t i = 0; i < pieces.size() && !out.exceeded; ++i) {
    std::set<std::size_t> candidates;
    for (SiteId v : flow_.simplex(pieces[i]->carrier))
      for (std::size_t j : at_site[v])
        if (j > i) candidates.insert(j);
    for (std::size_t j : candidates)
      if (meet({i, j})) nb[i].push_back(j);
    total += nb[i].size();
    if (total > max_simplices) out.exceeded = true;
  }
  out.nerve_simplices.assign(static_cast<std::size_t>(n), 0);
  std::vector<std::vector<topology::VertexId>> facets;
  auto vertex = [](std::size_t i) { return topology::VertexId(static_cast<std::uint32_t>(i)); };
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    facets.push_back({vertex(i)});
    for (std::size_t j : nb[i]) facets.push_back({vertex(i), vertex(j)});
  }
  auto common_after = [&](const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) {
    std::vector<std::size_t> c;
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(c));
    return c;
  };
  std::set<std::array<std::size_t, 3>> triples;
  for (std::size_t i = 0; i < pieces.size() && !out.exceeded; ++i)
    for (std::size_t j : nb[i])
      for (std::size_t k : common_after(nb[i], nb[j])) {
        if (!meet({i, j, k})) continue;
        triples.insert({i, j, k});
        facets.push_back({vertex(i), vertex(j), vertex(k)});
        if (++total > max_simplices) out.exceeded = true;
      }
  std::size_t quadruples = 0;
  if (n == 3) {
    for (const auto& t : triples) {
      if (out.exceeded) break;
      for (std::size_t l : common_after(common_after(nb[t[0]], nb[t[1]]), nb[t[2]])) {
        if (!triples.count({t[0], t[1], l}) || !triples.count({t[0], t[2], l}) || !triples.count({t[1], t[2], l})) continue;
        if (!meet({t[0], t[1], t[2], l})) continue;
        facets.push_back({vertex(t[0]), vertex(t[1]), vertex(t[2]), vertex(l)});
        ++quadruples;
        if (++total > max_simplices) out.exceeded = true;
      }
    }
  }
  // The corners: D_v meets the cut pieces holding v (all but the site itself) on the level set
  // β_v = 1 − t, where their cut pieces meet iff they meet near v in more than v.
  std::map<SiteId, std::vector<std::size_t>> holding;
  for (std::size_t i = 0; i < pieces.size(); ++i)
    for (SiteId v : vertices_held[i]) holding[v].push_back(i);
  std::size_t corner_simplices[3] = {0, 0, 0};
  for (const auto& [v, d] : corner) {
    if (out.exceeded) break;
    const std::size_t before = corner_simplices[0] + corner_simplices[1] + corner_simplices[2];
    facets.push_back({vertex(d)});
    const std::vector<std::size_t>& h = holding[v];  // sorted
    std::set<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t a : h) {
      facets.push_back({vertex(d), vertex(a)});
      ++corner_simplices[0];
      for (std::size_t b : common_after(nb[a], h)) {
        if (!link_meets(v, {a, b})) continue;
        pairs.emplace(a, b);
        facets.push_back({vertex(d), vertex(a), vertex(b)});
        ++corner_simplices[1];
      }
    }
    if (n == 3)
      for (const auto& [a, b] : pairs)
        for (std::size_t c : common_after(common_after(nb[a], nb[b]), h)) {
          if (!pairs.count({a, c}) || !pairs.count({b, c}) || !link_meets(v, {a, b, c})) continue;
          facets.push_back({vertex(d), vertex(a), vertex(b), vertex(c)});
          ++corner_simplices[2];
        }
    total += corner_simplices[0] + corner_simplices[1] + corner_simplices[2] - before;
    if (total > max_simplices) out.exceeded = true;
  }
  out.nerve_simplices[0] = 0;
  for (const auto& list : nb) out.nerve_simplices[0] += list.size();
  out.nerve_simplices[0] += corner_simplices[0];
  out.nerve_simplices[1] = triples.size() + corner_simplices[1];
  if (n == 3) out.nerve_simplices[2] = quadruples + corner_simplices[2];
  if (out.exceeded) return out;
  const topology::SimplicialComplex nerve = topology::SimplicialComplex::from_facets(pieces.size() + corner.size(), facets);
  for (const topology::FieldBetti& b : topology::betti_numbers(nerve, {2, 3})) {
    std::vector<int> values = b.values;
    values.resize(static_cast<std::size_t>(n), 0);  // β₀ … β_{n−1}: those of the union; the rest belongs to the skeleton
    (b.prime == 2 ? out.betti_z2 : out.betti_z3) = values;
  }
  return out;
}

}  // namespace flowcert
