// SPDX-License-Identifier: GPL-3.0-or-later
// submap: the command-line mesher. WKT (POLYGON, CURVEPOLYGON with circular arcs, or a collection
// of them: a model) or a DXF drawing in; OFF, OBJ, PLY, legacy VTK, Gmsh MSH or Exodus II out;
// SVG and JSON beside.
// Usage and exit codes: doc/cli.md.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Submap_2.h>
#include <CGAL/Submap_2/IO/read_DXF.h>
#include <CGAL/Submap_2/IO/read_curve_WKT.h>
#include <CGAL/Submap_2/IO/write_Exodus.h>
#include <CGAL/Submap_2/IO/write_MSH.h>
#include <CGAL/Submap_2/IO/write_model_report.h>
#include <CGAL/Submap_2/IO/write_OBJ.h>
#include <CGAL/Submap_2/IO/write_OFF.h>
#include <CGAL/Submap_2/IO/write_PLY.h>
#include <CGAL/Submap_2/IO/write_SVG.h>
#include <CGAL/Submap_2/IO/write_VTK.h>
#include <CGAL/Submap_2/IO/write_report.h>
#include <CGAL/Submap_2/sweep_mesh.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OBJ.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/boost/graph/IO/PLY.h>

#include "output_files.h"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace S2 = CGAL::Submap_2;

const char* usage =
  "usage: submap INPUT.{wkt,dxf} --size H --output OUT.{off,obj,ply,vtk,vtu,msh,exo} [--binary] [--report R.json] [--svg P.svg]\n"
  "              [--classifier optimal|angle|restricted] [--embedding auto|holes|o-grid] [--eps DEG]\n"
  "              [--vertex-type N=END|SIDE|CORNER|REVERSAL]...\n"
  "              [--intervals N=COUNT]... [--no-templates] [--no-smooth] [--smoothing-iterations N]\n"
  "              [--corner-attempts N] [--composite-tolerance D] [--time-limit SECONDS]\n"
  "              [--memory-limit BYTES[K|M|G]] [--threads N] [--keep-going] [--quiet]\n"
  "              [--extrude H | --revolve x|y DEG] [--layers N]   (hexahedra, to .msh, .vtk, .vtu or .exo)\n"
  "  N is a vertex index of the outer ring as written in the input (0-based), or RING:INDEX.\n"
  "  exit 0: mesh written; 2: bad input or usage; 3: valid input that cannot be submapped.\n";

struct Usage_error : S2::Invalid_input { using S2::Invalid_input::Invalid_input; };

struct Options
{
  std::string input, output, report, svg;
  bool quiet = false;
  bool binary = false; // a binary .msh or legacy .vtk
  // A sweep of the quads into hexahedra: along z by `height`, or by `angle` degrees about an
  // axis, in `layers` layers (0: from the size).
  enum class Sweep { NONE, EXTRUDE, REVOLVE } sweep = Sweep::NONE;
  double height = 0, angle = 0;
  S2::Revolve_axis axis = S2::Revolve_axis::Y;
  int layers = 0;
  // What the flags set, over the defaults of the named parameters' table; handed to the
  // library as named parameters by as_named_parameters().
  S2::internal::Options parameters;
};

// Every named parameter of the table, with the value the flags gave it.
auto as_named_parameters(const S2::internal::Options& o)
{
#define SUBMAP_CLI_CHAIN(owner, name, type, value, doc) .name(o.name)
  return S2::parameters::default_values() CGAL_SUBMAP_2_NAMED_PARAMETERS(SUBMAP_CLI_CHAIN);
#undef SUBMAP_CLI_CHAIN
}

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

// BYTES, or a number with K, M or G (powers of 1024), as in --memory-limit 4G.
double parse_bytes(const std::string& flag, const std::string& text)
{
  const char unit = text.empty() ? '\0' : static_cast<char>(std::toupper(static_cast<unsigned char>(text.back())));
  const double scale = unit == 'K' ? 1024.0 : unit == 'M' ? 1048576.0 : unit == 'G' ? 1073741824.0 : 1.0;
  const double x = parse_number(flag, scale > 1 ? text.substr(0, text.size() - 1) : text) * scale;
  if(!(x > 0) || !std::isfinite(x)) throw Usage_error(flag + " needs a positive amount of memory (as 512M or 4G), got '" + text + "'");
  return x;
}

S2::Loop_index parse_index(const std::string& flag, const std::string& text)
{
  const auto colon = text.find(':');
  const std::string ring = colon == std::string::npos ? "0" : text.substr(0, colon);
  const std::string index = colon == std::string::npos ? text : text.substr(colon + 1);
  std::size_t values[2];
  for(int k = 0; k < 2; ++k) {
    const std::string& s = k == 0 ? ring : index;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), values[k]);
    if(s.empty() || r.ptr != s.data() + s.size() || s.find_first_not_of("0123456789") != std::string::npos)
      throw Usage_error(flag + ": '" + text + "' is not a vertex index (N or RING:N)");
    if(r.ec == std::errc::result_out_of_range)
      throw Usage_error(flag + ": '" + text + "' is out of range for a vertex index");
  }
  return {values[0], values[1]};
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
    else if(a == "--size") { o.parameters.element_size = parse_number(a, value()); size_given = true; }
    else if(a == "--output" || a == "-o") o.output = value();
    else if(a == "--report") o.report = value();
    else if(a == "--svg") o.svg = value();
    else if(a == "--binary") o.binary = true;
    else if(a == "--eps") o.parameters.epsilon = parse_number(a, value());
    else if(a == "--no-smooth") o.parameters.do_smooth = false;
    else if(a == "--no-templates") o.parameters.use_feature_templates = false;
    else if(a == "--smoothing-iterations") o.parameters.number_of_iterations = parse_count(a, value(), 0);
    else if(a == "--corner-attempts") o.parameters.corner_attempts = parse_count(a, value(), 1);
    else if(a == "--memory-limit") o.parameters.memory_limit = parse_bytes(a, value());
    else if(a == "--threads") o.parameters.number_of_threads = parse_count(a, value(), 0);
    else if(a == "--keep-going" || a == "-k") o.parameters.keep_going = true;
    else if(a == "--composite-tolerance") {
      o.parameters.composite_tolerance = parse_number(a, value());
      if(!(o.parameters.composite_tolerance >= 0) || !std::isfinite(o.parameters.composite_tolerance))
        throw Usage_error("--composite-tolerance needs a distance of at least 0 (0: off), got '" + std::string(argv[i]) + "'");
    }
    else if(a == "--time-limit") {
      o.parameters.time_limit = parse_number(a, value());
      if(!(o.parameters.time_limit > 0))
        throw Usage_error("--time-limit needs a positive number of seconds (inf for none), got '" + std::string(argv[i]) + "'");
    }
    else if(a == "--quiet" || a == "-q") o.quiet = true;
    else if(a == "--extrude" || a == "--revolve") {
      if(o.sweep != Options::Sweep::NONE) throw Usage_error("one sweep a run: --extrude and --revolve were both given, or one twice");
      if(a == "--extrude") {
        o.sweep = Options::Sweep::EXTRUDE;
        o.height = parse_number(a, value());
        if(!std::isfinite(o.height) || o.height == 0) throw Usage_error("--extrude needs a finite nonzero height, got '" + std::string(argv[i]) + "'");
      } else {
        o.sweep = Options::Sweep::REVOLVE;
        const std::string axis = value();
        if(axis != "x" && axis != "y") throw Usage_error("--revolve needs the axis x or y, then the angle in degrees; got '" + axis + "'");
        o.axis = axis == "x" ? S2::Revolve_axis::X : S2::Revolve_axis::Y;
        o.angle = parse_number(a, value());
        if(!(o.angle > 0 && o.angle <= 360)) throw Usage_error("--revolve needs an angle in (0, 360] degrees, got '" + std::string(argv[i]) + "'");
      }
    }
    else if(a == "--layers") o.layers = parse_count(a, value(), 1);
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
        o.parameters.fixed_vertex_types[where] = *t;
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
  if(e != "off" && e != "obj" && e != "ply" && e != "vtk" && e != "vtu" && e != "msh" && e != "exo" && e != "e")
    throw Usage_error("--output must end in .off, .obj, .ply, .vtk, .vtu, .msh or .exo, got '" + o.output + "'");
  if(o.binary && e != "msh" && e != "vtk") throw Usage_error("--binary is for a .msh or .vtk output, got '" + o.output + "'");
  if(o.layers > 0 && o.sweep == Options::Sweep::NONE) throw Usage_error("--layers is for a sweep: give --extrude or --revolve");
  if(o.sweep != Options::Sweep::NONE && e != "msh" && e != "vtk" && e != "vtu" && e != "exo" && e != "e")
    throw Usage_error("a sweep's hexahedra are written as .msh, .vtk, .vtu or .exo, got '" + o.output + "'");
  return o;
}

// The hexahedra of the sweep the options ask for. Without --layers, a layer is about one
// element size thick: along z for an extrusion, along the arc of the node farthest from the
// axis for a revolution.
S2::Hex_mesh_3 sweep(const Options& o, const CGAL::Surface_mesh<K::Point_3>& sm)
{
  const double h = o.parameters.element_size;
  if(o.sweep == Options::Sweep::EXTRUDE)
    return S2::extrude_mesh(sm, o.height, o.layers > 0 ? o.layers : int(std::max(1.0, std::min(1e6, std::round(std::abs(o.height) / h)))));
  double radius = 0;
  for(auto v : sm.vertices()) radius = std::max(radius, std::abs(o.axis == S2::Revolve_axis::Y ? sm.point(v).x() : sm.point(v).y()));
  const double arc = radius * o.angle * 3.14159265358979323846 / 180;
  const int least = o.angle == 360 ? 3 : 1;
  return S2::revolve_mesh(sm, o.axis, o.angle, o.layers > 0 ? o.layers : int(std::max<double>(least, std::min(1e6, std::round(arc / h)))));
}

// Whether the output is Exodus II, which is written to a path (`path`), not to the stream.
bool is_exodus(const std::string& output) { return extension(output) == "exo" || extension(output) == "e"; }

// The mesh in the format of the output's extension, to `out` or, for Exodus, to `path`; a .msh
// and a .exo with the physical names `names`. With a sweep, its hexahedra, whose number goes to
// `hexes`.
bool write_mesh(std::ostream& out, const std::string& path, const Options& o, const CGAL::Surface_mesh<K::Point_3>& sm,
                const S2::IO::MSH_names& names, std::size_t& hexes)
{
  const std::string e = extension(o.output);
  if(o.sweep != Options::Sweep::NONE) {
    const S2::Hex_mesh_3 swept = sweep(o, sm);
    hexes = swept.number_of_hexes();
    const auto binary = CGAL::parameters::use_binary_mode(o.binary);
    return e == "vtk" ? S2::IO::write_VTK_legacy(out, swept, binary)
         : e == "vtu" ? S2::IO::write_VTU(out, swept)
         : is_exodus(o.output) ? S2::IO::write_Exodus(path, swept, names)
                               : S2::IO::write_MSH(out, swept, names, binary);
  }
  if(is_exodus(o.output)) return S2::IO::write_Exodus(path, sm, names);
  const auto binary = CGAL::parameters::use_binary_mode(o.binary);
  return e == "vtk" ? S2::IO::write_VTK_legacy(out, sm, binary)
       : e == "vtu" ? S2::IO::write_VTU(out, sm)
       : e == "msh" ? S2::IO::write_MSH(out, sm, names, binary)
       : e == "obj" ? S2::IO::write_OBJ(out, sm)
       : e == "ply" ? S2::IO::write_PLY(out, sm)
                    : S2::IO::write_OFF(out, sm);
}

// One face as a Gmsh model: one physical surface named after the input file, and a physical
// curve per boundary loop (the edge map they need, added to `sm`).
S2::IO::MSH_names face_names(const Options& o, const S2::Submap_result_2<K>& r, CGAL::Surface_mesh<K::Point_3>& sm)
{
  S2::IO::add_boundary_curve_map(r.mesh, sm);
  S2::IO::MSH_names names;
  const std::string file = o.input.substr(o.input.find_last_of('/') + 1);
  names.regions.push_back(file.substr(0, file.find_last_of('.')));
  names.curves.push_back("outer boundary");
  for(std::size_t h = 1; h <= r.boundary.number_of_holes(); ++h) names.curves.push_back("hole " + std::to_string(h));
  return names;
}

double since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Progress on stderr as Gmsh's Info lines, once the run has taken a second: a line when a stage
// starts, and one a second within a long stage ("Info: fill 40 % (3.2 s)"); the ends of stages
// are not shown, the next stage's start follows at once.
S2::Progress_callback progress_lines()
{
  struct Shown { std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now(), last; std::string stage; };
  return [shown = std::make_shared<Shown>()](const std::string& stage, double fraction) {
    const auto now = std::chrono::steady_clock::now();
    if(fraction >= 1 || since(shown->start) < 1 || (stage == shown->stage && now - shown->last < std::chrono::seconds(1))) return true;
    char line[160];
    std::snprintf(line, sizeof line, "Info: %s %d %% (%.1f s)\n", stage.c_str(), int(fraction * 100), since(shown->start));
    std::cerr << line;
    shown->stage = stage;
    shown->last = now;
    return true;
  };
}

// The CLI's own stages after the meshing, shown as the library's are.
void announce(const Options& o, const char* stage)
{
  if(o.parameters.progress) o.parameters.progress(stage, 0);
}

// The faces of the input, each in a region: a WKT collection's polygon N is region "polygon N";
// a DXF face is in the region of its layer.
struct Input_faces
{
  std::vector<S2::Curve_polygon_2<K>> faces;
  std::vector<std::size_t> region;  // per face
  std::vector<std::string> regions; // their names
  bool layered = false;             // regions are layers
  std::string face_name(std::size_t f) const
  {
    return "polygon " + std::to_string(f) + (layered ? " (layer '" + regions[region[f]] + "')" : "");
  }
};

Input_faces read_input(const std::string& path)
{
  Input_faces in;
  if(extension(path) == "dxf") {
    S2::IO::DXF_drawing<K> drawing;
    S2::IO::read_DXF_file(path, drawing);
    in.faces = std::move(drawing.faces);
    in.region = std::move(drawing.layer);
    in.regions = std::move(drawing.layers);
    in.layered = true;
    return in;
  }
  S2::IO::read_curve_polygons_WKT_file(path, in.faces);
  for(std::size_t f = 0; f < in.faces.size(); ++f) {
    in.region.push_back(f);
    in.regions.push_back("polygon " + std::to_string(f));
  }
  return in;
}

// The polygons of a collection or a drawing as one model (doc/models.md): one conforming mesh, a
// region per polygon or layer and a curve per model curve.
template <class NamedParameters>
void mesh_model(const Options& o, const Input_faces& in, const NamedParameters& np, std::ostream& mesh_out,
                const std::string& mesh_path, std::ostream* svg_out,
                std::ostream* report_out, std::vector<std::pair<std::string, double>>& io_seconds)
{
  auto start = std::chrono::steady_clock::now();
  CGAL::Surface_mesh<K::Point_3> sm;
  auto r = S2::submap_model_2(in.faces, sm, np);
  const double meshing = since(start);
  io_seconds.emplace_back("mesh_model", meshing);
  std::size_t left_out = 0;
  for(std::size_t f = 0; f < r.faces.size(); ++f) {
    for(const auto& w : r.faces[f].warnings) std::cerr << "warning: face " << f << ": " << w << "\n";
    if(r.left_out[f].empty()) continue;
    std::cerr << "warning: face " << f << " (" << in.face_name(r.model.faces[f].region) << ") left out (--keep-going): " << r.left_out[f] << "\n";
    ++left_out;
  }
  // From each polygon to its region, in the mesh and in the report.
  auto region = sm.property_map<CGAL::Surface_mesh<K::Point_3>::Face_index, std::size_t>("f:region").first;
  for(auto f : sm.faces()) region[f] = in.region[region[f]];
  for(auto& face : r.model.faces) face.region = in.region[face.region];
  start = std::chrono::steady_clock::now();
  announce(o, "write");
  S2::IO::MSH_names names;
  names.regions = in.regions;
  std::size_t hexes = 0;
  if(!write_mesh(mesh_out, mesh_path, o, sm, names, hexes) || !mesh_out.flush()) throw S2::Invalid_input("cannot write '" + o.output + "'");
  if(svg_out && (!S2::IO::write_SVG(*svg_out, sm, names, o.input.substr(o.input.find_last_of('/') + 1)) || !svg_out->flush()))
    throw S2::Invalid_input("cannot write '" + o.svg + "'");
  io_seconds.emplace_back("write", since(start));
  if(report_out) S2::IO::write_model_report_JSON(*report_out, r, sm, io_seconds, np);
  if(o.quiet) return;
  std::printf("%s: a model of %zu polygons, %zu faces%s, %zu curves\n", o.input.c_str(), in.faces.size(), r.faces.size(),
              left_out ? (" (" + std::to_string(left_out) + " left out)").c_str() : "", r.model.number_of_curves);
  std::printf("  %zu nodes, %zu quads, one interval program (max relative deviation %.3f)\n", std::size_t(sm.number_of_vertices()),
              std::size_t(sm.number_of_faces()), r.intervals.max_relative_deviation);
  if(hexes > 0) std::printf("  swept into %zu hexahedra\n", hexes);
  std::printf("  meshed in %.3f s; wrote %s\n", meshing, o.output.c_str());
}

// Options that take a value, for reading a command line that does not parse.
bool takes_value(const std::string& a)
{
  for(const char* f : {"--size", "--output", "-o", "--report", "--svg", "--eps", "--smoothing-iterations",
                       "--corner-attempts", "--composite-tolerance", "--time-limit", "--memory-limit", "--threads", "--extrude", "--layers", "--classifier", "--embedding", "--vertex-type", "--intervals"})
    if(a == f) return true;
  return false;
}

// The input and the --report of a command line that could not be parsed, so that a usage
// error is reported there too, and never over the input.
std::pair<std::string, std::string> input_and_report(int argc, char** argv)
{
  std::string input, report;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--revolve") i += 2; // its axis and angle
    else if(takes_value(a) && i + 1 < argc) { if(a == "--report") report = argv[i + 1]; ++i; }
    else if(input.empty() && !a.empty() && a[0] != '-') input = a;
  }
  return {input, report};
}

std::string error_report(const std::string& message, int code)
{
  return "{\n  \"status\": \"error\",\n  \"exit_code\": " + std::to_string(code) + ",\n  \"error\": " +
         S2::IO::json_string(message) + "\n}\n";
}

// Reports a failed run: the message on stderr and the error report (the only output a failed
// run writes; the other outputs' temporary files go with `files`).
int fail(submap::Output_files& files, std::ostream* report, const std::string& message, int code)
{
  std::cerr << "error: " << message << "\n";
  if(report) {
    *report << error_report(message, code);
    try {
      files.commit({"--report"});
    } catch(const submap::Output_error& e) {
      std::cerr << "error: " << e.what() << "\n";
    }
  }
  return code;
}

void print_summary(const Options& o, const S2::Submap_result_2<K>& r, const CGAL::Surface_mesh<K::Point_3>& sm, std::size_t hexes)
{
  const auto count = S2::internal::vertex_type_counts(r.boundary);
  std::printf("%s: %zu vertices (END %d, SIDE %d, CORNER %d, REVERSAL %d), max angle deviation %.2f deg\n",
              o.input.c_str(), r.boundary.vertices.size(), count[3], count[2], count[1], count[0], r.corners.max_deviation_deg);
  std::printf("  %zu sides, %d boundary intervals, %zu nodes, %zu quads, scaled Jacobian min %.3f mean %.3f\n",
              r.number_of_sides, r.intervals.total_intervals, std::size_t(sm.number_of_vertices()), std::size_t(sm.number_of_faces()),
              r.quality.min, r.quality.mean);
  if(r.boundary.embedding == S2::Map_embedding::O_GRID)
    std::printf("  O-grid, %d intervals around hole %zu%s\n", r.boundary.period, r.boundary.o_grid_hole,
                r.corners.alternative.empty() ? "" : (" (other embedding: " + r.corners.alternative + ")").c_str());
  if(hexes > 0) std::printf("  swept into %zu hexahedra\n", hexes);
  std::printf("  meshed in %.3f s; wrote %s\n", r.meshing_seconds(), o.output.c_str());
}

// The exit status of doc/cli.md for each kind of error.
int exit_status(S2::Error_code code)
{
  return code == S2::Error_code::INVALID_INPUT ? 2 : 3;
}

} // namespace

int main(int argc, char** argv)
{
  Options o;
  try {
    o = parse(argc, argv);
    if(!o.quiet) o.parameters.progress = progress_lines();
  } catch(const S2::Submap_error& e) {
    std::cerr << "error: " << e.what() << "\n" << usage;
    const auto [input, report] = input_and_report(argc, argv);
    if(!report.empty()) {
      try {
        submap::Output_files files(input);
        files.add("--report", report) << error_report(e.what(), 2);
        files.commit();
      } catch(const submap::Output_error& f) {
        std::cerr << "error: " << f.what() << "\n";
      }
    }
    return 2;
  }
  submap::Output_files files(o.input);
  std::ostream* report_out = nullptr;
  try {
    // Every output is opened first, as a temporary file beside its target: a path that cannot
    // be written fails before the meshing work, and nothing is replaced unless the run succeeds.
    if(!o.report.empty()) report_out = &files.add("--report", o.report);
    std::ostream& mesh_out = files.add("--output", o.output);
    const std::string& mesh_path = files.temporary_of("--output");
    std::ostream* svg_out = o.svg.empty() ? nullptr : &files.add("--svg", o.svg);

    std::vector<std::pair<std::string, double>> io_seconds;
    auto start = std::chrono::steady_clock::now();
    // One reader for POLYGON, CURVEPOLYGON and their collections, one for DXF; a face without
    // arcs is meshed as a polygon, more than one as a model.
    const Input_faces in = read_input(o.input);
    io_seconds.emplace_back("read", since(start));

    const auto np = as_named_parameters(o.parameters);
    if(in.faces.size() > 1) {
      mesh_model(o, in, np, mesh_out, mesh_path, svg_out, report_out, io_seconds);
      files.commit();
      return 0;
    }
    const S2::Curve_polygon_2<K>& face = in.faces.front();
    auto r = face.has_arcs() ? S2::submap_2(face, np) : S2::submap_2(S2::polygon_with_holes(face), np);
    for(const auto& w : r.warnings) std::cerr << "warning: " << w << "\n";

    // The picture first: it draws the result's mesh, which the Surface_mesh's build then takes
    // apart (the two are never whole at once); the per-quad qualities, which nothing here reads,
    // are freed before it.
    start = std::chrono::steady_clock::now();
    if(svg_out) {
      const std::string title = o.input.substr(o.input.find_last_of('/') + 1);
      if(!S2::IO::write_SVG(*svg_out, r.boundary, r.mesh, title) || !svg_out->flush())
        throw S2::Invalid_input("cannot write '" + o.svg + "'");
    }
    const double write_seconds = since(start);
    start = std::chrono::steady_clock::now();
    std::vector<double>().swap(r.quality.scaled_jacobian);
    CGAL::Surface_mesh<K::Point_3> sm;
    announce(o, "surface_mesh");
    const bool vtk = extension(o.output) == "vtk" || extension(o.output) == "vtu"; // the writers of the vertex maps
    S2::build_surface_mesh(std::move(r.mesh), r.boundary, sm, vtk && o.sweep == Options::Sweep::NONE);
    io_seconds.emplace_back("surface_mesh", since(start));

    start = std::chrono::steady_clock::now();
    announce(o, "write");
    // A sweep's sides are the boundary loops, as the curves of a .msh and the side sets of a .exo are.
    const bool curves = extension(o.output) == "msh" || is_exodus(o.output) || o.sweep != Options::Sweep::NONE;
    const S2::IO::MSH_names names = curves ? face_names(o, r, sm) : S2::IO::MSH_names();
    std::size_t hexes = 0;
    if(!write_mesh(mesh_out, mesh_path, o, sm, names, hexes) || !mesh_out.flush()) throw S2::Invalid_input("cannot write '" + o.output + "'");
    io_seconds.emplace_back("write", write_seconds + since(start));
    if(report_out) S2::IO::write_report_JSON(*report_out, r, sm, io_seconds, np);
    files.commit();
    if(!o.quiet) print_summary(o, r, sm, hexes);
    return 0;
  } catch(const submap::Output_error& e) {
    return fail(files, nullptr, e.what(), 2);
  } catch(const S2::Submap_error& e) {
    return fail(files, report_out, e.what(), exit_status(e.code()));
  } catch(const std::bad_alloc&) {
    return fail(files, report_out, "out of memory; use a larger --size", 3);
  } catch(const std::exception& e) {
    return fail(files, report_out, std::string("internal error: ") + e.what(), 1);
  }
}
