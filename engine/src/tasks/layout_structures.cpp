#include "tasks/layout_structures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace usv::detail {
namespace {

// The course of an episode and a direction across it, turned from square to the course by a
// uniform angle of at most `skew`: `u` along a structure's lines, `n` square to them toward the
// goal.
struct Across {
  double sx, sy, dx, dy;  // [m] the start, and the start to the goal
  double ux, uy, nx, ny;  // unit vectors
  double ahead;           // [m] how far the goal lies past the start along n
};

Across across(Rng& rng, const EpisodeStart& e, double skew) {
  Across a{};
  a.sx = e.start_x, a.sy = e.start_y;
  a.dx = e.goal_x - e.start_x, a.dy = e.goal_y - e.start_y;
  const double turn = skew > 0 ? rng.uniform(-skew, skew) : 0.0;
  const double angle = std::atan2(a.dy, a.dx) + 0.5 * kPi + turn;
  a.ux = std::cos(angle), a.uy = std::sin(angle);
  a.nx = a.uy, a.ny = -a.ux;
  a.ahead = a.nx * a.dx + a.ny * a.dy;
  return a;
}

// A line of `Across` through the course's point at `fraction` of it, clipped to the arena.
struct Span {
  double px, py, ux, uy;  // [m] where it crosses the course; its direction
  double lo, hi;          // [m] its ends in the arena along (ux, uy) from (px, py)
};

// The fraction of the course at which a line `offset` [m] along n from the one at `at` crosses
// it: not finite when the lines run along the course.
double crossing(const Across& a, double at, double offset) { return at + offset / a.ahead; }

// Clipped to the w x h arena by Liang and Barsky's parametric clipping; (px, py) lies inside,
// so both ends are finite.
Span span(const Across& a, double fraction, double w, double h) {
  Span s{a.sx + fraction * a.dx,
         a.sy + fraction * a.dy,
         a.ux,
         a.uy,
         -std::numeric_limits<double>::infinity(),
         std::numeric_limits<double>::infinity()};
  const auto clip = [&s](double p, double u, double size) {
    if (std::fabs(u) < 1e-12) return;  // parallel to this axis's edges: between them throughout
    const double t0 = -p / u, t1 = (size - p) / u;
    s.lo = std::max(s.lo, std::min(t0, t1));
    s.hi = std::min(s.hi, std::max(t0, t1));
  };
  clip(s.px, s.ux, w);
  clip(s.py, s.uy, h);
  return s;
}

struct Sizes {
  double spacing, radius, height;  // [m]
};

// Buoys `spacing` apart from arena edge to arena edge, centred on the span so that neither end
// leaves more than half a spacing open, but for those within half a `gap` of `gap_at` along it;
// at most span_buoys of the arena, which the capacity counts.
void lay_span(SlotWriter& out, const Span& s, const Sizes& b, double gap_at, double gap, double w,
              double h) {
  const double length = s.hi - s.lo;
  const int buoys = std::min(static_cast<int>(length / b.spacing) + 1, span_buoys(w, h, b.spacing));
  const double first = s.lo + 0.5 * (length - (buoys - 1) * b.spacing);
  for (int k = 0; k < buoys; ++k) {
    const double t = first + k * b.spacing;
    if (std::fabs(t - gap_at) < 0.5 * gap) continue;
    out.add(ObstacleKind::kBuoy, s.px + t * s.ux, s.py + t * s.uy, 0, b.radius, 0, 0, b.height);
  }
}

// Whether a line crossing the course at `fraction` of it has the start on one side and the goal
// on the other (false for NaN).
bool between(double fraction) { return fraction > 0 && fraction < 1; }

// -1 or 1, evenly.
double coin(Rng& rng) { return rng.uniform() < 0.5 ? -1.0 : 1.0; }

bool add_fences(Rng& rng, SlotWriter& out, const FenceSpec& f, const EpisodeStart& e, double w,
                double h) {
  const int pairs = draw(rng, f.count);
  for (int k = 0; k < pairs; ++k) {
    const double at = draw(rng, f.at), separation = draw(rng, f.separation);
    const Across a = across(rng, e, f.skew);
    const double end = coin(rng);  // of the first fence's gap, along u
    for (int fence = 0; fence < 2; ++fence) {
      const double fraction = crossing(a, at, (fence - 0.5) * separation);
      if (!between(fraction)) return false;
      const Span s = span(a, fraction, w, h);
      const Sizes b{draw(rng, f.spacing), draw(rng, f.radius), draw(rng, f.height)};
      const double gap = draw(rng, f.gap), inset = draw(rng, f.inset);
      const double side = fence == 0 ? end : -end;
      const double gap_at = side > 0 ? s.hi - inset - 0.5 * gap : s.lo + inset + 0.5 * gap;
      lay_span(out, s, b, gap_at, gap, w, h);
    }
  }
  return true;
}

// The base from corner to corner, then each arm from its corner toward the start, every stretch
// cut into equal steps of at most the drawn spacing.
bool add_traps(Rng& rng, SlotWriter& out, const TrapSpec& t, const EpisodeStart& e) {
  const int traps = draw(rng, t.count);
  for (int k = 0; k < traps; ++k) {
    const double at = draw(rng, t.at), offset = draw(rng, t.offset);
    const double width = draw(rng, t.width), arm = draw(rng, t.arm);
    const Across a = across(rng, e, t.skew);
    const double bx = a.sx + at * a.dx + offset * a.ux, by = a.sy + at * a.dy + offset * a.uy;
    // the start beyond the mouth: its distance behind the base, along the axis, past the arms
    if (!((bx - a.sx) * a.nx + (by - a.sy) * a.ny > arm)) return false;
    const Sizes b{draw(rng, t.spacing), draw(rng, t.radius), draw(rng, t.height)};
    const int across_steps = std::max(1, static_cast<int>(std::ceil(width / b.spacing)));
    for (int i = 0; i <= across_steps; ++i) {
      const double along = -0.5 * width + i * width / across_steps;
      out.add(ObstacleKind::kBuoy, bx + along * a.ux, by + along * a.uy, 0, b.radius, 0, 0,
              b.height);
    }
    const int arm_steps = std::max(1, static_cast<int>(std::ceil(arm / b.spacing)));
    for (const double side : {-0.5 * width, 0.5 * width}) {
      for (int j = 1; j <= arm_steps; ++j) {
        const double back = j * arm / arm_steps;
        out.add(ObstacleKind::kBuoy, bx + side * a.ux - back * a.nx, by + side * a.uy - back * a.ny,
                0, b.radius, 0, 0, b.height);
      }
    }
  }
  return true;
}

// Each row's gap `offset` from where the course crosses it, on alternate sides of the course,
// moved in from an arena edge that is nearer.
bool add_rows(Rng& rng, SlotWriter& out, const RowSpec& r, const EpisodeStart& e, double w,
              double h) {
  const int marinas = draw(rng, r.count);
  for (int k = 0; k < marinas; ++k) {
    const int rows = draw(rng, r.rows);
    const double at = draw(rng, r.at), pitch = draw(rng, r.row_spacing);
    const Across a = across(rng, e, r.skew);
    const double first = coin(rng);  // side of the first row's gap, along u
    for (int row = 0; row < rows; ++row) {
      const double fraction = crossing(a, at, (row - 0.5 * (rows - 1)) * pitch);
      if (!between(fraction)) return false;
      const Span s = span(a, fraction, w, h);
      const Sizes b{draw(rng, r.spacing), draw(rng, r.radius), draw(rng, r.height)};
      const double gap = draw(rng, r.gap);
      const double side = row % 2 == 0 ? first : -first;
      const double lo = s.lo + 0.5 * gap, hi = std::max(lo, s.hi - 0.5 * gap);
      lay_span(out, s, b, std::clamp(side * draw(rng, r.offset), lo, hi), gap, w, h);
    }
  }
  return true;
}

}  // namespace

bool has_course_structures(const GeneratorSpec& g) {
  return g.fences.count.max > 0 || g.traps.count.max > 0 || g.rows.count.max > 0;
}

bool add_course_structures(Rng& rng, SlotWriter& out, const GeneratorSpec& g, const EpisodeStart& e,
                           double w, double h) {
  if (g.fences.count.max > 0 && !add_fences(rng, out, g.fences, e, w, h)) return false;
  if (g.traps.count.max > 0 && !add_traps(rng, out, g.traps, e)) return false;
  return g.rows.count.max == 0 || add_rows(rng, out, g.rows, e, w, h);
}

}  // namespace usv::detail
