// Tests engine/src/tasks/layout_structures.cpp: fences, traps and marinas have the geometry their
// specs state, keep start and goal clear of them and solvable, and leave every other draw of a
// generator as it was.
#include "tasks/layout_structures.hpp"

#include "support/layout_drawer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace usv {
namespace {

using test::Drawer;

// A proxy of scenarios/proxies/ with nothing but its structures.
ScenarioSpec only_structures(const std::string& proxy, const std::vector<std::string>& more) {
  std::vector<std::string> overrides = {"generator.buoys = {count = 0}",
                                        "generator.drums = {count = 0}",
                                        "generator.lines = {count = 0}"};
  overrides.insert(overrides.end(), more.begin(), more.end());
  return load_scenario_file(resolve_scenario_path("proxies/" + proxy), overrides);
}

struct Point {
  double x, y;
};
Point at(const Drawer& d, int i) { return {d.x[i], d.y[i]}; }
double dot(Point a, Point b) { return a.x * b.x + a.y * b.y; }
Point minus(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }

// The frame of the lines through the first two buoys: along them and square to them.
struct Frame {
  Point origin, u, n;
  explicit Frame(const Drawer& d) : origin(at(d, 0)) {
    const Point v = minus(at(d, 1), origin);
    const double length = std::hypot(v.x, v.y);
    u = {v.x / length, v.y / length};
    n = {u.y, -u.x};
  }
  double along(Point p) const { return dot(minus(p, origin), u); }
  double off(Point p) const { return dot(minus(p, origin), n); }
};

// The stretch [lo, hi] along u, in the frame, of the line `off` from the origin inside the arena.
void arena_ends(const Frame& f, double off, double w, double h, double& lo, double& hi) {
  const Point p{f.origin.x + off * f.n.x, f.origin.y + off * f.n.y};
  lo = -1e9, hi = 1e9;
  const double pv[2] = {p.x, p.y}, uv[2] = {f.u.x, f.u.y}, size[2] = {w, h};
  for (int axis = 0; axis < 2; ++axis) {
    if (std::fabs(uv[axis]) < 1e-12) continue;
    const double t0 = -pv[axis] / uv[axis], t1 = (size[axis] - pv[axis]) / uv[axis];
    lo = std::max(lo, std::min(t0, t1));
    hi = std::min(hi, std::max(t0, t1));
  }
  const double shift = f.along(p);
  lo += shift, hi += shift;
}

// A wall-to-wall line of buoys: where along it its buoys lie, sorted, between the arena's edges.
struct Span {
  double off = 0;
  std::vector<double> along;
  // The widest step between neighbours, the edges counted, as [from, to].
  void widest(double& from, double& to) const {
    from = to = along.front();
    for (std::size_t k = 1; k < along.size(); ++k) {
      if (along[k] - along[k - 1] > to - from) from = along[k - 1], to = along[k];
    }
  }
  int steps_over(double length) const {
    int n = 0;
    for (std::size_t k = 1; k < along.size(); ++k) n += along[k] - along[k - 1] > length;
    return n;
  }
};

// The buoys of layout `l` sorted into lines parallel to the first two buoys', each a multiple of
// `pitch` from the first, bracketed by the arena's edges; a buoy off every such line fails.
std::vector<Span> spans(const Drawer& d, const detail::DrawnLayout& l, double pitch) {
  const Frame f(d);
  std::vector<Span> out;
  for (int i = 0; i < l.count; ++i) {
    const double off = f.off(at(d, i));
    const double k = std::round(off / pitch);
    EXPECT_NEAR(off, k * pitch, 0.02) << "buoy " << i;
    auto s = std::find_if(out.begin(), out.end(),
                          [&](const Span& x) { return std::fabs(x.off - k * pitch) < 1e-9; });
    if (s == out.end()) s = out.insert(out.end(), Span{k * pitch, {}});
    s->along.push_back(f.along(at(d, i)));
  }
  for (Span& s : out) {
    double lo, hi;
    arena_ends(f, s.off, l.arena_width, l.arena_height, lo, hi);
    std::sort(s.along.begin(), s.along.end());
    s.along.insert(s.along.begin(), lo);
    s.along.push_back(hi);
  }
  std::sort(out.begin(), out.end(), [](const Span& a, const Span& b) { return a.off < b.off; });
  return out;
}

// Whether the straight segment from p to q keeps `clearance` off every buoy.
bool clear(const Drawer& d, int count, Point p, Point q, double clearance) {
  const Point v = minus(q, p);
  for (int i = 0; i < count; ++i) {
    const Point o = minus(at(d, i), p);
    const double t = std::clamp(dot(o, v) / dot(v, v), 0.0, 1.0);
    const double reach = d.shapes[i].radius + clearance;
    if (std::hypot(o.x - t * v.x, o.y - t * v.y) < reach) return false;
  }
  return true;
}

Point start_of(const detail::DrawnLayout& l) { return {l.start.start_x, l.start.start_y}; }
Point goal_of(const detail::DrawnLayout& l) { return {l.start.goal_x, l.start.goal_y}; }

// Start and goal clear of every buoy, the goal reachable, and the straight course blocked.
void expect_solvable_and_in_the_way(Drawer& d, const detail::DrawnLayout& l, int& blocked) {
  EXPECT_TRUE(detail::start_goal_clear(d.rules, d.view(l.count), l.start));
  const Point s = start_of(l), g = goal_of(l);
  EXPECT_GE(d.grid.shortest_path(d.view(l.count), l.arena_width, l.arena_height,
                                 d.generator.inflate, s.x, s.y, g.x, g.y, d.generator.max_path),
            0);
  blocked += !clear(d, l.count, s, g, d.generator.inflate);
}

// Two wall-to-wall fences 6 m apart, start and goal on either side of both, one gap each, at
// most `inset` (2 m) of fence past it, the two gaps at opposite ends.
TEST(LayoutStructures, FencesAreTwoSpansWithTheirGapsAtOppositeEnds) {
  Drawer d(only_structures("fences", {"generator.fences.separation_m = 6"}));
  int drawn = 0, blocked = 0;
  for (std::uint32_t world = 0; world < 100; ++world) {
    const detail::DrawnLayout l = d.draw(world, 1);
    if (l.start.fallback) continue;
    ++drawn;
    const std::vector<Span> fences = spans(d, l, 6.0);
    ASSERT_EQ(fences.size(), 2u) << "world " << world;
    EXPECT_NEAR(fences[1].off - fences[0].off, 6.0, 0.02) << "world " << world;
    const Frame f(d);
    int high_ends = 0;
    for (const Span& fence : fences) {
      // the start before it, the goal past it
      EXPECT_LT(f.off(start_of(l)) - fence.off, 0) << "world " << world;
      EXPECT_GT(f.off(goal_of(l)) - fence.off, 0) << "world " << world;
      // from edge to edge, the edges counted, with one gap
      EXPECT_EQ(fence.steps_over(1.1 + 1e-3), 1) << "world " << world;
      double from, to;
      fence.widest(from, to);
      EXPECT_GE(to - from, 3.0) << "world " << world;
      const bool high = fence.along.back() - to < from - fence.along.front();
      EXPECT_LE(high ? fence.along.back() - to : from - fence.along.front(), 2.0 + 1e-3);
      high_ends += high;
    }
    EXPECT_EQ(high_ends, 1) << "world " << world;  // one gap at each end
    expect_solvable_and_in_the_way(d, l, blocked);
  }
  EXPECT_GT(drawn, 90);
  EXPECT_GT(blocked, 95 * drawn / 100);
}

// From inside the U, just short of its base on the course, the way ahead and both sides are
// closed to a boat and the way back to the start is open; no boat passes between its buoys, so
// the way to the goal leaves by the mouth. (Square to the course and within 1 m of it, the U's
// arms stay clear of the course.)
TEST(LayoutStructures, TrapsOpenTowardTheStart) {
  Drawer d(only_structures("traps",
                           {"generator.traps.skew_deg = 0", "generator.traps.offset_m = [-1, 1]"}));
  const double clearance = d.generator.inflate;
  const double range = 20.0;
  int drawn = 0, blocked = 0;
  for (std::uint32_t world = 0; world < 100; ++world) {
    const detail::DrawnLayout l = d.draw(world, 1);
    if (l.start.fallback) continue;
    ++drawn;
    const Point s = start_of(l), g = goal_of(l);
    const double length = std::hypot(g.x - s.x, g.y - s.y);
    const Point c{(g.x - s.x) / length, (g.y - s.y) / length}, side{-c.y, c.x};
    // where a boat on the course first meets a buoy (a line may slip between two), in 5 cm steps
    double hit = 0.05;
    while (hit < length && clear(d, l.count, s, {s.x + hit * c.x, s.y + hit * c.y}, clearance)) {
      hit += 0.05;
    }
    ASSERT_LT(hit, length) << "world " << world;  // the course runs into the U
    const Point inside{s.x + (hit - 1.0) * c.x, s.y + (hit - 1.0) * c.y};
    const auto ray = [&](Point dir) {
      return Point{inside.x + range * dir.x, inside.y + range * dir.y};
    };
    EXPECT_FALSE(clear(d, l.count, inside, ray(c), clearance)) << "world " << world;
    EXPECT_FALSE(clear(d, l.count, inside, ray(side), clearance)) << "world " << world;
    EXPECT_FALSE(clear(d, l.count, inside, ray({-side.x, -side.y}), clearance))
        << "world " << world;
    EXPECT_TRUE(clear(d, l.count, inside, s, clearance)) << "world " << world;
    for (int i = 0; i < l.count; ++i) {
      double nearest = 1e9;
      for (int j = 0; j < l.count; ++j) {
        if (j != i)
          nearest = std::min(nearest, std::hypot(at(d, i).x - d.x[j], at(d, i).y - d.y[j]));
      }
      EXPECT_LE(nearest, 1.0 + 1e-3) << "world " << world;
      EXPECT_LT(nearest - 2 * d.shapes[i].radius + 1e-3, 2 * clearance);
    }
    // out by the mouth, at least an arm (4 m) less the 2 m to the base back, and in again
    const double out = d.grid.shortest_path(d.view(l.count), l.arena_width, l.arena_height,
                                            clearance, inside.x, inside.y, g.x, g.y, 1e9);
    EXPECT_GT(out, std::hypot(g.x - inside.x, g.y - inside.y) + 2 * (4.0 - 2.0));
    expect_solvable_and_in_the_way(d, l, blocked);
  }
  EXPECT_GT(drawn, 90);
  EXPECT_EQ(blocked, drawn);
}

// 2 to 4 wall-to-wall rows 5 m apart, start and goal on either side of all, one gap each, the
// gaps on alternate sides of the course and so far apart.
TEST(LayoutStructures, RowsHaveOneGapEachOnAlternateSides) {
  Drawer d(only_structures("rows", {"generator.rows.row_spacing_m = 5"}));
  int drawn = 0, blocked = 0, pairs = 0, alternating = 0, far = 0, counts[5] = {};
  for (std::uint32_t world = 0; world < 100; ++world) {
    const detail::DrawnLayout l = d.draw(world, 1);
    if (l.start.fallback) continue;
    ++drawn;
    const std::vector<Span> rows = spans(d, l, 5.0);
    ASSERT_GE(rows.size(), 2u) << "world " << world;
    ASSERT_LE(rows.size(), 4u) << "world " << world;
    ++counts[rows.size()];
    const Frame f(d);
    const Point s = start_of(l), g = goal_of(l);
    double last_side = 0, last_gap = 0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      EXPECT_NEAR(rows[k].off - rows[0].off, 5.0 * k, 0.02) << "world " << world;
      const double start_off = f.off(s) - rows[k].off, goal_off = f.off(g) - rows[k].off;
      ASSERT_LT(start_off * goal_off, 0) << "world " << world;
      EXPECT_EQ(rows[k].steps_over(1.1 + 1e-3), 1) << "world " << world;
      double from, to;
      rows[k].widest(from, to);
      EXPECT_GE(to - from, 3.0) << "world " << world;
      // where the course crosses the row, along it
      const double t = start_off / (start_off - goal_off);
      const double course = f.along({s.x + t * (g.x - s.x), s.y + t * (g.y - s.y)});
      const double gap = 0.5 * (from + to), side = gap > course ? 1 : -1;
      if (k > 0) {
        ++pairs;
        alternating += side != last_side;
        far += std::fabs(gap - last_gap) > 4.0;
      }
      last_side = side, last_gap = gap;
    }
    expect_solvable_and_in_the_way(d, l, blocked);
  }
  EXPECT_GT(drawn, 90);
  EXPECT_GT(counts[2] * counts[3] * counts[4], 0);
  EXPECT_GT(alternating, 95 * pairs / 100);  // an arena edge near the course may move a gap over
  EXPECT_GT(far, 95 * pairs / 100);
  EXPECT_GT(blocked, 95 * drawn / 100);
}

// Structures are drawn after everything else, the barriers too: with them, a layout accepted at
// its first attempt holds the same other obstacles, start and goal, bit for bit, as without.
TEST(LayoutStructures, LeaveTheOtherObstaclesAsTheyWere) {
  const std::vector<std::string> roomy = {"episode.max_steps = 800",
                                          "episode.min_goal_distance_m = 14"};
  const ScenarioSpec without = load_scenario_file(resolve_scenario_path("proxies/barriers"), roomy);
  for (const std::string structure :
       {"generator.fences = {count = 1}", "generator.traps = {count = 1}",
        "generator.rows = {count = 1, rows = 2}"}) {
    std::vector<std::string> overrides = roomy;
    overrides.push_back(structure);
    const ScenarioSpec with =
        load_scenario_file(resolve_scenario_path("proxies/barriers"), overrides);
    Drawer a(without), b(with);
    int compared = 0;
    for (std::uint32_t world = 0; world < 60; ++world) {
      const detail::DrawnLayout la = a.draw(world, 1), lb = b.draw(world, 1);
      if (la.attempts != 1 || lb.attempts != 1) continue;  // a redraw draws anew
      ++compared;
      EXPECT_EQ(la.start.start_x, lb.start.start_x) << structure << ", world " << world;
      EXPECT_EQ(la.start.goal_y, lb.start.goal_y) << structure << ", world " << world;
      ASSERT_GT(lb.count, la.count) << structure << ", world " << world;
      for (int i = 0; i < la.count; ++i) {
        EXPECT_EQ(a.x[i], b.x[i]) << structure << ", world " << world;
        EXPECT_EQ(a.y[i], b.y[i]) << structure << ", world " << world;
        EXPECT_EQ(a.shapes[i].radius, b.shapes[i].radius) << structure << ", world " << world;
      }
    }
    EXPECT_GT(compared, 10) << structure;
  }
}

// Their capacity is what they can lay: each proxy's largest draws stay within it, and the
// fallback is rare.
TEST(LayoutStructures, TheProxiesDrawWithinTheirCapacity) {
  for (const std::string proxy : {"fences", "traps", "rows"}) {
    const ScenarioSpec s = load_scenario_file(resolve_scenario_path("proxies/" + proxy));
    EXPECT_TRUE(detail::has_course_structures(*s.generator)) << proxy;
    Drawer d(s);
    int fallbacks = 0;
    for (std::uint32_t world = 0; world < 100; ++world) {
      const detail::DrawnLayout l = d.draw(world, 1);
      EXPECT_LE(l.count, d.generator.capacity) << proxy;
      fallbacks += l.start.fallback;
    }
    EXPECT_LE(fallbacks, 2) << proxy;
  }
}

}  // namespace
}  // namespace usv
