// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: reading the faces of a planar drawing from DXF with dxflib (QCAD's reader), a
// layer per region.
#ifndef CGAL_SUBMAP_2_IO_READ_DXF_H
#define CGAL_SUBMAP_2_IO_READ_DXF_H

#include <CGAL/Submap_2/Curve_polygon_2.h>
#include <CGAL/Submap_2/IO/internal/read_text_file.h>
#include <CGAL/Submap_2/Submap_error.h>
#include <CGAL/Submap_2/internal/point_text.h>
#include <CGAL/Submap_2/validate_curve_polygon.h>

#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace IO {

/// \ingroup PkgSubmap2IO
/// The faces of a drawing, as `read_DXF_file()` finds them: polygons with holes whose edges
/// are segments and circular arcs, each on a layer.
template <class K>
struct DXF_drawing
{
  std::vector<Curve_polygon_2<K>> faces; ///< per face: its outer loop, then its holes
  std::vector<std::size_t> layer;        ///< per face: its layer, an index into `layers`
  std::vector<std::string> layers;       ///< the names of the layers that have a face, in the order of the file
};

} // namespace IO

namespace internal {

// One curve of a drawing, as drawn: a segment, an arc from `source` through `through` to
// `target`, or a full circle (`source == target`, `through` diametrically opposite).
struct DXF_curve
{
  std::array<double, 2> source{}, through{}, target{};
  bool is_arc = false;
};

// A closed loop as drawn (a closed polyline or a circle), or an open run to be chained
// (a line, an arc, an open polyline), with what names it in a message.
struct DXF_run
{
  std::vector<DXF_curve> curves;
  bool closed = false;
  std::size_t layer = 0;
  std::string entity; // e.g. "entity 4 (LWPOLYLINE)"
};

// dxflib's callbacks, collecting the runs of the ENTITIES section by layer.
class DXF_collector : public DL_CreationAdapter
{
public:
  std::vector<DXF_run> runs;
  std::vector<std::string> layers;
  std::string error; // the first entity refused

  void addBlock(const DL_BlockData&) override { in_block = true; }
  void endBlock() override { in_block = false; }
  void addLine(const DL_LineData& d) override
  {
    DXF_run& r = start("LINE");
    r.curves.push_back({{d.x1, d.y1}, {}, {d.x2, d.y2}, false});
    check_run(r);
  }
  void addArc(const DL_ArcData& d) override
  {
    DXF_run& r = start("ARC");
    double a1 = d.angle1, a2 = d.angle2; // degrees, counter-clockwise from a1 to a2
    while(a2 <= a1) a2 += 360;
    const auto at = [&](double deg) { return std::array<double, 2>{d.cx + d.radius * std::cos(deg * pi / 180), d.cy + d.radius * std::sin(deg * pi / 180)}; };
    r.curves.push_back({at(a1), at((a1 + a2) / 2), at(a2), true});
    if(!(d.radius > 0)) refuse(r, "has radius " + shortest_text(d.radius));
    check_run(r);
  }
  void addCircle(const DL_CircleData& d) override
  {
    DXF_run& r = start("CIRCLE");
    r.closed = true;
    r.curves.push_back({{d.cx + d.radius, d.cy}, {d.cx - d.radius, d.cy}, {d.cx + d.radius, d.cy}, true});
    if(!(d.radius > 0)) refuse(r, "has radius " + shortest_text(d.radius));
    check_run(r);
  }
  void addPolyline(const DL_PolylineData& d) override
  {
    DXF_run& r = start("POLYLINE");
    r.closed = (d.flags & 1) != 0;
    in_polyline = true;
  }
  void addVertex(const DL_VertexData& d) override
  {
    if(!in_polyline || in_block) return;
    vertices.push_back({d.x, d.y, d.bulge});
  }
  void endEntity() override { end_polyline(); }
  void finish() { end_polyline(); }
  void endSequence() override { end_polyline(); }
  void addEllipse(const DL_EllipseData&) override { refuse_kind("ELLIPSE"); }
  void addSpline(const DL_SplineData&) override { refuse_kind("SPLINE"); }
  void addInsert(const DL_InsertData&) override { refuse_kind("INSERT (a block reference: explode it first)"); }

private:
  static constexpr double pi = 3.14159265358979323846;
  bool in_block = false, in_polyline = false;
  std::size_t entities = 0;
  std::vector<std::array<double, 3>> vertices; // of the polyline being read: x, y, bulge

  DXF_run& start(const char* kind)
  {
    end_polyline();
    DXF_run r;
    r.entity = "entity " + std::to_string(entities++) + " (" + kind + ")";
    const std::string name = attributes.getLayer();
    const auto it = std::find(layers.begin(), layers.end(), name);
    r.layer = std::size_t(it - layers.begin());
    if(it == layers.end()) layers.push_back(name);
    if(in_block) { scratch = r; return scratch; }
    runs.push_back(r);
    return runs.back();
  }
  DXF_run scratch; // an entity of a block definition, read and dropped

  void refuse(const DXF_run& r, const std::string& why)
  {
    if(error.empty() && !in_block) error = r.entity + " on layer '" + layers[r.layer] + "' " + why;
  }
  void refuse_kind(const char* kind)
  {
    const DXF_run& r = start(kind);
    refuse(r, "is not read: draw faces with LINE, ARC, CIRCLE and LWPOLYLINE");
    if(!in_block) runs.pop_back();
  }
  // In the plane z = 0 seen from +z (a normal of -z mirrors x, as DXF's arbitrary axis
  // algorithm does), with coordinates of at most 1e100.
  void check_run(DXF_run& r)
  {
    if(in_block) return;
    const double* n = getExtrusion()->getDirection();
    if(std::abs(n[0]) > 1e-12 || std::abs(n[1]) > 1e-12 || n[2] == 0) return refuse(r, "is not in the XY plane");
    for(auto& c : r.curves)
      for(auto* p : {&c.source, &c.through, &c.target}) {
        if(n[2] < 0) (*p)[0] = -(*p)[0];
        for(double x : *p)
          if(!std::isfinite(x) || std::abs(x) > 1e100) return refuse(r, "has a coordinate beyond 1e100 or not finite");
      }
  }
  void end_polyline()
  {
    if(!in_polyline) return;
    in_polyline = false;
    if(in_block) { vertices.clear(); return; }
    DXF_run& r = runs.back();
    const std::size_t n = vertices.size();
    for(std::size_t i = 0; i + (r.closed ? 0 : 1) < n; ++i) {
      const auto& v = vertices[i];
      const auto& w = vertices[(i + 1) % n];
      DXF_curve c{{v[0], v[1]}, {}, {w[0], w[1]}, v[2] != 0};
      if(c.is_arc) { // the bulge is tan(a / 4) of the arc's angle a, counter-clockwise when positive
        const double dx = w[0] - v[0], dy = w[1] - v[1], sagitta = v[2] / 2;
        c.through = {(v[0] + w[0]) / 2 + sagitta * dy, (v[1] + w[1]) / 2 - sagitta * dx};
      }
      r.curves.push_back(c);
    }
    vertices.clear();
    if(n < 2) refuse(r, "has " + std::to_string(n) + " vertices");
    check_run(r);
  }
};

// dxflib trusts a drawing's counts (a polyline's vertices) when it allocates, and takes any text
// for a number: the groups of every entity dxflib reads, in whatever section (it does not ask),
// are checked first, so that a malformed file is refused with the line at fault rather than
// read wrong or not survived.
inline void check_DXF_groups(const std::string& text)
{
  if(text.rfind("AutoCAD Binary DXF", 0) == 0) throw Invalid_input("binary DXF is not read: save the drawing as ASCII DXF");
  std::vector<std::pair<std::size_t, std::size_t>> lines; // [begin, end) of each line, blanks and CR trimmed
  for(std::size_t at = 0; at < text.size();) {
    std::size_t end = text.find('\n', at);
    if(end == std::string::npos) end = text.size();
    std::size_t b = at, e = end;
    while(b < e && (text[b] == ' ' || text[b] == '\t')) ++b;
    while(e > b && (text[e - 1] == ' ' || text[e - 1] == '\t' || text[e - 1] == '\r')) --e;
    lines.emplace_back(b, e);
    at = end + 1;
  }
  const auto line = [&](std::size_t i) { return text.substr(lines[i].first, lines[i].second - lines[i].first); };
  const auto printable = [](std::string v) { // at most 40 bytes, '?' for each byte that is not printable ASCII
    v.resize(std::min<std::size_t>(v.size(), 40));
    for(char& c : v)
      if(c < 0x20 || c > 0x7e) c = '?';
    return v;
  };
  const auto integer = [](const std::string& v, long long& x) {
    if(v.empty() || v.size() > 18) return false;
    char* end = nullptr;
    x = std::strtoll(v.c_str(), &end, 10);
    return *end == '\0';
  };
  const long long groups = (long long)(lines.size() / 2);
  static const char* const entities[] = {"LINE", "ARC", "CIRCLE", "LWPOLYLINE", "POLYLINE", "VERTEX", "SPLINE", "ELLIPSE", "INSERT",
                                         "HATCH", "LEADER", "POINT", "XLINE", "RAY", "SOLID", "TRACE", "3DFACE", "TEXT", "MTEXT",
                                         "DIMENSION", "ATTRIB", "IMAGE"};
  bool in_entity = false;
  for(std::size_t i = 0; i + 1 < lines.size(); i += 2) {
    long long code = 0;
    const std::string value = line(i + 1);
    const auto refuse = [&](const std::string& why) {
      throw Invalid_input("line " + std::to_string(i + 2) + ": group " + std::to_string(code) + " " + why);
    };
    if(!integer(line(i), code)) throw Invalid_input("line " + std::to_string(i + 1) + ": '" + printable(line(i)) + "' is not a group code");
    if(code == 0)
      in_entity = std::any_of(std::begin(entities), std::end(entities), [&](const char* e) { return value == e; });
    if(!in_entity) continue;
    const bool real = (code >= 10 && code <= 59) || (code >= 110 && code <= 149) || (code >= 210 && code <= 239) || (code >= 1010 && code <= 1059);
    const bool whole = (code >= 60 && code <= 79) || (code >= 90 && code <= 99) || (code >= 170 && code <= 179) || (code >= 270 && code <= 289);
    if(real) {
      char* end = nullptr;
      const double x = std::strtod(value.c_str(), &end);
      if(value.empty() || *end != '\0' || !std::isfinite(x)) refuse("has '" + printable(value) + "', not a finite number");
    } else if(whole) {
      long long x = 0;
      if(!integer(value, x) || x < -2147483648LL || x > 2147483647LL) refuse("has '" + printable(value) + "', not a 32-bit integer");
      if(code >= 90 && code <= 99 && x > std::max(groups, 65536LL))
        refuse("counts " + value + ", more than the file's " + std::to_string(groups) + " groups");
    }
  }
}

// One loop: its curves with their ends snapped, and its layer.
struct DXF_loop
{
  std::vector<DXF_curve> curves;
  std::size_t layer = 0;
};

inline std::string xy_text(const std::array<double, 2>& p)
{
  return "(" + shortest_text(p[0]) + ", " + shortest_text(p[1]) + ")";
}

// The closed loops of the runs: curve ends within `tolerance` of each other are one point (the
// first one read), closed runs are loops as drawn, and open runs are chained end to end within
// their layer, where each point must end exactly two of them.
inline std::vector<DXF_loop> DXF_loops(std::vector<DXF_run> runs, const std::vector<std::string>& layers, double tolerance)
{
  // Snap: a grid of cells of the tolerance, each point compared with the 3 x 3 cells around it.
  // Cells are numbered in doubles: far from the origin neighbouring numbers may coincide, which
  // only makes a cell larger.
  // A point read again is snapped as it was the first time, though points kept since may be as near.
  std::map<std::pair<double, double>, std::vector<std::array<double, 2>>> grid;
  std::map<std::array<double, 2>, std::array<double, 2>> snapped;
  const auto snap = [&](std::array<double, 2>& p) {
    const auto [known, added] = snapped.emplace(p, p);
    if(!added) { p = known->second; return; }
    const double i = std::floor(p[0] / tolerance), j = std::floor(p[1] / tolerance);
    for(double a : {i - 1, i, i + 1})
      for(double b : {j - 1, j, j + 1}) {
        const auto it = grid.find({a, b});
        if(it == grid.end()) continue;
        for(const auto& q : it->second)
          if(std::hypot(p[0] - q[0], p[1] - q[1]) <= tolerance) { p = known->second = q; return; }
      }
    grid[{i, j}].push_back(p);
  };
  for(auto& r : runs) {
    for(auto& c : r.curves) { snap(c.source); snap(c.target); }
    r.curves.erase(std::remove_if(r.curves.begin(), r.curves.end(), [](const DXF_curve& c) { return !c.is_arc && c.source == c.target; }),
                   r.curves.end());
    for(const auto& c : r.curves)
      if(c.is_arc && c.source == c.target && !(r.closed && r.curves.size() == 1))
        throw Invalid_input(r.entity + " on layer '" + layers[r.layer] + "' is an arc whose ends are closer than the drawing's tolerance " +
                            shortest_text(tolerance));
  }
  std::vector<DXF_loop> loops;
  std::map<std::pair<std::size_t, std::array<double, 2>>, std::vector<std::size_t>> open_at; // (layer, point) -> open runs ending there
  for(std::size_t k = 0; k < runs.size(); ++k) {
    const DXF_run& r = runs[k];
    if(r.curves.empty()) continue;
    if(r.closed) {
      loops.push_back({r.curves, r.layer});
    } else {
      open_at[{r.layer, r.curves.front().source}].push_back(k);
      open_at[{r.layer, r.curves.back().target}].push_back(k);
    }
  }
  for(const auto& [at, ending] : open_at)
    if(ending.size() != 2)
      throw Invalid_input("layer '" + layers[at.first] + "': " + std::to_string(ending.size()) + " open curve" +
                          (ending.size() == 1 ? " ends" : "s end") + " at " + xy_text(at.second) + " (" + runs[ending[0]].entity +
                          "); each end of a line or arc must meet exactly one other of its layer, within " + shortest_text(tolerance));
  std::vector<bool> used(runs.size(), false);
  for(std::size_t k = 0; k < runs.size(); ++k) {
    if(runs[k].closed || runs[k].curves.empty() || used[k]) continue;
    DXF_loop loop{{}, runs[k].layer};
    std::size_t at = k;
    bool forward = true;
    while(!used[at]) { // walk the chain, each run the way it continues the loop
      used[at] = true;
      std::vector<DXF_curve> cs = runs[at].curves;
      if(!forward) {
        std::reverse(cs.begin(), cs.end());
        for(auto& c : cs) std::swap(c.source, c.target);
      }
      loop.curves.insert(loop.curves.end(), cs.begin(), cs.end());
      const auto& next = open_at[{loop.layer, loop.curves.back().target}];
      at = next[0] == at ? next[1] : next[0];
      forward = runs[at].curves.front().source == loop.curves.back().target;
    }
    loops.push_back(loop);
  }
  return loops;
}

} // namespace internal

namespace IO {

/// \ingroup PkgSubmap2IO
/// Reads the faces of a planar drawing, the text of an ASCII DXF file, with dxflib into `out`.
/// - **Curves.** `LINE`, `ARC`, `CIRCLE`, and `LWPOLYLINE` or `POLYLINE` (with bulges: arcs), in
///   the plane z = 0 (an extrusion direction of -z, as CAD programs write for a mirrored arc, is
///   taken). Entities of block definitions are not drawn; `INSERT`, `ELLIPSE` and `SPLINE` are
///   refused. Text, dimensions, hatches and points are ignored.
/// - **Loops.** Curve ends closer than `tolerance` times the drawing's extent (the diagonal of
///   the box around its curve ends, at least 1) are one point. A closed polyline or a circle is
///   a loop as drawn; lines, arcs and open polylines are chained end to end within their layer
///   into loops, so that every end meets exactly one other.
/// - **Faces.** On each layer, a loop inside an even number of the layer's other loops bounds a
///   face, and the loops directly inside it are its holes, as in a hatch's even-odd rule. The
///   face's layer is its region. Faces of different layers may share curves; a face of another
///   layer inside a face is cut out of it when the model is built (`build_planar_model()`).
/// \throws Invalid_input if the file cannot be read, is binary DXF, or has, in an entity, a
///         group whose value is not the number its code calls for (naming the line) or a count
///         beyond the file's number of groups; for an entity refused above
///         (naming the entity by its place in the file from 0, its type and its layer), for an
///         end of a line or arc that meets no other of its layer or several, for two loops of a
///         layer that coincide, and for a drawing without a loop.
template <class K>
void read_DXF_text(const std::string& file, DXF_drawing<K>& out, double tolerance = 1e-9)
{
  internal::check_DXF_groups(file);
  std::istringstream text(file);
  internal::DXF_collector collector;
  DL_Dxf dxf;
  if(!dxf.in(text, &collector)) throw Invalid_input("dxflib cannot read it");
  collector.finish();
  if(!collector.error.empty()) throw Invalid_input(collector.error);
  double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
  for(const auto& r : collector.runs)
    for(const auto& c : r.curves)
      for(const auto* p : {&c.source, &c.target})
        for(int i = 0; i < 2; ++i) lo[i] = std::min(lo[i], (*p)[i]), hi[i] = std::max(hi[i], (*p)[i]);
  const double extent = lo[0] <= hi[0] ? std::hypot(hi[0] - lo[0], hi[1] - lo[1]) : 0;
  const std::vector<internal::DXF_loop> loops = internal::DXF_loops(collector.runs, collector.layers, tolerance * std::max(extent, 1.0));
  if(loops.empty()) throw Invalid_input("no closed loop to mesh");

  // Nesting, decided exactly on the true curves: the loops of a layer as the rings of one face.
  using Point = internal::Exact_circle_traits::Point_2;
  const auto segment = [](const internal::DXF_curve& c) {
    Curve_segment_2<K> s;
    s.source = typename K::Point_2(c.source[0], c.source[1]);
    s.target = typename K::Point_2(c.target[0], c.target[1]);
    s.is_arc = c.is_arc;
    if(c.is_arc) s.through = typename K::Point_2(c.through[0], c.through[1]);
    return s;
  };
  std::vector<Curve_ring_2<K>> rings;
  for(const auto& loop : loops) {
    rings.emplace_back();
    for(const auto& c : loop.curves) rings.back().push_back(segment(c));
  }
  std::vector<std::size_t> depth(loops.size(), 0), parent(loops.size(), loops.size());
  for(std::size_t l = 0; l < collector.layers.size(); ++l) {
    Curve_polygon_2<K> layer;
    std::vector<std::size_t> of; // ring -> loop
    for(std::size_t k = 0; k < loops.size(); ++k)
      if(loops[k].layer == l) { layer.rings.push_back(rings[k]); of.push_back(k); }
    if(of.empty()) continue;
    const std::vector<internal::Curve_piece> pieces = internal::x_monotone_pieces(layer);
    std::vector<std::size_t> begin(of.size() + 1, pieces.size()); // pieces come ring by ring
    for(std::size_t i = pieces.size(); i-- > 0;) begin[pieces[i].ring] = i;
    for(std::size_t a = of.size(); a-- > 0;) begin[a] = std::min(begin[a], begin[a + 1]);
    std::vector<CGAL::Bbox_2> box(of.size());
    for(const auto& c : pieces) box[c.ring] += c.curve.bbox();
    const internal::Exact_circle_traits traits;
    const auto on = [&](std::size_t ring, const Point& p) {
      for(std::size_t i = begin[ring]; i < begin[ring + 1]; ++i) {
        const auto& c = pieces[i].curve;
        if(traits.compare_x_2_object()(c.left(), p) != CGAL::LARGER && traits.compare_x_2_object()(p, c.right()) != CGAL::LARGER &&
           traits.compare_y_at_x_2_object()(p, c) == CGAL::EQUAL)
          return true;
      }
      return false;
    };
    // inside[a][b]: loop a lies inside loop b. Loops that do not cross lie on one side of each
    // other, which any point of a off b tells.
    std::vector<std::vector<char>> inside(of.size(), std::vector<char>(of.size(), 0));
    for(std::size_t a = 0; a < of.size(); ++a)
      for(std::size_t b = 0; b < of.size(); ++b) {
        if(a == b || box[a].xmin() < box[b].xmin() || box[a].xmax() > box[b].xmax() || box[a].ymin() < box[b].ymin() ||
           box[a].ymax() > box[b].ymax())
          continue;
        bool found = false;
        for(std::size_t i = begin[a]; i < begin[a + 1] && !found; ++i)
          if(!on(b, pieces[i].curve.source())) {
            found = true;
            inside[a][b] = internal::ring_contains(pieces.begin() + begin[b], pieces.begin() + begin[b + 1], pieces[i].curve.source());
          }
        if(!found)
          throw Invalid_input("layer '" + collector.layers[l] + "' has two loops on the same curves, through " +
                              internal::xy_text(loops[of[a]].curves.front().source));
        if(inside[a][b]) ++depth[of[a]];
      }
    for(std::size_t a = 0; a < of.size(); ++a) // a hole's face: the loop around it one level up
      for(std::size_t b = 0; b < of.size(); ++b)
        if(depth[of[a]] % 2 == 1 && inside[a][b] && depth[of[b]] + 1 == depth[of[a]]) parent[of[a]] = of[b];
  }
  std::vector<std::size_t> kept_layer(collector.layers.size(), collector.layers.size());
  DXF_drawing<K> drawing;
  for(std::size_t k = 0; k < loops.size(); ++k) {
    if(depth[k] % 2 == 1) continue;
    Curve_polygon_2<K> face;
    face.rings.push_back(rings[k]);
    for(std::size_t h = 0; h < loops.size(); ++h)
      if(parent[h] == k) face.rings.push_back(rings[h]);
    std::size_t& layer = kept_layer[loops[k].layer];
    if(layer == collector.layers.size()) { layer = drawing.layers.size(); drawing.layers.push_back(collector.layers[loops[k].layer]); }
    drawing.faces.push_back(std::move(face));
    drawing.layer.push_back(layer);
  }
  out = std::move(drawing);
}

/// \ingroup PkgSubmap2IO
/// Same as `read_DXF_text()`, from a file of at most 256 MiB.
/// \throws Invalid_input as `read_DXF_text()` does, as `DXF 'PATH': ...`, and if the file
///         cannot be read, is a directory or is longer.
template <class K>
void read_DXF_file(const std::string& path, DXF_drawing<K>& out, double tolerance = 1e-9)
{
  const std::string text = internal::read_text_file(path);
  try {
    read_DXF_text(text, out, tolerance);
  } catch(const Invalid_input& e) {
    throw Invalid_input("DXF '" + path + "': " + e.what());
  }
}

} // namespace IO
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_IO_READ_DXF_H
