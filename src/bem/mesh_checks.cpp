// Mesh checks (see mesh_checks.hpp): orientation, closure, waterline, degeneracy, depth, resolution.
#include "moorspec/bem/mesh_checks.hpp"
#include "moorspec/core/option_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace moorspec::bem {

namespace {

std::string panel_name(std::size_t index) { return "panel " + std::to_string(index + 1); }

std::string format_point(const Vec3& p) {
  std::ostringstream out;
  out << std::setprecision(6) << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return out.str();
}

std::string format_number(double value, int precision = 4) {
  std::ostringstream out;
  out << std::setprecision(precision) << value;
  return out.str();
}

/// Merges vertices closer than `tolerance` into one id (hash grid with neighbour-cell search), so
/// that edges shared by neighbouring panels can be matched.
class VertexWelder {
 public:
  explicit VertexWelder(double tolerance) : tolerance_(tolerance), cell_(2.0 * tolerance) {}

  std::size_t id_of(const Vec3& p) {
    const std::array<std::int64_t, 3> c = cell_of(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = grid_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == grid_.end()) continue;
          for (std::size_t id : it->second)
            if ((points_[id] - p).norm() <= tolerance_) return id;
        }
    points_.push_back(p);
    grid_[key(c)].push_back(points_.size() - 1);
    return points_.size() - 1;
  }
  const Vec3& point(std::size_t id) const { return points_[id]; }

 private:
  std::array<std::int64_t, 3> cell_of(const Vec3& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x() / cell_)), static_cast<std::int64_t>(std::floor(p.y() / cell_)),
            static_cast<std::int64_t>(std::floor(p.z() / cell_))};
  }
  static std::uint64_t key(const std::array<std::int64_t, 3>& c) {
    // Mix the three cell indices (collisions only cost a few extra distance tests).
    std::uint64_t h = 1469598103934665603ull;
    for (std::int64_t v : c) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
    return h;
  }
  double tolerance_, cell_;
  std::vector<Vec3> points_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid_;
};

struct EdgeUse {
  std::size_t panel;
  std::size_t from, to;  // welded vertex ids, in the panel's order
};

void add_issue(MeshCheckReport& report, MeshIssueSeverity severity, std::string code,
               std::optional<std::size_t> panel, std::size_t count, std::string message) {
  report.issues.push_back(MeshIssue{severity, std::move(code), panel, count, std::move(message)});
}

/// Whether the open edge a->b is covered over its whole length by collinear open edges running
/// the opposite way (a T-junction: one long panel edge against several shorter ones).
bool covered_by_collinear_edges(const Vec3& a, const Vec3& b, const std::vector<std::pair<Vec3, Vec3>>& others,
                                const std::vector<std::size_t>& candidates, std::size_t self,
                                double absolute_tolerance, double relative_tolerance) {
  const Vec3 d = b - a;
  const double length = d.norm();
  // Vertices of non-conforming mesh blocks are often printed to a few decimals (the MSS tanker:
  // 1 mm), so collinearity is judged relative to the edge length.
  const double base_tolerance = std::max(absolute_tolerance, relative_tolerance * length);
  if (length <= base_tolerance) return true;
  const Vec3 u = d / length;
  std::vector<std::pair<double, double>> intervals;
  for (std::size_t k : candidates) {
    if (k == self) continue;
    const auto& [c, e] = others[k];
    const Vec3 f = e - c;
    if (f.dot(u) >= 0.0) continue;  // must run the opposite way
    const double tolerance = std::max(base_tolerance, relative_tolerance * f.norm());
    auto off_line = [&](const Vec3& p) { return ((p - a) - (p - a).dot(u) * u).norm(); };
    if (off_line(c) > tolerance || off_line(e) > tolerance) continue;
    double t0 = (e - a).dot(u), t1 = (c - a).dot(u);
    t0 = std::max(t0, 0.0);
    t1 = std::min(t1, length);
    if (t1 > t0) intervals.emplace_back(t0, t1);
  }
  std::sort(intervals.begin(), intervals.end());
  double reached = 0.0;
  for (const auto& [t0, t1] : intervals) {
    if (t0 > reached + base_tolerance) return false;
    reached = std::max(reached, t1);
  }
  return reached >= length - base_tolerance;
}

}  // namespace

bool MeshCheckReport::has_errors() const { return error_count() > 0; }
std::size_t MeshCheckReport::error_count() const {
  return static_cast<std::size_t>(std::count_if(issues.begin(), issues.end(), [](const MeshIssue& i) {
    return i.severity == MeshIssueSeverity::error;
  }));
}
std::size_t MeshCheckReport::warning_count() const { return issues.size() - error_count(); }

double wavelength_m(double period_s, std::optional<double> depth_m, double g) {
  if (!(period_s > 0.0) || !std::isfinite(period_s))
    throw InputError("", "", "wave period must be > 0 s (found " + format_number(period_s) + ")");
  const double omega = 2.0 * units::pi / period_s;
  const double k_deep = omega * omega / g;
  if (!depth_m) return 2.0 * units::pi / k_deep;
  if (!(*depth_m > 0.0)) throw InputError("", "", "water depth must be > 0 m (found " + format_number(*depth_m) + ")");
  const double h = *depth_m;
  // Newton on f(k) = k tanh(k h) - k_deep, started from the deep/shallow-water blend
  // (monotone and convex in k, so Newton from above converges).
  double k = std::max(k_deep, omega / std::sqrt(g * h));
  for (int it = 0; it < 100; ++it) {
    const double t = std::tanh(k * h);
    const double f = k * t - k_deep;
    const double df = t + k * h * (1.0 - t * t);
    const double step = f / df;
    k -= step;
    if (std::abs(step) < 1e-14 * k) break;
  }
  return 2.0 * units::pi / k;
}

MeshCheckReport check_mesh(const Mesh& mesh, const MeshCheckOptions& options) {
  require_valid(options, "bem::check_mesh options");
  MeshCheckReport report;
  report.panel_count = mesh.panels.size();
  if (options.water_depth_m && !(*options.water_depth_m > 0.0))
    throw InputError("", "", "water depth must be > 0 m (found " + format_number(*options.water_depth_m) + ")");
  if (mesh.panels.empty()) {
    add_issue(report, MeshIssueSeverity::error, "empty_mesh", std::nullopt, 0, "the mesh has no panels");
    return report;
  }

  // Geometry is recomputed here so that the checks do not depend on the caller having done it.
  Mesh m = mesh;
  m.update_geometry();
  const std::size_t n = m.panels.size();

  double extent = 0.0;
  report.min_z_m = std::numeric_limits<double>::infinity();
  report.max_z_m = -report.min_z_m;
  std::size_t lowest_panel = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (const Vec3& v : m.panels[i].vertices) {
      extent = std::max(extent, v.cwiseAbs().maxCoeff());
      if (v.z() < report.min_z_m) {
        report.min_z_m = v.z();
        lowest_panel = i;
      }
      report.max_z_m = std::max(report.max_z_m, v.z());
    }
  const double tol = options.relative_tolerance * std::max(extent, 1e-3);

  // --- Degenerate, collapsed and warped panels; panel sizes. ---
  VertexWelder welder(tol);
  std::vector<std::array<std::size_t, 4>> ids(n);
  std::vector<double> sizes(n);
  std::size_t degenerate = 0, collapsed = 0, warped_warn = 0, warped_err = 0;
  std::optional<std::size_t> first_degenerate, first_collapsed, worst_warped;
  double worst_warp_ratio = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Panel& p = m.panels[i];
    for (int k = 0; k < 4; ++k) ids[i][k] = welder.id_of(p.vertices[k]);
    double longest = 0.0;
    for (int k = 0; k < 4; ++k) longest = std::max(longest, (p.vertices[(k + 1) % 4] - p.vertices[k]).norm());
    sizes[i] = longest;
    std::array<std::size_t, 4> sorted = ids[i];
    std::sort(sorted.begin(), sorted.end());
    const auto distinct = static_cast<std::size_t>(std::unique(sorted.begin(), sorted.end()) - sorted.begin());
    const bool is_degenerate = distinct < 3 || !(p.area_m2 > options.degenerate_area_ratio * longest * longest);
    if (is_degenerate) {
      ++degenerate;
      if (!first_degenerate) first_degenerate = i;
      continue;
    }
    if (distinct == 3 && !(ids[i][3] == ids[i][2])) {
      ++collapsed;
      if (!first_collapsed) first_collapsed = i;
    }
    if (distinct == 4) {
      const double half_diagonal =
          0.5 * std::max((p.vertices[2] - p.vertices[0]).norm(), (p.vertices[3] - p.vertices[1]).norm());
      const double ratio = p.warp_m / half_diagonal;
      if (ratio > worst_warp_ratio) {
        worst_warp_ratio = ratio;
        worst_warped = i;
      }
      if (ratio > options.warp_ratio_error) ++warped_err;
      else if (ratio > options.warp_ratio_warning) ++warped_warn;
    }
  }
  report.max_warp_ratio = worst_warp_ratio;
  report.largest_panel_size_m = *std::max_element(sizes.begin(), sizes.end());
  {
    std::vector<double> s = sizes;
    std::nth_element(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(s.size() / 2), s.end());
    report.median_panel_size_m = s[s.size() / 2];
  }
  if (degenerate > 0) {
    const Panel& p = m.panels[*first_degenerate];
    add_issue(report, MeshIssueSeverity::error, "degenerate_panel", first_degenerate, degenerate,
              std::to_string(degenerate) + " degenerate panel(s) (zero area or fewer than 3 distinct vertices), first " +
                  panel_name(*first_degenerate) + " with area " + format_number(p.area_m2) + " m^2, vertices " +
                  format_point(p.vertices[0]) + " " + format_point(p.vertices[1]) + " " + format_point(p.vertices[2]) +
                  " " + format_point(p.vertices[3]));
  }
  if (collapsed > 0)
    add_issue(report, MeshIssueSeverity::warning, "collapsed_vertices", first_collapsed, collapsed,
              std::to_string(collapsed) + " triangle(s) written with two coincident vertices other than the 3rd and 4th, first " +
                  panel_name(*first_collapsed) + " (accepted as a triangle)");
  if (warped_err > 0)
    add_issue(report, MeshIssueSeverity::error, "warped_panel", worst_warped, warped_err,
              std::to_string(warped_err) + " strongly non-planar quad(s): worst " + panel_name(*worst_warped) +
                  " has warp " + format_number(m.panels[*worst_warped].warp_m) + " m = " +
                  format_number(worst_warp_ratio, 3) + " of its half-diagonal (limit " +
                  format_number(options.warp_ratio_error, 3) + "); split it into triangles");
  else if (warped_warn > 0)
    add_issue(report, MeshIssueSeverity::warning, "warped_panel", worst_warped, warped_warn,
              std::to_string(warped_warn) + " warped quad(s): worst " + panel_name(*worst_warped) + " has warp " +
                  format_number(m.panels[*worst_warped].warp_m) + " m = " + format_number(worst_warp_ratio, 3) +
                  " of its half-diagonal (warning above " + format_number(options.warp_ratio_warning, 3) + ")");

  // --- Panels above the waterline. ---
  {
    std::size_t count = 0;
    std::optional<std::size_t> first;
    double highest = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      double zmax = -std::numeric_limits<double>::infinity();
      for (const Vec3& v : m.panels[i].vertices) zmax = std::max(zmax, v.z());
      if (zmax > tol) {
        ++count;
        if (!first || zmax > highest) {
          first = i;
          highest = zmax;
        }
      }
    }
    if (count > 0)
      add_issue(report, MeshIssueSeverity::error, "above_waterline", first, count,
                std::to_string(count) + " panel(s) reach above the waterline z = 0, highest " + panel_name(*first) +
                    " at z = " + format_number(highest) +
                    " m; the mesh must be the mean wetted surface only (cut it at z = 0)");
  }

  // --- Edge topology: orientation consistency, open edges. ---
  std::unordered_map<std::uint64_t, std::vector<EdgeUse>> edges;
  auto edge_key = [](std::size_t a, std::size_t b) {
    const std::uint64_t lo = std::min(a, b), hi = std::max(a, b);
    return (hi << 32) ^ lo;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (first_degenerate && !(m.panels[i].area_m2 > 0.0)) continue;
    for (int k = 0; k < 4; ++k) {
      const std::size_t a = ids[i][k], b = ids[i][(k + 1) % 4];
      if (a == b) continue;
      edges[edge_key(a, b)].push_back(EdgeUse{i, a, b});
    }
  }
  // Orientation: flood fill over manifold edges; neighbours traversing a shared edge in the same
  // direction have opposite orientations.
  std::vector<std::vector<std::pair<std::size_t, bool>>> neighbours(n);  // (panel, same-direction?)
  std::size_t non_manifold = 0;
  std::optional<std::size_t> first_non_manifold;
  std::vector<std::pair<Vec3, Vec3>> open_candidates;
  std::vector<std::size_t> open_candidate_panel;
  for (const auto& [key, uses] : edges) {
    (void)key;
    if (uses.size() == 2) {
      const bool same_direction = uses[0].from == uses[1].from;
      neighbours[uses[0].panel].emplace_back(uses[1].panel, same_direction);
      neighbours[uses[1].panel].emplace_back(uses[0].panel, same_direction);
    } else if (uses.size() > 2) {
      ++non_manifold;
      if (!first_non_manifold || uses[0].panel < *first_non_manifold) first_non_manifold = uses[0].panel;
    } else {
      const Vec3& a = welder.point(uses[0].from);
      const Vec3& b = welder.point(uses[0].to);
      if (std::abs(a.z()) <= tol && std::abs(b.z()) <= tol) {
        ++report.open_edges_waterline;
      } else if (m.symmetric_y && std::abs(a.y()) <= tol && std::abs(b.y()) <= tol) {
        ++report.open_edges_symmetry;
      } else {
        open_candidates.emplace_back(a, b);
        open_candidate_panel.push_back(uses[0].panel);
      }
    }
  }
  if (non_manifold > 0)
    add_issue(report, MeshIssueSeverity::warning, "non_manifold_edge", first_non_manifold, non_manifold,
              std::to_string(non_manifold) + " edge(s) shared by more than two panels, e.g. at " +
                  panel_name(*first_non_manifold) + " (thin plates or duplicated panels?)");

  {
    std::vector<int> orientation(n, 0);  // +1 as seed, -1 flipped relative to the seed, 0 unvisited
    std::size_t minority_total = 0;
    std::optional<std::size_t> first_minority;
    std::pair<std::size_t, std::size_t> example_pair{0, 0};
    for (std::size_t seed = 0; seed < n; ++seed) {
      if (orientation[seed] != 0) continue;
      std::vector<std::size_t> component{seed}, stack{seed};
      orientation[seed] = 1;
      while (!stack.empty()) {
        const std::size_t p = stack.back();
        stack.pop_back();
        for (const auto& [q, same_direction] : neighbours[p]) {
          if (orientation[q] != 0) continue;
          orientation[q] = same_direction ? -orientation[p] : orientation[p];
          component.push_back(q);
          stack.push_back(q);
        }
      }
      std::size_t flipped = 0;
      for (std::size_t p : component) flipped += orientation[p] < 0 ? 1 : 0;
      if (flipped == 0) continue;
      const int minority = flipped * 2 <= component.size() ? -1 : 1;
      for (std::size_t p : component)
        if (orientation[p] == minority) {
          ++minority_total;
          if (!first_minority || p < *first_minority) first_minority = p;
        }
      for (std::size_t p : component)
        for (const auto& [q, same] : neighbours[p])
          if (same && orientation[p] == minority) example_pair = {p, q};
    }
    if (minority_total > 0)
      add_issue(report, MeshIssueSeverity::error, "mixed_orientation", first_minority, minority_total,
                std::to_string(minority_total) + " panel(s) are ordered opposite to their neighbours, first " +
                    panel_name(*first_minority) + " (" + panel_name(example_pair.first) + " and " +
                    panel_name(example_pair.second) +
                    " traverse their common edge in the same direction); reverse their vertex order");
  }

  // Holes: open edges not on z = 0 or y = 0, unless covered by collinear opposite edges. The
  // remaining edges are grouped into connected boundaries; a boundary enclosing a sliver (mean
  // width = |vector area| / half perimeter below gap_width_fraction of the median panel size,
  // e.g. vertices of neighbouring blocks that miss each other by millimetres) is a warning, any
  // other boundary is a hole.
  {
    // Spatial buckets of the open edges (cells of about a panel size) so that each edge is only
    // compared with its neighbours: linear cost even for a mesh with no shared vertices at all.
    const double cell = std::max(report.median_panel_size_m, 10.0 * tol);
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> buckets;
    auto cell_key = [&](const Vec3& p) {
      std::uint64_t h = 1469598103934665603ull;
      for (int d = 0; d < 3; ++d)
        h = (h ^ static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(p[d] / cell)))) * 1099511628211ull;
      return h;
    };
    auto cells_of = [&](std::size_t k) {
      const auto& [a, b] = open_candidates[k];
      const int samples = 1 + static_cast<int>(std::min(1e4, 2.0 * (b - a).norm() / cell));
      std::vector<std::uint64_t> keys;
      for (int i = 0; i <= samples; ++i) keys.push_back(cell_key(a + (b - a) * (double(i) / samples)));
      std::sort(keys.begin(), keys.end());
      keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
      return keys;
    };
    for (std::size_t k = 0; k < open_candidates.size(); ++k)
      for (std::uint64_t key : cells_of(k)) buckets[key].push_back(k);
    std::vector<std::size_t> uncovered;
    for (std::size_t k = 0; k < open_candidates.size(); ++k) {
      std::vector<std::size_t> near;
      for (std::uint64_t key : cells_of(k)) {
        const auto& list = buckets[key];
        near.insert(near.end(), list.begin(), list.end());
      }
      std::sort(near.begin(), near.end());
      near.erase(std::unique(near.begin(), near.end()), near.end());
      if (!covered_by_collinear_edges(open_candidates[k].first, open_candidates[k].second, open_candidates, near, k,
                                      tol, options.t_junction_relative_tolerance))
        uncovered.push_back(k);
    }
    // Connected components of the uncovered edges through (welded) shared end points.
    VertexWelder end_welder(std::max(tol, 1e-3 * report.median_panel_size_m));
    std::vector<std::size_t> parent;
    auto find = [&](std::size_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    std::vector<std::pair<std::size_t, std::size_t>> ends;
    for (std::size_t k : uncovered) {
      const std::size_t a = end_welder.id_of(open_candidates[k].first);
      const std::size_t b = end_welder.id_of(open_candidates[k].second);
      while (parent.size() <= std::max(a, b)) parent.push_back(parent.size());
      parent[find(a)] = find(b);
      ends.emplace_back(a, b);
    }
    std::unordered_map<std::size_t, std::vector<std::size_t>> groups;  // root -> indices into uncovered
    for (std::size_t j = 0; j < uncovered.size(); ++j) groups[find(ends[j].first)].push_back(j);
    std::size_t hole_edges = 0, sliver_edges = 0;
    std::optional<std::size_t> first_hole, first_sliver;
    std::size_t first_hole_edge = 0;
    double widest_sliver_m = 0.0;
    for (const auto& [root, members] : groups) {
      (void)root;
      Vec3 centre = Vec3::Zero();
      for (std::size_t j : members)
        centre += 0.5 * (open_candidates[uncovered[j]].first + open_candidates[uncovered[j]].second);
      centre /= static_cast<double>(members.size());
      Vec3 vector_area = Vec3::Zero();
      double perimeter = 0.0;
      for (std::size_t j : members) {
        const auto& [a, b] = open_candidates[uncovered[j]];
        vector_area += 0.5 * (a - centre).cross(b - centre);
        perimeter += (b - a).norm();
      }
      const double mean_width_m = vector_area.norm() / (0.5 * perimeter);
      const bool sliver = mean_width_m < options.gap_width_fraction * report.median_panel_size_m;
      for (std::size_t j : members) {
        const std::size_t k = uncovered[j];
        const std::size_t panel = open_candidate_panel[k];
        if (sliver) {
          ++sliver_edges;
          widest_sliver_m = std::max(widest_sliver_m, mean_width_m);
          if (!first_sliver || panel < *first_sliver) first_sliver = panel;
        } else {
          ++hole_edges;
          if (!first_hole || panel < *first_hole) {
            first_hole = panel;
            first_hole_edge = k;
          }
        }
      }
    }
    report.open_edges_hole = hole_edges;
    report.open_edges_sliver = sliver_edges;
    if (hole_edges > 0)
      add_issue(report, MeshIssueSeverity::error, "hole", first_hole, hole_edges,
                "hole in the wetted surface: " + std::to_string(hole_edges) +
                    std::string(m.symmetric_y ? " open edge(s) are neither on the waterline z = 0 nor on the symmetry plane y = 0"
                                            : " open edge(s) are not on the waterline z = 0") +
                    ", first at " +
                    panel_name(*first_hole) + " from " + format_point(open_candidates[first_hole_edge].first) +
                    " to " + format_point(open_candidates[first_hole_edge].second));
    if (sliver_edges > 0)
      add_issue(report, MeshIssueSeverity::warning, "sliver_gap", first_sliver, sliver_edges,
                std::to_string(sliver_edges) + " open edge(s) bound narrow gaps between neighbouring panels (mean width up to " +
                    format_number(widest_sliver_m, 3) + " m, under " + format_number(100.0 * options.gap_width_fraction, 3) +
                    " % of the median panel size), first at " + panel_name(*first_sliver) +
                    ": vertices of adjacent panels do not coincide");
  }

  // --- Global orientation from the divergence volume of the full body. ---
  {
    double volume = 0.0;
    for (const Panel& p : m.panels) volume += p.centroid.z() * p.normal.z() * p.area_m2;
    if (m.symmetric_y) volume *= 2.0;
    report.signed_volume_m3 = volume;
    if (!(volume > 0.0))
      add_issue(report, MeshIssueSeverity::error, "inward_normals", std::size_t{0}, n,
                "the normals point into the body (divergence volume int z n_z dS = " + format_number(volume) +
                    " m^3 <= 0, e.g. " + panel_name(0) + " normal " + format_point(m.panels[0].normal) +
                    "); vertices must be ordered counter-clockwise seen from the fluid");
  }

  // --- Water depth. ---
  if (options.water_depth_m && report.min_z_m < -*options.water_depth_m - tol)
    add_issue(report, MeshIssueSeverity::error, "deeper_than_water", lowest_panel, 1,
              "the hull reaches z = " + format_number(report.min_z_m) + " m at " + panel_name(lowest_panel) +
                  ", below the sea bed at z = " + format_number(-*options.water_depth_m) +
                  " m: the draft is deeper than the water");

  // --- Resolution for the shortest wave. ---
  if (options.min_wave_period_s) {
    const double lambda = wavelength_m(*options.min_wave_period_s, options.water_depth_m, options.gravity_m_s2);
    report.shortest_wavelength_m = lambda;
    report.panels_per_wavelength = lambda / report.largest_panel_size_m;
    const double max_size = lambda / options.min_panels_per_wavelength;
    std::size_t coarse = 0;
    std::size_t worst = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (sizes[i] > max_size) ++coarse;
      if (sizes[i] > sizes[worst]) worst = i;
    }
    if (coarse > 0)
      add_issue(report, MeshIssueSeverity::warning, "coarse_panels", worst, coarse,
                std::to_string(coarse) + " panel(s) longer than wavelength/" +
                    format_number(options.min_panels_per_wavelength, 3) + " = " + format_number(max_size) +
                    " m for T = " + format_number(*options.min_wave_period_s) + " s (wavelength " +
                    format_number(lambda) + " m): largest " + panel_name(worst) + " of " +
                    format_number(sizes[worst]) + " m gives " + format_number(*report.panels_per_wavelength, 3) +
                    " panels per wavelength");
  }
  return report;
}

MeshCheckReport require_valid_mesh(const Mesh& mesh, const std::string& file, const MeshCheckOptions& options) {
  MeshCheckReport report = check_mesh(mesh, options);
  for (const MeshIssue& issue : report.issues)
    if (issue.severity == MeshIssueSeverity::error)
      throw InputError(file, issue.panel_index ? panel_name(*issue.panel_index) : "", issue.code + ": " + issue.message);
  return report;
}

}  // namespace moorspec::bem

namespace moorspec::bem {

bool MeshCheckOptions::is_valid(std::string* why) const {
  // The shortest period is bounded below so that the wavelength g T^2 / (2 pi) stays a usable
  // length (1e-300 s underflows it to zero and the panels-per-wavelength ratio to NaN).
  return OptionCheck("MeshCheckOptions", why)
      .greater("water_depth_m", water_depth_m.value_or(1.0), 0.0)
      .in_range("min_wave_period_s", min_wave_period_s.value_or(1.0), 0.1, 1000.0)
      .greater("gravity_m_s2", gravity_m_s2, 0.0)
      .greater("min_panels_per_wavelength", min_panels_per_wavelength, 0.0)
      .in_range("relative_tolerance", relative_tolerance, 1e-15, 0.1)
      .in_range("t_junction_relative_tolerance", t_junction_relative_tolerance, 0.0, 0.5)
      .in_range("gap_width_fraction", gap_width_fraction, 0.0, 1.0)
      .greater("warp_ratio_warning", warp_ratio_warning, 0.0)
      .at_least("warp_ratio_error", warp_ratio_error, std::isfinite(warp_ratio_warning) ? warp_ratio_warning : 0.0)
      .in_range("degenerate_area_ratio", degenerate_area_ratio, 0.0, 0.5);
}

}  // namespace moorspec::bem
