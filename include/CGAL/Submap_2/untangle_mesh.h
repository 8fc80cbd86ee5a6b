// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2 stage 5b: untangling, for the fills whose interpolation folded.
#ifndef CGAL_SUBMAP_2_UNTANGLE_MESH_H
#define CGAL_SUBMAP_2_UNTANGLE_MESH_H

#include <CGAL/Submap_2/Quad_mesh_2.h>
#include <CGAL/Submap_2/internal/deadline.h>
#include <CGAL/Submap_2/internal/grid_stencil.h>
#include <CGAL/Submap_2/measure_quality.h>

#include <CGAL/assertions.h>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// What the untangling did.
struct Untangling_report
{
  std::size_t inverted_before = 0; ///< inverted quads of the fill
  std::size_t inverted_after = 0;  ///< inverted quads left (0 for a mesh `submap_2()` returns)
  int epsilon_steps = 0;   ///< rounds of the regularisation (the outer loop), over every region
  int newton_steps = 0;    ///< Newton steps in all
  double min_corner_jacobian = 0; ///< the worst corner of any quad at the end, over the size squared
  bool stopped_by_time_limit = false; ///< the run's time limit ended it early
  /// A quad corner whose three nodes are boundary nodes is inverted: no placement of the
  /// interior repairs it, so nothing was tried.
  bool pinned_by_boundary = false;
};

namespace internal {

// The untangler of Garanzha, Kaporin, Kudryavtseva, Protais, Ray and Sokolov, "Foldover-free
// maps in 50 lines of code" (SIGGRAPH 2021), on the corner triangles of the quads (each quad as
// its four corners, so that every corner of every quad ends convex). Each corner, its edges
// (a, b) along i and k divided by the size h, has the energy
//   ((1 - theta) (|a|^2 + |b|^2) + theta (1 + D^2)) / chi(D, eps),  D = det(a, b),
//   chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2,
// finite for every placement and, as eps goes to 0, a barrier against D <= 0 whose minimum is
// the square corner. It is minimised over the interior nodes (the boundary is fixed) by Newton's
// method, each corner's 4x4 Hessian projected onto the positive semi-definite matrices and the
// sparse system solved by Eigen's Cholesky factorisation, with eps lowered by the paper's rule
// from the worst D, until no corner is inverted and the energy has settled. Only the nodes
// marked free move; the energy is over the quads that have one.
template <class K>
class Foldover_free_untangler
{
  using Vector4 = Eigen::Matrix<double, 4, 1>;
  using Matrix4 = Eigen::Matrix<double, 4, 4>;

public:
  static constexpr double theta = 1.0 / 128; // weight of the area term, as in the paper's code
  static constexpr int max_epsilon_steps = 100;
  static constexpr int max_newton_steps = 5; // per eps: the next eps starts from there anyway
  // A Newton step's work per quad with a free node (assembly, factorisation, line search), in
  // reference seconds (internal::add_work()): Liberation Mono "4"'s 510 steps over 1,424 quads.
  static constexpr double seconds_per_quad_step = 8.6e-6;

  Foldover_free_untangler(Grid_stencil<K>& g, const std::vector<std::uint8_t>& free) : m_g(g), m_unknown(g.x.size(), -1)
  {
    const auto& mesh = g.mesh;
    for(std::size_t v = 0; v < m_unknown.size(); ++v)
      if(free[v]) m_unknown[v] = m_unknowns++;
    for(std::uint32_t q = 0; q < mesh.number_of_quads(); ++q)
      if(std::any_of(mesh.quads[q].begin(), mesh.quads[q].end(), [&](std::uint32_t v) { return free[v] != 0; })) m_quads.push_back(q);
    // The size: the mean quad's side, from the area of the whole mesh (which folds do not
    // change; a small folded region's signed area can be near 0).
    double area = 0;
    for(std::uint32_t q = 0; q < mesh.number_of_quads(); ++q) {
      std::array<double, 4> x, y;
      for(int c = 0; c < 4; ++c) { x[c] = g.x[mesh.quads[q][c]]; y[c] = g.y[mesh.quads[q][c]]; }
      area += 0.5 * twice_area(x, y);
    }
    m_h = std::sqrt(std::abs(area) / std::max<std::size_t>(1, mesh.number_of_quads()));
    // The Hessian's pattern is the same at every Newton step: made and ordered once, with the
    // place in its values of each entry the assembly adds, in the order it adds them.
    std::vector<Eigen::Triplet<double>> pattern;
    pattern.reserve(m_quads.size() * 4 * 21 + 2 * m_unknowns);
    for(std::uint32_t q : m_quads)
      for(int c = 0; c < 4; ++c)
        for_each_lower_entry(unknowns_of(corner_nodes(q, c)), [&](int, int, long row, long col) { pattern.emplace_back(row, col, 0.0); });
    for(long i = 0; i < 2 * m_unknowns; ++i) pattern.emplace_back(i, i, 0.0);
    m_hessian.resize(2 * m_unknowns, 2 * m_unknowns);
    m_hessian.setFromTriplets(pattern.begin(), pattern.end());
    m_place.reserve(pattern.size());
    for(const auto& t : pattern) {
      const int* rows = m_hessian.innerIndexPtr();
      const int* first = rows + m_hessian.outerIndexPtr()[t.col()];
      const int* last = rows + m_hessian.outerIndexPtr()[t.col() + 1];
      m_place.push_back(static_cast<std::uint32_t>(std::lower_bound(first, last, t.row()) - rows));
    }
    if(m_unknowns > 0) m_solver.analyzePattern(m_hessian);
  }

  // Untangles the stencil's coordinates in place, in at most `rounds` rounds of eps; returns
  // true if no corner is inverted.
  bool run(Untangling_report& report, int rounds = max_epsilon_steps)
  {
    if(m_unknowns == 0 || !(m_h > 0)) return false;
    double eps = 1;
    double detmin = min_det();
    for(int round = 0; round < rounds; ++round, ++report.epsilon_steps) {
      if(out_of_time()) { report.stopped_by_time_limit = true; break; }
      const double before = energy(eps);
      minimise(eps, report);
      const double after = energy(eps);
      detmin = min_det();
      // Done once no corner is inverted and the energy, a pure barrier by then, has settled.
      if(detmin > 0 && eps <= 1e-9 && std::abs(before - after) <= 1e-4 * after) break;
      const double sigma = std::max(1 - after / before, 0.1);
      const double mu = (1 - sigma) * chi(detmin, eps);
      eps = detmin < mu ? std::max(1e-9, 2 * std::sqrt(mu * (mu - detmin))) : 1e-9;
    }
    report.min_corner_jacobian = detmin;
    return detmin > 0;
  }

  // The energy of one corner (u: its two edges over the size), its gradient g and its Hessian H
  // in u, projected onto the positive semi-definite matrices (tested against an eigensolver's).
  // H = a I + b HD + beta (u dD' + dD u') + gamma dD dD', with HD the Hessian of the
  // determinant: its eigenspaces E+ and E- (eigenvalues 1 and -1) do not depend on u, so H's
  // eigenvectors are known but for one angle. With u = (P, M) in them, dD = HD u = (P, -M):
  // across P in E+ the eigenvalue is a + b, across M in E- it is a - b, and the plane of P and
  // M holds a symmetric 2 x 2 block. Clamping the four eigenvalues in closed form is the same
  // projection as an iterative eigensolver's, to rounding, at a tenth of its cost (with the
  // eigensolver, the corners' Hessians were a third of the untangler's time).
  static double corner_energy(const Vector4& u, double eps, Vector4& g, Matrix4& H)
  {
    const double D = det(u);
    const double s = std::sqrt(eps * eps + D * D);
    const double c = chi(D, eps), c1 = 0.5 * (1 + D / s), c2 = 0.5 * eps * eps / (s * s * s);
    const double N = (1 - theta) * u.squaredNorm() + theta * (1 + D * D);
    Vector4 dD;
    dD << u[3], -u[2], -u[1], u[0];
    const Vector4 dN = 2 * (1 - theta) * u + 2 * theta * D * dD;
    g = dN / c - N * c1 / (c * c) * dD;
    const double a = 2 * (1 - theta) / c, b = 2 * theta * D / c - N * c1 / (c * c);
    const double beta = -2 * (1 - theta) * c1 / (c * c);
    const double gamma = 2 * theta / c - 4 * theta * D * c1 / (c * c) - N * c2 / (c * c) + 2 * N * c1 * c1 / (c * c * c);
    // E+ has the orthonormal basis (1, 0, 0, 1) r, (0, 1, -1, 0) r; E- (1, 0, 0, -1) r, (0, 1, 1, 0) r.
    const double r = std::sqrt(0.5);
    const double P0 = r * (u[0] + u[3]), P1 = r * (u[1] - u[2]), M0 = r * (u[0] - u[3]), M1 = r * (u[1] + u[2]);
    const double p = std::sqrt(P0 * P0 + P1 * P1), m = std::sqrt(M0 * M0 + M1 * M1);
    const double pc = p > 0 ? P0 / p : 1, ps = p > 0 ? P1 / p : 0, mc = m > 0 ? M0 / m : 1, ms = m > 0 ? M1 / m : 0;
    Vector4 along_p, across_p, along_m, across_m;
    along_p << r * pc, r * ps, -r * ps, r * pc;
    across_p << -r * ps, r * pc, -r * pc, -r * ps;
    along_m << r * mc, r * ms, r * ms, -r * mc;
    across_m << -r * ms, r * mc, r * mc, r * ms;
    // The block on (along_p, along_m), its larger eigenvalue's eigenvector from the better
    // conditioned of its two rows.
    const double x = a + b + (2 * beta + gamma) * p * p, y = a - b + (gamma - 2 * beta) * m * m, z = -gamma * p * m;
    const double mid = 0.5 * (x + y), half = std::sqrt(0.25 * (x - y) * (x - y) + z * z);
    const double l1 = mid + half, l2 = mid - half;
    double e0 = z, e1 = l1 - x;
    if(std::abs(l1 - y) >= std::abs(l1 - x)) { e0 = l1 - y; e1 = z; }
    const double e = std::sqrt(e0 * e0 + e1 * e1);
    if(e > 0) { e0 /= e; e1 /= e; } else { e0 = 1; e1 = 0; }
    const Vector4 v1 = e0 * along_p + e1 * along_m, v2 = e0 * along_m - e1 * along_p;
    H = std::max(a + b, 0.0) * across_p * across_p.transpose() + std::max(a - b, 0.0) * across_m * across_m.transpose() +
        std::max(l1, 0.0) * v1 * v1.transpose() + std::max(l2, 0.0) * v2 * v2.transpose();
    return N / c;
  }

private:
  static double chi(double D, double eps)
  {
    const double s = std::sqrt(eps * eps + D * D);
    return D > 0 ? 0.5 * (D + s) : 0.5 * eps * eps / (s - D); // the same, without cancellation
  }

  // A corner's node, then the next and the previous around its quad.
  std::array<std::uint32_t, 3> corner_nodes(std::uint32_t q, int c) const
  {
    const auto& quad = m_g.mesh.quads[q];
    return {{quad[c], quad[(c + 1) % 4], quad[(c + 3) % 4]}};
  }

  // The corner's edges (a, b), divided by the size, from its node; its three nodes.
  Vector4 corner(std::uint32_t q, int c, std::array<std::uint32_t, 3>& nodes) const
  {
    nodes = corner_nodes(q, c);
    Vector4 u;
    u << (m_g.x[nodes[1]] - m_g.x[nodes[0]]) / m_h, (m_g.y[nodes[1]] - m_g.y[nodes[0]]) / m_h,
         (m_g.x[nodes[2]] - m_g.x[nodes[0]]) / m_h, (m_g.y[nodes[2]] - m_g.y[nodes[0]]) / m_h;
    return u;
  }

  static double det(const Vector4& u) { return u[0] * u[3] - u[1] * u[2]; }

  // The unknowns of a corner's six coordinates (its nodes' x and y), -1 where a node is fixed.
  std::array<long, 6> unknowns_of(const std::array<std::uint32_t, 3>& nodes) const
  {
    std::array<long, 6> k;
    for(int i = 0; i < 6; ++i) {
      const long u = m_unknown[nodes[i / 2]];
      k[i] = u < 0 ? -1 : 2 * u + i % 2;
    }
    return k;
  }

  // f(i, j, row, col) for each of a corner's Hessian entries in the lower triangle, the
  // factorisation's (row >= col), in the order the assembly adds them.
  template <class F>
  static void for_each_lower_entry(const std::array<long, 6>& k, F f)
  {
    for(int i = 0; i < 6; ++i)
      if(k[i] >= 0)
        for(int j = 0; j < 6; ++j)
          if(k[j] >= 0 && k[j] <= k[i]) f(i, j, k[i], k[j]);
  }

  double min_det() const
  {
    double worst = 1e300;
    std::array<std::uint32_t, 3> nodes;
    for(std::uint32_t q : m_quads)
      for(int c = 0; c < 4; ++c) worst = std::min(worst, det(corner(q, c, nodes)));
    return worst;
  }

  double energy(double eps) const
  {
    double total = 0;
    std::array<std::uint32_t, 3> nodes;
    for(std::uint32_t q : m_quads)
      for(int c = 0; c < 4; ++c) {
        const Vector4 u = corner(q, c, nodes);
        const double D = det(u);
        total += ((1 - theta) * u.squaredNorm() + theta * (1 + D * D)) / chi(D, eps);
      }
    return total;
  }

  // Newton steps on the energy at this eps, with a backtracking line search.
  void minimise(double eps, Untangling_report& report)
  {
    const Eigen::Index n = 2 * static_cast<Eigen::Index>(m_unknowns);
    // u = A p / h for the corner's nodes p = (p0, p1, p2): a = p1 - p0, b = p2 - p0.
    static const Eigen::Matrix<double, 4, 6> A = (Eigen::Matrix<double, 4, 6>() <<
      -1, 0, 1, 0, 0, 0,
      0, -1, 0, 1, 0, 0,
      -1, 0, 0, 0, 1, 0,
      0, -1, 0, 0, 0, 1).finished();
    for(int step = 0; step < max_newton_steps; ++step, ++report.newton_steps) {
      if(out_of_time()) { report.stopped_by_time_limit = true; return; }
      add_work(double(m_quads.size()) * seconds_per_quad_step);
      Eigen::VectorXd gradient = Eigen::VectorXd::Zero(n);
      // -0 + x is x, so each entry is the sum, in the same order, that Eigen's
      // setFromTriplets() would make of the same entries: the same bits.
      double* value = m_hessian.valuePtr();
      std::fill(value, value + m_hessian.nonZeros(), -0.0);
      std::size_t added = 0;
      double total = 0;
      std::array<std::uint32_t, 3> nodes;
      for(std::uint32_t q : m_quads)
        for(int c = 0; c < 4; ++c) {
          const Vector4 u = corner(q, c, nodes);
          Vector4 g;
          Matrix4 H;
          total += corner_energy(u, eps, g, H);
          const Eigen::Matrix<double, 6, 1> gx = A.transpose() * g / m_h;
          const Eigen::Matrix<double, 6, 6> Hx = A.transpose() * H * A / (m_h * m_h);
          const std::array<long, 6> k = unknowns_of(nodes);
          for(int i = 0; i < 6; ++i)
            if(k[i] >= 0) gradient[k[i]] += gx[i];
          for_each_lower_entry(k, [&](int i, int j, long, long) { value[m_place[added++]] += Hx(i, j); });
        }
      for(Eigen::Index i = 0; i < n; ++i) value[m_place[added++]] += 1e-12; // keeps the factorisation definite
      m_solver.factorize(m_hessian);
      if(m_solver.info() != Eigen::Success) return;
      const Eigen::VectorXd d = m_solver.solve(-gradient);
      const double slope = gradient.dot(d);
      if(!(slope < 0) || -slope <= 1e-7 * total) return; // converged
      // Backtracking: the energy is finite everywhere (eps > 0), so any step can be tried.
      const std::vector<double> x0 = m_g.x, y0 = m_g.y;
      double t = 1;
      for(int halvings = 0;; ++halvings, t *= 0.5) {
        for(std::size_t v = 0; v < m_unknown.size(); ++v)
          if(m_unknown[v] >= 0) {
            m_g.x[v] = x0[v] + t * d[2 * m_unknown[v]];
            m_g.y[v] = y0[v] + t * d[2 * m_unknown[v] + 1];
          }
        if(energy(eps) <= total + 1e-4 * t * slope) break;
        if(halvings == 40) { m_g.x = x0; m_g.y = y0; return; }
      }
      if(t * std::sqrt(d.squaredNorm()) < 1e-9 * m_h * std::sqrt(double(n))) return;
    }
  }

  Grid_stencil<K>& m_g;
  std::vector<long> m_unknown; // index of a node's unknowns, or -1 for a fixed node
  long m_unknowns = 0;
  std::vector<std::uint32_t> m_quads; // those with a free node
  double m_h = 0;
  Eigen::SparseMatrix<double> m_hessian;   // a Newton step's, its lower triangle
  std::vector<std::uint32_t> m_place;      // where in its values each added entry goes
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> m_solver; // ordered once, for m_hessian's pattern
};

template <class K>
std::size_t count_inverted(const Grid_stencil<K>& g)
{
  std::size_t n = 0;
  for(std::uint32_t q = 0; q < g.mesh.number_of_quads(); ++q) n += g.quad_quality(q) <= 0;
  return n;
}

// Whether an inverted quad has a corner whose three nodes are boundary nodes and whose
// Jacobian is not positive: no placement of the interior nodes repairs that corner.
template <class K>
bool has_pinned_fold(const Grid_stencil<K>& g)
{
  for(std::uint32_t q = 0; q < g.mesh.number_of_quads(); ++q) {
    if(g.quad_quality(q) > 0) continue;
    const auto& quad = g.mesh.quads[q];
    for(int c = 0; c < 4; ++c) {
      const std::uint32_t a = quad[c], b = quad[(c + 1) % 4], d = quad[(c + 3) % 4];
      if(g.movable[a] || g.movable[b] || g.movable[d]) continue;
      if((g.x[b] - g.x[a]) * (g.y[d] - g.y[a]) - (g.y[b] - g.y[a]) * (g.x[d] - g.x[a]) <= 0) return true;
    }
  }
  return false;
}

// The untangler's first region: the interior nodes this many rings of quads from an inverted
// one, with this many rounds of eps (the 102 scattered folds of a 500-hole plate take 8; a fold
// the region cannot repair then costs a quarter of a whole-mesh run more).
constexpr std::size_t first_untangling_rings = 4;
constexpr int local_untangling_rounds = 25;

// The interior nodes within `rings` rings of quads of an inverted quad (ring 1: their own nodes).
template <class K>
std::vector<std::uint8_t> nodes_near_inverted(const Grid_stencil<K>& g, std::size_t rings)
{
  std::vector<std::uint8_t> free(g.x.size(), 0), reached(g.mesh.number_of_quads(), 0);
  std::vector<std::uint32_t> layer;
  for(std::uint32_t q = 0; q < g.mesh.number_of_quads(); ++q)
    if(g.quad_quality(q) <= 0) { layer.push_back(q); reached[q] = 1; }
  for(std::size_t r = 0; r < rings && !layer.empty(); ++r) {
    std::vector<std::uint32_t> next;
    for(std::uint32_t q : layer)
      for(std::uint32_t v : g.mesh.quads[q]) {
        if(!g.movable[v] || free[v]) continue;
        free[v] = 1;
        for(std::uint32_t n : g.quads_of[v])
          if(!reached[n]) { reached[n] = 1; next.push_back(n); }
      }
    layer.swap(next);
  }
  return free;
}

} // namespace internal

/// \ingroup PkgSubmap2Stages
/// Makes a folded fill valid where a valid placement of its interior nodes exists: the
/// foldover-free untangler of Garanzha et al. (2021) on the quads' corner triangles
/// (`internal::Foldover_free_untangler`), boundary nodes fixed, then the pattern search of
/// `smooth_mesh()` around any quad still inverted. The untangler moves the interior nodes
/// within a few rings of the inverted quads first, then, if some remain, every interior node
/// connected to them: a fold is usually local, and a Newton step costs as much as the region
/// is large. Does nothing to a mesh without inverted quads (`Quality_report::inverted`), nor to
/// one where an inverted corner has three boundary nodes (`Untangling_report::pinned_by_boundary`). The mesh may remain folded (no valid
/// placement with this topology, or the time limit); the self-check then refuses it. Inside
/// `submap_2()`, it stops when the run's time limit is reached. The inverted quads are counted
/// from `quality`, which `measure_quality()` measured on `mesh` as it is: `submap_2()` measures
/// the fill's quality first, and keeps it as the mesh's where nothing moves a node afterwards.
template <class K>
Untangling_report untangle_mesh(Quad_mesh_2<K>& mesh, const Quality_report& quality)
{
  CGAL_precondition(mesh.has_consistent_arrays() && quality.scaled_jacobian.size() == mesh.number_of_quads());
  Untangling_report report;
  report.inverted_before = quality.inverted;
  report.inverted_after = report.inverted_before;
  if(report.inverted_before == 0) return report;
  internal::Grid_stencil<K> g(mesh);
  if(internal::has_pinned_fold(g)) {
    report.pinned_by_boundary = true;
    return report;
  }
  std::size_t inverted = report.inverted_before;
  // (rings, rounds of eps): the rings round the folds, then all the rings reach
  const std::pair<std::size_t, int> regions[] = {{internal::first_untangling_rings, internal::local_untangling_rounds},
                                                 {mesh.number_of_quads(), internal::Foldover_free_untangler<K>::max_epsilon_steps}};
  for(const auto& [rings, rounds] : regions) {
    internal::Foldover_free_untangler<K>(g, internal::nodes_near_inverted(g, rings)).run(report, rounds);
    inverted = internal::count_inverted(g);
    if(inverted == 0 || report.stopped_by_time_limit) break;
  }
  for(int pass = 0; inverted > 0 && pass < 10 && !report.stopped_by_time_limit; ++pass) {
    bool moved = false;
    for(std::uint32_t q = 0; q < mesh.number_of_quads(); ++q) {
      if(g.quad_quality(q) > 0) continue;
      for(std::uint32_t v : mesh.quads[q])
        if(g.movable[v]) moved |= g.improve_node(v);
    }
    inverted = internal::count_inverted(g);
    if(!moved) break;
  }
  report.inverted_after = inverted;
  g.write_back(mesh);
  return report;
}

/// \ingroup PkgSubmap2Stages
/// The same, with the fill's quality measured here.
template <class K>
Untangling_report untangle_mesh(Quad_mesh_2<K>& mesh)
{
  return untangle_mesh(mesh, measure_quality(mesh));
}

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_UNTANGLE_MESH_H
