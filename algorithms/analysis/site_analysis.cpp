#include "flowcert/algorithms/analysis/site_analysis.h"

#include <utility>

namespace flowcert {

SiteAnalysis::SiteAnalysis(PointSet sites, CriticalOptions options)
    : sites_(std::move(sites)), options_(options) {}

const Kernel& SiteAnalysis::kernel() {
  if (!kernel_) kernel_ = std::make_unique<Kernel>(sites_);
  return *kernel_;
}

const DelaunayComplex& SiteAnalysis::complex() {
  if (!complex_) complex_ = std::make_unique<DelaunayComplex>(sites_);
  return *complex_;
}

const CriticalAnalysis& SiteAnalysis::critical() {
  if (!critical_) {
    if (sites_.dimension() != 2 && sites_.dimension() != 3)
      throw std::invalid_argument("find_critical_points: dimension " + std::to_string(sites_.dimension()) +
                                  " is not supported (2 or 3)");
    critical_ = find_critical_points(sites_, complex(), options_);
  }
  return *critical_;
}

}  // namespace flowcert
