// The shipped harbour chart, scenarios/maps/harbour.toml (usv/chart_generator.hpp). Its layout is
// fixed here in metres; only the uncharted obstacles are drawn from the seed.
#include "chart/placement.hpp"

#include "usv/chart_generator.hpp"
#include "usv/real.hpp"

#include <cmath>

namespace usv {
namespace {

constexpr double kWidth = 1200, kHeight = 1000;  // [m]
// The quay: a straight shore at y = 120 m between these x, inside the two breakwater arms.
constexpr double kQuayWest = 130, kQuayEast = 640, kQuayY = 120;

// The natural shore line elsewhere [m]: a gentle swell of bays and points.
double shore_y(double x) { return 150 + 25 * std::sin(x / 90) + 12 * std::sin(x / 37 + 1); }

ChartObstacle polygon_of(ChartKind kind, double height, std::vector<polygon::Point> vertices) {
  ChartObstacle o;
  o.kind = kind;
  o.height = height;
  o.vertices = std::move(vertices);
  const polygon::Point mean = polygon::vertex_mean(o.vertices);
  o.x = mean.x;
  o.y = mean.y;
  return o;
}

ChartObstacle box(ChartKind kind, double x, double y, double length, double width, double yaw_deg,
                  double height) {
  ChartObstacle o;
  o.kind = kind;
  o.x = detail::centimetres(x);
  o.y = detail::centimetres(y);
  o.length = length;
  o.width = width;
  o.yaw = yaw_deg * kDegree;
  o.height = height;
  return o;
}

ChartObstacle cylinder(ChartKind kind, double x, double y, double radius, double height) {
  ChartObstacle o;
  o.kind = kind;
  o.x = detail::centimetres(x);
  o.y = detail::centimetres(y);
  o.radius = radius;
  o.height = height;
  return o;
}

// Land along the south edge, counter-clockwise: the bottom corners, then the shore from east to
// west every 10 m, with the quay straight.
ChartObstacle coastline() {
  std::vector<polygon::Point> v = {{0, 0}, {kWidth, 0}};
  for (int x = static_cast<int>(kWidth); x >= 0; x -= 10) {
    const double shore = detail::centimetres(shore_y(x));
    if (x == kQuayEast) {
      v.push_back({kQuayEast, shore});
      v.push_back({kQuayEast, kQuayY});
    } else if (x == kQuayWest) {
      v.push_back({kQuayWest, kQuayY});
      v.push_back({kQuayWest, shore});
    } else {
      v.push_back({static_cast<double>(x), x > kQuayWest && x < kQuayEast ? kQuayY : shore});
    }
  }
  return polygon_of(ChartKind::kCoastline, 3.0, std::move(v));
}

void add_breakwaters(std::vector<ChartObstacle>& out) {
  // the east arm runs north from the quay's end, then west; the west arm north, then east; the
  // entrance between them is 80 m wide, facing north
  out.push_back(
      polygon_of(ChartKind::kBreakwater, 2.5,
                 {{620, 100}, {632, 100}, {632, 432}, {330, 432}, {330, 420}, {620, 420}}));
  out.push_back(
      polygon_of(ChartKind::kBreakwater, 2.5,
                 {{118, 100}, {130, 100}, {130, 420}, {250, 420}, {250, 432}, {118, 432}}));
}

void add_marina(std::vector<ChartObstacle>& out) {
  // nine piers north from the quay, each with five finger pontoons a side
  for (int p = 0; p < 9; ++p) {
    const double x = 160 + 25 * p;
    out.push_back(box(ChartKind::kPier, x, kQuayY + 30, 62, 3, 90, 1.2));
    for (int k = 0; k < 5; ++k) {
      const double y = kQuayY + 12 + 11 * k;
      out.push_back(box(ChartKind::kPontoon, x - 5.5, y, 8, 1.5, 0, 0.4));
      out.push_back(box(ChartKind::kPontoon, x + 5.5, y, 8, 1.5, 0, 0.4));
    }
  }
}

void add_mooring_field(std::vector<ChartObstacle>& out, double x0, double x1, double y0, double y1,
                       double spacing) {
  for (double y = y0; y <= y1 + 1e-9; y += spacing) {
    for (double x = x0; x <= x1 + 1e-9; x += spacing) {
      out.push_back(cylinder(ChartKind::kMooring, x, y, 0.45, 0.5));
    }
  }
}

// Pairs of channel markers `half_width` either side of the line a -> b, every `step` metres.
void add_channel(std::vector<ChartObstacle>& out, polygon::Point a, polygon::Point b,
                 double half_width, double step) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  const double ux = (b.x - a.x) / length, uy = (b.y - a.y) / length;
  for (double s = 0; s <= length + 1e-9; s += step) {
    const double cx = a.x + s * ux, cy = a.y + s * uy;
    out.push_back(
        cylinder(ChartKind::kMarker, cx - half_width * uy, cy + half_width * ux, 0.4, 1.5));
    out.push_back(
        cylinder(ChartKind::kMarker, cx + half_width * uy, cy - half_width * ux, 0.4, 1.5));
  }
}

void add_islands(std::vector<ChartObstacle>& out) {
  // island shapes are fixed (key seed 0), whatever the uncharted seed
  const struct {
    double x, y, radius;
  } islands[] = {{900, 650, 60}, {1080, 840, 50}, {420, 900, 40}, {760, 860, 30}};
  std::uint32_t n = 0;
  for (const auto& island : islands) {
    Rng rng(0, 0, 0, n++, RngStream::kObstacles);
    out.push_back(polygon_of(ChartKind::kIsland, 8.0,
                             detail::star_polygon(rng, island.x, island.y, island.radius, 24)));
    // reefs off each island's shore, just awash
    for (int k = 0; k < 6; ++k) {
      const double angle = (k + rng.uniform(0, 0.5)) * kPi / 3;
      const double r = island.radius + rng.uniform(10, 25);
      // one draw per statement: the order of a call's arguments is the compiler's choice
      const double length = detail::centimetres(rng.uniform(4, 12));
      const double width = detail::centimetres(rng.uniform(2, 5));
      out.push_back(box(ChartKind::kReef, island.x + r * std::cos(angle),
                        island.y + r * std::sin(angle), length, width, std::round(angle / kDegree),
                        0.05));
    }
  }
}

void add_uncharted(ChartSpec& c, std::uint64_t seed) {
  // 50 drums and 40 unlisted buoys anywhere in the water; 30 boats each lying 6 m downwind of
  // a mooring (a moored boat swings to the wind)
  std::vector<ChartObstacle> moorings;
  for (const ChartObstacle& o : c.obstacles) {
    if (o.kind == ChartKind::kMooring && o.y > 250) moorings.push_back(o);
  }
  std::uint32_t slot = 0;
  for (int n = 0; n < 120; ++n) {
    Rng rng(seed, 0, 0, slot++, RngStream::kObstacles);
    for (int attempt = 0; attempt < 64; ++attempt) {
      ChartObstacle o;
      if (n < 90) {
        const double x = rng.uniform(5, kWidth - 5);
        const double y = rng.uniform(5, kHeight - 5);
        o = cylinder(n < 50 ? ChartKind::kDrum : ChartKind::kBuoy, x, y, n < 50 ? 0.3 : 0.35,
                     n < 50 ? 0.45 : 0.8);
      } else {
        const ChartObstacle& m =
            moorings[static_cast<std::size_t>(rng.uniform() * moorings.size())];
        const double yaw = c.water.wind_direction;
        const double length = detail::centimetres(rng.uniform(3.5, 6));
        const double width = detail::centimetres(rng.uniform(1.4, 2.2));
        o = box(ChartKind::kBoat, m.x + 6 * std::cos(yaw), m.y + 6 * std::sin(yaw), length, width,
                std::round(yaw / kDegree), 0.9);
      }
      o.charted = false;
      const double clearance = o.kind == ChartKind::kBoat ? 2.0 : 5.0;
      if (detail::keeps_clear(o, c.obstacles, clearance)) {
        c.obstacles.push_back(o);
        break;
      }
    }
  }
}

}  // namespace

ChartSpec generate_harbour_chart(std::uint64_t seed) {
  ChartSpec c;
  c.name = "harbour";
  c.width = kWidth;
  c.height = kHeight;
  c.wave_level = 1;
  c.water.waves = wave_level(1);
  c.water.current_speed = 0.1;
  c.water.current_direction = 60 * kDegree;
  c.water.wind_speed = 4;
  c.water.wind_direction = 30 * kDegree;
  std::vector<ChartObstacle>& o = c.obstacles;
  o.push_back(coastline());
  add_breakwaters(o);
  add_marina(o);
  add_mooring_field(o, 400, 600, 230, 390, 20);    // inside the basin
  add_mooring_field(o, 700, 1150, 260, 460, 25);   // east of the harbour
  add_mooring_field(o, 40, 240, 560, 785, 25);     // the north-west bay
  add_channel(o, {290, 460}, {640, 960}, 25, 40);  // from the entrance to the open sea
  add_channel(o, {290, 200}, {290, 410}, 15, 42);  // inside the basin, to the marina
  add_islands(o);
  for (int k = 0; k < 19; ++k) o.push_back(cylinder(ChartKind::kBuoy, 700 + 25 * k, 228, 0.3, 0.6));
  add_uncharted(c, seed);
  detail::sort_by_kind(o);
  c.missions = {
      {500, 300, 90 * kDegree, 800, 960},
      {60, 960, 0, 1150, 600},
      {300, 250, 90 * kDegree, 900, 780},
      {1150, 300, 180 * kDegree, 100, 500},
  };
  UnchartedRandomSpec u;
  u.drums = {5, 15, 0.25, 0.35, 0, 0, 0.3, 0.6};
  u.buoys = {3, 8, 0.2, 0.5, 0, 0, 0.3, 1.0};
  u.boats = {0, 4, 3.0, 8.0, 1.2, 2.8, 0.5, 1.5};
  u.clearance = 3.0;
  c.uncharted_random = u;
  return c;
}

}  // namespace usv
