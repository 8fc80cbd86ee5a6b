// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the JSON report of a model: each face's corners and quality, each curve's count.
#ifndef CGAL_SUBMAP_2_IO_WRITE_MODEL_REPORT_H
#define CGAL_SUBMAP_2_IO_WRITE_MODEL_REPORT_H

#include <CGAL/Submap_2/IO/write_report.h>
#include <CGAL/Submap_2/submap_model_2.h>

#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace IO {

/// \ingroup PkgSubmap2IO
/// Writes the report of `submap_model_2()` as JSON: `"status": "ok"`, the size, the counts of
/// faces, regions and curves, then per face its region, vertices, corner types, largest angle
/// deviation, quads, scaled Jacobian and stage times, per curve its length, goal and
/// intervals, the interval program's status, and the merged mesh's nodes and quads.
/// `"left_out"` counts the faces not in the mesh (`keep_going`); such a face's report has its
/// reason as `"left_out"` (else `null`) and no quads.
/// `"threads"` is the number the faces were meshed on. `"seconds"` has `"faces_total"`, the sum
/// of the faces' own stage times (on all threads), then the wall-clock time of each of the
/// model's stages (`Submap_model_result_2::seconds`), then `extra_seconds` (the CLI's: reading,
/// the whole model's meshing, writing).
template <class K, class Point_3, class NamedParameters = parameters::Default_named_parameters>
void write_model_report_JSON(std::ostream& out, const Submap_model_result_2<K>& r, const CGAL::Surface_mesh<Point_3>& sm,
                             const std::vector<std::pair<std::string, double>>& extra_seconds = {},
                             const NamedParameters& np = parameters::default_values())
{
  const Submap_2::internal::Options p = Submap_2::internal::options(np);
  std::size_t regions = 0;
  for(const auto& f : r.model.faces) regions = std::max(regions, f.region + 1);
  double meshing = 0;
  out << "{\n  \"status\": \"ok\",\n  \"model\": true,\n  \"size\": " << json_number(p.element_size) << ",\n  \"faces\": " << r.faces.size()
      << ",\n  \"regions\": " << regions << ",\n  \"curves\": " << r.model.number_of_curves
      << ",\n  \"left_out\": " << std::count_if(r.left_out.begin(), r.left_out.end(), [](const std::string& w) { return !w.empty(); })
      << ",\n  \"face_reports\": [";
  for(std::size_t f = 0; f < r.faces.size(); ++f) {
    const auto& x = r.faces[f];
    const auto count = Submap_2::internal::vertex_type_counts(x.boundary);
    meshing += x.meshing_seconds();
    out << (f ? "," : "") << "\n    {\"face\": " << f << ", \"region\": " << r.model.faces[f].region << ", \"vertices\": " << x.boundary.vertices.size()
        << ", \"END\": " << count[3] << ", \"SIDE\": " << count[2] << ", \"CORNER\": " << count[1] << ", \"REVERSAL\": " << count[0]
        << ", \"max_angle_deviation_deg\": " << json_number(x.corners.max_deviation_deg) << ", \"templates\": " << (x.templates_used ? "true" : "false")
        << ", \"quads\": " << x.mesh.number_of_quads() << ", \"scaled_jacobian_min\": " << json_number(x.quality.min)
        << ", \"scaled_jacobian_mean\": " << json_number(x.quality.mean) << ", \"seconds\": " << json_number(x.meshing_seconds())
        << ", \"left_out\": " << (r.left_out[f].empty() ? std::string("null") : json_string(r.left_out[f])) << ", \"warnings\": [";
    for(std::size_t w = 0; w < x.warnings.size(); ++w) out << (w ? ", " : "") << json_string(x.warnings[w]);
    out << "]}";
  }
  out << "\n  ],\n  \"curve_reports\": [";
  for(std::size_t c = 0; c < r.curve_intervals.size(); ++c)
    out << (c ? "," : "") << "\n    {\"curve\": " << c << ", \"length\": " << json_number(r.curve_length[c])
        << ", \"goal\": " << json_number(r.curve_length[c] / p.element_size) << ", \"intervals\": " << r.curve_intervals[c] << "}";
  out << "\n  ],\n  \"intervals\": {\"status\": " << json_string(status_text(r.intervals)) << ", \"solver_calls\": " << r.intervals.solver_calls
      << ", \"rounds\": " << r.intervals.rounds << ", \"embedding_constraints\": " << r.intervals.embedding_constraints
      << ", \"max_relative_deviation\": " << json_number(r.intervals.max_relative_deviation) << ", \"seconds\": " << json_number(r.intervals.seconds)
      << "},\n  \"threads\": " << Submap_2::internal::threads_to_use(p.number_of_threads) << ",\n  \"nodes\": " << sm.number_of_vertices() << ",\n  \"quads\": " << sm.number_of_faces() << ",\n  \"seconds\": {";
  out << "\"faces_total\": " << json_number(meshing);
  for(const auto& [stage, s] : r.seconds) out << ", " << json_string(stage) << ": " << json_number(s);
  for(const auto& [stage, s] : extra_seconds) out << ", " << json_string(stage) << ": " << json_number(s);
  out << "}\n}\n";
}

} // namespace IO
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_IO_WRITE_MODEL_REPORT_H
