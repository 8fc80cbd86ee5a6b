// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness: the DXF reader (dxflib behind our checks) on arbitrary bytes. It may only
// refuse with Invalid_input; what it accepts is a drawing of closed rings, each face on a
// named layer, with coordinates finite and within range.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Submap_2/IO/read_DXF.h>

#include "fuzz_checks.h"

#include <cstdint>
#include <string>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace S2 = CGAL::Submap_2;

using fuzz::in_range;
using fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  try {
    S2::IO::DXF_drawing<K> drawing;
    S2::IO::read_DXF_text(std::string(reinterpret_cast<const char*>(data), size), drawing);
    require(!drawing.faces.empty() && drawing.layer.size() == drawing.faces.size());
    for(std::size_t f = 0; f < drawing.faces.size(); ++f) {
      require(drawing.layer[f] < drawing.layers.size() && !drawing.faces[f].rings.empty());
      for(const auto& ring : drawing.faces[f].rings) {
        require(!ring.empty());
        for(std::size_t i = 0; i < ring.size(); ++i) {
          require(ring[i].target == ring[(i + 1) % ring.size()].source);
          require(in_range(ring[i].source) && (!ring[i].is_arc || in_range(ring[i].through)));
        }
      }
    }
  } catch(const S2::Invalid_input&) {
  }
  return 0;
}
