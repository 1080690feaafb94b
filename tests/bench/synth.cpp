// Synthetic maps: floor plans (first half) and the robot that maps them
// (second half). See synth.h for what the ground truth is.
#include "synth.h"

#include <mrpt/img/CImage.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/random/RandomGenerators.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "map_io.h"

namespace rpv_synth
{
using mrpt::maps::COccupancyGridMap2D;
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;
using mrpt::math::TSegment2D;

namespace
{
constexpr double kPi = 3.14159265358979323846;

double deg2rad(double d) { return d * kPi / 180.0; }

/** SplitMix64 finalizer: decorrelates the seeds of the random streams. */
uint64_t mix(uint64_t z)
{
	z += 0x9E3779B97F4A7C15ULL;
	z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
	z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
	return z ^ (z >> 31);
}

/** MRPT's MT19937 (CRandomGenerator) with a fixed seed, drawn only through
 * drawUniform32bit(), which is the same on every platform; Gaussians by
 * Box-Muller (CRandomGenerator::drawGaussian1D goes through the standard
 * library's distributions, which differ between library versions). */
class Random
{
   public:
	Random(uint64_t seed, uint64_t stream)
		: m_gen(uint32_t(mix(mix(seed) ^ stream) >> 32))
	{
	}
	double uniform01() { return m_gen.drawUniform32bit() * (1.0 / 4294967296.0); }
	double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
	/** Uniform integer in [lo, hi]. */
	int uniformInt(int lo, int hi)
	{
		const uint64_t n = uint64_t(hi - lo + 1);
		return lo + int((uint64_t(m_gen.drawUniform32bit()) * n) >> 32);
	}
	bool chance(double p) { return uniform01() < p; }
	double gaussian()
	{
		const double u1 = (double(m_gen.drawUniform32bit()) + 1.0) / 4294967297.0;
		const double u2 = uniform01();
		return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
	}

   private:
	mrpt::random::CRandomGenerator m_gen;
};

double distToSegment(const TPoint2D& p, const TPoint2D& a, const TPoint2D& b)
{
	const TPoint2D d = b - a;
	const double L2 = d.sqrNorm();
	double t = L2 > 0 ? ((p.x - a.x) * d.x + (p.y - a.y) * d.y) / L2 : 0.0;
	t = std::clamp(t, 0.0, 1.0);
	return (a + d * t - p).norm();
}

// =========================================================================
// Floor plans
// =========================================================================

/** Collects the solids and the route of one plan. */
class PlanBuilder
{
   public:
	PlanBuilder(PlanKind kind, uint64_t seed, double resolution)
		: m_rng(seed, 0x100 + uint64_t(kind)), m_res(resolution)
	{
		m_plan.kind = kind;
	}

	Random& rng() { return m_rng; }
	/** A wall thickness of lo..hi cells of the built map. */
	double thickness(int lo = 1, int hi = 4) { return m_res * m_rng.uniformInt(lo, hi); }

	/** A wall whose centre line runs from a to b (square caps). */
	void wall(const TPoint2D& a, const TPoint2D& b, double t)
	{
		Solid s;
		s.type = Solid::Type::Wall;
		s.a = a;
		s.b = b;
		s.width = t;
		s.cap = t / 2;
		m_plan.solids.push_back(s);
	}
	/** A wall from a to b with door openings, each given by its centre
	 * (distance from a) and width; the openings are exactly that wide. */
	void wallWithDoors(
		const TPoint2D& a, const TPoint2D& b, double t,
		std::vector<std::pair<double, double>> doors)
	{
		std::sort(doors.begin(), doors.end());
		const TPoint2D d = b - a;
		const double L = d.norm();
		const TPoint2D u = d * (1.0 / L);
		double from = 0;
		for (const auto& [c, w] : doors)
		{
			const double to = c - w / 2 - t / 2;
			if (to > from) wall(a + u * from, a + u * to, t);
			from = c + w / 2 + t / 2;
		}
		if (L > from) wall(a + u * from, b, t);
	}
	/** A solid rectangle with centre line a-b and the given depth. */
	void block(const TPoint2D& a, const TPoint2D& b, double depth, Solid::Type type = Solid::Type::Block)
	{
		Solid s;
		s.type = type;
		s.a = a;
		s.b = b;
		s.width = depth;
		m_plan.solids.push_back(s);
	}
	/** An axis-aligned square pillar. */
	void squarePillar(const TPoint2D& c, double side)
	{
		block({c.x - side / 2, c.y}, {c.x + side / 2, c.y}, side);
	}
	void round(const TPoint2D& c, double r)
	{
		Solid s;
		s.type = Solid::Type::Round;
		s.a = c;
		s.radius = r;
		m_plan.solids.push_back(s);
	}
	void waypoint(const TPoint2D& p) { m_plan.route.push_back(p); }

	/** True if a disc of radius r at c keeps `margin` from the route. */
	bool clearOfRoute(const TPoint2D& c, double r, double margin) const
	{
		for (size_t i = 0; i + 1 < m_plan.route.size(); i++)
			if (distToSegment(c, m_plan.route[i], m_plan.route[i + 1]) < r + margin) return false;
		return true;
	}

	/** Rotates solids and route by `angle` about `centre`. */
	void rotate(double angle, const TPoint2D& centre)
	{
		const double c = std::cos(angle), s = std::sin(angle);
		auto rot = [&](TPoint2D& p) {
			const TPoint2D d = p - centre;
			p = {centre.x + c * d.x - s * d.y, centre.y + s * d.x + c * d.y};
		};
		for (auto& so : m_plan.solids)
		{
			rot(so.a);
			rot(so.b);
		}
		for (auto& p : m_plan.route) rot(p);
	}

	FloorPlan finish()
	{
		FloorPlan& p = m_plan;
		p.x_min = p.y_min = 1e18;
		p.x_max = p.y_max = -1e18;
		for (const auto& s : p.solids)
		{
			const double r = s.type == Solid::Type::Round ? s.radius : std::max(s.width / 2, s.cap) + s.width / 2;
			for (const TPoint2D& q : {s.a, s.b})
			{
				p.x_min = std::min(p.x_min, q.x - r);
				p.x_max = std::max(p.x_max, q.x + r);
				p.y_min = std::min(p.y_min, q.y - r);
				p.y_max = std::max(p.y_max, q.y + r);
			}
		}
		return p;
	}

   private:
	FloorPlan m_plan;
	Random m_rng;
	double m_res;
};

/** The outer walls of the rectangle [x0, x1] x [y0, y1] (centre lines). */
void outerWalls(PlanBuilder& B, double x0, double y0, double x1, double y1, double t)
{
	B.wall({x0, y0}, {x1, y0}, t);
	B.wall({x1, y0}, {x1, y1}, t);
	B.wall({x1, y1}, {x0, y1}, t);
	B.wall({x0, y1}, {x0, y0}, t);
}

/** Partition positions 0 = x_0 < ... < x_n = L with rooms lo..hi wide. */
std::vector<double> partitions(Random& rng, double L, double lo, double hi)
{
	std::vector<double> xs{0.0};
	for (;;)
	{
		const double next = xs.back() + rng.uniform(lo, hi);
		if (L - next < lo * 0.8) break;
		xs.push_back(next);
	}
	xs.push_back(L);
	return xs;
}

/** A door centre inside [lo, hi] (room extent along the wall). */
double doorIn(Random& rng, double lo, double hi, double margin)
{
	return rng.uniform(lo + margin, std::max(lo + margin, hi - margin));
}

/** Offices along a corridor (the corridor runs along x, y in [0, cw]); with
 * `angled`, some rooms get a 45-degree wall across a far corner and one
 * partition is slanted. */
void officeLayout(PlanBuilder& B, bool angled)
{
	Random& R = B.rng();
	const double L = R.uniform(18, 28), cw = R.uniform(1.8, 2.4);
	const double dn = R.uniform(3.5, 5.0), ds = R.uniform(3.5, 5.0);
	const double t_out = B.thickness(3, 4), t_in = B.thickness(1, 3);
	const double y_top = cw + dn, y_bot = -ds, door = 0.9;
	outerWalls(B, 0, y_bot, L, y_top, t_out);

	struct Room
	{
		double x0, x1, door;
		bool north;
	};
	std::vector<Room> rooms;
	for (bool north : {true, false})
	{
		const std::vector<double> xs = partitions(R, L, 3.0, 5.0);
		std::vector<std::pair<double, double>> doors;
		for (size_t i = 0; i + 1 < xs.size(); i++)
		{
			Room r{xs[i], xs[i + 1], doorIn(R, xs[i], xs[i + 1], door / 2 + t_in + 0.25), north};
			rooms.push_back(r);
			doors.push_back({r.door, door});
		}
		const double yc = north ? cw : 0.0, yo = north ? y_top : y_bot;
		B.wallWithDoors({0, yc}, {L, yc}, t_in, doors);
		// the one slanted partition of an angled plan
		const size_t slanted = angled && xs.size() > 3 ? 1 + size_t(R.uniformInt(0, int(xs.size()) - 3)) : 0;
		for (size_t i = 1; i + 1 < xs.size(); i++)
		{
			const double lean = i == slanted ? R.uniform(-0.7, 0.7) : 0.0;
			B.wall({xs[i], yc}, {xs[i] + lean, yo}, t_in);
		}
		if (!angled) continue;
		for (size_t i = 0; i + 1 < xs.size(); i++)
		{
			if (!R.chance(0.6)) continue;
			const double c = R.uniform(1.0, 1.5);
			const double s = north ? -1 : 1;  // towards the corridor
			if (R.chance(0.5))
				B.wall({xs[i], yo + s * c}, {xs[i] + c, yo}, t_in);
			else
				B.wall({xs[i + 1], yo + s * c}, {xs[i + 1] - c, yo}, t_in);
		}
	}

	// Route: along the corridor into every north room, back into every south one.
	const double ym = cw / 2;
	B.waypoint({0.8, ym});
	auto visit = [&](const Room& r) {
		const double y_in = r.north ? cw + 0.8 : -0.8;
		const double y_c = r.north ? cw + dn / 2 : -ds / 2;
		B.waypoint({r.door, ym});
		B.waypoint({r.door, y_in});
		B.waypoint({(r.x0 + r.x1) / 2, y_c});
		B.waypoint({r.door, y_in});
		B.waypoint({r.door, ym});
	};
	for (const Room& r : rooms)
		if (r.north) visit(r);
	B.waypoint({L - 0.8, ym});
	for (auto it = rooms.rbegin(); it != rooms.rend(); ++it)
		if (!it->north) visit(*it);
	B.waypoint({0.8, ym});
}

void officePlan(PlanBuilder& B) { officeLayout(B, false); }

void rotatedPlan(PlanBuilder& B)
{
	officeLayout(B, true);
	Random& R = B.rng();
	const double angle = deg2rad(R.uniform(8, 37)) * (R.chance(0.5) ? 1 : -1);
	B.rotate(angle, {0, 0});
}

void hallPlan(PlanBuilder& B)
{
	Random& R = B.rng();
	const double W = R.uniform(20, 28), H = R.uniform(14, 20);
	outerWalls(B, 0, 0, W, H, B.thickness(2, 4));
	const int nx = std::max(3, int(std::lround(W / R.uniform(3.0, 4.5))));
	const int ny = std::max(2, int(std::lround(H / R.uniform(3.0, 4.5))));
	const double sx = W / nx, sy = H / ny;
	std::vector<std::pair<int, int>> walls;	 // free-standing walls between pillars
	for (int k = R.uniformInt(1, 2); k > 0; k--) walls.push_back({R.uniformInt(0, nx - 2), R.uniformInt(0, ny - 1)});
	for (int j = 0; j < ny; j++)
		for (int i = 0; i < nx; i++)
		{
			const TPoint2D c{sx * (i + 0.5), sy * (j + 0.5)};
			if (R.chance(0.6))
				B.squarePillar(c, R.uniform(0.4, 0.7));
			else
				B.round(c, R.uniform(0.15, 0.3));
		}
	for (auto [i, j] : walls)
	{
		const double y = sy * (j + 0.5);
		B.wall({sx * (i + 0.5) + 0.6, y}, {sx * (i + 1.5) - 0.6, y}, B.thickness(1, 2));
	}
	// Serpentine between the pillar rows, and between the walls and the
	// outer rows and columns.
	for (int j = 0; j <= ny; j++)
	{
		const double y = j == 0 ? sy / 4 : (j == ny ? H - sy / 4 : sy * j);
		const bool right = j % 2 == 0;
		B.waypoint({right ? sx / 4 : W - sx / 4, y});
		B.waypoint({right ? W - sx / 4 : sx / 4, y});
	}
}

void corridorPlan(PlanBuilder& B)
{
	Random& R = B.rng();
	const double L1 = R.uniform(30, 42), L2 = R.uniform(12, 18), w = R.uniform(1.6, 2.2);
	const double t = B.thickness(2, 4), t_room = B.thickness(1, 3), door = 0.9;
	// Side rooms, each with a door into the corridor.
	struct Side
	{
		double y_wall, dir, x_end;	// corridor wall, towards the rooms, last x
	};
	const Side sides[2] = {{0.0, -1.0, L1 - 1.0}, {w, 1.0, L1 - w - 1.0}};
	std::vector<std::pair<double, double>> doors[2];
	for (int k = 0; k < 2; k++)
	{
		const Side& S = sides[k];
		for (double x = R.uniform(1, 4);;)
		{
			const double rw = R.uniform(3.0, 4.5), rd = R.uniform(3.0, 4.0);
			if (x + rw > S.x_end) break;
			const double yo = S.y_wall + S.dir * rd;
			B.wall({x, S.y_wall}, {x, yo}, t_room);
			B.wall({x, yo}, {x + rw, yo}, t_room);
			B.wall({x + rw, yo}, {x + rw, S.y_wall}, t_room);
			doors[k].push_back({doorIn(R, x, x + rw, door / 2 + t_room + 0.2), door});
			x += rw + R.uniform(1.0, 6.0);
		}
	}
	B.wallWithDoors({0, 0}, {L1, 0}, t, doors[0]);
	B.wallWithDoors({0, w}, {L1 - w, w}, t, doors[1]);
	B.wall({0, 0}, {0, w}, t);
	B.wall({L1, 0}, {L1, w + L2}, t);
	B.wall({L1 - w, w}, {L1 - w, w + L2}, t);
	B.wall({L1 - w, w + L2}, {L1, w + L2}, t);
	// Out and back.
	const TPoint2D p0{0.8, w / 2}, p1{L1 - w / 2, w / 2}, p2{L1 - w / 2, w + L2 - 0.8};
	for (const TPoint2D& p : {p0, p1, p2, p1, p0}) B.waypoint(p);
}

void warehousePlan(PlanBuilder& B)
{
	Random& R = B.rng();
	const double W = R.uniform(30, 40), H = R.uniform(20, 28);
	outerWalls(B, 0, 0, W, H, B.thickness(3, 4));
	const double depth = R.uniform(0.9, 1.2), aisle = R.uniform(2.4, 3.0);
	const double y_lo = 3.0, y_hi = H - 3.0, y_mid = H / 2;
	std::vector<double> lanes{1.5};
	double x = 3.0;
	for (; x + depth + 3.0 <= W; x += depth + aisle)
	{
		const double xc = x + depth / 2;
		B.block({xc, y_lo}, {xc, y_mid - 1.5}, depth);
		B.block({xc, y_mid + 1.5}, {xc, y_hi}, depth);
		lanes.push_back(std::min(x + depth + aisle / 2, (x + depth + W) / 2));
	}
	// Serpentine through the aisles.
	for (size_t k = 0; k < lanes.size(); k++)
	{
		const bool up = k % 2 == 0;
		B.waypoint({lanes[k], up ? 1.5 : H - 1.5});
		B.waypoint({lanes[k], up ? H - 1.5 : 1.5});
	}
	// Pallets on the floor of the front and back lanes, off the route.
	for (int n = R.uniformInt(4, 8), tries = 0; n > 0 && tries < 200; tries++)
	{
		const double side = R.uniform(0.8, 1.2);
		const TPoint2D c{R.uniform(2, W - 2), R.chance(0.5) ? R.uniform(0.8, 2.2) : R.uniform(H - 2.2, H - 0.8)};
		if (!B.clearOfRoute(c, side * 0.71, route_clearance + 0.1) || c.y - side / 2 < 0.3 ||
			c.y + side / 2 > H - 0.3)
			continue;
		B.squarePillar(c, side);
		n--;
	}
}

void clutterPlan(PlanBuilder& B)
{
	Random& R = B.rng();
	const int n_rooms = R.uniformInt(2, 3);
	const double H = R.uniform(7, 9), door = 1.0;
	std::vector<double> xs{0.0};
	for (int k = 0; k < n_rooms; k++) xs.push_back(xs.back() + R.uniform(7, 10));
	const double W = xs.back(), t_in = B.thickness(1, 3);
	outerWalls(B, 0, 0, W, H, B.thickness(2, 4));
	std::vector<double> door_y;
	for (int k = 1; k < n_rooms; k++)
	{
		door_y.push_back(R.uniform(2.0, H - 2.0));
		B.wallWithDoors({xs[k], 0}, {xs[k], H}, t_in, {{door_y.back(), door}});
	}
	// A loop through every room, from door to door.
	for (int k = 0; k < n_rooms; k++)
	{
		const double x0 = xs[k] + 1.4, x1 = xs[k + 1] - 1.4;
		if (k > 0) B.waypoint({x0, door_y[k - 1]});
		for (const TPoint2D& p : std::vector<TPoint2D>{{x0, 1.4}, {x1, 1.4}, {x1, H - 1.4}, {x0, H - 1.4}, {x0, H / 2}})
			B.waypoint(p);
		if (k + 1 < n_rooms)
		{
			B.waypoint({x1, door_y[k]});
			B.waypoint({xs[k + 1] + 1.4, door_y[k]});
		}
	}
	// Clutter: small boxes at any angle, bins, chairs (four legs).
	for (int k = 0; k < n_rooms; k++)
		for (int n = R.uniformInt(25, 40), tries = 0; n > 0 && tries < 2000; tries++)
		{
			const TPoint2D c{R.uniform(xs[k] + 0.5, xs[k + 1] - 0.5), R.uniform(0.5, H - 0.5)};
			const int what = R.uniformInt(0, 2);
			const double r = what == 2 ? 0.3 : 0.25;
			if (!B.clearOfRoute(c, r, route_clearance + 0.1)) continue;
			if (what == 0)
			{
				const double a = R.uniform(0, kPi), h = R.uniform(0.05, 0.17);
				const TPoint2D u{std::cos(a) * h, std::sin(a) * h};
				B.block(c - u, c + u, R.uniform(0.1, 0.34), Solid::Type::Clutter);
			}
			else if (what == 1)
				B.round(c, R.uniform(0.04, 0.2));
			else
				for (int leg = 0; leg < 4; leg++)
					B.round({c.x + (leg & 1 ? 0.2 : -0.2), c.y + (leg & 2 ? 0.2 : -0.2)}, 0.025);
			n--;
		}
}

// =========================================================================
// Ground truth bookkeeping
// =========================================================================

/** One ground-truth segment and the laser hits along it, per cell of its
 * length. */
struct Track
{
	TPoint2D a, b;
	double half_width = 0;	//!< walls: thickness/2; block faces: 0
	std::vector<int> hits;
	/** Walls: hits on the face left of a->b, and on the right face. */
	int left_hits = 0, right_hits = 0;
};

std::vector<Track> planTracks(const FloorPlan& plan)
{
	std::vector<Track> out;
	for (const Solid& s : plan.solids)
	{
		if (s.type == Solid::Type::Wall)
			out.push_back({s.a, s.b, s.width / 2, {}});
		else if (s.type == Solid::Type::Block || s.type == Solid::Type::Clutter)
		{
			// Solid boxes, clutter included: their four faces (faces shorter
			// than the minimum ground-truth piece are dropped later).
			const TPoint2D d = s.b - s.a;
			const double L = d.norm();
			const TPoint2D n = TPoint2D(-d.y, d.x) * (s.width / 2 / L);
			const TPoint2D c[4] = {s.a + n, s.b + n, s.b - n, s.a - n};
			for (int k = 0; k < 4; k++) out.push_back({c[k], c[(k + 1) % 4], 0.0, {}});
		}
	}
	return out;
}

/** Buckets of 0.5 m listing the tracks that come near. */
class TrackIndex
{
   public:
	TrackIndex(const std::vector<Track>& tracks, const FloorPlan& plan, double reach)
		: m_tracks(tracks), m_reach(reach), m_x0(plan.x_min - 1), m_y0(plan.y_min - 1)
	{
		m_nx = int((plan.x_max + 1 - m_x0) / kB) + 1;
		m_ny = int((plan.y_max + 1 - m_y0) / kB) + 1;
		m_cells.resize(size_t(m_nx) * size_t(m_ny));
		for (size_t id = 0; id < tracks.size(); id++)
		{
			const Track& t = tracks[id];
			const double r = t.half_width + reach;
			for (int by = bucket(std::min(t.a.y, t.b.y) - r, m_y0, m_ny);
				 by <= bucket(std::max(t.a.y, t.b.y) + r, m_y0, m_ny); by++)
				for (int bx = bucket(std::min(t.a.x, t.b.x) - r, m_x0, m_nx);
					 bx <= bucket(std::max(t.a.x, t.b.x) + r, m_x0, m_nx); bx++)
					m_cells[size_t(bx + by * m_nx)].push_back(id);
		}
	}
	/** The track a laser hit at p belongs to, or -1: the one whose solid
	 * surface is nearest, if within `reach`. */
	int nearest(const TPoint2D& p) const
	{
		const int bx = bucket(p.x, m_x0, m_nx), by = bucket(p.y, m_y0, m_ny);
		int best = -1;
		double best_d = m_reach;
		for (size_t id : m_cells[size_t(bx + by * m_nx)])
		{
			const Track& t = m_tracks[id];
			const double d = distToSegment(p, t.a, t.b) - t.half_width;
			if (d <= best_d)
			{
				best_d = d;
				best = int(id);
			}
		}
		return best;
	}

   private:
	static constexpr double kB = 0.5;
	static int bucket(double v, double v0, int n) { return std::clamp(int((v - v0) / kB), 0, n - 1); }
	const std::vector<Track>& m_tracks;
	double m_reach, m_x0, m_y0;
	int m_nx = 0, m_ny = 0;
	std::vector<std::vector<size_t>> m_cells;
};

/** Counts a true laser hit at p on the track it belongs to. */
void countHit(std::vector<Track>& tracks, const TrackIndex& index, const TPoint2D& p)
{
	const int id = index.nearest(p);
	if (id < 0) return;
	Track& t = tracks[size_t(id)];
	const TPoint2D d = t.b - t.a;
	const double L = d.norm();
	const double s = L > 0 ? ((p.x - t.a.x) * d.x + (p.y - t.a.y) * d.y) / L : 0.0;
	const int n = int(t.hits.size());
	t.hits[size_t(std::clamp(int(s / L * n), 0, n - 1))]++;
	// which face: the hit lies just inside the wall, near one of its faces
	const double across = L > 0 ? (d.x * (p.y - t.a.y) - d.y * (p.x - t.a.x)) / L : 0.0;
	if (across > t.half_width / 2) t.left_hits++;
	if (across < -t.half_width / 2) t.right_hits++;
}

/** Where a vector map should draw a wall: on its centre line if the laser
 * saw both faces (one line covers both within tau), else on the face it saw
 * (a centre line would lie half a thickness, up to 2 cells, off the
 * occupied cells). Returns the offset along the left normal, metres. */
double wallLineOffset(const Track& t)
{
	const int total = t.left_hits + t.right_hits;
	if (t.half_width <= 0 || total == 0) return 0.0;
	const int minority = std::min(t.left_hits, t.right_hits);
	if (minority >= 0.15 * total) return 0.0;
	return t.left_hits > t.right_hits ? t.half_width : -t.half_width;
}

/** The observed runs of a track as segments (see SimOptions::gt_*). */
void observedPieces(const Track& t, const SimOptions& o, std::vector<TSegment2D>& out)
{
	const int n = int(t.hits.size());
	const double L = (t.b - t.a).norm(), bin = L / n;
	const int bridge = int(std::floor(o.gt_bridge / bin + 1e-9));
	std::vector<std::pair<int, int>> runs;	// [first, last] bins
	for (int i = 0; i < n; i++)
	{
		if (t.hits[size_t(i)] < o.gt_min_hits) continue;
		if (!runs.empty() && i - runs.back().second - 1 <= bridge)
			runs.back().second = i;
		else
			runs.push_back({i, i});
	}
	const TPoint2D u = (t.b - t.a) * (1.0 / L);
	const TPoint2D shift = TPoint2D(-u.y, u.x) * wallLineOffset(t);
	for (auto [i0, i1] : runs)
	{
		if ((i1 - i0 + 1) * bin + 1e-9 < o.gt_min_length) continue;
		const TPoint2D p = t.a + u * (i0 * bin), q = i1 == n - 1 ? t.b : t.a + u * ((i1 + 1) * bin);
		out.emplace_back(p + shift, q + shift);
	}
}

// =========================================================================
// The robot
// =========================================================================

/** The poses of the scans along the route: every scan_spacing metres along
 * a leg, every turn_spacing_deg when turning on the spot between legs. */
std::vector<TPose2D> scanPoses(const FloorPlan& plan, const SimOptions& o)
{
	std::vector<TPose2D> poses;
	const auto& r = plan.route;
	for (size_t i = 0; i + 1 < r.size(); i++)
	{
		const TPoint2D d = r[i + 1] - r[i];
		const double L = d.norm();
		if (L < 1e-9) continue;
		const double phi = std::atan2(d.y, d.x);
		if (!poses.empty())
		{
			const double phi0 = poses.back().phi;
			const double turn = mrpt::math::wrapToPi(phi - phi0);
			const int steps = int(std::floor(std::abs(turn) / deg2rad(o.turn_spacing_deg)));
			for (int k = 1; k <= steps; k++)
				poses.push_back({r[i].x, r[i].y, mrpt::math::wrapToPi(phi0 + turn * k / (steps + 1))});
		}
		const int n = std::max(1, int(std::ceil(L / o.scan_spacing)));
		for (int k = 0; k < n; k++)
		{
			const TPoint2D p = r[i] + d * (double(k) / n);
			poses.push_back({p.x, p.y, phi});
		}
	}
	if (!r.empty() && !poses.empty()) poses.push_back({r.back().x, r.back().y, poses.back().phi});
	return poses;
}

/** The pose error: each component an Ornstein-Uhlenbeck process in the
 * distance travelled (0 at the start). */
class Drift
{
   public:
	explicit Drift(const SimOptions& o)
		: m_sigma{o.drift_xy, o.drift_xy, deg2rad(o.drift_phi_deg)}, m_length(o.drift_length)
	{
	}
	/** Advances by ds metres (turning counts 0.3 m per radian). */
	void step(double ds, double dphi, Random& rng)
	{
		const double s = ds + 0.3 * std::abs(dphi);
		const double rho = std::exp(-s / m_length), k = std::sqrt(1 - rho * rho);
		for (int i = 0; i < 3; i++) m_e[i] = rho * m_e[i] + k * m_sigma[i] * rng.gaussian();
	}
	TPose2D apply(const TPose2D& p) const { return {p.x + m_e[0], p.y + m_e[1], mrpt::math::wrapToPi(p.phi + m_e[2])}; }

   private:
	double m_sigma[3];
	double m_length;
	double m_e[3] = {0, 0, 0};
};

/** Grid limits: the plan's box grown by `margin`, on multiples of res. */
void setSizeAround(COccupancyGridMap2D& g, const FloorPlan& plan, double margin, double res, float p)
{
	auto down = [&](double v) { return std::floor((v - margin) / res) * res; };
	auto up = [&](double v) { return std::ceil((v + margin) / res) * res; };
	g.setSize(
		float(down(plan.x_min)), float(up(plan.x_max)), float(down(plan.y_min)), float(up(plan.y_max)),
		float(res), p);
}
}  // namespace

// =========================================================================
// Public functions
// =========================================================================

std::string toString(PlanKind k)
{
	switch (k)
	{
		case PlanKind::Office: return "office";
		case PlanKind::Hall: return "hall";
		case PlanKind::Rotated: return "rotated";
		case PlanKind::Corridor: return "corridor";
		case PlanKind::Warehouse: return "warehouse";
		case PlanKind::Clutter: return "clutter";
	}
	return "?";
}

PlanKind planKindFromString(const std::string& s)
{
	for (PlanKind k : allPlanKinds())
		if (toString(k) == s) return k;
	throw std::invalid_argument("unknown plan kind '" + s + "' (office|hall|rotated|corridor|warehouse|clutter)");
}

const std::vector<PlanKind>& allPlanKinds()
{
	static const std::vector<PlanKind> all{PlanKind::Office,   PlanKind::Hall,		PlanKind::Rotated,
										   PlanKind::Corridor, PlanKind::Warehouse, PlanKind::Clutter};
	return all;
}

bool Solid::contains(const TPoint2D& p) const
{
	if (type == Type::Round) return (p - a).norm() <= radius;
	const TPoint2D d = b - a;
	const double L = d.norm();
	const TPoint2D u = L > 0 ? d * (1.0 / L) : TPoint2D(1, 0);
	const TPoint2D q = p - a;
	const double along = q.x * u.x + q.y * u.y, across = q.x * u.y - q.y * u.x;
	return along >= -cap && along <= L + cap && std::abs(across) <= width / 2;
}

FloorPlan makeFloorPlan(PlanKind kind, uint64_t seed, double resolution)
{
	if (!(resolution > 0)) throw std::invalid_argument("resolution must be > 0");
	PlanBuilder B(kind, seed, resolution);
	switch (kind)
	{
		case PlanKind::Office: officePlan(B); break;
		case PlanKind::Hall: hallPlan(B); break;
		case PlanKind::Rotated: rotatedPlan(B); break;
		case PlanKind::Corridor: corridorPlan(B); break;
		case PlanKind::Warehouse: warehousePlan(B); break;
		case PlanKind::Clutter: clutterPlan(B); break;
	}
	return B.finish();
}

std::vector<TSegment2D> planSegments(const FloorPlan& plan)
{
	std::vector<TSegment2D> out;
	for (const Track& t : planTracks(plan)) out.emplace_back(t.a, t.b);
	return out;
}

double routeClearance(const FloorPlan& plan)
{
	double best = 1e18;
	const auto& r = plan.route;
	for (size_t i = 0; i + 1 < r.size(); i++)
	{
		const TPoint2D d = r[i + 1] - r[i];
		const int n = std::max(1, int(std::ceil(d.norm() / 0.02)));
		for (int k = 0; k <= n; k++)
		{
			const TPoint2D p = r[i] + d * (double(k) / n);
			for (const Solid& s : plan.solids)
			{
				if (s.contains(p)) return 0.0;
				// distance to the solid's boundary, from its centre-line model
				double dist;
				if (s.type == Solid::Type::Round)
					dist = (p - s.a).norm() - s.radius;
				else
				{
					const TPoint2D dd = s.b - s.a;
					const double L = dd.norm();
					const TPoint2D u = L > 0 ? dd * (1.0 / L) : TPoint2D(1, 0);
					const TPoint2D q = p - s.a;
					const double along = q.x * u.x + q.y * u.y, across = q.x * u.y - q.y * u.x;
					const double ex = std::max({-s.cap - along, along - L - s.cap, 0.0});
					const double ey = std::max(std::abs(across) - s.width / 2, 0.0);
					dist = std::hypot(ex, ey);
				}
				best = std::min(best, dist);
			}
		}
	}
	return best;
}

void SimOptions::validate() const
{
	auto need = [](bool ok, const char* what) {
		if (!ok) throw std::invalid_argument(what);
	};
	need(resolution > 0, "resolution: must be > 0");
	need(raster_oversampling >= 1, "raster_oversampling: must be >= 1");
	need(scan_spacing > 0, "scan_spacing: must be > 0");
	need(turn_spacing_deg > 0, "turn_spacing_deg: must be > 0");
	need(fov_deg > 0 && fov_deg <= 360, "fov_deg: must be in (0, 360]");
	need(n_rays >= 2, "n_rays: must be >= 2");
	need(max_range > 0, "max_range: must be > 0");
	need(range_noise >= 0 && angle_noise_deg >= 0, "range_noise/angle_noise_deg: must be >= 0");
	need(p_no_echo >= 0 && p_spurious >= 0 && p_through >= 0 && p_no_echo + p_spurious + p_through <= 1,
		 "p_no_echo/p_spurious/p_through: must be >= 0 with sum <= 1");
	need(drift_xy >= 0 && drift_phi_deg >= 0, "drift_xy/drift_phi_deg: must be >= 0");
	need(drift_length > 0, "drift_length: must be > 0");
	need(gt_min_hits >= 1, "gt_min_hits: must be >= 1");
	need(gt_bridge >= 0 && gt_min_length >= 0, "gt_bridge/gt_min_length: must be >= 0");
}

COccupancyGridMap2D rasterizePlan(const FloorPlan& plan, double cell)
{
	COccupancyGridMap2D g;
	setSizeAround(g, plan, 0.5, cell, 1.0f);
	for (const Solid& s : plan.solids)
	{
		const double r = s.type == Solid::Type::Round ? s.radius : std::max(s.width / 2, s.cap) + s.width / 2;
		const int x0 = std::max(0, g.x2idx(std::min(s.a.x, s.b.x) - r));
		const int x1 = std::min(int(g.getSizeX()) - 1, g.x2idx(std::max(s.a.x, s.b.x) + r));
		const int y0 = std::max(0, g.y2idx(std::min(s.a.y, s.b.y) - r));
		const int y1 = std::min(int(g.getSizeY()) - 1, g.y2idx(std::max(s.a.y, s.b.y) + r));
		for (int cy = y0; cy <= y1; cy++)
			for (int cx = x0; cx <= x1; cx++)
				if (s.contains({g.idx2x(cx), g.idx2y(cy)})) g.setCell(cx, cy, 0.0f);
	}
	return g;
}

SynthMap buildMap(const FloorPlan& plan, const SimOptions& o)
{
	o.validate();
	SynthMap m;
	m.plan = plan;
	m.options = o;
	const double fine_res = o.resolution / o.raster_oversampling;
	const COccupancyGridMap2D truth = rasterizePlan(plan, fine_res);
	// Unknown all around: beams through walls reach up to 1.5 m beyond them.
	setSizeAround(m.grid, plan, 2.0, o.resolution, 0.5f);
	m.grid.insertionOptions.maxDistanceInsertion = float(o.max_range);

	std::vector<Track> tracks = planTracks(plan);
	for (Track& t : tracks) t.hits.assign(size_t(std::max(1.0, std::ceil((t.b - t.a).norm() / o.resolution))), 0);
	const TrackIndex index(tracks, plan, 0.5 * o.resolution + 2 * fine_res);

	Random rng(o.seed, 0x200 + uint64_t(plan.kind));
	Drift drift(o);
	mrpt::obs::CObservation2DRangeScan scan;
	scan.aperture = float(deg2rad(o.fov_deg));
	scan.rightToLeft = true;
	scan.maxRange = float(o.max_range);
	scan.stdError = float(o.range_noise);
	scan.sensorLabel = "LASER_SIM";
	scan.resizeScan(size_t(o.n_rays));
	const double angle_noise = deg2rad(o.angle_noise_deg);
	// simulateScanRay() (2.5.8) steps RAYTRACE_STEP_SIZE_IN_CELL_UNITS cells
	// at a time but stops after max_range / resolution steps, i.e. at 0.8 x
	// max_range by default: ask for more, cut at max_range ourselves.
	const double ray_limit = o.max_range / std::min(1.0, COccupancyGridMap2D::RAYTRACE_STEP_SIZE_IN_CELL_UNITS) + fine_res;

	m.true_poses = scanPoses(plan, o);
	for (size_t k = 0; k < m.true_poses.size(); k++)
	{
		const TPose2D& P = m.true_poses[k];
		if (k > 0)
		{
			const TPose2D& Q = m.true_poses[k - 1];
			drift.step(std::hypot(P.x - Q.x, P.y - Q.y), mrpt::math::wrapToPi(P.phi - Q.phi), rng);
		}
		for (size_t i = 0; i < size_t(o.n_rays); i++)
		{
			const double angle = P.phi + scan.getScanAngle(i) + angle_noise * rng.gaussian();
			float range = 0;
			bool valid = false;
			truth.simulateScanRay(P.x, P.y, angle, range, valid, ray_limit, 0.5f);
			if (valid && range > o.max_range) valid = false;
			const double u = rng.uniform01();
			double r = valid ? range : o.max_range;
			// MRPT inserts an invalid ray as free space up to the last valid
			// range of the scan (maxDistanceInsertion for the first ray): a
			// lost echo clears up to about the wall and leaves the wall out.
			if (u < o.p_no_echo && i > 0)
				valid = false;
			else if (u < o.p_no_echo + o.p_spurious)
				r = range * rng.uniform(0.1, 0.9), valid = true;
			else if (valid && u < o.p_no_echo + o.p_spurious + o.p_through)
				r = std::min(o.max_range - 0.01, range + rng.uniform(0.2, 1.5));
			else if (valid)
			{
				countHit(tracks, index, {P.x + range * std::cos(angle), P.y + range * std::sin(angle)});
				m.n_hits++;
				r = std::max(0.01, range + o.range_noise * rng.gaussian());
			}
			scan.setScanRange(i, float(r));
			scan.setScanRangeValidity(i, valid);
		}
		m.n_rays_total += size_t(o.n_rays);
		const TPose2D est = drift.apply(P);
		m.map_poses.push_back(est);
		m.grid.insertObservation(scan, mrpt::poses::CPose3D(mrpt::poses::CPose2D(est)));
	}
	for (const Track& t : tracks) observedPieces(t, o, m.ground_truth);
	return m;
}

SynthMap generate(PlanKind kind, const SimOptions& options)
{
	return buildMap(makeFloorPlan(kind, options.seed, options.resolution), options);
}

void writeSynthMap(const SynthMap& m, const std::string& dir, const std::string& name)
{
	std::filesystem::create_directories(dir);
	const std::string base = (std::filesystem::path(dir) / name).string();
	saveGridmapGz(m.grid, base + ".gridmap.gz");
	saveRosMap(m.grid, base + ".yaml");
	writeSegmentsCsv(m.ground_truth, base + ".gt.csv");
	std::ostringstream o;
	o << std::setprecision(9) << "x,y,phi,map_x,map_y,map_phi\n";
	for (size_t k = 0; k < m.true_poses.size(); k++)
	{
		const TPose2D &p = m.true_poses[k], &q = m.map_poses[k];
		o << p.x << ',' << p.y << ',' << p.phi << ',' << q.x << ',' << q.y << ',' << q.phi << '\n';
	}
	writeFileAtomically(base + ".poses.csv", o.str());
}

void savePreview(
	const COccupancyGridMap2D& grid, const std::vector<TSegment2D>& segments,
	const std::vector<TPose2D>& route, const std::string& png, int scale)
{
	mrpt::img::CImage img, big;
	grid.getAsImage(img, false, true);	// north up, RGB
	const int W = int(grid.getSizeX()), H = int(grid.getSizeY());
	img.scaleImage(big, unsigned(W * scale), unsigned(H * scale), mrpt::img::IMG_INTERP_NN);
	const double res = grid.getResolution();
	auto px = [&](double x) { return int(std::lround((x - grid.getXMin()) / res * scale)); };
	auto py = [&](double y) { return int(std::lround((grid.getYMax() - y) / res * scale)); };
	for (size_t k = 0; k + 1 < route.size(); k++)
		big.line(px(route[k].x), py(route[k].y), px(route[k + 1].x), py(route[k + 1].y),
				 mrpt::img::TColor(40, 90, 255), 1);
	for (const auto& s : segments)
		big.line(px(s.point1.x), py(s.point1.y), px(s.point2.x), py(s.point2.y),
				 mrpt::img::TColor(255, 0, 0), unsigned(std::max(1, scale / 2)));
	if (!big.saveToFile(png)) throw std::runtime_error(png + ": cannot write");
}

}  // namespace rpv_synth
