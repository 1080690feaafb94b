// The data-driven operators of the enhanced mode. Each builds a child with
// CoverageProblem::edit() (parents untouched) and returns nullopt when it
// does not apply.
#include <mrpt_rpv/enhanced.h>
#include <mrpt_rpv/options.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace mrpt_rpv
{
FitParams FitParams::FromOptions(const Options& o)
{
	FitParams f;
	f.band = std::min(o.cover_inner + 0.5, 1.5);
	f.gap = o.gap_cells;
	f.merge_angle_rad = o.merge_angle_deg * M_PI / 180.0;
	f.snap = o.snap_cells;
	f.rectify_rad = o.rectify_angle_deg * M_PI / 180.0;
	return f;
}

namespace
{
// Cells farther than this from a first fit are left out of the refit.
constexpr double kTrim = 0.75;

struct Dir
{
	double u, v;
};
Dir direction(const Line& l)
{
	const double du = l.p2.u - l.p1.u, dv = l.p2.v - l.p1.v, n = std::hypot(du, dv);
	return n > 0 ? Dir{du / n, dv / n} : Dir{1, 0};
}
double lengthOf(const Line& l) { return std::hypot(l.p2.u - l.p1.u, l.p2.v - l.p1.v); }

// |sin| of the angle between two lines (0 = parallel).
double sinAngle(const Line& a, const Line& b)
{
	const Dir da = direction(a), db = direction(b);
	return std::abs(da.u * db.v - da.v * db.u);
}

CellPoint clampTo(const CellPoint& p, const CellRect& r)
{
	return {std::clamp(p.u, double(r.x0), double(r.x1 - 1)), std::clamp(p.v, double(r.y0), double(r.y1 - 1))};
}
Line clampLine(Line l, const CellRect& r)
{
	l.p1 = clampTo(l.p1, r);
	l.p2 = clampTo(l.p2, r);
	return l;
}

std::vector<EvidenceCell> gather(const std::vector<EvidenceCell>& cells, const std::vector<size_t>& idx)
{
	std::vector<EvidenceCell> out;
	out.reserve(idx.size());
	for (size_t i : idx) out.push_back(cells[i]);
	return out;
}

// Support of line i restricted to the cells within `band` of it.
std::vector<size_t> tightSupport(const EnhancedContext& ctx, const State& s, size_t i)
{
	std::vector<size_t> out;
	for (size_t c : ctx.problem.support(s, i))
		if (s.dist[c] <= ctx.fit.band) out.push_back(c);
	return out;
}

// Drops the lines that explain no cell: the fitness only improves.
State prune(const EnhancedContext& ctx, State s)
{
	// A line's support (the cells it is nearest to) is a range of the
	// State's support lists: empty ranges are the lines to drop.
	std::vector<size_t> dead;
	for (size_t i = 0; i < s.program.size(); i++)
		if (s.support_start[i + 1] == s.support_start[i]) dead.push_back(i);
	if (dead.empty()) return s;
	return ctx.problem.edit(s, dead, {});
}

std::optional<State> replace(const EnhancedContext& ctx, const State& s, std::vector<size_t> removed, std::vector<Line> added)
{
	for (Line& l : added) l = clampLine(l, ctx.bounds);
	return prune(ctx, ctx.problem.edit(s, std::move(removed), added));
}

// Index drawn with probability proportional to w (nullopt if all are 0).
std::optional<size_t> roulette(const std::vector<double>& w, Rng& rng)
{
	const double sum = std::accumulate(w.begin(), w.end(), 0.0);
	if (!(sum > 0)) return std::nullopt;
	double r = rng.uniform01() * sum;
	for (size_t i = 0; i < w.size(); i++)
	{
		if (w[i] <= 0) continue;
		r -= w[i];
		if (r < 0) return i;
	}
	for (size_t i = w.size(); i-- > 0;)
		if (w[i] > 0) return i;
	return std::nullopt;
}
}  // namespace

std::optional<Line> fitSegment(const std::vector<EvidenceCell>& cells, double trim)
{
	if (trim > 0)
	{
		const auto first = fitSegment(cells);
		if (!first) return first;
		const double du = first->p2.u - first->p1.u, dv = first->p2.v - first->p1.v, n = std::hypot(du, dv);
		std::vector<EvidenceCell> kept;
		for (const auto& c : cells)
			if (std::abs(-(c.u - first->p1.u) * dv + (c.v - first->p1.v) * du) / n <= trim) kept.push_back(c);
		if (kept.size() == cells.size()) return first;
		const auto again = fitSegment(kept);
		return again ? again : first;
	}
	double sw = 0, su = 0, sv = 0;
	for (const auto& c : cells)
	{
		sw += c.w;
		su += c.w * c.u;
		sv += c.w * c.v;
	}
	if (cells.size() < 2 || !(sw > 0)) return std::nullopt;
	const double cu = su / sw, cv = sv / sw;
	double sxx = 0, sxy = 0, syy = 0;
	for (const auto& c : cells)
	{
		const double du = c.u - cu, dv = c.v - cv;
		sxx += c.w * du * du;
		sxy += c.w * du * dv;
		syy += c.w * dv * dv;
	}
	const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);
	const double du = std::cos(theta), dv = std::sin(theta);
	double t0 = 1e300, t1 = -1e300;
	for (const auto& c : cells)
	{
		const double t = (c.u - cu) * du + (c.v - cv) * dv;
		t0 = std::min(t0, t);
		t1 = std::max(t1, t);
	}
	if (!(t1 > t0)) return std::nullopt;
	Line l;
	l.p1 = {cu + t0 * du, cv + t0 * dv};
	l.p2 = {cu + t1 * du, cv + t1 * dv};
	return l;
}

// ------------------------------------------------------------------ growLine

namespace
{
// The cells within `band` of the line through o along d, walking outwards
// from o while the gap since the last supported step stays <= gap.
std::vector<size_t> walkWall(const EnhancedContext& ctx, CellPoint o, Dir d, double band, double gap)
{
	const auto& cells = ctx.problem.cells();
	std::vector<size_t> inliers;
	// Cells already taken in this walk: a stamp per cell, never cleared.
	thread_local std::vector<uint32_t> seen;
	thread_local uint32_t epoch = 0;
	if (seen.size() < cells.size()) seen.assign(cells.size(), 0);
	if (++epoch == 0)
	{
		std::fill(seen.begin(), seen.end(), 0);
		epoch = 1;
	}
	const double h = band + 0.5;
	for (int sign = -1; sign <= 1; sign += 2)
	{
		double last = 0;
		for (double t = sign > 0 ? 0.0 : -1.0; std::abs(t) - std::abs(last) <= gap + 1.0; t += sign)
		{
			const double pu = o.u + t * d.u, pv = o.v + t * d.v;
			bool supported = false;
			ctx.problem.index().forEach(pu - h, pv - h, pu + h, pv + h, [&](size_t c) {
				const double du = cells[c].u - o.u, dv = cells[c].v - o.v;
				const double along = du * d.u + dv * d.v, lateral = std::abs(-du * d.v + dv * d.u);
				if (lateral > band || std::abs(along - t) > 0.5) return;
				supported = true;
				if (seen[c] != epoch)
				{
					seen[c] = epoch;
					inliers.push_back(c);
				}
			});
			if (supported) last = t;
			if (std::abs(t) > 1e5) break;
		}
	}
	return inliers;
}
}  // namespace

std::optional<Line> growLine(const EnhancedContext& ctx, size_t seed, std::vector<size_t>* inliers)
{
	const auto& cells = ctx.problem.cells();
	const EvidenceCell& s = cells[seed];
	const double R = ctx.fit.seed_radius;
	std::vector<size_t> nb;
	ctx.problem.index().query(s.u - R, s.v - R, s.u + R, s.v + R, nb);
	// The direction through the seed that explains most of its neighbourhood.
	constexpr int K = 60;
	static const std::array<Dir, K> dirs = [] {
		std::array<Dir, K> a{};
		for (int k = 0; k < K; k++) a[size_t(k)] = {std::cos(M_PI * k / K), std::sin(M_PI * k / K)};
		return a;
	}();
	// score[k] = weight of the neighbours within 0.8 cells of the line
	// through the seed along dirs[k]. Per cell only the directions around
	// its own bearing can pass (a contiguous range, walked outwards from the
	// nearest direction with the exact test): the same sums, in the same
	// order, as testing all K directions, for a fraction of the work.
	std::array<double, K> score{};
	for (size_t c : nb)
	{
		const double du = cells[c].u - s.u, dv = cells[c].v - s.v;
		const double r2 = du * du + dv * dv;
		if (r2 > R * R) continue;
		const double w = cells[c].w;
		auto passes = [&](int k) {
			const Dir& d = dirs[size_t(k)];
			return std::abs(-du * d.v + dv * d.u) <= 0.8;
		};
		if (r2 <= 0.85 * 0.85)	// (nearly) every direction passes: test them all
		{
			for (int k = 0; k < K; k++)
				if (passes(k)) score[size_t(k)] += w;
			continue;
		}
		double bearing = std::atan2(dv, du);  // (-pi, pi] -> [0, pi)
		if (bearing < 0) bearing += M_PI;
		const int kc = int(std::lround(bearing * K / M_PI)) % K;
		// The nearest direction fails: all the others are farther off.
		if (!passes(kc)) continue;
		score[size_t(kc)] += w;
		// Beyond 0.85 cells at most asin(0.8 / 0.85) = 70 deg either side pass,
		// so the two walks never meet.
		for (int step = 1; step < K / 2; step++)
		{
			const int k = (kc + step) % K;
			if (!passes(k)) break;
			score[size_t(k)] += w;
		}
		for (int step = 1; step < K / 2; step++)
		{
			const int k = (kc - step + K) % K;
			if (!passes(k)) break;
			score[size_t(k)] += w;
		}
	}
	double best_score = -1;
	Dir best{1, 0};
	for (int k = 0; k < K; k++)
		if (score[size_t(k)] > best_score)
		{
			best_score = score[size_t(k)];
			best = dirs[size_t(k)];
		}
	std::optional<Line> fit = fitSegment(gather(cells, walkWall(ctx, {s.u, s.v}, best, ctx.fit.band, ctx.fit.gap)), kTrim);
	if (!fit) return std::nullopt;
	// Once more along the fitted line, from its middle.
	const CellPoint mid{(fit->p1.u + fit->p2.u) / 2, (fit->p1.v + fit->p2.v) / 2};
	std::vector<size_t> along = walkWall(ctx, mid, direction(*fit), ctx.fit.band, ctx.fit.gap);
	std::optional<Line> refit = fitSegment(gather(cells, along), kTrim);
	if (inliers) *inliers = std::move(along);
	Line out = refit ? *refit : *fit;
	out.thickness = 1;
	return clampLine(out, ctx.bounds);
}

// ------------------------------------------------------------------ operators

std::optional<State> opPropose(const EnhancedContext& ctx, const State& s, Rng& rng)
{
	const auto& cells = ctx.problem.cells();
	std::vector<double> w(cells.size());
	for (size_t c = 0; c < cells.size(); c++) w[c] = cells[c].w * ctx.problem.params().coverCost(s.dist[c]);
	const auto seed = roulette(w, rng);
	if (!seed) return std::nullopt;
	const auto l = growLine(ctx, *seed);
	if (!l) return std::nullopt;
	return replace(ctx, s, {}, {*l});
}

std::optional<State> opDeleteLine(const EnhancedContext& ctx, const State& s, Rng& rng)
{
	if (s.program.empty()) return std::nullopt;
	size_t victim = rng.index(uint32_t(s.program.size()));
	if (rng.uniform01() < 0.5)
	{
		// The line that explains the least wall.
		std::vector<double> support(s.program.size(), 0);
		const auto& cells = ctx.problem.cells();
		for (size_t c = 0; c < cells.size(); c++)
			if (s.nearest[c] >= 0) support[size_t(s.nearest[c])] += cells[c].w;
		victim = size_t(std::min_element(support.begin(), support.end()) - support.begin());
	}
	return replace(ctx, s, {victim}, {});
}

std::optional<State> opMerge(const EnhancedContext& ctx, const State& s, Rng& rng)
{
	const size_t n = s.program.size();
	if (n < 2) return std::nullopt;
	const size_t i = rng.index(uint32_t(n));
	const Line& a = s.program.lines[i];
	const Dir d = direction(a);
	const double la = lengthOf(a);
	std::optional<size_t> best;
	double best_gap = 1e300;
	for (size_t j = 0; j < n; j++)
	{
		if (j == i) continue;
		const Line& b = s.program.lines[j];
		if (sinAngle(a, b) > std::sin(ctx.fit.merge_angle_rad)) continue;
		// b's end points near a's line, and the two extents close along it.
		double t0 = 1e300, t1 = -1e300, lat = 0;
		for (const CellPoint& p : {b.p1, b.p2})
		{
			const double du = p.u - a.p1.u, dv = p.v - a.p1.v;
			const double t = du * d.u + dv * d.v;
			lat = std::max(lat, std::abs(-du * d.v + dv * d.u));
			t0 = std::min(t0, t);
			t1 = std::max(t1, t);
		}
		if (lat > 2 * ctx.fit.band) continue;
		const double gap = std::max({0.0, t0 - la, -t1});
		if (gap > ctx.fit.gap + 1.0 || gap >= best_gap) continue;
		best_gap = gap;
		best = j;
	}
	if (!best) return std::nullopt;
	std::vector<size_t> sup = tightSupport(ctx, s, i);
	const std::vector<size_t> sj = tightSupport(ctx, s, *best);
	sup.insert(sup.end(), sj.begin(), sj.end());
	std::optional<Line> merged = fitSegment(gather(ctx.problem.cells(), sup), kTrim);
	if (!merged) return std::nullopt;
	return replace(ctx, s, {i, *best}, {*merged});
}

std::optional<State> opSplit(const EnhancedContext& ctx, const State& s, Rng& rng)
{
	if (s.program.empty()) return std::nullopt;
	const size_t i = rng.index(uint32_t(s.program.size()));
	const Line& l = s.program.lines[i];
	const Dir d = direction(l);
	const auto& cells = ctx.problem.cells();
	std::vector<std::pair<double, size_t>> proj;
	for (size_t c : tightSupport(ctx, s, i))
		proj.push_back({(cells[c].u - l.p1.u) * d.u + (cells[c].v - l.p1.v) * d.v, c});
	if (proj.size() < 4) return std::nullopt;
	std::sort(proj.begin(), proj.end());
	// At the largest gap if it is wider than a bridged one, else at a random
	// point (a bent wall).
	size_t cut = 0;
	double widest = 0;
	for (size_t k = 1; k < proj.size(); k++)
		if (proj[k].first - proj[k - 1].first > widest)
		{
			widest = proj[k].first - proj[k - 1].first;
			cut = k;
		}
	if (widest <= ctx.fit.gap) cut = 2 + rng.index(uint32_t(proj.size() - 3));
	std::vector<EvidenceCell> left, right;
	for (size_t k = 0; k < proj.size(); k++) (k < cut ? left : right).push_back(cells[proj[k].second]);
	std::vector<Line> parts;
	for (const auto* part : {&left, &right})
		if (auto f = fitSegment(*part, kTrim)) parts.push_back(*f);
	if (parts.empty()) return std::nullopt;
	return replace(ctx, s, {i}, parts);
}

std::optional<State> opSnap(const EnhancedContext& ctx, const State& s, Rng& rng)
{
	const size_t n = s.program.size();
	if (n < 2) return std::nullopt;
	const size_t i = rng.index(uint32_t(n));
	const bool first = rng.uniform01() < 0.5;
	const Line& a = s.program.lines[i];
	const CellPoint e = first ? a.p1 : a.p2;
	const Dir da = direction(a);
	std::optional<CellPoint> best;
	double best_d = ctx.fit.snap;
	for (size_t j = 0; j < n; j++)
	{
		if (j == i) continue;
		const Line& b = s.program.lines[j];
		if (sinAngle(a, b) < 0.34) continue;	// > 20 degrees only
		const Dir db = direction(b);
		// a.p1 + t da = b.p1 + r db
		const double den = da.u * db.v - da.v * db.u;
		const double wu = b.p1.u - a.p1.u, wv = b.p1.v - a.p1.v;
		const double t = (wu * db.v - wv * db.u) / den, r = (wu * da.v - wv * da.u) / den;
		const double lb = lengthOf(b);
		if (r < -ctx.fit.snap || r > lb + ctx.fit.snap) continue;
		const CellPoint x{a.p1.u + t * da.u, a.p1.v + t * da.v};
		const double dist = std::hypot(x.u - e.u, x.v - e.v);
		if (dist < best_d)
		{
			best_d = dist;
			best = x;
		}
	}
	if (!best) return std::nullopt;
	Line moved = a;
	(first ? moved.p1 : moved.p2) = *best;
	return replace(ctx, s, {i}, {moved});
}

std::optional<State> opPolish(const EnhancedContext& ctx, const State& s, Rng& rng)
{
	if (s.program.empty()) return std::nullopt;
	const size_t i = rng.index(uint32_t(s.program.size()));
	const auto f = fitSegment(gather(ctx.problem.cells(), tightSupport(ctx, s, i)), kTrim);
	if (!f) return std::nullopt;
	return replace(ctx, s, {i}, {*f});
}

std::optional<State> opHill(const EnhancedContext& ctx, const State& s, Rng& rng)
{
	if (s.program.empty()) return std::nullopt;
	OperatorContext oc = ctx.paper;
	oc.hill_range = ctx.fit.band;
	// k tries scored without building them; only the best becomes a child.
	size_t best_i = 0;
	Line best_l;
	double best_f = 0;
	for (int k = 0; k < std::max(1, oc.hill_k); k++)
	{
		const size_t i = rng.index(uint32_t(s.program.size()));
		const Line l = clampLine(jitterLine(s.program.lines[i], oc, rng), ctx.bounds);
		const double f = ctx.problem.editFitness(s, {i}, {l});
		if (k == 0 || f < best_f)
		{
			best_f = f;
			best_i = i;
			best_l = l;
		}
	}
	return replace(ctx, s, {best_i}, {best_l});
}

std::optional<State> opAddRandom(const EnhancedContext& ctx, const State& s, Rng& rng)
{
	const CellRect& b = ctx.bounds;
	Line l;
	l.p1 = {rng.uniform(b.x0, b.x1 - 1), rng.uniform(b.y0, b.y1 - 1)};
	l.p2 = {rng.uniform(b.x0, b.x1 - 1), rng.uniform(b.y0, b.y1 - 1)};
	return replace(ctx, s, {}, {l});
}

Line rotateLine(const Line& l, double angle)
{
	const double mu = (l.p1.u + l.p2.u) / 2, mv = (l.p1.v + l.p2.v) / 2;
	const double c = std::cos(angle), sn = std::sin(angle);
	auto turn = [&](const CellPoint& p) {
		const double du = p.u - mu, dv = p.v - mv;
		return CellPoint{mu + c * du - sn * dv, mv + sn * du + c * dv};
	};
	Line out = l;
	out.p1 = turn(l.p1);
	out.p2 = turn(l.p2);
	return out;
}

double squareTurn(const Line& l, double theta)
{
	const double a = std::atan2(l.p2.v - l.p1.v, l.p2.u - l.p1.u);
	// difference modulo 90 degrees, in (-45, 45]
	double d = std::fmod(theta - a, M_PI / 2);
	if (d > M_PI / 4) d -= M_PI / 2;
	if (d <= -M_PI / 4) d += M_PI / 2;
	return d;
}

std::optional<State> opRectify(const EnhancedContext& ctx, const State& s, Rng& rng)
{
	const size_t n = s.program.size();
	if (n < 2) return std::nullopt;
	const size_t i = rng.index(uint32_t(n));
	const Line& a = s.program.lines[i];
	const double la = lengthOf(a);
	// The longest neighbour (an end point of one within reach of the other)
	// that is nearly parallel or perpendicular to a.
	std::optional<size_t> ref;
	double ref_len = la;
	const double reach = ctx.fit.snap + 1.0;
	for (size_t j = 0; j < n; j++)
	{
		const Line& b = s.program.lines[j];
		const double lb = lengthOf(b);
		if (j == i || lb <= ref_len) continue;
		const double turn = std::abs(squareTurn(a, std::atan2(b.p2.v - b.p1.v, b.p2.u - b.p1.u)));
		if (turn < 1e-9 || turn > ctx.fit.rectify_rad) continue;
		const bool touching = distanceToLine(a.p1.u, a.p1.v, b) <= reach || distanceToLine(a.p2.u, a.p2.v, b) <= reach ||
							  distanceToLine(b.p1.u, b.p1.v, a) <= reach || distanceToLine(b.p2.u, b.p2.v, a) <= reach;
		if (!touching) continue;
		ref = j;
		ref_len = lb;
	}
	if (!ref) return std::nullopt;
	const Line& b = s.program.lines[*ref];
	return replace(ctx, s, {i}, {rotateLine(a, squareTurn(a, std::atan2(b.p2.v - b.p1.v, b.p2.u - b.p1.u)))});
}

State greedyCover(const EnhancedContext& ctx, Rng* rng)
{
	const auto& cells = ctx.problem.cells();
	State s = ctx.problem.evaluate(Program{});
	std::vector<size_t> order(cells.size());
	std::iota(order.begin(), order.end(), 0);
	if (rng)
	{
		for (size_t k = order.size(); k > 1; k--) std::swap(order[k - 1], order[rng->index(uint32_t(k))]);
	}
	else
		std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return cells[a].w > cells[b].w; });
	// A seed on the wall of a line already proposed would propose it again.
	std::vector<uint8_t> tried(cells.size(), 0);
	std::vector<size_t> inliers;
	for (size_t c : order)
	{
		if (tried[c] || s.dist[c] <= ctx.problem.params().cover_inner) continue;
		const auto l = growLine(ctx, c, &inliers);
		tried[c] = 1;
		for (size_t k : inliers) tried[k] = 1;
		if (!l || ctx.problem.editFitness(s, {}, {*l}) >= s.fitness) continue;
		State child = prune(ctx, ctx.problem.edit(s, {}, {*l}));
		if (child.fitness < s.fitness) s = std::move(child);
	}
	return s;
}

}  // namespace mrpt_rpv
