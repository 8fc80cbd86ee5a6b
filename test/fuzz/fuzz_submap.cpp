// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness: the whole pipeline on whatever the WKT reader accepts, at a size of an
// eighth of the face (small meshes, fast runs), with a short time limit and a small memory
// limit. It may only refuse with a Submap_error; a returned mesh must pass the independent
// checks below as well as the package's own.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Submap_2.h>
#include <CGAL/Submap_2/IO/read_curve_WKT.h>

#include "fuzz_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace S2 = CGAL::Submap_2;

using fuzz::require;

namespace {

// Quads counter-clockwise at every corner (exact orientation), interior nodes in 4 quads.
void check_result(const S2::Submap_result_2<K>& r)
{
  require(r.check.valid());
  const auto& m = r.mesh;
  require(m.number_of_quads() > 0);
  std::vector<int> count(m.number_of_nodes(), 0);
  for(const auto& q : m.quads)
    for(int c = 0; c < 4; ++c) {
      ++count[q[c]];
      require(CGAL::orientation(m.points[q[(c + 3) % 4]], m.points[q[c]], m.points[q[(c + 1) % 4]]) == CGAL::LEFT_TURN);
    }
  for(std::size_t v = 0; v < m.number_of_nodes(); ++v)
    if(!m.on_boundary[v]) require(count[v] == 4);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size > 4096) return -1; // keep each run short: faces of a few dozen vertices
  S2::Curve_polygon_2<K> face;
  try {
    S2::IO::read_curve_polygon_WKT_text(std::string(reinterpret_cast<const char*>(data), size), face);
  } catch(const S2::Invalid_input&) {
    return 0;
  }
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  std::size_t segments = 0;
  const auto grow = [&](const K::Point_2& p) {
    x0 = std::min(x0, p.x()); x1 = std::max(x1, p.x()); y0 = std::min(y0, p.y()); y1 = std::max(y1, p.y());
  };
  for(const auto& ring : face.rings)
    for(const auto& s : ring) {
      ++segments;
      grow(s.source);
      if(s.is_arc) grow(s.through);
    }
  if(segments > 64) return -1;
  const double element_size = std::max(x1 - x0, y1 - y0) / 8;
  if(!(element_size > 0) || !std::isfinite(element_size)) return 0;
  const auto parameters = S2::parameters::element_size(element_size).time_limit(2).memory_limit(64e6).number_of_iterations(20);
  try {
    check_result(face.has_arcs() ? S2::submap_2(face, parameters) : S2::submap_2(S2::polygon_with_holes(face), parameters));
  } catch(const S2::Submap_error&) {
  }
  return 0;
}
