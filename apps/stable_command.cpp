// flowcert stable FILE [--critical ID | --index K] [--weighted] -o OUT.(svg|json|ply|off)
// Planar sites (SVG, JSON, PLY/OFF at z = 0) and 3D sites (JSON, PLY/OFF), weighted or not.
#include "flowcert/algorithms/analysis/site_analysis.h"
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/manifolds/stable_manifold_2.h"
#include "flowcert/algorithms/manifolds/stable_manifold_3.h"
#include "flowcert/apps/commands.h"
#include "flowcert/apps/option_checks.h"
#include "flowcert/apps/output.h"
#include "flowcert/io/mesh_io.h"
#include "flowcert/apps/svg_frame.h"
#include "flowcert/io/point_io.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <map>

#include <algorithm>
#include <iostream>
#include <memory>

namespace flowcert::app {

namespace {

struct StableArguments {
  std::string file, out;
  long critical_id = -1;
  int index = -1;
  bool exact_input = false, weighted = false;
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void write_svg(std::ostream& out, const PointSet& sites, const std::vector<StableManifold2>& manifolds) {
  const PlanarSvgFrame frame(sites);
  auto X = [&](const Rational& x) { return frame.x(x); };
  auto Y = [&](const Rational& y) { return frame.y(y); };
  frame.open(out, "Stable manifolds (flowcert stable; drawn in doubles, computed exactly)");
  const char* palette[] = {"#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f", "#edc948", "#b07aa1", "#ff9da7"};
  for (std::size_t k = 0; k < manifolds.size(); ++k) {
    const char* colour = palette[k % 8];
    out << "<g class=\"stable-manifold\" data-index=\"" << manifolds[k].critical.dimension() << "\">\n";
    for (const auto& t : manifolds[k].triangles)
      out << "<polygon points=\"" << X(t[0][0]) << "," << Y(t[0][1]) << " " << X(t[1][0]) << "," << Y(t[1][1]) << " "
          << X(t[2][0]) << "," << Y(t[2][1]) << "\" fill=\"" << colour << "\" fill-opacity=\"0.55\" stroke=\"" << colour
          << "\" stroke-width=\"0.3\"/>\n";
    for (const auto& s : manifolds[k].segments)
      out << "<line x1=\"" << X(s[0][0]) << "\" y1=\"" << Y(s[0][1]) << "\" x2=\"" << X(s[1][0]) << "\" y2=\""
          << Y(s[1][1]) << "\" stroke=\"" << colour << "\" stroke-width=\"2\"/>\n";
    out << "</g>\n";
  }
  for (std::uint32_t i = 0; i < sites.size(); ++i)
    out << "<circle class=\"site\" cx=\"" << X(sites.exact(SiteId(i), 0)) << "\" cy=\"" << Y(sites.exact(SiteId(i), 1))
        << "\" r=\"2\" fill=\"black\"/>\n";
  out << "</svg>\n";
}

/// The manifolds as one mesh in the plane z = 0 for viewers (ParaView, MeshLab): shared vertices
/// (exact points, written as nearest doubles), triangles of index-2 manifolds and segments of
/// index-1 ones; PLY carries per-face / per-edge `manifold` (position in the output) and `index`.
struct ManifoldMesh {
  std::vector<ExactPoint> vertices;
  std::vector<std::array<int, 5>> faces;  // v0 v1 v2 manifold index
  std::vector<std::array<int, 4>> edges;  // v0 v1 manifold index
};

ManifoldMesh manifold_mesh(const std::vector<StableManifold2>& manifolds) {
  ManifoldMesh mesh;
  std::map<ExactPoint, int> id;
  auto vertex = [&](const ExactPoint& p) {
    const auto [it, fresh] = id.emplace(p, static_cast<int>(mesh.vertices.size()));
    if (fresh) mesh.vertices.push_back(p);
    return it->second;
  };
  for (std::size_t m = 0; m < manifolds.size(); ++m) {
    const int index = manifolds[m].critical.dimension();
    for (const auto& t : manifolds[m].triangles)
      mesh.faces.push_back({vertex(t[0]), vertex(t[1]), vertex(t[2]), static_cast<int>(m), index});
    for (const auto& e : manifolds[m].segments) mesh.edges.push_back({vertex(e[0]), vertex(e[1]), static_cast<int>(m), index});
    for (const auto& p : manifolds[m].points) vertex(p);
  }
  return mesh;
}

/// The mesh as PLY (per-face and per-edge manifold and index) or OFF (segments as 2-vertex
/// faces); vertices are the shortest decimals of the exact vertices' nearest doubles, so that the
/// file reads back through flowcert homology (io/mesh_io.h).
void write_mesh(std::ostream& out, const ManifoldMesh& mesh, bool ply, const std::string& what) {
  if (ply) {
    out << "ply\nformat ascii 1.0\ncomment flowcert stable: " << what << "\n"
        << "element vertex " << mesh.vertices.size() << "\nproperty double x\nproperty double y\nproperty double z\n"
        << "element face " << mesh.faces.size() << "\nproperty list uchar int vertex_indices\nproperty int manifold\n"
        << "property int index\nelement edge " << mesh.edges.size()
        << "\nproperty int vertex1\nproperty int vertex2\nproperty int manifold\nproperty int index\nend_header\n";
  } else {
    out << "OFF\n# flowcert stable: " << what << "; segments as 2-vertex faces\n"
        << mesh.vertices.size() << " " << mesh.faces.size() + mesh.edges.size() << " 0\n";
  }
  topology::write_double_vertices(out, topology::nearest_doubles(mesh.vertices), "flowcert stable");
  for (const auto& f : mesh.faces) {
    out << "3 " << f[0] << " " << f[1] << " " << f[2];
    if (ply) out << " " << f[3] << " " << f[4];
    out << "\n";
  }
  for (const auto& e : mesh.edges) {
    if (ply) out << e[0] << " " << e[1] << " " << e[2] << " " << e[3] << "\n";
    else out << "2 " << e[0] << " " << e[1] << "\n";
  }
}

/// 3D: the top-dimensional pieces as one mesh (cone facets and patch triangles fanned into
/// triangles, segments as edges), per-face manifold and index.
ManifoldMesh manifold_mesh_3(const std::vector<StableManifold3>& manifolds) {
  ManifoldMesh mesh;
  std::map<ExactPoint, int> id;
  auto vertex = [&](const ExactPoint& p) {
    const auto [it, fresh] = id.emplace(p, static_cast<int>(mesh.vertices.size()));
    if (fresh) mesh.vertices.push_back(p);
    return it->second;
  };
  auto fan = [&](const std::vector<ExactPoint>& c, int m, int index) {
    for (std::size_t i = 1; i + 1 < c.size(); ++i) mesh.faces.push_back({vertex(c[0]), vertex(c[i]), vertex(c[i + 1]), m, index});
  };
  for (std::size_t m = 0; m < manifolds.size(); ++m) {
    const int index = manifolds[m].index, mi = static_cast<int>(m);
    for (const StablePiece3& piece : manifolds[m].pieces) {
      if (piece.dimension == 3) {
        for (const auto& f : piece.facets) fan(f, mi, index);
      } else if (piece.dimension == 2) {
        fan(piece.polygon, mi, index);
      } else if (piece.dimension == 1) {
        mesh.edges.push_back({vertex(piece.polygon[0]), vertex(piece.polygon[1]), mi, index});
      } else {
        vertex(piece.polygon[0]);
      }
    }
  }
  return mesh;
}

std::vector<Simplex> choose(const StableArguments& args, const CriticalAnalysis& critical, int default_index) {
  std::vector<Simplex> chosen;
  if (args.critical_id >= 0) {
    if (static_cast<std::size_t>(args.critical_id) >= critical.critical.size())
      throw InputError("--critical " + std::to_string(args.critical_id) + ": there are " +
                       std::to_string(critical.critical.size()) + " critical points (ids as in flowcert critical --list)");
    chosen.push_back(critical.critical[static_cast<std::size_t>(args.critical_id)]);
  } else {
    const int index = args.index < 0 ? default_index : args.index;
    for (const Simplex& s : critical.critical)
      if (s.dimension() == index) chosen.push_back(s);
  }
  return chosen;
}

int run_stable_3(const StableArguments& args, const PointSet& sites) {
  if (affine_rank(sites) < 3) throw InputError(args.file + ": the points do not span R^3");
  if (!ends_with(args.out, ".json") && !ends_with(args.out, ".ply") && !ends_with(args.out, ".off") && args.out != "-")
    throw InputError("-o: in 3D the output must end in .json, .ply or .off (or be '-' for JSON on stdout)");
  if (args.index > 3) throw InputError("--index must be 0, 1, 2 or 3 in R^3");
  SiteAnalysis pipeline(sites);
  const CriticalAnalysis& critical = pipeline.critical();
  if (!critical.general_position())
    std::cerr << "flowcert stable: warning: the sites are not in general position (" << critical.degeneracies.size()
              << " degeneracies; see flowcert critical)\n";
  const std::vector<Simplex> chosen = choose(args, critical, 3);
  const DelaunayComplex& complex = pipeline.complex();
  const Kernel& kernel = pipeline.kernel();
  std::vector<StableManifold3> manifolds;
  for (const Simplex& s : chosen) manifolds.push_back(stable_manifold_3(kernel, complex, s));
  if (ends_with(args.out, ".ply") || ends_with(args.out, ".off")) {
    const ManifoldMesh mesh = manifold_mesh_3(manifolds);
    write_output(args.out, [&](std::ostream& out) { write_mesh(out, mesh, ends_with(args.out, ".ply"), "exact stable manifolds in R^3 (thesis Prop. 2.14)"); });
  } else {
    nlohmann::json doc;
    doc["input"] = args.file;
    doc["dimension"] = 3;
    doc["weighted"] = sites.weighted();
    doc["arithmetic"] = to_string(sites.mode());
    auto point = [](const ExactPoint& p) {
      return nlohmann::json::array({to_exact_string(p[0]), to_exact_string(p[1]), to_exact_string(p[2])});
    };
    auto cycle = [&](const std::vector<ExactPoint>& c) {
      nlohmann::json a = nlohmann::json::array();
      for (const ExactPoint& p : c) a.push_back(point(p));
      return a;
    };
    nlohmann::json list = nlohmann::json::array();
    for (const StableManifold3& sm : manifolds) {
      nlohmann::json j;
      j["critical_simplex"] = nlohmann::json::array();
      for (SiteId v : sm.critical) j["critical_simplex"].push_back(v.value());
      j["index"] = sm.index;
      j["location"] = point(sm.location);
      nlohmann::json pieces = nlohmann::json::array();
      for (const StablePiece3& piece : sm.pieces) {
        nlohmann::json pj{{"dimension", piece.dimension}, {"cell", piece.face[0].value()}};
        if (piece.dimension == 3) {
          if (piece.apex) {
            pj["cone_base"] = cycle(piece.polygon);
            pj["cone_apex"] = point(*piece.apex);
          }
          nlohmann::json facets = nlohmann::json::array();
          for (const auto& f : piece.facets) facets.push_back(cycle(f));
          pj["facets"] = facets;
        } else {
          pj["vertices"] = cycle(piece.polygon);
        }
        pieces.push_back(pj);
      }
      j["pieces"] = pieces;
      j["boundary_drivers"] = nlohmann::json::array();
      for (const Simplex& d : sm.boundary_drivers) {
        nlohmann::json a = nlohmann::json::array();
        for (SiteId v : d) a.push_back(v.value());
        j["boundary_drivers"].push_back(a);
      }
      nlohmann::json degeneracies = nlohmann::json::array();
      for (const Degeneracy& d : sm.degeneracies) {
        nlohmann::json a = nlohmann::json::array();
        for (SiteId v : d.simplex) a.push_back(v.value());
        degeneracies.push_back({{"assumption", to_string(d.assumption)}, {"sites", a}, {"detail", d.detail}});
      }
      j["degeneracies"] = degeneracies;
      j["patch_violations"] = sm.patch_violations;
      list.push_back(j);
    }
    doc["stable_manifolds"] = list;
    write_output(args.out, [&](std::ostream& out) { out << doc.dump(2) << "\n"; });
  }
  if (args.out != "-") {
    std::size_t pieces = 0, events = 0;
    for (const auto& sm : manifolds) {
      pieces += sm.pieces.size();
      events += sm.degeneracies.size();
    }
    std::cout << "flowcert stable: " << manifolds.size() << " stable manifolds (" << pieces << " exact pieces, " << events
              << " general-position events) of " << args.file << " -> " << args.out << "\n";
  }
  return 0;
}

int run_stable(const StableArguments& args) {
  PointReadOptions options;
  options.weighted = args.weighted;
  options.mode = args.exact_input ? ArithmeticMode::ExactRational : ArithmeticMode::DoubleInput;
  const PointReadResult input = read_points(args.file, options);
  const PointSet& sites = input.sites;
  if (sites.dimension() == 3) return run_stable_3(args, sites);
  if (affine_rank(sites) < 2) throw InputError(args.file + ": the points do not span the plane");
  if (!ends_with(args.out, ".svg") && !ends_with(args.out, ".json") && !ends_with(args.out, ".ply") &&
      !ends_with(args.out, ".off") && args.out != "-")
    throw InputError("-o: the output must end in .svg, .json, .ply or .off (or be '-' for JSON on stdout)");
  if (args.index > 2) throw InputError("--index must be 0, 1 or 2 in the plane");
  SiteAnalysis pipeline(sites);
  const CriticalAnalysis& critical = pipeline.critical();
  if (!critical.general_position())
    std::cerr << "flowcert stable: warning: the sites are not in general position (" << critical.degeneracies.size()
              << " degeneracies; see flowcert critical)\n";
  const std::vector<Simplex> chosen = choose(args, critical, 2);
  const DelaunayComplex& complex = pipeline.complex();
  const Kernel& kernel = pipeline.kernel();
  std::vector<StableManifold2> manifolds;
  for (const Simplex& s : chosen) manifolds.push_back(stable_manifold_2(kernel, complex, s));
  if (ends_with(args.out, ".svg")) {
    write_output(args.out, [&](std::ostream& out) { write_svg(out, sites, manifolds); });
  } else if (ends_with(args.out, ".ply") || ends_with(args.out, ".off")) {
    const ManifoldMesh mesh = manifold_mesh(manifolds);
    write_output(args.out, [&](std::ostream& out) { write_mesh(out, mesh, ends_with(args.out, ".ply"), "exact stable manifolds (thesis Prop. 2.14), z = 0"); });
  } else {
    nlohmann::json doc;
    doc["input"] = args.file;
    doc["arithmetic"] = to_string(sites.mode());
    auto point = [](const ExactPoint& p) { return nlohmann::json::array({to_exact_string(p[0]), to_exact_string(p[1])}); };
    nlohmann::json list = nlohmann::json::array();
    for (const StableManifold2& sm : manifolds) {
      nlohmann::json j;
      j["critical_simplex"] = nlohmann::json::array();
      for (SiteId v : sm.critical) j["critical_simplex"].push_back(v.value());
      j["index"] = sm.critical.dimension();
      j["triangles"] = nlohmann::json::array();
      for (const auto& t : sm.triangles) j["triangles"].push_back(nlohmann::json::array({point(t[0]), point(t[1]), point(t[2])}));
      j["segments"] = nlohmann::json::array();
      for (const auto& s : sm.segments) j["segments"].push_back(nlohmann::json::array({point(s[0]), point(s[1])}));
      j["points"] = nlohmann::json::array();
      for (const auto& p : sm.points) j["points"].push_back(point(p));
      j["degeneracies"] = sm.degeneracies;
      list.push_back(j);
    }
    doc["stable_manifolds"] = list;
    write_output(args.out, [&](std::ostream& out) { out << doc.dump(2) << "\n"; });
  }
  if (args.out != "-") {
    std::size_t triangles = 0;
    for (const auto& sm : manifolds) triangles += sm.triangles.size();
    std::cout << "flowcert stable: " << manifolds.size() << " stable manifolds (" << triangles
              << " exact triangles) of " << args.file << " -> " << args.out << "\n";
  }
  return 0;
}

}  // namespace

Command register_stable(CLI::App& app) {
  auto args = std::make_shared<StableArguments>();
  CLI::App* sub = app.add_subcommand("stable", "Stable manifolds by Inflow (planar and 3D sites, weighted or not), exact");
  sub->add_option("FILE", args->file, "planar or 3D sites (the format of flowcert critical)")->required();
  auto* id = sub->add_option("--critical", args->critical_id, "one critical point, by its position in flowcert critical --list")
                 ->check(within(0L, kMaxCriticalId));
  sub->add_option("--index", args->index, "all critical points of this index (default: the maxima, 2 in the plane, 3 in R^3)")->excludes(id)->check(within(0, 3));
  sub->add_flag("--weighted", args->weighted, "last column is the weight (power distance ‖x − p‖² − w)");
  sub->add_flag("--exact-input", args->exact_input, "read the sites as exact rationals");
  add_output_option(sub, "-o,--output", args->out, "OUT.svg (picture), OUT.json (exact coordinates), OUT.ply / OUT.off (mesh for viewers; z = 0 in the plane); '-' = JSON on stdout")
      ->required();
  return [args] { return run_stable(*args); };
}

}  // namespace flowcert::app
