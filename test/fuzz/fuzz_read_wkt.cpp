// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness: both WKT readers on arbitrary bytes. They may only refuse with
// Invalid_input; what they accept must be a well-formed face (rings closed, pieces chained, arcs
// through three distinct non-collinear points, coordinates finite and within range).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Submap_2/IO/read_WKT.h>
#include <CGAL/Submap_2/IO/read_curve_WKT.h>

#include "fuzz_checks.h"

#include <cstdint>
#include <string>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace S2 = CGAL::Submap_2;

using fuzz::in_range;
using fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    S2::Curve_polygon_2<K> face;
    S2::IO::read_curve_polygon_WKT_text(text, face);
    require(!face.rings.empty());
    for(const auto& ring : face.rings) {
      require(!ring.empty());
      for(std::size_t i = 0; i < ring.size(); ++i) {
        const auto& s = ring[i];
        require(s.target == ring[(i + 1) % ring.size()].source);
        require(in_range(s.source) && in_range(s.target));
        if(!s.is_arc) continue;
        require(in_range(s.through));
        require(s.source == s.target ? s.through != s.source && ring.size() == 1
                                     : CGAL::orientation(s.source, s.through, s.target) != CGAL::COLLINEAR);
      }
    }
  } catch(const S2::Invalid_input&) {
  }
  try {
    CGAL::Polygon_with_holes_2<K> polygon;
    S2::IO::read_polygon_WKT_text(text, polygon);
    require(polygon.outer_boundary().size() >= 3);
    for(const auto& p : polygon.outer_boundary().container()) require(in_range(p));
  } catch(const S2::Invalid_input&) {
  }
  return 0;
}
