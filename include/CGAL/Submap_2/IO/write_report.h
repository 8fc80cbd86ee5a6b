// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the JSON report of a run (schema in doc/cli.md).
#ifndef CGAL_SUBMAP_2_IO_WRITE_REPORT_H
#define CGAL_SUBMAP_2_IO_WRITE_REPORT_H

#include <CGAL/Submap_2.h>

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>

namespace CGAL {
namespace Submap_2 {
namespace IO {

/// \ingroup PkgSubmap2IO
/// A JSON string of any bytes: valid UTF-8 passes, control characters are escaped, and a byte
/// that is not part of a valid UTF-8 sequence becomes the code point of its value (as Latin-1
/// would read it), so that the report of binary input is still valid JSON.
inline std::string json_string(const std::string& s)
{
  std::string out = "\"";
  const auto escape = [&](unsigned code) { char buf[8]; std::snprintf(buf, sizeof buf, "\\u%04x", code); out += buf; };
  for(std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if(c == '"' || c == '\\') { out += '\\'; out += char(c); ++i; continue; }
    if(c < 0x20 || c == 0x7f) { escape(c); ++i; continue; }
    if(c < 0x80) { out += char(c); ++i; continue; }
    // The length of a well-formed sequence starting here (no overlong forms, no surrogates), or 0.
    std::size_t n = c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
    for(std::size_t k = 1; k < n; ++k)
      if(i + k >= s.size() || (static_cast<unsigned char>(s[i + k]) & 0xc0) != 0x80) n = 0;
    if(n >= 3) {
      const unsigned char d = static_cast<unsigned char>(s[i + 1]);
      if((c == 0xe0 && d < 0xa0) || (c == 0xed && d > 0x9f) || (c == 0xf0 && d < 0x90) || (c == 0xf4 && d > 0x8f)) n = 0;
    }
    if(n == 0) { escape(c); ++i; continue; }
    out.append(s, i, n);
    i += n;
  }
  return out + "\"";
}

/// \ingroup PkgSubmap2IO
/// A JSON number that reads back as `x` exactly, or `null` if `x` is not finite.
inline std::string json_number(double x)
{
  if(!std::isfinite(x)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

namespace internal {

inline std::string json_numbers(const std::vector<double>& xs)
{
  std::string s = "[";
  for(std::size_t i = 0; i < xs.size(); ++i) s += (i ? ", " : "") + json_number(xs[i]);
  return s + "]";
}

// The report, with the mesh's numbers of nodes and quads given: the result's mesh may have been
// taken apart into a Surface_mesh.
template <class K, class NamedParameters>
void write_report(std::ostream& out, const Submap_result_2<K>& r, std::size_t nodes, std::size_t quads,
                  const std::vector<std::pair<std::string, double>>& extra_seconds, const NamedParameters& np)
{
  const Submap_2::internal::Options p = Submap_2::internal::options(np);
  const auto& b = r.boundary;
  int type_sum = 0;
  out << "{\n  \"status\": \"ok\",\n  \"size\": " << json_number(p.element_size) << ",\n  \"eps_deg\": " << json_number(p.epsilon)
      << ",\n  \"time_limit_s\": " << json_number(p.time_limit) << ",\n  \"classifier\": " << json_string(r.corners.classifier) << ",\n  \"arc_corner_spans_deg\": " << internal::json_numbers(r.arc_corner_spans_deg)
      << ",\n  \"composite_tolerance\": " << json_number(p.composite_tolerance) << ",\n  \"composite_dropped\": [";
  for(std::size_t i = 0; i < r.composite_dropped.size(); ++i)
    out << (i ? ", " : "") << "[" << r.composite_dropped[i].first << ", " << r.composite_dropped[i].second << "]";
  out << "],\n  \"composite_max_deviation\": " << json_number(r.composite_deviation) << ",\n  \"holes\": " << b.number_of_holes()
      << ",\n  \"vertices\": [\n";
  for(std::size_t v = 0; v < b.vertices.size(); ++v) {
    const auto& x = b.vertices[v];
    type_sum += x.type;
    out << "    {\"loop\": " << x.loop << ", \"index\": " << x.input_index << ", \"x\": " << json_number(CGAL::to_double(x.point.x()))
        << ", \"y\": " << json_number(CGAL::to_double(x.point.y())) << ", \"angle_deg\": " << json_number(x.angle_deg)
        << ", \"effective_angle_deg\": " << json_number(x.effective_angle_deg) << ", \"feature\": " << x.feature
        << ", \"type\": " << json_string(vertex_type_name(x.vertex_type())) << ", \"alpha\": " << x.type
        << ", \"angle_type\": " << x.angle_type << ", \"deviation_deg\": " << json_number(angle_deviation_deg(x.effective_angle_deg, x.type))
        << ", \"virtual\": " << (x.is_virtual ? "true" : "false") << ", \"template_corner\": " << (x.template_corner ? "true" : "false") << ", \"fixed\": " << (x.user_fixed ? "true" : "false")
        << ", \"logical\": [" << b.edges[v].logical_source[0] << ", " << b.edges[v].logical_source[1] << "]}"
        << (v + 1 < b.vertices.size() ? "," : "") << "\n";
  }
  out << "  ],\n  \"loops\": [";
  for(std::size_t l = 0; l < b.number_of_loops(); ++l) {
    int sum = 0;
    for(std::size_t v = b.loop_begin[l]; v < b.loop_begin[l + 1]; ++v) sum += b.vertices[v].type;
    out << (l ? ", " : "") << "{\"loop\": " << l << ", \"vertices\": " << b.loop_begin[l + 1] - b.loop_begin[l]
        << ", \"type_sum\": " << sum << ", \"origin\": [" << b.loop_origin[l][0] << ", " << b.loop_origin[l][1] << "]}";
  }
  out << "],\n  \"embedding\": " << json_string(embedding_name(b.embedding)) << ",\n  \"o_grid_hole\": " << b.o_grid_hole << ",\n  \"period\": " << b.period
      << ",\n  \"embedding_alternative\": " << json_string(r.corners.alternative);
  out << ",\n  \"templates\": " << (r.templates_used ? "true" : "false") << ",\n  \"features\": [";
  for(std::size_t i = 0; i < r.features.size(); ++i) {
    const auto& f = r.features[i];
    const auto indices = [&](const std::vector<std::size_t>& vs) {
      std::string s = "[";
      for(std::size_t k = 0; k < vs.size(); ++k) s += (k ? ", " : "") + std::to_string(b.vertices[vs[k]].input_index);
      return s + "]";
    };
    out << (i ? ",\n" : "\n") << "    {\"kind\": " << json_string(feature_kind_name(f.kind)) << ", \"source\": " << json_string(f.source)
        << ", \"loop\": " << f.loop << ", \"chain\": " << indices(f.chain) << ", \"turning_deg\": " << json_number(f.turning_deg)
        << ", \"radius\": " << json_number(f.radius) << ", \"corners\": " << f.corners
        << ", \"virtual_vertices\": " << indices(f.virtual_vertices) << "}";
  }
  out << (r.features.empty() ? "" : "\n  ") << "],\n  \"type_sum\": " << type_sum << ",\n  \"max_angle_deviation_deg\": " << json_number(r.corners.max_deviation_deg)
      << ",\n  \"sum_angle_deviation_deg\": " << json_number(r.corners.sum_deviation_deg)
      << ",\n  \"corner_solver\": {\"status\": " << json_string(status_text(r.corners)) << ", \"seconds\": " << json_number(r.corners.seconds)
      << ", \"solver_calls\": " << r.corners.solver_calls << "},\n  \"sides\": " << r.number_of_sides << ",\n  \"intervals\": {\n    \"status\": "
      << json_string(status_text(r.intervals)) << ", \"seconds\": " << json_number(r.intervals.seconds) << ", \"solver_calls\": "
      << r.intervals.solver_calls << ", \"rounds\": " << r.intervals.rounds << ", \"embedding_constraints\": "
      << r.intervals.embedding_constraints << ",\n    \"max_relative_deviation\": " << json_number(r.intervals.max_relative_deviation)
      << ", \"total\": " << r.intervals.total_intervals << ", \"refinement\": " << r.intervals.refinement << ",\n    \"edges\": [\n";
  for(std::size_t e = 0; e < b.edges.size(); ++e) {
    const auto& x = b.edges[e];
    out << "      {\"loop\": " << b.vertices[e].loop << ", \"from\": " << b.vertices[e].input_index << ", \"direction\": "
        << json_string(direction_name(x.direction)) << ", \"side\": " << x.side << ", \"length\": " << json_number(x.length)
        << ", \"goal\": " << json_number(x.goal) << ", \"intervals\": " << x.intervals << ", \"fixed\": " << (x.user_fixed ? "true" : "false")
        << "}" << (e + 1 < b.edges.size() ? "," : "") << "\n";
  }
  out << "    ]\n  },\n  \"nodes\": " << nodes << ",\n  \"quads\": " << quads
      << ",\n  \"smoothing\": {\"enabled\": " << (p.do_smooth ? "true" : "false") << ", \"sweeps\": " << r.smoothing.sweeps
      << ", \"moves_rejected\": " << r.smoothing.moves_rejected
      << ", \"stopped_by_time_limit\": " << (r.smoothing.stopped_by_time_limit ? "true" : "false")
      << "},\n  \"untangling\": {\"inverted_before\": " << r.untangling.inverted_before << ", \"inverted_after\": "
      << r.untangling.inverted_after << ", \"epsilon_steps\": " << r.untangling.epsilon_steps << ", \"newton_steps\": "
      << r.untangling.newton_steps << "},\n  \"quality\": {\n    \"scaled_jacobian\": {\"min\": "
      << json_number(r.quality.min) << ", \"mean\": " << json_number(r.quality.mean) << ", \"histogram_0_to_1\": [";
  for(std::size_t i = 0; i < r.quality.histogram.size(); ++i) out << (i ? ", " : "") << r.quality.histogram[i];
  out << "]},\n    \"structured\": " << (r.check.structured() ? "true" : "false") << ",\n    \"inverted\": " << r.check.inverted
      << ",\n    \"valid\": " << (r.check.valid() ? "true" : "false") << ",\n    \"area_relative_error\": "
      << json_number(r.check.area_relative_error) << "\n  },\n  \"warnings\": [";
  for(std::size_t i = 0; i < r.warnings.size(); ++i) out << (i ? ", " : "") << json_string(r.warnings[i]);
  // A stage run more than once (the retries of the corner assignment, the samplings of a
  // curved face) is reported once, with its total, so that every key is unique.
  std::vector<std::pair<std::string, double>> totals;
  for(const auto& list : {r.seconds, extra_seconds})
    for(const auto& [stage, s] : list) {
      auto it = std::find_if(totals.begin(), totals.end(), [&](const auto& t) { return t.first == stage; });
      if(it == totals.end()) totals.emplace_back(stage, s); else it->second += s;
    }
  out << "],\n  \"work\": " << json_number(r.work) << ",\n  \"seconds\": {";
  for(const auto& [stage, s] : totals) out << json_string(stage) << ": " << json_number(s) << ", ";
  out << "\"meshing_total\": " << json_number(r.meshing_seconds()) << "}\n}\n";
}

} // namespace internal

/// \ingroup PkgSubmap2IO
/// Writes the report of a successful run. `extra_seconds` (file reading and writing) are
/// reported beside the stages; `meshing_total` counts the stages only. The named parameters
/// are those the run was given, for the report's record of them.
///
/// \submap_named_parameters{element_size epsilon do_smooth time_limit composite_tolerance}
template <class K, class NamedParameters = parameters::Default_named_parameters>
void write_report_JSON(std::ostream& out, const Submap_result_2<K>& r,
                       const std::vector<std::pair<std::string, double>>& extra_seconds = {},
                       const NamedParameters& np = parameters::default_values())
{
  internal::write_report(out, r, r.mesh.number_of_nodes(), r.mesh.number_of_quads(), extra_seconds, np);
}

/// \ingroup PkgSubmap2IO
/// The same, with the numbers of nodes and quads of `sm`, the `Surface_mesh` the result's mesh
/// was built into (by `build_surface_mesh()`, which may have taken that mesh apart).
template <class K, class Point_3, class NamedParameters = parameters::Default_named_parameters>
void write_report_JSON(std::ostream& out, const Submap_result_2<K>& r, const CGAL::Surface_mesh<Point_3>& sm,
                       const std::vector<std::pair<std::string, double>>& extra_seconds = {},
                       const NamedParameters& np = parameters::default_values())
{
  internal::write_report(out, r, sm.number_of_vertices(), sm.number_of_faces(), extra_seconds, np);
}

} // namespace IO
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_IO_WRITE_REPORT_H
