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
	size_t a = 0, b = kNew;	 //!< vertices; b == kNew: the point pb on an edge
	CellPoint pa, pb;
	double score = 0;  //!< width, more for a gap that runs along one wall only
};

/** The wall graph's edges with a "which edges pass near" index. */
class Edges
{
   public:
	explicit Edges(const CellGraph& g) : m_g(g), m_segs(segsOf(g)), m_index(m_segs, 16) {}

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
		  m_cos_align(std::cos(o.door_align_deg * M_PI / 180))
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
		return out;
	}

   private:
	const CellMap& m_map;
	const CellGraph& m_g;
	Edges m_edges;
	std::vector<End> m_ends;
	std::vector<double> m_comp;
	double m_min_comp;
	double m_min, m_max, m_cos_align;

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
		if (aligned == 0 || !valid(pu, pv, u.v, v.v)) return;
		out.push_back({u.v, v.v, pu, pv, aligned == 2 ? w : 1.5 * w});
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
	for (const Candidate& c : chosen) doors.push_back({c.a, c.b == kNew ? vertexOnEdge(g, c.pb) : c.b});
	return doors;
}

}  // namespace mrpt_rpv::structure
