// Where exact flow lines end, memoised by Voronoi vertex (thesis Sec. 2.3): the flow is a
// semiflow, so the end of the flow line through a point depends on the point alone; flow lines
// of h_P merge at Voronoi vertices (a flow on a Voronoi edge runs into its end vertex, Lemma
// 2.6), so once the line from one vertex has been traced to its end, every later line reaching
// that vertex stops there. Exact: each answer is the end of one exact trace (algorithms/flow/flow.h),
// shared, never approximated. Used where many lines are traced on one sample (the cofaces of
// every 2-saddle, algorithms/complex/saddle_poset_3.h).
#pragma once

#include "flowcert/algorithms/flow/flow.h"

#include <map>
#include <vector>

namespace flowcert {

struct FlowLineEnd {
  FlowEnd end = FlowEnd::PieceLimit;
  Simplex critical;  ///< FlowEnd::CriticalPoint: the critical simplex reached
  std::vector<std::string> degeneracies;  ///< the remarks of the traces it was assembled from
};

class FlowEndCache {
 public:
  FlowEndCache(const Kernel& kernel, const DelaunayComplex& complex, std::size_t max_pieces = 100000);
  /// The end of the flow line from the exact point x.
  FlowLineEnd end_of(const ExactPoint& x);
  std::size_t vertices_remembered() const { return at_vertex_.size(); }
  std::size_t pieces_traced() const { return pieces_traced_; }

 private:
  const Kernel& kernel_;
  const DelaunayComplex& complex_;
  std::size_t max_pieces_;
  std::size_t pieces_traced_ = 0;
  /// A_P(v) (sorted, ≥ n + 1 sites: a Voronoi vertex) → the end of the line from v.
  std::map<std::vector<SiteId>, FlowLineEnd> at_vertex_;
};

}  // namespace flowcert
