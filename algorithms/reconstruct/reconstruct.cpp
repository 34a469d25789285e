#include "flowcert/algorithms/reconstruct/reconstruct.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace flowcert {

namespace {

/// All cells above each cell (the transitive closure of the incidences, which Prop. 2.20 makes
/// transitive already; closing it here keeps the rule right for any poset given).
std::vector<std::vector<std::size_t>> cells_above(std::size_t cell_count, const std::vector<Incidence>& incidences) {
  std::vector<std::vector<std::size_t>> cofaces(cell_count);
  for (const Incidence& i : incidences) {
    if (i.face.value() >= cell_count || i.coface.value() >= cell_count)
      throw std::invalid_argument("reconstruct: an incidence names a cell that does not exist");
    cofaces[i.face.value()].push_back(i.coface.value());
  }
  std::vector<std::vector<std::size_t>> above(cell_count);
  for (std::size_t c = 0; c < cell_count; ++c) {
    std::vector<bool> seen(cell_count, false);
    std::vector<std::size_t> stack = cofaces[c];
    while (!stack.empty()) {
      const std::size_t x = stack.back();
      stack.pop_back();
      if (seen[x] || x == c) continue;
      seen[x] = true;
      above[c].push_back(x);
      for (std::size_t y : cofaces[x]) stack.push_back(y);
    }
  }
  return above;
}

ExactPoint barycentre(const std::vector<ExactPoint>& vertices) {
  ExactPoint b = vertices.front();
  for (std::size_t i = 1; i < vertices.size(); ++i)
    for (std::size_t k = 0; k < b.size(); ++k) b[k] += vertices[i][k];
  for (Rational& x : b) x /= static_cast<long>(vertices.size());
  return b;
}

std::string describe(const std::vector<ExactPoint>& simplex) {
  std::ostringstream out;
  out << "[";
  for (std::size_t i = 0; i < simplex.size(); ++i) {
    out << (i ? ", " : "") << "(";
    for (std::size_t k = 0; k < simplex[i].size(); ++k) out << (k ? ", " : "") << to_exact_string(simplex[i][k]);
    out << ")";
  }
  return out.str() + "]";
}

struct Owner {
  int index;
  std::size_t cell;
};

}  // namespace

ReconstructCells reconstruct_cells(std::size_t cell_count, const std::vector<Incidence>& incidences,
                                   const std::vector<bool>& selected, std::size_t infinity) {
  if (selected.size() != cell_count) throw std::invalid_argument("reconstruct: one selection flag per cell");
  if (infinity >= cell_count || selected[infinity])
    throw std::invalid_argument("reconstruct: the maximum at infinity cannot be an inner critical point");
  const auto above = cells_above(cell_count, incidences);
  ReconstructCells out;
  out.selected = selected;
  out.in_closure.assign(cell_count, false);
  out.on_boundary.assign(cell_count, false);
  for (std::size_t c = 0; c < cell_count; ++c) {
    const bool some_above = std::any_of(above[c].begin(), above[c].end(), [&](std::size_t x) { return selected[x]; });
    const bool all_above = std::all_of(above[c].begin(), above[c].end(), [&](std::size_t x) { return selected[x]; });
    out.in_closure[c] = selected[c] || some_above;
    out.on_boundary[c] = out.in_closure[c] && !(selected[c] && all_above);
  }
  return out;
}

Reconstruction reconstruct_from_pieces(const std::vector<int>& cell_index, const std::vector<Incidence>& incidences,
                                       const std::vector<bool>& selected, std::size_t infinity,
                                       const std::vector<CellPieces>& pieces, bool with_volume,
                                       bool lower_cells_given) {
  const std::size_t n = cell_index.size();
  if (pieces.size() != n) throw std::invalid_argument("reconstruct: one piece list per cell");
  Reconstruction out;
  out.cells = reconstruct_cells(n, incidences, selected, infinity);

  // The owner of every face of every piece of a cell in cl S̃: the cell of least index whose
  // pieces contain it.
  std::map<ExactPoint, std::uint32_t> vertex_id;
  std::vector<ExactPoint> vertex_position;
  auto id_of = [&](const ExactPoint& p) {
    const auto [it, inserted] = vertex_id.emplace(p, static_cast<std::uint32_t>(vertex_position.size()));
    if (inserted) vertex_position.push_back(p);
    return it->second;
  };
  std::map<std::vector<std::uint32_t>, Owner> owner;
  std::map<std::vector<std::uint32_t>, bool> conflict_reported;
  for (std::size_t c = 0; c < n; ++c) {
    if (!out.cells.in_closure[c]) continue;
    for (const std::vector<ExactPoint>& piece : pieces[c]) {
      if (piece.empty() || piece.size() > 4) throw std::invalid_argument("reconstruct: a piece must have 1 to 4 vertices");
      std::vector<std::uint32_t> ids;
      for (const ExactPoint& p : piece) ids.push_back(id_of(p));
      for (unsigned mask = 1; mask < (1u << ids.size()); ++mask) {
        std::vector<std::uint32_t> face;
        for (std::size_t k = 0; k < ids.size(); ++k)
          if (mask & (1u << k)) face.push_back(ids[k]);
        std::sort(face.begin(), face.end());
        const auto [it, inserted] = owner.emplace(face, Owner{cell_index[c], c});
        if (inserted || it->second.cell == c) continue;
        if (cell_index[c] < it->second.index) {
          it->second = Owner{cell_index[c], c};
        } else if (cell_index[c] == it->second.index && !conflict_reported[face] &&
                   (lower_cells_given || static_cast<int>(face.size()) - 1 == cell_index[c])) {
          conflict_reported[face] = true;
          std::vector<ExactPoint> where;
          for (std::uint32_t v : face) where.push_back(vertex_position[v]);
          out.inconsistencies.push_back("simplex " + describe(where) + " lies in the pieces of cells " +
                                        std::to_string(it->second.cell) + " and " + std::to_string(c) +
                                        " of the same index " + std::to_string(cell_index[c]));
        }
      }
    }
  }

  topology::ComplexBuilder volume, surface, model;
  out.volume_computed = with_volume;
  for (std::size_t c = 0; c < n; ++c) {
    if (!out.cells.in_closure[c]) continue;
    for (const std::vector<ExactPoint>& piece : pieces[c]) {
      if (out.cells.on_boundary[c]) surface.add_simplex(piece);
      if (!with_volume || !out.cells.selected[c]) continue;
      volume.add_simplex(piece);
      // Δ(A) restricted to this piece: every full flag of its faces, cut down to the faces in A.
      std::vector<std::size_t> order(piece.size());
      std::iota(order.begin(), order.end(), 0);
      do {
        std::vector<ExactPoint> chain, face;
        std::vector<std::uint32_t> ids;
        for (std::size_t k : order) {
          face.push_back(piece[k]);
          ids.push_back(vertex_id.at(piece[k]));
          std::vector<std::uint32_t> key = ids;
          std::sort(key.begin(), key.end());
          if (out.cells.selected[owner.at(key).cell]) chain.push_back(barycentre(face));
        }
        if (!chain.empty()) model.add_simplex(chain);
      } while (std::next_permutation(order.begin(), order.end()));
    }
  }
  out.volume = volume.build();
  out.surface = surface.build();
  out.open_volume_model = model.build();
  return out;
}

std::vector<CellPieces> stable_manifold_pieces_2(const Kernel& kernel, const FlowComplex2& fc,
                                                const StableManifoldSource& manifold) {
  std::vector<CellPieces> pieces(fc.cells.size());
  for (std::size_t i = 0; i < fc.cells.size(); ++i) {
    const FlowCell& cell = fc.cells[i];
    if (cell.at_infinity) continue;
    if (cell.index == 0) {
      pieces[i].push_back({cell.location});
    } else if (cell.index == 1) {
      const ExactPoint p = kernel.sites().exact_point(cell.simplex[0]), q = kernel.sites().exact_point(cell.simplex[1]);
      pieces[i].push_back({p, cell.location});
      pieces[i].push_back({cell.location, q});
    } else {
      for (const auto& t : manifold(cell.simplex).triangles) pieces[i].push_back({t[0], t[1], t[2]});
    }
  }
  return pieces;
}

Reconstruction reconstruct_2(const Kernel& kernel, const FlowComplex2& fc, const std::vector<bool>& selected,
                             const StableManifoldSource& manifold) {
  std::vector<int> index;
  for (const FlowCell& c : fc.cells) index.push_back(c.index);
  return reconstruct_from_pieces(index, fc.incidences, selected, fc.infinity().value(),
                                 stable_manifold_pieces_2(kernel, fc, manifold));
}

Reconstruction reconstruct_3(const FlowComplex& fc, const std::vector<bool>& selected,
                             const StableManifold3Source& manifold, bool lower_cells_given) {
  std::vector<int> index;
  for (const FlowCell& c : fc.cells) index.push_back(c.index);
  const ReconstructCells cells = reconstruct_cells(fc.cells.size(), fc.incidences, selected, fc.infinity().value());
  std::vector<CellPieces> pieces(fc.cells.size());
  for (std::size_t i = 0; i < fc.cells.size(); ++i) {
    const FlowCell& cell = fc.cells[i];
    if (!cells.on_boundary[i] || cell.at_infinity) continue;
    if (cell.index == 0) {
      pieces[i].push_back({cell.location});
      continue;
    }
    if (cell.index == 3) throw std::invalid_argument("reconstruct_3: a maximum on the boundary of S̃ (the poset is not a cell complex)");
    for (const StablePiece3& piece : manifold(cell.simplex).pieces) {
      const std::vector<ExactPoint>& v = piece.polygon;
      if (v.size() <= 3) {
        pieces[i].push_back(v);
      } else {
        for (std::size_t k = 1; k + 1 < v.size(); ++k) pieces[i].push_back({v[0], v[k], v[k + 1]});
      }
    }
  }
  return reconstruct_from_pieces(index, fc.incidences, selected, fc.infinity().value(), pieces, false, lower_cells_given);
}

bool is_closed_curve(const topology::SimplicialComplex& complex) {
  if (complex.dimension() != 1) return false;
  std::vector<int> degree(complex.vertex_count(), 0);
  for (std::size_t e = 0; e < complex.count(1); ++e)
    for (topology::VertexId v : complex.simplex(1, e)) ++degree[v.value()];
  return std::all_of(degree.begin(), degree.end(), [](int d) { return d == 2; });
}

}  // namespace flowcert
