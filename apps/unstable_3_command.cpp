// flowcert unstable FILE(3D) [--critical ID | --index K] -o OUT.(json|ply|off): Outflow's exact
// unstable manifolds (thesis Prop. 2.19); weighted sites by the sweep of unstable_weighted_3.h. JSON carries exact rational coordinates (directions for
// unbounded pieces); PLY/OFF are for viewers: doubles, unbounded pieces cut at a display radius,
// per-face `manifold` (position in the output) and `index` in PLY.
#include "flowcert/algorithms/analysis/site_analysis.h"
#include "flowcert/apps/unstable_3_command.h"

#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/geometry/exact_convex.h"
#include "flowcert/algorithms/manifolds/unstable_manifold_3.h"
#include "flowcert/algorithms/manifolds/unstable_weighted_3.h"
#include "flowcert/apps/output.h"
#include "flowcert/io/mesh_io.h"
#include "flowcert/io/point_io.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <set>

namespace flowcert::app {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

nlohmann::json exact_json(const ExactPoint& p) {
  nlohmann::json a = nlohmann::json::array();
  for (const Rational& x : p) a.push_back(to_exact_string(x));
  return a;
}

nlohmann::json sites_json(const Simplex& s) {
  nlohmann::json a = nlohmann::json::array();
  for (SiteId v : s) a.push_back(v.value());
  return a;
}

nlohmann::json hom_json(const HomPoint& p) {
  return p.finite ? nlohmann::json{{"point", exact_json(p.x)}} : nlohmann::json{{"direction", exact_json(p.x)}};
}

nlohmann::json manifold_json(const UnstableManifold3& um) {
  nlohmann::json j{{"critical_simplex", sites_json(um.critical)}, {"index", um.index}, {"location", exact_json(um.location)}};
  auto polygons = [](const std::vector<UnstablePolygon>& list) {
    nlohmann::json a = nlohmann::json::array();
    for (const UnstablePolygon& p : list) {
      nlohmann::json v = nlohmann::json::array();
      for (const HomPoint& q : p.vertices) v.push_back(hom_json(q));
      a.push_back({{"voronoi_facet_of", sites_json(p.face)}, {"vertices", v}});
    }
    return a;
  };
  if (um.index == 0) j["voronoi_cell_facets"] = polygons(um.cell_facets);
  j["polygons"] = polygons(um.polygons);
  j["segments"] = nlohmann::json::array();
  for (const UnstableSegment& s : um.segments)
    j["segments"].push_back({{"voronoi_edge_of", sites_json(s.face)}, {"from", hom_json(s.a)}, {"to", hom_json(s.b)}});
  j["flow_lines"] = nlohmann::json::array();
  for (const UnstableBranch& b : um.flow_lines) {
    nlohmann::json line{{"polyline", nlohmann::json::array()}};
    for (const ExactPoint& p : b.points) line["polyline"].push_back(exact_json(p));
    if (b.ray) line["ray_direction"] = exact_json(*b.ray);
    if (b.line.end == FlowEnd::CriticalPoint) line["ends_at"] = sites_json(b.line.critical);
    else line["ends_at"] = b.line.end == FlowEnd::Infinity ? "infinity" : "piece limit";
    j["flow_lines"].push_back(line);
  }
  j["contains_critical"] = nlohmann::json::array();
  for (const Simplex& s : um.contains) j["contains_critical"].push_back(sites_json(s));
  j["contains_infinity"] = um.contains_infinity;
  j["events"] = nlohmann::json::array();
  for (const Degeneracy& d : um.events) {
    nlohmann::json sites = nlohmann::json::array();
    for (SiteId s : d.simplex) sites.push_back(s.value());
    j["events"].push_back({{"assumption", to_string(d.assumption)}, {"sites", sites}, {"detail", d.detail}});
  }
  if (um.piece_limit) j["incomplete"] = "Outflow work limit reached";
  return j;
}

struct Mesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::pair<std::vector<int>, std::array<int, 2>>> faces;  // polygon, (manifold, index)
  std::vector<std::array<int, 4>> edges;
};

void add_manifold(Mesh& mesh, const UnstableManifold3& um, int m, double radius) {
  auto vertex = [&](const std::array<double, 3>& p) {
    mesh.vertices.push_back(p);
    return static_cast<int>(mesh.vertices.size() - 1);
  };
  auto approx = [](const ExactPoint& p) { return std::array<double, 3>{nearest_double(p[0]), nearest_double(p[1]), nearest_double(p[2])}; };
  // a direction after/before a finite vertex becomes that vertex + radius·(unit direction)
  auto display = [&](const std::vector<HomPoint>& v) {
    std::vector<int> ids;
    const std::size_t k = v.size();
    for (std::size_t i = 0; i < k; ++i) {
      if (v[i].finite) {
        ids.push_back(vertex(approx(v[i].x)));
        continue;
      }
      const HomPoint& prev = v[(i + k - 1) % k];
      const HomPoint& next = v[(i + 1) % k];
      const HomPoint& anchor = prev.finite ? prev : next;
      if (!anchor.finite) continue;
      const std::array<double, 3> a = approx(anchor.x), d = approx(v[i].x);
      const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      ids.push_back(vertex({a[0] + radius * d[0] / n, a[1] + radius * d[1] / n, a[2] + radius * d[2] / n}));
    }
    return ids;
  };
  for (const auto* list : {&um.cell_facets, &um.polygons})
    for (const UnstablePolygon& p : *list) {
      std::vector<int> ids = display(p.vertices);
      if (ids.size() >= 3) mesh.faces.push_back({ids, {m, um.index}});
    }
  for (const UnstableSegment& s : um.segments) {
    const std::vector<int> ids = display({s.a, s.b});
    if (ids.size() == 2) mesh.edges.push_back({ids[0], ids[1], m, um.index});
  }
  for (const UnstableBranch& b : um.flow_lines) {
    std::vector<HomPoint> pts;
    for (const ExactPoint& p : b.points) pts.push_back({p, true});
    if (b.ray) pts.push_back({*b.ray, false});
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const std::vector<int> ids = display({pts[i], pts[i + 1]});
      if (ids.size() == 2) mesh.edges.push_back({ids[0], ids[1], m, um.index});
    }
  }
  if (um.index == 3) vertex(approx(um.location));
}

nlohmann::json weighted_manifold_json(const WeightedUnstableManifold3& um) {
  nlohmann::json j{{"critical_simplex", sites_json(um.critical)}, {"index", um.index}, {"location", exact_json(um.location)}};
  j["pieces"] = nlohmann::json::array();
  for (const WeightedUnstablePiece& p : um.pieces) {
    nlohmann::json points = nlohmann::json::array();
    for (const ExactPoint& x : p.points) points.push_back(exact_json(x));
    j["pieces"].push_back({{"power_face_of", sites_json(p.face)}, {"convex_hull_of", points}});
  }
  j["leaves_box"] = um.unbounded;
  j["events"] = um.degeneracies;
  if (um.work_limit) j["incomplete"] = "Outflow work limit reached";
  return j;
}

/// The boundary polygons of conv(points) in R³ (exact supporting planes over all triples; for the
/// small pieces of the weighted sweep), each in cyclic order; a planar set gives itself.
std::vector<std::vector<ExactPoint>> hull_faces(const std::vector<ExactPoint>& points) {
  if (affine_dimension(points) <= 2) return {planar_extreme_points(points)};
  std::set<std::vector<std::size_t>> seen;
  std::vector<std::vector<ExactPoint>> faces;
  const std::size_t m = points.size();
  auto sub = [](const ExactPoint& a, const ExactPoint& b) { return ExactPoint{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j)
      for (std::size_t k = j + 1; k < m; ++k) {
        const ExactPoint u = sub(points[j], points[i]), v = sub(points[k], points[i]);
        const ExactPoint n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        if (sgn(n[0]) == 0 && sgn(n[1]) == 0 && sgn(n[2]) == 0) continue;
        int side = 0;
        bool supporting = true;
        std::vector<std::size_t> on;
        for (std::size_t l = 0; l < m && supporting; ++l) {
          const ExactPoint w = sub(points[l], points[i]);
          const int s = sgn(n[0] * w[0] + n[1] * w[1] + n[2] * w[2]);
          if (s == 0) on.push_back(l);
          else if (side == 0) side = s;
          else if (s != side) supporting = false;
        }
        if (!supporting || !seen.insert(on).second) continue;
        std::vector<ExactPoint> face;
        for (std::size_t l : on) face.push_back(points[l]);
        faces.push_back(planar_extreme_points(face));
      }
  return faces;
}

void add_weighted_manifold(Mesh& mesh, const WeightedUnstableManifold3& um, int m) {
  auto vertex = [&](const ExactPoint& p) {
    mesh.vertices.push_back({nearest_double(p[0]), nearest_double(p[1]), nearest_double(p[2])});
    return static_cast<int>(mesh.vertices.size() - 1);
  };
  for (const WeightedUnstablePiece& piece : um.pieces)
    for (const std::vector<ExactPoint>& face : hull_faces(piece.points)) {
      std::vector<int> ids;
      for (const ExactPoint& x : face) ids.push_back(vertex(x));
      if (ids.size() >= 3) mesh.faces.push_back({ids, {m, um.index}});
      else if (ids.size() == 2) mesh.edges.push_back({ids[0], ids[1], m, um.index});
    }
  if (um.index == 3) vertex(um.location);
}

void write_mesh(std::ostream& out, const Mesh& mesh, bool ply) {
  if (ply) {
    out << "ply\nformat ascii 1.0\ncomment flowcert unstable: exact unstable manifolds (thesis Prop. 2.19) as doubles; "
           "unbounded pieces cut for display\n"
        << "element vertex " << mesh.vertices.size() << "\nproperty double x\nproperty double y\nproperty double z\n"
        << "element face " << mesh.faces.size() << "\nproperty list uchar int vertex_indices\nproperty int manifold\n"
        << "property int index\nelement edge " << mesh.edges.size()
        << "\nproperty int vertex1\nproperty int vertex2\nproperty int manifold\nproperty int index\nend_header\n";
  } else {
    out << "OFF\n# flowcert unstable: exact unstable manifolds (thesis Prop. 2.19) as doubles; segments as 2-vertex faces; "
           "unbounded pieces cut for display\n"
        << mesh.vertices.size() << " " << mesh.faces.size() + mesh.edges.size() << " 0\n";
  }
  // a vertex per face and piece: equal ones merge when read back, as they should
  topology::write_double_vertices(out, mesh.vertices, "flowcert unstable", false);
  for (const auto& [ids, tag] : mesh.faces) {
    out << ids.size();
    for (int id : ids) out << " " << id;
    if (ply) out << " " << tag[0] << " " << tag[1];
    out << "\n";
  }
  for (const auto& e : mesh.edges) {
    if (ply) out << e[0] << " " << e[1] << " " << e[2] << " " << e[3] << "\n";
    else out << "2 " << e[0] << " " << e[1] << "\n";
  }
}

/// The output both kinds of sites share: the mesh, or the JSON document (`doc` with its
/// manifolds filled in), and the summary line.
int finish_output(const PointSet& sites, const std::string& file, const std::string& out, const Mesh* mesh, nlohmann::json doc,
                  std::size_t count, const std::string& kind) {
  if (mesh) {
    write_output(out, [&](std::ostream& os) { write_mesh(os, *mesh, ends_with(out, ".ply")); });
  } else {
    doc["input"] = file;
    doc["arithmetic"] = to_string(sites.mode());
    doc["dimension"] = 3;
    write_output(out, [&](std::ostream& os) { os << doc.dump(2) << "\n"; });
  }
  if (out != "-") std::cout << "flowcert unstable: " << count << " unstable manifolds of " << kind << file << " -> " << out << "\n";
  return 0;
}

/// Weighted sites: the exact sweep of algorithms/manifolds/unstable_weighted_3.h; the box it cuts at is
/// stated in the JSON, and the mesh shows each piece's hull.
int write_weighted(const PointSet& sites, const std::string& file, const std::string& out, bool mesh,
                   const DelaunayComplex& complex, const Kernel& kernel, const std::vector<Simplex>& chosen) {
  WeightedOutflow3 outflow(kernel, complex);
  std::vector<WeightedUnstableManifold3> manifolds;
  for (const Simplex& s : chosen) manifolds.push_back(outflow.manifold(s));
  Mesh m;
  nlohmann::json doc;
  if (mesh) {
    for (std::size_t i = 0; i < manifolds.size(); ++i) add_weighted_manifold(m, manifolds[i], static_cast<int>(i));
  } else {
    doc["weighted"] = true;
    doc["box"] = {{"lo", nlohmann::json::array()}, {"hi", nlohmann::json::array()}};
    for (std::size_t a = 0; a < 3; ++a) {
      doc["box"]["lo"].push_back(to_exact_string(outflow.box_lo()[a]));
      doc["box"]["hi"].push_back(to_exact_string(outflow.box_hi()[a]));
    }
    doc["unstable_manifolds"] = nlohmann::json::array();
    for (const WeightedUnstableManifold3& um : manifolds) doc["unstable_manifolds"].push_back(weighted_manifold_json(um));
  }
  return finish_output(sites, file, out, mesh ? &m : nullptr, std::move(doc), manifolds.size(), "weighted ");
}

}  // namespace

int run_unstable_3(const PointSet& sites, const std::string& file, const std::string& out, long critical_id, int index) {
  const bool mesh = ends_with(out, ".ply") || ends_with(out, ".off");
  if (!mesh && !ends_with(out, ".json") && out != "-")
    throw InputError("-o: for 3D sites the output must end in .json, .ply or .off (or be '-' for JSON on stdout)");
  if (affine_rank(sites) < 3) throw InputError(file + ": the points do not span R^3");
  if (index > 3) throw InputError("--index must be 0, 1, 2 or 3 in R^3");
  SiteAnalysis pipeline(sites);
  const CriticalAnalysis& critical = pipeline.critical();
  if (!critical.general_position())
    std::cerr << "flowcert unstable: warning: the sites are not in general position (" << critical.degeneracies.size()
              << " degeneracies; see flowcert critical)\n";
  std::vector<Simplex> chosen;
  if (critical_id >= 0) {
    if (static_cast<std::size_t>(critical_id) >= critical.critical.size())
      throw InputError("--critical " + std::to_string(critical_id) + ": there are " + std::to_string(critical.critical.size()) +
                       " critical points (ids as in flowcert critical --list)");
    chosen.push_back(critical.critical[static_cast<std::size_t>(critical_id)]);
  } else {
    const int k = index < 0 ? 1 : index;
    for (const Simplex& s : critical.critical)
      if (s.dimension() == k) chosen.push_back(s);
  }
  const DelaunayComplex& complex = pipeline.complex();
  const Kernel& kernel = pipeline.kernel();
  if (sites.weighted()) return write_weighted(sites, file, out, mesh, complex, kernel, chosen);
  VoronoiGeometry3 geometry(kernel, complex);
  std::vector<UnstableManifold3> manifolds;
  for (const Simplex& s : chosen) manifolds.push_back(unstable_manifold_3(geometry, s, critical.critical));
  if (mesh) {
    // display radius: twice the sites' bounding-box diagonal
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (std::uint32_t i = 0; i < sites.size(); ++i)
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], sites.approx(SiteId(i), a));
        hi[a] = std::max(hi[a], sites.approx(SiteId(i), a));
      }
    const double radius =
        2 * std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
    Mesh m;
    for (std::size_t i = 0; i < manifolds.size(); ++i) add_manifold(m, manifolds[i], static_cast<int>(i), radius);
    return finish_output(sites, file, out, &m, nlohmann::json(), manifolds.size(), "");
  }
  nlohmann::json doc;
  doc["unstable_manifolds"] = nlohmann::json::array();
  for (const UnstableManifold3& um : manifolds) doc["unstable_manifolds"].push_back(manifold_json(um));
  return finish_output(sites, file, out, nullptr, std::move(doc), manifolds.size(), "");
}

}  // namespace flowcert::app
