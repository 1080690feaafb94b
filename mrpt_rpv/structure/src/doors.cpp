// Door candidates: gaps of door width in the wall lines (see doors.h).
#include "doors.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "cell_geom.h"
#include "seg_index.h"
#include "union_find.h"

namespace mrpt_rpv::structure
{
namespace
{
constexpr size_t kNew = size_t(-1);	 //!< a vertex still to be made on an edge

/** A vertex where one wall ends, and the direction its wall points there. */
struct End
{
	size_t v;
	CellPoint dir;
};

std::vector<End> danglingEnds(const CellGraph& g)
{
	std::vector<size_t> degree(g.vertices.size(), 0), other(g.vertices.size(), 0);
	for (const auto& e : g.edges)
	{
		degree[e.a]++, degree[e.b]++;
		other[e.a] = e.b, other[e.b] = e.a;
	}
	std::vector<End> ends;
	for (size_t v = 0; v < degree.size(); v++)
		if (degree[v] == 1) ends.push_back({v, unit(g.vertices[other[v]], g.vertices[v])});
	return ends;
}

/** Per vertex: the total length (cells) of the walls connected to it (a
 * door's jambs are ends of walls that belong to the building, not the
 * short, isolated outlines of furniture and clutter). */
std::vector<double> componentLength(const CellGraph& g)
{
	UnionFind uf(g.vertices.size());
	for (const auto& e : g.edges) uf.unite(e.a, e.b);
	std::vector<double> len(g.vertices.size(), 0);
	for (const auto& e : g.edges) len[uf.find(e.a)] += dist(g.vertices[e.a], g.vertices[e.b]);
	std::vector<double> out(g.vertices.size(), 0);
	for (size_t v = 0; v < out.size(); v++) out[v] = len[uf.find(v)];
	return out;
}

struct Candidate
{
	size_t a = 0, b = kNew;	 //!< vertices; kNew: the point pa / pb on an edge
	CellPoint pa, pb;
	double score = 0;  //!< width, more from a wall end to the side of a wall
};

/** The wall graph's edges with a "which edges pass near" index. */
class Edges
{
   public:
	explicit Edges(const CellGraph& g) : m_g(g), m_segs(segsOf(g)), m_index(m_segs, 16) {}

	const std::vector<CellSeg>& segs() const { return m_segs; }
	const SegIndex& index() const { return m_index; }

	/** The segment p-q properly crosses an edge not incident to a or b. */
	bool crossed(const CellPoint& p, const CellPoint& q, size_t a, size_t b) const
	{
		for (size_t e : m_index.near(p, q, 0))
		{
			const WallEdge& w = m_g.edges[e];
			if (w.a == a || w.b == a || w.a == b || w.b == b) continue;
			if (properCross(p, q, m_segs[e].a, m_segs[e].b)) return true;
		}
		return false;
	}

	/** The first edge the ray from vertex v along d meets within `reach`,
	 * not incident to v: (distance, point). */
	std::optional<std::pair<double, CellPoint>> hit(size_t v, const CellPoint& d, double reach) const
	{
		const CellPoint p = m_g.vertices[v], q = p + d * reach;
		std::optional<std::pair<double, CellPoint>> best;
		for (size_t e : m_index.near(p, q, 0))
		{
			const WallEdge& w = m_g.edges[e];
			if (w.a == v || w.b == v) continue;
			const auto x = rayHit(p, d, m_segs[e]);
			if (x && x->first <= reach && (!best || x->first < best->first)) best = x;
		}
		return best;
	}

   private:
	const CellGraph& m_g;
	std::vector<CellSeg> m_segs;
	SegIndex m_index;

	static std::vector<CellSeg> segsOf(const CellGraph& g)
	{
		std::vector<CellSeg> s;
		for (const auto& e : g.edges) s.push_back({g.vertices[e.a], g.vertices[e.b]});
		return s;
	}
	static bool properCross(const CellPoint& p, const CellPoint& q, const CellPoint& a, const CellPoint& b)
	{
		const double d1 = cross(q - p, a - p), d2 = cross(q - p, b - p), d3 = cross(b - a, p - a), d4 = cross(b - a, q - a);
		return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
	}
	static std::optional<std::pair<double, CellPoint>> rayHit(const CellPoint& p, const CellPoint& d, const CellSeg& s)
	{
		const CellPoint e = s.b - s.a;
		const double den = cross(d, e);
		if (std::abs(den) < 1e-9) return std::nullopt;
		const double t = cross(s.a - p, e) / den, u = cross(s.a - p, d) / den;
		if (t <= 0 || u < 0 || u > 1) return std::nullopt;
		return std::make_pair(t, p + d * t);
	}
};

/** The cells a door spans are not walls: of its samples away from the
 * jambs (1.5 cells), at most a quarter on wall cells. */
bool overGap(const CellMap& m, const CellPoint& p, const CellPoint& q)
{
	const double len = dist(p, q);
	int n = 0, wall = 0;
	for (double t = 1.5; t <= len - 1.5; t += 0.5, n++)
		wall += m.atPoint((p + (q - p) * (t / len)).u, (p + (q - p) * (t / len)).v) == CellMap::kWall;
	return n == 0 || wall <= n / 4;
}

/** Makes the candidates of a graph (see doorCandidates()). */
class Finder
{
   public:
	Finder(const CellMap& m, const CellGraph& g, const StructureOptions& o)
		: m_map(m), m_g(g), m_edges(g), m_ends(danglingEnds(g)), m_comp(componentLength(g)),
		  m_min_comp(o.door_jamb_walls / m.frame().resolution),
		  m_min(o.door_min_width / m.frame().resolution), m_max(o.door_max_width / m.frame().resolution),
		  m_cos_align(std::cos(o.door_align_deg * M_PI / 180)), m_snap(o.snap_cells)
	{
	}

	std::vector<Candidate> all() const
	{
		std::vector<Candidate> out;
		for (size_t i = 0; i < m_ends.size(); i++)
		{
			if (m_comp[m_ends[i].v] < m_min_comp) continue;
			for (size_t j = i + 1; j < m_ends.size(); j++)
				if (m_comp[m_ends[j].v] >= m_min_comp) endToEnd(m_ends[i], m_ends[j], out);
			endToWall(m_ends[i], out);
		}
		lineGaps(out);
		return out;
	}

   private:
	const CellMap& m_map;
	const CellGraph& m_g;
	Edges m_edges;
	std::vector<End> m_ends;
	std::vector<double> m_comp;
	double m_min_comp;
	double m_min, m_max, m_cos_align, m_snap;
	static constexpr double kLineBack = 1.0, kLineAhead = 0.5;	//!< m

	bool valid(const CellPoint& p, const CellPoint& q, size_t a, size_t b) const
	{
		const double w = dist(p, q);
		return w >= m_min && w <= m_max && !m_edges.crossed(p, q, a, b) && overGap(m_map, p, q);
	}

	void endToEnd(const End& u, const End& v, std::vector<Candidate>& out) const
	{
		const CellPoint pu = m_g.vertices[u.v], pv = m_g.vertices[v.v];
		const double w = dist(pu, pv);
		if (w < m_min || w > m_max) return;
		const int aligned = int(dot(u.dir, unit(pu, pv)) >= m_cos_align) + int(dot(v.dir, unit(pv, pu)) >= m_cos_align);
		if (aligned < 2 || !valid(pu, pv, u.v, v.v)) return;
		out.push_back({u.v, v.v, pu, pv, w});
	}

	/** Gaps in a wall line, read off the cells (a doorway's jambs are
	 * often blobs of clutter and thick wall, so its vertices are
	 * junctions of short edges, not wall ends): beyond an edge's end,
	 * along its line, the wall (wallNear()) stops within snap_cells, the
	 * line runs over door-wide cells that are no wall and mostly free, and
	 * the wall starts again. The wall line runs on behind the gap
	 * (kLineBack, 80 % of it) and beyond it (kLineAhead, 70 %): a gap in a
	 * wall, not the space between clutter; and neither jamb is a wall
	 * running across the line (tee()). The door's ends go onto the
	 * nearest edges (within 2 cells). */
	void lineGaps(std::vector<Candidate>& out) const
	{
		for (const auto& e : m_g.edges)
			for (int side = 0; side < 2; side++)
			{
				const CellPoint p = m_g.vertices[side ? e.b : e.a], o = m_g.vertices[side ? e.a : e.b];
				if (dist(p, o) >= 2) gapAhead(p, unit(o, p), out);
			}
	}

	/** A wall cell within 1.5 cells of c across the line (n: the line's
	 * normal): a wall line's cells drawn by a robot wander that much. */
	bool wallNear(const CellPoint& c, const CellPoint& n) const
	{
		for (double k : {-1.5, -0.75, 0.0, 0.75, 1.5})
			if (m_map.atPoint((c + n * k).u, (c + n * k).v) == CellMap::kWall) return true;
		return false;
	}

	/** Fraction of the samples from t0 to t1 (step 0.5) along d with a wall
	 * near the line. */
	double wallFraction(const CellPoint& p, const CellPoint& d, const CellPoint& n, double t0, double t1) const
	{
		int k = 0, w = 0;
		for (double t = std::min(t0, t1); t <= std::max(t0, t1); t += 0.5, k++) w += wallNear(p + d * t, n);
		return k ? double(w) / k : 0;
	}

	void gapAhead(const CellPoint& p, const CellPoint& d, std::vector<Candidate>& out) const
	{
		const CellPoint n{-d.v, d.u};
		const double res = m_map.frame().resolution, back = kLineBack / res, ahead = kLineAhead / res;
		if (wallFraction(p, d, n, -back, 0) < 0.8) return;
		double t = 0;
		while (t <= m_snap && wallNear(p + d * t, n)) t += 0.5;
		if (t > m_snap) return;
		const double t0 = t - 0.5;	// the jamb: the last sample on the wall
		int k = 0, free_samples = 0;
		for (; t - t0 <= m_max + 0.5 && !wallNear(p + d * t, n); t += 0.5, k++)
			free_samples += m_map.atPoint((p + d * t).u, (p + d * t).v) == CellMap::kFree;
		const double width = t - t0;
		if (width < m_min || width > m_max || free_samples * 2 < k) return;
		if (wallFraction(p, d, n, t, t + ahead) < 0.7) return;
		if (tee(p + d * t0, n, ahead) || tee(p + d * t, n, ahead)) return;
		const auto a = onEdge(p + d * t0), b = onEdge(p + d * t);
		if (!a || !b || dist(*a, *b) < m_min || dist(*a, *b) > m_max) return;
		const CellPoint u = unit(*a, *b);
		if (m_edges.crossed(*a + u, *b - u, kNew, kNew) || !overGap(m_map, *a, *b)) return;
		out.push_back({kNew, kNew, *a, *b, dist(*a, *b)});
	}

	/** A wall runs across the line at c on both sides (its jamb is a T
	 * junction: walls that line up across a corridor, not a doorway). */
	bool tee(const CellPoint& c, const CellPoint& n, double reach) const
	{
		const CellPoint d{n.v, -n.u};
		return wallFraction(c, n, d, 2, reach) >= 0.7 && wallFraction(c, n, d, -reach, -2) >= 0.7;
	}

	/** The nearest point within 2 cells of c on an edge. */
	std::optional<CellPoint> onEdge(const CellPoint& c) const
	{
		std::optional<CellPoint> best;
		double best_d = 2.0;
		for (size_t e : m_edges.index().near(c, 2.0))
		{
			const CellPoint q = closestOnSegment(c, m_edges.segs()[e].a, m_edges.segs()[e].b);
			if (dist(q, c) <= best_d) best_d = dist(q, c), best = q;
		}
		return best;
	}

	void endToWall(const End& u, std::vector<Candidate>& out) const
	{
		const auto h = m_edges.hit(u.v, u.dir, m_max);
		const CellPoint pu = m_g.vertices[u.v];
		if (!h || !valid(pu, h->second, u.v, kNew)) return;
		out.push_back({u.v, kNew, pu, h->second, 1.5 * h->first});
	}
};

bool segmentsCross(const Candidate& x, const Candidate& y)
{
	const double d1 = cross(x.pb - x.pa, y.pa - x.pa), d2 = cross(x.pb - x.pa, y.pb - x.pa);
	const double d3 = cross(y.pb - y.pa, x.pa - y.pa), d4 = cross(y.pb - y.pa, x.pb - y.pa);
	return d1 * d2 < 0 && d3 * d4 < 0;
}

/** Two doors across one gap from the two faces of a thick wall (each face
 * vectorized as its own wall line): nearly parallel, side by side, their
 * middles within `apart` cells. Both would cut off the sliver between them
 * and neither would separate two rooms. */
bool twins(const Candidate& x, const Candidate& y, double apart)
{
	const CellPoint dx = unit(x.pa, x.pb), dy = unit(y.pa, y.pb);
	if (std::abs(dot(dx, dy)) < std::cos(20 * M_PI / 180)) return false;
	const CellPoint mx = (x.pa + x.pb) * 0.5, my = (y.pa + y.pb) * 0.5;
	return dist(mx, my) <= apart;
}

/** Greedy: narrowest (by score) first; each end once; no two crossing, no
 * twins (the narrower one stays). */
std::vector<Candidate> choose(std::vector<Candidate> cands, double twin_cells)
{
	std::stable_sort(cands.begin(), cands.end(), [](const Candidate& x, const Candidate& y) { return x.score < y.score; });
	std::vector<Candidate> chosen;
	std::vector<size_t> used;
	auto isUsed = [&](size_t v) { return v != kNew && std::find(used.begin(), used.end(), v) != used.end(); };
	for (const Candidate& c : cands)
	{
		if (isUsed(c.a) || isUsed(c.b)) continue;
		if (std::any_of(chosen.begin(), chosen.end(),
				[&](const Candidate& d) { return segmentsCross(c, d) || twins(c, d, twin_cells); }))
			continue;
		chosen.push_back(c);
		used.push_back(c.a);
		if (c.b != kNew) used.push_back(c.b);
	}
	return chosen;
}

/** A vertex at p on the edge nearest to it (split there), or the vertex
 * within a cell of p. */
size_t vertexOnEdge(CellGraph& g, const CellPoint& p)
{
	size_t best = 0;
	double best_d = 1e300;
	for (size_t e = 0; e < g.edges.size(); e++)
	{
		const double d = distToSegment(p, g.vertices[g.edges[e].a], g.vertices[g.edges[e].b]);
		if (d < best_d) best_d = d, best = e;
	}
	const WallEdge w = g.edges[best];
	for (size_t v : {w.a, w.b})
		if (dist(g.vertices[v], p) <= 1.0) return v;
	const size_t v = g.vertices.size();
	g.vertices.push_back(p);
	g.edges[best] = {w.a, v};
	g.edges.push_back({v, w.b});
	return v;
}
}  // namespace

std::vector<CellDoor> doorCandidates(const CellMap& map, CellGraph& g, const StructureOptions& o)
{
	// Twins: the faces of a wall up to snap_cells + 1 apart (what the graph
	// snaps across).
	const std::vector<Candidate> chosen = choose(Finder(map, g, o).all(), o.snap_cells + 1);
	std::vector<CellDoor> doors;
	for (const Candidate& c : chosen)
	{
		const size_t a = c.a == kNew ? vertexOnEdge(g, c.pa) : c.a;
		doors.push_back({a, c.b == kNew ? vertexOnEdge(g, c.pb) : c.b});
	}
	return doors;
}

}  // namespace mrpt_rpv::structure
