#include "flowcert/algorithms/complex/flow_complex_3.h"
#include "flowcert/algorithms/manifolds/stable_manifold_stream_3.h"

#include "flowcert/algorithms/flow/flow_end_cache.h"
#include "flowcert/algorithms/complex/saddle_poset_3.h"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

namespace flowcert {

namespace {

CriticalId id_of(std::size_t i) { return CriticalId(static_cast<std::uint32_t>(i)); }

void note(std::vector<std::string>& list, const std::string& what) {
  if (std::find(list.begin(), list.end(), what) == list.end()) list.push_back(what);
}

void require_spatial(const Kernel& kernel, const char* what) {
  if (kernel.sites().dimension() != 3) throw std::invalid_argument(std::string(what) + ": sites in R³ only");
}

const std::vector<ExactPoint>& piece_vertices(const StablePiece3& piece) {
  return piece.dimension == 3 ? piece.vertices : piece.polygon;
}

}  // namespace

std::vector<FlowCell> flow_cells_3(const Kernel& kernel, const std::vector<Simplex>& critical) {
  require_spatial(kernel, "flow_cells_3");
  std::vector<FlowCell> cells;
  for (const Simplex& s : critical) {
    FlowCell c;
    c.simplex = s;
    c.index = s.dimension();
    c.location = s.dimension() == 0 ? kernel.sites().exact_point(s[0]) : kernel.weighted_circumcenter(s);
    cells.push_back(c);
  }
  FlowCell infinity;
  infinity.index = 3;
  infinity.at_infinity = true;
  cells.push_back(infinity);
  return cells;
}

FlowComplex3 stable_flow_complex_3(const Kernel& kernel, const DelaunayComplex& complex,
                                   const std::vector<Simplex>& critical, unsigned threads) {
  require_spatial(kernel, "stable_flow_complex_3");
  StableComplexBuilder3 builder(kernel, critical);
  std::vector<Simplex> positive;  // index ≥ 1, with their positions in `critical`
  std::vector<std::size_t> position;
  for (std::size_t j = 0; j < critical.size(); ++j)
    if (critical[j].dimension() > 0) {
      positive.push_back(critical[j]);
      position.push_back(j);
    }
  std::vector<StableComplexBuilder3::Contribution> parts(positive.size());
  for_each_stable_manifold_3(
      kernel.sites(), complex, positive, threads, [](std::size_t, const StableManifold3&) {}, {},
      [&](std::size_t k, const StableManifold3& sm) { parts[k] = builder.contribution(position[k], sm); });
  for (std::size_t k = 0; k < positive.size(); ++k) builder.add(position[k], parts[k]);
  return builder.finish();
}

FlowComplex3 stable_flow_complex_3(const Kernel& kernel, const DelaunayComplex&, const std::vector<Simplex>& critical,
                                   const StableManifold3Source& manifold) {
  StableComplexBuilder3 builder(kernel, critical);
  for (std::size_t j = 0; j < critical.size(); ++j)
    if (critical[j].dimension() > 0) builder.add(j, manifold(critical[j]));
  return builder.finish();
}

StableComplexBuilder3::StableComplexBuilder3(const Kernel& kernel, const std::vector<Simplex>& critical)
    : kernel_(kernel) {
  out_.dimension = 3;
  out_.cells = flow_cells_3(kernel, critical);
  const std::size_t finite = out_.cells.size() - 1;
  for (std::size_t i = 0; i < finite; ++i) id_.emplace(out_.cells[i].simplex, i);
  by_site_.resize(kernel.sites().size());
  for (std::size_t i = 0; i < finite; ++i)
    for (SiteId s : out_.cells[i].simplex) by_site_[s.value()].push_back(i);
}

void StableComplexBuilder3::add(std::size_t j, const StableManifold3& sm) { add(j, sm, locate(j, sm)); }

StableComplexBuilder3::Located StableComplexBuilder3::locate(std::size_t j, const StableManifold3& sm) const {
  if (j + 1 >= out_.cells.size()) throw std::invalid_argument("StableComplexBuilder3::locate: no such critical point");
  Located out;
  const FlowCell& coface = out_.cells[j];
  if (coface.index == 0) return out;
  // The critical points a piece can hold: those with a vertex at the piece's cell's site
  // (a piece holding x lies in a cell of A(x), the vertices of x's simplex).
  std::vector<std::size_t> candidates;
  std::optional<SiteId> last;
  for (const auto& [site, piece] : sm.by_cell) {
    if (last && *last == site) continue;
    last = site;
    if (site.value() >= by_site_.size()) continue;
    candidates.insert(candidates.end(), by_site_[site.value()].begin(), by_site_[site.value()].end());
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  for (const std::size_t i : candidates) {
    const ExactPoint& x = out_.cells[i].location;
    if (i == j || !stable_manifold_contains(sm, x, out_.cells[i].simplex.vertices())) continue;
    out.faces.push_back(i);
    if (out_.cells[i].index != 2 || coface.index != 3) continue;
    // the sides of aff t the pieces through z(t) reach (their vertices' strict sides); those
    // pieces lie in the cells of t's vertices
    const Simplex& t = out_.cells[i].simplex;
    const ExactPoint p = kernel_.sites().exact_point(t[0]), q = kernel_.sites().exact_point(t[1]),
                     r = kernel_.sites().exact_point(t[2]);
    const ExactPoint u{q[0] - p[0], q[1] - p[1], q[2] - p[2]}, w{r[0] - p[0], r[1] - p[1], r[2] - p[2]};
    const ExactPoint n{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    std::set<std::uint32_t> through;
    for (SiteId s : t) {
      auto it = std::lower_bound(sm.by_cell.begin(), sm.by_cell.end(), std::make_pair(s, std::uint32_t(0)));
      for (; it != sm.by_cell.end() && it->first == s; ++it)
        if (piece_contains(sm.pieces[it->second], x)) through.insert(it->second);
    }
    std::set<int> sides;
    for (const std::uint32_t k : through)
      for (const ExactPoint& v : piece_vertices(sm.pieces[k])) {
        const int side = sgn(n[0] * (v[0] - p[0]) + n[1] * (v[1] - p[1]) + n[2] * (v[2] - p[2]));
        if (side != 0) sides.insert(side);
      }
    for (int side : sides) out.covered.emplace_back(i, side);
  }
  return out;
}

StableComplexBuilder3::Contribution StableComplexBuilder3::contribution(std::size_t j, const StableManifold3& sm) const {
  return Contribution{locate(j, sm), sm.degeneracies, sm.patch_violations, sm.boundary_drivers};
}

void StableComplexBuilder3::add(std::size_t j, const StableManifold3& sm, const Located& located) {
  add(j, Contribution{located, sm.degeneracies, sm.patch_violations, sm.boundary_drivers});
}

void StableComplexBuilder3::add(std::size_t j, const Contribution& part) {
  if (j + 1 >= out_.cells.size()) throw std::invalid_argument("StableComplexBuilder3::add: no such critical point");
  const FlowCell& coface = out_.cells[j];
  if (coface.index == 0) return;
  const Located& located = part.located;
  for (const Degeneracy& d : part.degeneracies) note(out_.degeneracies, describe_degeneracy(d));
  for (const std::string& v : part.patch_violations) note(out_.degeneracies, "Sec. 2.4.1 patch triangles: " + v);
  for (const Simplex& d : part.boundary_drivers) {
    const auto it = id_.find(d);
    if (it != id_.end()) drivers_.insert({id_of(it->second), id_of(j)});
    else note(out_.degeneracies, "Inflow met a critical driver not in the list of critical points");
  }
  for (const std::size_t i : located.faces) incidences_.insert({id_of(i), id_of(j)});
  for (const auto& [i, side] : located.covered) covered_[i].insert(side);
}

FlowComplex3 StableComplexBuilder3::finish() {
  // The maximum at infinity: 2-saddles with an uncovered side, then what lies below them.
  const std::size_t finite = out_.cells.size() - 1;
  const CriticalId inf = out_.infinity();
  std::vector<std::vector<std::size_t>> cofaces(finite);
  for (const Incidence& inc : incidences_) cofaces[inc.face.value()].push_back(inc.coface.value());
  std::vector<bool> below(finite, false);
  for (int index = 2; index >= 0; --index)
    for (std::size_t i = 0; i < finite; ++i) {
      if (out_.cells[i].index != index) continue;
      bool b = false;
      if (index == 2) {
        const auto it = covered_.find(i);
        b = it == covered_.end() || it->second.size() < 2;
      } else {
        bool any_above = false;
        for (std::size_t c : cofaces[i]) {
          if (out_.cells[c].index == 3) continue;
          any_above = true;
          if (below[c]) b = true;
        }
        if (!any_above) b = std::none_of(cofaces[i].begin(), cofaces[i].end(), [&](std::size_t c) { return out_.cells[c].index == 3; });
      }
      below[i] = b;
      if (b) incidences_.insert({id_of(i), inf});
    }
  out_.incidences.assign(incidences_.begin(), incidences_.end());
  out_.driver_incidences.assign(drivers_.begin(), drivers_.end());
  return std::move(out_);
}

std::vector<Incidence> traced_saddle_ends_3(const Kernel& kernel, const DelaunayComplex& complex,
                                            const std::vector<FlowCell>& cells, std::vector<std::string>& degeneracies) {
  require_spatial(kernel, "traced_saddle_ends_3");
  const CriticalId infinity = id_of(cells.size() - 1);
  std::map<Simplex, CriticalId> ids;
  for (std::size_t i = 0; i + 1 < cells.size(); ++i) ids.emplace(cells[i].simplex, id_of(i));
  std::set<Incidence> out;
  FlowEndCache ends(kernel, complex);  // the saddles' lines merge at Voronoi vertices
  for (std::size_t i = 0; i + 1 < cells.size(); ++i) {
    if (cells[i].index != 2) continue;
    const Simplex& t = cells[i].simplex;
    const ExactPoint& z = cells[i].location;
    const auto link = complex.link(t.vertices());
    if (!link || link->empty()) continue;
    // points of V(t) strictly between z(t) and each end of V(t)
    std::vector<ExactPoint> starts;
    for (SiteId o : *link) {
      const ExactPoint w = kernel.weighted_circumcenter(Simplex{t[0], t[1], t[2], o});
      if (w == z) {
        note(degeneracies, "a 2-saddle is a Voronoi vertex (Assumption 2.2)");
        continue;
      }
      starts.push_back({(z[0] + w[0]) / 2, (z[1] + w[1]) / 2, (z[2] + w[2]) / 2});
      if (link->size() == 1) starts.push_back({2 * z[0] - w[0], 2 * z[1] - w[1], 2 * z[2] - w[2]});
    }
    for (const ExactPoint& s : starts) {
      const FlowLineEnd line = ends.end_of(s);
      if (line.end == FlowEnd::Infinity) {
        out.insert({id_of(i), infinity});
      } else if (line.end == FlowEnd::CriticalPoint) {
        const auto it = ids.find(line.critical);
        if (it != ids.end()) out.insert({id_of(i), it->second});
        else note(degeneracies, "a traced flow line ends at a critical point not in the list");
      } else {
        note(degeneracies, "a traced flow line reached the piece limit");
      }
    }
  }
  return {out.begin(), out.end()};
}

}  // namespace flowcert
