// Private to the structure stage: small vector algebra on cell points.
#pragma once

#include <mrpt_rpv/core/types.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace mrpt_rpv::structure
{
inline CellPoint operator+(const CellPoint& a, const CellPoint& b) { return {a.u + b.u, a.v + b.v}; }
inline CellPoint operator-(const CellPoint& a, const CellPoint& b) { return {a.u - b.u, a.v - b.v}; }
inline CellPoint operator*(const CellPoint& a, double k) { return {a.u * k, a.v * k}; }
inline double dot(const CellPoint& a, const CellPoint& b) { return a.u * b.u + a.v * b.v; }
inline double cross(const CellPoint& a, const CellPoint& b) { return a.u * b.v - a.v * b.u; }
inline double norm(const CellPoint& a) { return std::hypot(a.u, a.v); }
inline double dist(const CellPoint& a, const CellPoint& b) { return norm(a - b); }
/** b - a scaled to length 1 ({1, 0} if a == b). */
inline CellPoint unit(const CellPoint& a, const CellPoint& b)
{
	const CellPoint d = b - a;
	const double n = norm(d);
	return n > 0 ? d * (1.0 / n) : CellPoint{1, 0};
}
/** The intersection of the lines p + s d and q + t e (nullopt if parallel). */
inline std::optional<CellPoint> intersectLines(const CellPoint& p, const CellPoint& d, const CellPoint& q, const CellPoint& e)
{
	const double den = cross(d, e);
	if (std::abs(den) < 1e-12) return std::nullopt;
	return p + d * (cross(q - p, e) / den);
}
/** The point of the segment a-b nearest to p. */
inline CellPoint closestOnSegment(const CellPoint& p, const CellPoint& a, const CellPoint& b)
{
	const CellPoint d = b - a;
	const double l2 = dot(d, d);
	const double t = l2 > 0 ? std::clamp(dot(p - a, d) / l2, 0.0, 1.0) : 0.0;
	return a + d * t;
}
/** Distance from p to the segment a-b. */
inline double distToSegment(const CellPoint& p, const CellPoint& a, const CellPoint& b)
{
	return dist(p, closestOnSegment(p, a, b));
}

}  // namespace mrpt_rpv::structure
