// Figures of the thesis drawn from real computations (issue 11): `flowcert figure KIND`, and
// the `critical` figure of `flowcert report`. Everything drawn is computed exactly (critical
// points z(σ), flow-line breakpoints, stable-manifold triangles are exact rationals) and drawn
// in doubles; each figure is a self-contained SVG with a title and a legend.
//
// Kinds (planar samples only):
//   critical  thesis Fig. 3.2: sample points, critical points coloured surface / inner medial /
//             outer medial (ground truth of the surface, Cor. 3.4's classes) or surface / medial
//             (the pole classifier of Sec. 3.2, without a surface); marker shape = index
//   flow      thesis Fig. 2.1: exact flow lines of v_P from a grid or random start points
//   stable    stable manifolds of the maxima (algorithm Inflow, Fig. 2.2, Prop. 2.14)
//   reconstruct, core (issue 9), wrap (issue 10): not implemented yet. Adding one is one
//             function `std::string reconstruct_figure(SampleContext&, const FigureOptions&)`
//             and its entry in figure_kinds().
#pragma once

#include "flowcert/proofs/checks/sample_context.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace flowcert::app {

struct FigureOptions {
  std::uint64_t seed = 1;         ///< random start points of `flow`
  std::size_t grid = 12;          ///< flow: a grid × grid lattice of start points ...
  std::size_t random_starts = 0;  ///< ... or this many random ones (when > 0)
  std::string id = "figure";      ///< prefix of SVG element ids (several figures in one page)
  std::string subtitle;           ///< what the sample is (surface, ε, seed / file)
};

using FigureFunction = std::function<std::string(checks::SampleContext&, const FigureOptions&)>;

struct FigureKind {
  std::string name, description;
  int issue = 0;          ///< the issue that will implement it (when draw is empty)
  FigureFunction draw;    ///< empty: not implemented yet
};

/// Every figure kind, implemented or announced.
const std::vector<FigureKind>& figure_kinds();
/// nullptr when unknown.
const FigureKind* find_figure_kind(const std::string& name);

/// Class name and colour of a critical point, from the ground truth when the sample has a
/// surface, else from the pole classifier (shared with `flowcert export`).
struct CriticalLabels {
  std::string source;              ///< "ground truth" | "pole classifier"
  std::vector<std::string> names;  ///< per critical point: surface, inner-medial, outer-medial, medial, ...
};
CriticalLabels label_critical_points(checks::SampleContext& sample);

std::string critical_figure(checks::SampleContext& sample, const FigureOptions& options);
std::string flow_figure(checks::SampleContext& sample, const FigureOptions& options);
std::string stable_figure(checks::SampleContext& sample, const FigureOptions& options);

}  // namespace flowcert::app
