#include "flowcert/algorithms/delaunay/delaunay_complex.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>

namespace flowcert {

namespace {
std::atomic<std::uint64_t> built_triangulations{0};
}

DelaunayComplex::DelaunayComplex(const PointSet& sites) : dimension_(sites.dimension()) {
  if (dimension_ != 2 && dimension_ != 3) throw std::invalid_argument("DelaunayComplex: dimension must be 2 or 3");
  detail::FlatTriangulation flat = detail::triangulate(sites);
  ++built_triangulations;
  cells_ = std::move(flat.finite);
  infinite_cells_ = std::move(flat.infinite);
  neighbours_ = std::move(flat.neighbours);
  hidden_ = std::move(flat.hidden);
  star_begin_.assign(sites.size() + 1, 0);
  const int arity = dimension_ + 1;
  for (const Cell& c : cells_)
    for (int i = 0; i < arity; ++i) ++star_begin_[c[i] + 1];
  for (std::size_t i = 0; i < sites.size(); ++i) star_begin_[i + 1] += star_begin_[i];
  star_.resize(star_begin_.back());
  std::vector<std::size_t> fill(star_begin_.begin(), star_begin_.end() - 1);
  for (std::uint32_t ci = 0; ci < cells_.size(); ++ci)
    for (int i = 0; i < arity; ++i) star_[fill[cells_[ci][i]]++] = ci;
}

std::uint64_t DelaunayComplex::triangulations_built() { return built_triangulations.load(); }

int DelaunayComplex::mirror_index(CellIndex c, int i) const {
  const Cell& across = neighbours_[neighbours_[c][i]];
  for (int j = 0; j <= dimension_; ++j)
    if (across[j] == c) return j;
  throw std::logic_error("DelaunayComplex: neighbour relation is not symmetric");
}

std::vector<SiteId> DelaunayComplex::adjacent_sites(SiteId v) const {
  std::vector<SiteId> out;
  const int arity = dimension_ + 1;
  for (std::uint32_t ci : star(v))
    for (int i = 0; i < arity; ++i)
      if (cells_[ci][i] != v.value()) out.emplace_back(cells_[ci][i]);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::optional<std::vector<SiteId>> DelaunayComplex::link(const std::vector<SiteId>& sigma) const {
  if (sigma.empty()) return std::nullopt;
  const int arity = dimension_ + 1;
  std::vector<SiteId> result;
  bool found = false;
  const std::uint32_t first = sigma.front().value();
  if (first + 1 >= star_begin_.size()) return std::nullopt;
  for (std::size_t s = star_begin_[first]; s < star_begin_[first + 1]; ++s) {
    const Cell& c = cells_[star_[s]];
    const auto begin = c.begin(), end = c.begin() + arity;
    bool contains_all = true;
    for (SiteId v : sigma) contains_all = contains_all && std::find(begin, end, v.value()) != end;
    if (!contains_all) continue;
    found = true;
    for (auto it = begin; it != end; ++it)
      if (std::find(sigma.begin(), sigma.end(), SiteId(*it)) == sigma.end()) result.emplace_back(*it);
  }
  if (!found) return std::nullopt;
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  return result;
}

}  // namespace flowcert
