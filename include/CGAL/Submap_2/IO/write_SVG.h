// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: an SVG picture of a face's mesh, its vertex types and a legend; or of a model's
// mesh, its regions and curves.
#ifndef CGAL_SUBMAP_2_IO_WRITE_SVG_H
#define CGAL_SUBMAP_2_IO_WRITE_SVG_H

#include <CGAL/Submap_2/IO/write_MSH.h>
#include <CGAL/Submap_2/Quad_mesh_2.h>
#include <CGAL/Submap_2/Submap_boundary_2.h>

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Submap_2 {
namespace IO {

/// \ingroup PkgSubmap2IO
/// Draws the quads (all of them up to `max_quads`, then only the boundary), the polygon, and
/// its vertices coloured by type: END red, SIDE grey, CORNER blue, REVERSAL purple; virtual
/// vertices (and the vertices templates made corners) hollow; feature chains in orange.
/// `title` goes above the legend.
template <class K>
bool write_SVG(std::ostream& out, const Submap_boundary_2<K>& boundary, const Quad_mesh_2<K>& mesh,
               const std::string& title, std::size_t max_quads = 200000)
{
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for(const auto& v : boundary.vertices) {
    const double x = CGAL::to_double(v.point.x()), y = CGAL::to_double(v.point.y());
    xmin = std::min(xmin, x); xmax = std::max(xmax, x); ymin = std::min(ymin, y); ymax = std::max(ymax, y);
  }
  const double size = 800, margin = 20, legend = 150;
  const double scale = (size - 2 * margin) / std::max({xmax - xmin, ymax - ymin, 1e-300});
  const double w = (xmax - xmin) * scale + 2 * margin + legend, h = std::max((ymax - ymin) * scale + 2 * margin, 160.0);
  const auto X = [&](const typename K::Point_2& p) { return margin + (CGAL::to_double(p.x()) - xmin) * scale; };
  const auto Y = [&](const typename K::Point_2& p) { return h - margin - (CGAL::to_double(p.y()) - ymin) * scale; };
  out.precision(6);
  out << std::fixed;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h << "\" viewBox=\"0 0 " << w << ' '
      << h << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if(mesh.number_of_quads() <= max_quads) {
    out << "<path fill=\"#dbe9f6\" stroke=\"#36618e\" stroke-width=\"0.6\" d=\"";
    for(const auto& q : mesh.quads) {
      out << 'M' << X(mesh.points[q[0]]) << ',' << Y(mesh.points[q[0]]);
      for(int c = 1; c < 4; ++c) out << 'L' << X(mesh.points[q[c]]) << ',' << Y(mesh.points[q[c]]);
      out << 'Z';
    }
    out << "\"/>\n";
  }
  out << "<path fill=\"none\" stroke=\"black\" stroke-width=\"1.6\" d=\"";
  for(std::size_t l = 0; l < boundary.number_of_loops(); ++l) {
    for(std::size_t v = boundary.loop_begin[l]; v < boundary.loop_begin[l + 1]; ++v)
      out << (v == boundary.loop_begin[l] ? 'M' : 'L') << X(boundary.vertices[v].point) << ',' << Y(boundary.vertices[v].point);
    out << 'Z';
  }
  out << "\"/>\n";
  for(std::size_t v = 0; v < boundary.vertices.size(); ++v) { // feature chains, in orange
    const std::size_t u = boundary.next(v);
    if(boundary.vertices[v].feature >= 0 && boundary.vertices[v].feature == boundary.vertices[u].feature)
      out << "<line x1=\"" << X(boundary.vertices[v].point) << "\" y1=\"" << Y(boundary.vertices[v].point) << "\" x2=\""
          << X(boundary.vertices[u].point) << "\" y2=\"" << Y(boundary.vertices[u].point)
          << "\" stroke=\"#f08c00\" stroke-width=\"4\"/>\n";
  }
  const char* colour[] = {"#7b2cbf", "#1f5fd1", "#8a8a8a", "#d62828"}; // alpha + 2
  for(const auto& v : boundary.vertices) {
    const char* c = colour[std::max(-2, std::min(1, v.type)) + 2];
    out << "<circle cx=\"" << X(v.point) << "\" cy=\"" << Y(v.point) << "\" r=\"5\" stroke=\"" << c << "\" stroke-width=\"2\" fill=\""
        << (v.is_virtual || v.template_corner ? "white" : c) << "\"/>\n";
  }
  const double lx = w - legend + 10;
  out << "<g font-family=\"sans-serif\" font-size=\"13\">\n<text x=\"" << lx << "\" y=\"24\" font-weight=\"bold\">" << title << "</text>\n";
  const char* names[] = {"REVERSAL", "CORNER", "SIDE", "END"};
  for(int t = 3, row = 0; t >= 0; --t, ++row) {
    const double y = 50 + 22 * row;
    out << "<circle cx=\"" << lx + 6 << "\" cy=\"" << y - 4 << "\" r=\"5\" fill=\"" << colour[t] << "\"/><text x=\"" << lx + 18
        << "\" y=\"" << y << "\">" << names[t] << "</text>\n";
  }
  out << "<circle cx=\"" << lx + 6 << "\" cy=\"" << 50 + 22 * 4 - 4 << "\" r=\"5\" fill=\"white\" stroke=\"black\" stroke-width=\"2\"/><text x=\""
      << lx + 18 << "\" y=\"" << 50 + 22 * 4 << "\">virtual</text>\n";
  out << "<line x1=\"" << lx << "\" y1=\"" << 50 + 22 * 5 - 4 << "\" x2=\"" << lx + 12 << "\" y2=\"" << 50 + 22 * 5 - 4
      << "\" stroke=\"#f08c00\" stroke-width=\"4\"/><text x=\"" << lx + 18 << "\" y=\"" << 50 + 22 * 5 << "\">feature</text>\n";
  out << "<text x=\"" << lx << "\" y=\"" << 50 + 22 * 6 << "\">" << mesh.number_of_quads() << " quads</text>\n</g>\n</svg>\n";
  return static_cast<bool>(out);
}

/// \ingroup PkgSubmap2IO
/// Draws a model's mesh (`submap_model_2()`): the quads filled in the colour of their region
/// (the face map `"f:region"`; all of them up to `max_quads`, else only the curves), the edges
/// on model curves (the edge map `"e:curve"`) in black, and a legend of the regions, named by
/// `names.regions` (else "region R"; the first 40 of them). Colours repeat after 12 regions.
template <class Point_3>
bool write_SVG(std::ostream& out, const CGAL::Surface_mesh<Point_3>& sm, const MSH_names& names, const std::string& title,
               std::size_t max_quads = 200000)
{
  using SM = CGAL::Surface_mesh<Point_3>;
  const auto region = sm.template property_map<typename SM::Face_index, std::size_t>("f:region");
  const auto curve = sm.template property_map<typename SM::Edge_index, std::size_t>("e:curve");
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for(auto v : sm.vertices()) {
    const double x = CGAL::to_double(sm.point(v).x()), y = CGAL::to_double(sm.point(v).y());
    xmin = std::min(xmin, x); xmax = std::max(xmax, x); ymin = std::min(ymin, y); ymax = std::max(ymax, y);
  }
  std::size_t regions = 1;
  if(region.second)
    for(auto f : sm.faces()) regions = std::max(regions, region.first[f] + 1);
  const double size = 800, margin = 20, legend = 180;
  const double scale = (size - 2 * margin) / std::max({xmax - xmin, ymax - ymin, 1e-300});
  const double w = std::max((xmax - xmin) * scale, 0.0) + 2 * margin + legend;
  const double h = std::max({(ymax - ymin) * scale + 2 * margin, 60.0 + 20.0 * double(std::min<std::size_t>(regions, 40))});
  const auto X = [&](const Point_3& p) { return margin + (CGAL::to_double(p.x()) - xmin) * scale; };
  const auto Y = [&](const Point_3& p) { return h - margin - (CGAL::to_double(p.y()) - ymin) * scale; };
  const char* colour[] = {"#8dd3c7", "#ffffb3", "#bebada", "#fb8072", "#80b1d3", "#fdb462",
                          "#b3de69", "#fccde5", "#d9d9d9", "#bc80bd", "#ccebc5", "#ffed6f"};
  out.precision(6);
  out << std::fixed;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h << "\" viewBox=\"0 0 " << w << ' '
      << h << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if(sm.number_of_faces() <= max_quads) {
    // One path per region, its quads' outlines thin and grey.
    std::vector<std::vector<typename SM::Face_index>> by_region(regions);
    for(auto f : sm.faces()) by_region[region.second ? region.first[f] : 0].push_back(f);
    for(std::size_t r = 0; r < regions; ++r) {
      if(by_region[r].empty()) continue;
      out << "<path fill=\"" << colour[r % 12] << "\" stroke=\"#5a5a5a\" stroke-width=\"0.4\" d=\"";
      for(auto f : by_region[r]) {
        char op = 'M';
        for(auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) { out << op << X(sm.point(v)) << ',' << Y(sm.point(v)); op = 'L'; }
        out << 'Z';
      }
      out << "\"/>\n";
    }
  }
  out << "<path fill=\"none\" stroke=\"black\" stroke-width=\"1.6\" d=\"";
  for(auto e : sm.edges()) {
    if(curve.second ? curve.first[e] == no_curve : !sm.is_border(e)) continue;
    const auto hd = sm.halfedge(e);
    out << 'M' << X(sm.point(sm.source(hd))) << ',' << Y(sm.point(sm.source(hd))) << 'L' << X(sm.point(sm.target(hd))) << ','
        << Y(sm.point(sm.target(hd)));
  }
  out << "\"/>\n";
  const auto text = [](const std::string& t) { // as XML character data
    std::string x;
    for(char c : t) x += c == '&' ? "&amp;" : c == '<' ? "&lt;" : c == '>' ? "&gt;" : std::string(1, c);
    return x;
  };
  const double lx = w - legend + 10;
  out << "<g font-family=\"sans-serif\" font-size=\"13\">\n<text x=\"" << lx << "\" y=\"24\" font-weight=\"bold\">" << text(title) << "</text>\n";
  const std::size_t shown = std::min<std::size_t>(regions, 40);
  for(std::size_t r = 0; r < shown; ++r) {
    const double y = 48 + 20 * double(r);
    const std::string name = r < names.regions.size() ? names.regions[r] : "region " + std::to_string(r);
    out << "<rect x=\"" << lx << "\" y=\"" << y - 11 << "\" width=\"12\" height=\"12\" fill=\"" << colour[r % 12]
        << "\" stroke=\"#5a5a5a\"/><text x=\"" << lx + 18 << "\" y=\"" << y << "\">" << text(name) << "</text>\n";
  }
  out << "<text x=\"" << lx << "\" y=\"" << 48 + 20 * double(shown) << "\">" << sm.number_of_faces() << " quads"
      << (regions > shown ? ", " + std::to_string(regions - shown) + " more regions" : std::string()) << "</text>\n</g>\n</svg>\n";
  return static_cast<bool>(out);
}

} // namespace IO
} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_IO_WRITE_SVG_H
