// rpv_synth: synthetic occupancy grid maps with ground-truth walls, built the
// way a robot builds them: a floor plan, a route through its free space, laser
// scans simulated with MRPT on a fine raster of the plan, inserted with MRPT's
// own insertObservation() at poses that drift, into a fresh
// COccupancyGridMap2D.
//
//   rpv_synth::SimOptions o;                       // resolution, noise, drift
//   auto plan = rpv_synth::makeFloorPlan(rpv_synth::PlanKind::Office, 7, o.resolution);
//   rpv_synth::SynthMap m = rpv_synth::buildMap(plan, o);
//   // m.grid: the map; m.ground_truth: observed wall segments, metres
//
// Ground truth (what NAME.gt.csv holds) is where a vector map should draw the
// walls the robot saw:
// - a wall (1-4 cells thick) seen from both sides: its CENTRE LINE, which lies
//   within tau = 2 cells of both faces, so one segment covers the wall;
// - a wall seen from one side only (outer walls): that FACE, since the map
//   only has occupied cells there and the centre line can be 2 cells off;
// - a solid block thicker than a wall (square pillar, shelf row, pallet): its
//   FACES;
// each clipped to the parts the simulated laser actually hit (see
// SimOptions::gt_min_hits). Round pillars and clutter are in the map but not
// in the ground truth: they are not walls. Coordinates are metres in the
// frame of the built map (the world frame of the plan; the drift starts at
// zero at the first pose, so the map frame is the plan frame).
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt/math/TSegment2D.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rpv_synth
{
/** The kinds of floor plan makeFloorPlan() draws. */
enum class PlanKind
{
	Office,	 //!< rooms on both sides of a corridor, one door gap each
	Hall,  //!< a large hall with a grid of square and round pillars
	Rotated,  //!< an office with 45-degree corner walls, rotated arbitrarily
	Corridor,  //!< a long L-shaped corridor with doors into side rooms
	Warehouse,	//!< a hall with rows of shelves (solid blocks) and aisles
	Clutter,  //!< rooms full of small boxes and round objects
};
std::string toString(PlanKind k);
/** "office" | "hall" | "rotated" | "corridor" | "warehouse" | "clutter";
 * throws std::invalid_argument otherwise. */
PlanKind planKindFromString(const std::string& s);
const std::vector<PlanKind>& allPlanKinds();

/** One solid object of a floor plan. */
struct Solid
{
	enum class Type
	{
		Wall,  //!< ground truth: the centre line a-b
		Block,	//!< ground truth: the four faces of the rectangle
		Round,	//!< a disc (centre a, radius); not ground truth
		Clutter	 //!< a small rectangle; ground truth: its faces, as a Block's
	};
	Type type = Type::Wall;
	/** Wall/Block/Clutter: the centre line of the rectangle (metres). Round:
	 * `a` is the centre. */
	mrpt::math::TPoint2D a, b;
	/** Extent across the centre line (wall thickness, block depth), metres. */
	double width = 0;
	/** The rectangle extends this far beyond a and b along the centre line
	 * (walls: width/2, square caps that close corners; blocks: 0). */
	double cap = 0;
	/** Round: the radius, metres. */
	double radius = 0;

	/** True if the point lies inside the solid. */
	bool contains(const mrpt::math::TPoint2D& p) const;
};

/** A floor plan: solids, and the route of the robot through its free space. */
struct FloorPlan
{
	PlanKind kind = PlanKind::Office;
	std::vector<Solid> solids;
	/** Waypoints of the robot, metres; consecutive ones are joined by
	 * straight legs that keep at least route_clearance from every solid. */
	std::vector<mrpt::math::TPoint2D> route;
	/** Bounding box of the solids, metres. */
	double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
};

/** Clearance (metres) every route leg keeps from every solid. */
constexpr double route_clearance = 0.3;

/** A floor plan of `kind` drawn from `seed`. `resolution` is the cell size
 * of the map that will be built: wall thicknesses are 1-4 of its cells. The
 * same arguments give the same plan. */
FloorPlan makeFloorPlan(PlanKind kind, uint64_t seed, double resolution);

/** The walls of a plan, observed or not: wall centre lines and block
 * faces. */
std::vector<mrpt::math::TSegment2D> planSegments(const FloorPlan& plan);

/** Smallest distance from the route legs to the solids, metres (sampled
 * every 2 cm along the legs; used to check a plan). */
double routeClearance(const FloorPlan& plan);

/** How the robot, its laser and its pose estimate behave. */
struct SimOptions
{
	/** Cell size of the built map, metres. */
	double resolution = 0.05;
	/** The laser is simulated on a raster of the plan whose cells are
	 * resolution / raster_oversampling wide. */
	int raster_oversampling = 4;
	/** Seed of the floor plan and of every random draw of the simulation. */
	uint64_t seed = 1;

	// --- the robot ------------------------------------------------------------
	/** Distance travelled between two scans, metres. */
	double scan_spacing = 0.8;
	/** Turning on the spot at a waypoint: one scan every this many degrees. */
	double turn_spacing_deg = 45;

	// --- the laser ------------------------------------------------------------
	double fov_deg = 180;  //!< field of view, degrees
	int n_rays = 361;  //!< rays per scan, evenly over the field of view
	double max_range = 10;	//!< metres; farther walls give no echo
	double range_noise = 0.01;	//!< Gaussian sigma of the range, metres
	double angle_noise_deg = 0.05;	//!< Gaussian sigma of a ray's bearing
	/** Per ray: no echo (an invalid range; MRPT inserts it as free space up
	 * to the range stored with it, here the true distance to the wall, so
	 * the wall misses that hit). Rays that hit nothing within max_range are
	 * invalid too, stored at max_range: the fans into open space. */
	double p_no_echo = 0.01;
	/** Per ray: a spurious short echo at a uniform fraction of the true
	 * range (a faint occupied cell in free space). */
	double p_spurious = 0.004;
	/** Per ray: the beam goes through the wall (glass, a gap) and returns
	 * 0.2-1.5 m behind it (a spike of free cells behind the wall). */
	double p_through = 0.001;

	// --- the pose estimate ------------------------------------------------------
	/** The map is built at the true pose plus an error that performs a
	 * random walk along the path, pulled back towards zero over
	 * drift_length metres of travel (an Ornstein-Uhlenbeck process: the
	 * local drift of odometry, bounded as by loop closures). These are its
	 * stationary standard deviations; 0 = no drift. */
	double drift_xy = 0.03;	 //!< metres, per axis
	double drift_phi_deg = 0.3;	 //!< degrees
	double drift_length = 10;  //!< metres of travel

	// --- the ground truth -------------------------------------------------------
	/** A piece of a wall (one cell of its length) is ground truth if at
	 * least this many true laser hits landed on it. */
	int gt_min_hits = 2;
	/** Unobserved gaps shorter than this (metres) inside an observed wall
	 * are bridged (occlusions by pillars, sparse far hits). */
	double gt_bridge = 0.5;
	/** Observed pieces shorter than this (metres) are dropped. */
	double gt_min_length = 0.2;

	/** Throws std::invalid_argument("<field>: <problem>"). */
	void validate() const;
};

/** A built map with its ground truth and the path that built it. */
struct SynthMap
{
	FloorPlan plan;
	SimOptions options;
	/** The map as the robot built it. */
	mrpt::maps::COccupancyGridMap2D grid;
	/** Observed parts of planSegments(plan), on the observed face of walls
	 * seen from one side only; metres, map frame. */
	std::vector<mrpt::math::TSegment2D> ground_truth;
	/** Where each scan was taken, and where it was inserted (with drift). */
	std::vector<mrpt::math::TPose2D> true_poses, map_poses;
	size_t n_rays_total = 0, n_hits = 0;
};

/** The plan as a fine grid: solids occupied (p_free 0), the rest free. */
mrpt::maps::COccupancyGridMap2D rasterizePlan(
	const FloorPlan& plan, double cell_size);

/** Drives the route, simulates and inserts the scans, extracts the ground
 * truth. Deterministic: the same plan and options give the same map, bit
 * for bit (all random draws come from MRPT's CRandomGenerator, seeded from
 * options.seed, through platform-independent uniform draws). */
SynthMap buildMap(const FloorPlan& plan, const SimOptions& options);

/** makeFloorPlan(kind, options.seed, options.resolution) + buildMap(). */
SynthMap generate(PlanKind kind, const SimOptions& options);

/** Writes DIR/NAME.gridmap.gz (serialized COccupancyGridMap2D), NAME.pgm +
 * NAME.yaml (ROS map_server, mode: scale, grey = round(255 (1 - p_occ)),
 * first image row = max y), NAME.gt.csv (header x1,y1,x2,y2; metres) and
 * NAME.poses.csv (true and inserted pose of every scan). Each file is
 * written to a temporary name and renamed. Throws std::runtime_error. */
void writeSynthMap(
	const SynthMap& m, const std::string& dir, const std::string& name);

/** An RGB picture of the grid (north up, `scale` pixels per cell) with
 * `segments` drawn in red and `route` in blue, saved as PNG. */
void savePreview(
	const mrpt::maps::COccupancyGridMap2D& grid,
	const std::vector<mrpt::math::TSegment2D>& segments,
	const std::vector<mrpt::math::TPose2D>& route, const std::string& png,
	int scale = 1);

}  // namespace rpv_synth
