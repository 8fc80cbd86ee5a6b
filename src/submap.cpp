// SPDX-License-Identifier: GPL-3.0-or-later
// submap: the command-line mesher. WKT (POLYGON, or CURVEPOLYGON with circular arcs) in; OFF,
// OBJ, PLY or legacy VTK out; SVG and JSON beside.
// Usage and exit codes: doc/cli.md.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Submap_2.h>
#include <CGAL/Submap_2/IO/read_WKT.h>
#include <CGAL/Submap_2/IO/read_curve_WKT.h>
#include <CGAL/Submap_2/IO/write_SVG.h>
#include <CGAL/Submap_2/IO/write_VTK.h>
#include <CGAL/Submap_2/IO/write_report.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OBJ.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/boost/graph/IO/PLY.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace S2 = CGAL::Submap_2;

const char* usage =
  "usage: submap INPUT.wkt --size H --output OUT.{off,obj,ply,vtk} [--report R.json] [--svg P.svg]\n"
  "              [--classifier optimal|angle|restricted] [--embedding auto|holes|o-grid] [--eps DEG]\n"
  "              [--vertex-type N=END|SIDE|CORNER|REVERSAL]...\n"
  "              [--intervals N=COUNT]... [--no-templates] [--no-smooth] [--smoothing-iterations N]\n"
  "              [--corner-attempts N] [--quiet]\n"
  "  N is a vertex index of the outer ring as written in the input (0-based), or RING:INDEX.\n"
  "  exit 0: mesh written; 2: bad input or usage; 3: valid input that cannot be submapped.\n";

struct Usage_error : S2::Invalid_input { using S2::Invalid_input::Invalid_input; };

struct Options
{
  std::string input, output, report, svg;
  bool quiet = false;
  S2::Submap_parameters parameters;
};

double parse_number(const std::string& flag, const std::string& text)
{
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if(text.empty() || *end != '\0') throw Usage_error(flag + " needs a number, got '" + text + "'");
  return x;
}

int parse_count(const std::string& flag, const std::string& text, int min)
{
  const double x = parse_number(flag, text);
  if(x != std::floor(x) || x < min || x > 1e9)
    throw Usage_error(flag + " needs a whole number of at least " + std::to_string(min) + ", got '" + text + "'");
  return static_cast<int>(x);
}

S2::Loop_index parse_index(const std::string& flag, const std::string& text)
{
  const auto colon = text.find(':');
  const std::string ring = colon == std::string::npos ? "0" : text.substr(0, colon);
  const std::string index = colon == std::string::npos ? text : text.substr(colon + 1);
  for(const std::string& s : {ring, index})
    if(s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
      throw Usage_error(flag + ": '" + text + "' is not a vertex index (N or RING:N)");
  return {std::stoul(ring), std::stoul(index)};
}

std::string extension(const std::string& path)
{
  const auto dot = path.find_last_of('.');
  std::string e = dot == std::string::npos ? "" : path.substr(dot + 1);
  for(char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

Options parse(int argc, char** argv)
{
  Options o;
  bool size_given = false;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if(i + 1 >= argc) throw Usage_error(a + " needs a value");
      return argv[++i];
    };
    if(a == "--help" || a == "-h") { std::cout << usage; std::exit(0); }
    else if(a == "--size") { o.parameters.size = parse_number(a, value()); size_given = true; }
    else if(a == "--output" || a == "-o") o.output = value();
    else if(a == "--report") o.report = value();
    else if(a == "--svg") o.svg = value();
    else if(a == "--eps") o.parameters.eps_deg = parse_number(a, value());
    else if(a == "--no-smooth") o.parameters.smooth = false;
    else if(a == "--no-templates") o.parameters.use_templates = false;
    else if(a == "--smoothing-iterations") o.parameters.smoothing_iterations = parse_count(a, value(), 0);
    else if(a == "--corner-attempts") o.parameters.corner_attempts = parse_count(a, value(), 1);
    else if(a == "--quiet" || a == "-q") o.quiet = true;
    else if(a == "--classifier") {
      const std::string c = value();
      if(c == "optimal") o.parameters.classifier = S2::Corner_classifier::OPTIMAL;
      else if(c == "angle") o.parameters.classifier = S2::Corner_classifier::ANGLE;
      else if(c == "restricted") o.parameters.classifier = S2::Corner_classifier::RESTRICTED;
      else throw Usage_error("--classifier must be optimal, angle or restricted, got '" + c + "'");
    } else if(a == "--embedding") {
      const std::string c = value();
      if(c == "auto") o.parameters.embedding = S2::Embedding_choice::AUTOMATIC;
      else if(c == "holes") o.parameters.embedding = S2::Embedding_choice::LOGICAL_HOLES;
      else if(c == "o-grid") o.parameters.embedding = S2::Embedding_choice::O_GRID;
      else throw Usage_error("--embedding must be auto, holes or o-grid, got '" + c + "'");
    } else if(a == "--vertex-type" || a == "--intervals") {
      const std::string v = value();
      const auto eq = v.find('=');
      if(eq == std::string::npos) throw Usage_error(a + " takes N=VALUE, got '" + v + "'");
      const auto where = parse_index(a, v.substr(0, eq));
      if(a == "--vertex-type") {
        const auto t = S2::parse_vertex_type(v.substr(eq + 1));
        if(!t) throw Usage_error("--vertex-type: '" + v.substr(eq + 1) + "' is not END, SIDE, CORNER or REVERSAL");
        o.parameters.fixed_types[where] = *t;
      } else {
        o.parameters.fixed_intervals[where] = parse_count(a, v.substr(eq + 1), 1);
      }
    } else if(!a.empty() && a[0] == '-') throw Usage_error("unknown option " + a);
    else if(o.input.empty()) o.input = a;
    else throw Usage_error("more than one input file: '" + o.input + "' and '" + a + "'");
  }
  if(o.input.empty()) throw Usage_error("no input file");
  if(!size_given) throw Usage_error("--size is required");
  if(o.output.empty()) throw Usage_error("--output is required");
  const std::string e = extension(o.output);
  if(e != "off" && e != "obj" && e != "ply" && e != "vtk")
    throw Usage_error("--output must end in .off, .obj, .ply or .vtk, got '" + o.output + "'");
  return o;
}

double since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Reports a failed run: the message on stderr, the error report, and no mesh or picture left
// behind (the outputs were opened, hence created, before meshing).
int fail(const Options& o, const std::string& message, int code)
{
  std::cerr << "error: " << message << "\n";
  for(const std::string& path : {o.output, o.svg})
    if(!path.empty()) std::remove(path.c_str());
  if(!o.report.empty()) {
    std::ofstream out(o.report);
    out << "{\n  \"status\": \"error\",\n  \"exit_code\": " << code << ",\n  \"error\": " << S2::IO::json_string(message) << "\n}\n";
  }
  return code;
}

} // namespace

int main(int argc, char** argv)
{
  Options o;
  try {
    o = parse(argc, argv);
  } catch(const S2::Submap_error& e) {
    std::cerr << "error: " << e.what() << "\n" << usage;
    return 2;
  }
  try {
    // Open every output first, so an unwritable path fails before the meshing work.
    const auto open = [](const std::string& path) {
      auto out = std::make_unique<std::ofstream>();
      if(!path.empty()) {
        out->open(path);
        if(!*out) throw S2::Invalid_input("cannot write '" + path + "'");
      }
      return out;
    };
    const auto mesh_out = open(o.output), svg_out = open(o.svg), report_out = open(o.report);

    std::vector<std::pair<std::string, double>> io_seconds;
    auto start = std::chrono::steady_clock::now();
    // CURVEPOLYGON (arcs) or POLYGON, by the first word of the text.
    const std::string text = S2::internal::read_text_file(o.input);
    std::string keyword;
    for(char c : text.substr(text.find_first_not_of(" \t\r\n") == std::string::npos ? 0 : text.find_first_not_of(" \t\r\n"), 12))
      keyword += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    const bool curved = keyword.rfind("CURVEPOLYGON", 0) == 0;
    CGAL::Polygon_with_holes_2<K> polygon;
    S2::Curve_polygon_2<K> curve_polygon;
    if(curved) S2::IO::read_curve_polygon_WKT_text(text, curve_polygon);
    else S2::IO::read_polygon_WKT_text(text, polygon);
    io_seconds.emplace_back("read", since(start));

    const auto r = curved ? S2::submap_2(curve_polygon, o.parameters) : S2::submap_2(polygon, o.parameters);
    for(const auto& w : r.warnings) std::cerr << "warning: " << w << "\n";

    start = std::chrono::steady_clock::now();
    CGAL::Surface_mesh<K::Point_3> sm;
    S2::build_surface_mesh(r.mesh, r.boundary, sm);
    io_seconds.emplace_back("surface_mesh", since(start));

    start = std::chrono::steady_clock::now();
    const std::string e = extension(o.output);
    const auto precision = CGAL::parameters::stream_precision(17);
    const bool ok = e == "vtk" ? S2::IO::write_VTK_legacy(*mesh_out, sm)
                  : e == "obj" ? CGAL::IO::write_OBJ(*mesh_out, sm, precision)
                  : e == "ply" ? CGAL::IO::write_PLY(*mesh_out, sm, precision)
                               : CGAL::IO::write_OFF(*mesh_out, sm, precision);
    if(!ok || !mesh_out->flush()) throw S2::Invalid_input("cannot write '" + o.output + "'");
    if(!o.svg.empty()) {
      const std::string title = o.input.substr(o.input.find_last_of('/') + 1);
      if(!S2::IO::write_SVG(*svg_out, r.boundary, r.mesh, title) || !svg_out->flush())
        throw S2::Invalid_input("cannot write '" + o.svg + "'");
    }
    io_seconds.emplace_back("write", since(start));
    if(!o.report.empty()) {
      S2::IO::write_report_JSON(*report_out, r, o.parameters, io_seconds);
      if(!report_out->flush()) throw S2::Invalid_input("cannot write '" + o.report + "'");
    }
    if(!o.quiet) {
      int count[4] = {0, 0, 0, 0};
      for(const auto& v : r.boundary.vertices) ++count[v.type + 2];
      std::printf("%s: %zu vertices (END %d, SIDE %d, CORNER %d, REVERSAL %d), max angle deviation %.2f deg\n",
                  o.input.c_str(), r.boundary.vertices.size(), count[3], count[2], count[1], count[0], r.corners.max_deviation_deg);
      std::printf("  %zu sides, %d boundary intervals, %zu nodes, %zu quads, scaled Jacobian min %.3f mean %.3f\n",
                  r.number_of_sides, r.intervals.total_intervals, r.mesh.number_of_nodes(), r.mesh.number_of_quads(),
                  r.quality.min, r.quality.mean);
      if(r.boundary.embedding == S2::Map_embedding::O_GRID)
        std::printf("  O-grid, %d intervals around hole %zu%s\n", r.boundary.period, r.boundary.o_grid_hole,
                    r.corners.alternative.empty() ? "" : (" (other embedding: " + r.corners.alternative + ")").c_str());
      std::printf("  meshed in %.3f s; wrote %s\n", r.meshing_seconds(), o.output.c_str());
    }
    return 0;
  } catch(const S2::Submap_error& e) {
    return fail(o, e.what(), e.exit_code());
  } catch(const std::bad_alloc&) {
    return fail(o, "out of memory; use a larger --size", 3);
  } catch(const std::exception& e) {
    return fail(o, std::string("internal error: ") + e.what(), 1);
  }
}
