// Point-to-segment ICP on SE(2): robust Gauss-Newton with a damped solve,
// coarse-to-fine correspondence gates, covariance and degeneracy from the
// information matrix.
//
// For a point p (robot frame) and the pose (t, phi), q = R(phi) p + t. Its
// residual against the nearest segment is r = n . (q - c), c the closest
// point of the segment and n its unit normal (point-to-line), or, if c is an
// end point, n = (q - c)/|q - c| (point-to-point). The Jacobian of r with
// respect to (t_x, t_y, phi) is J = (n_x, n_y, n . perp(R p)), perp(v) =
// (-v_y, v_x). Each iteration solves (H + mu I) delta = -g with H = sum w J
// J^T, g = sum w J r and w the robust kernel's weight (IRLS).
#include <mrpt/core/bits_math.h>
#include <mrpt/maps/CPointsMap.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt_rpv/matching.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mrpt_rpv
{
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;

namespace
{
/** Variance reported along a direction no correspondence constrains. */
constexpr double kUnconstrainedVariance = 1e6;

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/** One point matched to its segment at the current pose. */
struct Correspondence
{
	double r = 0;  //!< signed residual, metres
	Vec3 J;	 //!< d r / d (t_x, t_y, phi)
	TPoint2D rotated;  //!< R(phi) p, for the length scale
};

double kernelWeight(RobustKernel k, double r, double scale)
{
	const double u = r / scale;
	switch (k)
	{
		case RobustKernel::L2: return 1.0;
		case RobustKernel::Huber: return std::abs(u) <= 1 ? 1.0 : 1.0 / std::abs(u);
		case RobustKernel::Cauchy: return 1.0 / (1.0 + u * u);
		case RobustKernel::Tukey:
			return std::abs(u) <= 1 ? (1 - u * u) * (1 - u * u) : 0.0;
	}
	return 1.0;
}

/** Matches every point within `gate` of a segment at `pose`. */
std::vector<Correspondence> correspond(
	const SegmentIndex& index, const std::vector<TPoint2D>& pts,
	const TPose2D& pose, double gate, double surface_offset)
{
	const double c = std::cos(pose.phi), s = std::sin(pose.phi);
	std::vector<Correspondence> out;
	out.reserve(pts.size());
	for (const auto& p : pts)
	{
		const TPoint2D rp{c * p.x - s * p.y, s * p.x + c * p.y};
		const TPoint2D q{rp.x + pose.x, rp.y + pose.y};
		const auto nn = index.nearest(q, gate);
		if (!nn) continue;
		TPoint2D n;
		double r = 0;
		if (nn->interior)
		{
			const auto& seg = index.segments()[nn->segment];
			const TPoint2D d = seg.point2 - seg.point1;
			n = TPoint2D{-d.y, d.x} * (1.0 / d.norm());
			r = n.x * (q.x - nn->closest.x) + n.y * (q.y - nn->closest.y);
			// The surface seen lies surface_offset in front of the line, on the
			// sensor's side.
			const double side = n.x * (pose.x - nn->closest.x) + n.y * (pose.y - nn->closest.y);
			r -= side >= 0 ? surface_offset : -surface_offset;
		}
		else if (nn->distance > 0)
		{
			n = (q - nn->closest) * (1.0 / nn->distance);
			r = nn->distance;
		}
		else
			continue;  // exactly on an end point: no direction to pull
		out.push_back({r, Vec3(n.x, n.y, -n.x * rp.y + n.y * rp.x), rp});
	}
	return out;
}

/** H and g of the robust least squares. */
struct NormalEquations
{
	Mat3 H = Mat3::Zero();
	Vec3 g = Vec3::Zero();
	double weight_sum = 0;
};

NormalEquations accumulate(
	const std::vector<Correspondence>& corr, RobustKernel kernel, double scale)
{
	NormalEquations ne;
	for (const auto& c : corr)
	{
		const double w = kernelWeight(kernel, c.r, scale);
		ne.H.noalias() += w * c.J * c.J.transpose();
		ne.g += w * c.r * c.J;
		ne.weight_sum += w;
	}
	return ne;
}

/** The damped Gauss-Newton step (H + mu I) delta = -g. */
Vec3 solveStep(const NormalEquations& ne, double damping)
{
	const double mu = std::max(damping * ne.H.diagonal().maxCoeff(), 1e-12);
	return (ne.H + mu * Mat3::Identity()).ldlt().solve(-ne.g);
}

/** The inliers' statistics, covariance and degeneracy at the final pose. */
void finalize(
	const SegmentIndex& index, const std::vector<TPoint2D>& pts,
	const MatchOptions& o, MatchResult& res)
{
	const auto corr = correspond(index, pts, res.pose, o.inlier_distance, o.surface_offset);
	res.n_inliers = corr.size();
	res.inlier_ratio = pts.empty() ? 0.0 : double(corr.size()) / double(pts.size());
	res.enough_inliers = corr.size() >= size_t(o.min_points);
	if (corr.size() < 3)
	{
		res.degeneracy.degenerate = true;
		res.covariance.setIdentity();
		res.covariance *= kUnconstrainedVariance;
		return;
	}
	double ss = 0;
	Mat3 H = Mat3::Zero();
	TPoint2D m{0, 0};  // centroid of the rotated points
	for (const auto& c : corr)
	{
		ss += c.r * c.r;
		m = m + c.rotated;
		H.noalias() += c.J * c.J.transpose();
	}
	const double n = double(corr.size());
	m = m * (1.0 / n);
	res.rms = std::sqrt(ss / n);
	const double sigma2 = std::max(o.sigma * o.sigma, ss / std::max(1.0, n - 3));

	// Normalized information (see Degeneracy): the rotation about the
	// points' centroid m (delta_origin = A delta_centroid, H_c = A^T H A), as
	// arc length at the RMS distance L from it.
	Mat3 A = Mat3::Identity();
	A(0, 2) = m.y, A(1, 2) = -m.x;
	double rr = 0;
	for (const auto& c : corr) rr += (c.rotated - m).sqrNorm();
	const double L = std::max(std::sqrt(rr / n), 1e-3);
	const Vec3 S(1, 1, 1 / L);
	const Mat3 Hs = S.asDiagonal() * A.transpose() * H * A * S.asDiagonal();
	Eigen::SelfAdjointEigenSolver<Mat3> es(Hs);
	auto& d = res.degeneracy;
	d.length_scale = L;
	for (int i = 0; i < 3; i++) d.eigenvalues[size_t(i)] = es.eigenvalues()(i) / n;
	for (int i = 0; i < 3; i++) d.weakest_direction[size_t(i)] = es.eigenvectors()(i, 0);
	d.degenerate = d.eigenvalues[0] < o.degeneracy_threshold;

	// Covariance sigma^2 H^-1 in the normalized space, huge along directions
	// no correspondence constrains, then back to (x, y, phi).
	Vec3 inv;
	for (int i = 0; i < 3; i++)
	{
		const double lam = es.eigenvalues()(i);
		inv(i) = lam > 1e-9 * n ? sigma2 / lam : kUnconstrainedVariance;
	}
	const Mat3 cov_s = es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
	const Mat3 cov = A * S.asDiagonal() * cov_s * S.asDiagonal() * A.transpose();
	const Mat3 info = H / sigma2;
	for (int r = 0; r < 3; r++)
		for (int c = 0; c < 3; c++)
			res.covariance(r, c) = cov(r, c), res.information(r, c) = info(r, c);
}

std::vector<TPoint2D> thin(const std::vector<TPoint2D>& pts, double spacing)
{
	if (spacing <= 0) return pts;
	std::vector<TPoint2D> out;
	out.reserve(pts.size());
	for (const auto& p : pts)
		if (out.empty() || (p - out.back()).norm() >= spacing) out.push_back(p);
	return out;
}
}  // namespace

MatchResult matchPoints(
	const SegmentIndex& index, const std::vector<TPoint2D>& points,
	const TPose2D& guess, const MatchOptions& o)
{
	o.validate();
	MatchResult res;
	res.pose = guess;
	res.n_points = points.size();
	res.covariance.setIdentity();
	res.covariance *= kUnconstrainedVariance;
	res.information.setZero();
	double gate = std::min(o.max_corr_distance, index.maxDistance());
	const double last_gate = std::min(o.min_corr_distance, gate);
	res.stages = 1;
	int stage_iterations = 0;
	while (res.iterations < o.max_iterations)
	{
		const auto corr = correspond(index, points, res.pose, gate, o.surface_offset);
		if (corr.size() < size_t(o.min_points)) break;
		const double scale = std::max(o.kernel_scale, gate * o.kernel_gate_ratio);
		const Vec3 delta = solveStep(accumulate(corr, o.kernel, scale), o.damping);
		res.pose.x += delta(0), res.pose.y += delta(1);
		res.pose.phi = mrpt::math::wrapToPi(res.pose.phi + delta(2));
		res.iterations++, stage_iterations++;
		const double dt = std::hypot(delta(0), delta(1)), dr = std::abs(delta(2));
		const bool small = dt < o.min_step_translation && dr < o.min_step_rotation;
		// A correspondence flip-flopping at noise level never gets below the
		// thresholds: such a stage ends after max_stage_iterations.
		const bool capped = stage_iterations >= o.max_stage_iterations;
		if (!small && !capped) continue;
		if (gate <= last_gate)
		{
			res.converged = small || (dt < 10 * o.min_step_translation && dr < 10 * o.min_step_rotation);
			break;
		}
		gate = std::max(last_gate, gate * o.corr_decay);
		res.stages++;
		stage_iterations = 0;
	}
	finalize(index, points, o, res);
	return res;
}

std::vector<TPoint2D> scanPoints(
	const mrpt::obs::CObservation2DRangeScan& scan, const MatchOptions& o)
{
	const size_t n = scan.getScanSize();
	const double max_r = o.max_range > 0 ? o.max_range : double(scan.maxRange);
	const mrpt::poses::CPose3D& sp = scan.sensorPose;
	const double sc = std::cos(sp.yaw()), ss = std::sin(sp.yaw());
	std::vector<TPoint2D> pts;
	pts.reserve(n);
	const double da = n > 1 ? scan.aperture / double(n - 1) : 0.0;
	for (size_t i = 0; i < n; i++)
	{
		if (!scan.getScanRangeValidity(i)) continue;
		const double r = scan.getScanRange(i);
		if (!(r >= o.min_range && r <= max_r)) continue;
		const double a = scan.rightToLeft ? -0.5 * scan.aperture + double(i) * da
										  : 0.5 * scan.aperture - double(i) * da;
		const double lx = r * std::cos(a), ly = r * std::sin(a);
		pts.push_back({sp.x() + sc * lx - ss * ly, sp.y() + ss * lx + sc * ly});
	}
	return thin(pts, o.point_spacing);
}

MatchResult matchScan(
	const SegmentIndex& index, const mrpt::obs::CObservation2DRangeScan& scan,
	const TPose2D& guess, const MatchOptions& o)
{
	return matchPoints(index, scanPoints(scan, o), guess, o);
}

MatchResult matchPointsMap(
	const SegmentIndex& index, const mrpt::maps::CPointsMap& map,
	const TPose2D& guess, const MatchOptions& o)
{
	std::vector<TPoint2D> pts;
	pts.reserve(map.size());
	const auto& xs = map.getPointsBufferRef_x();
	const auto& ys = map.getPointsBufferRef_y();
	for (size_t i = 0; i < map.size(); i++) pts.push_back({xs[i], ys[i]});
	return matchPoints(index, thin(pts, o.point_spacing), guess, o);
}

bool MatchResult::ok() const
{
	return converged && enough_inliers && !degeneracy.degenerate;
}

std::string MatchResult::summary() const
{
	char buf[320];
	std::snprintf(buf, sizeof(buf),
		"pose (%.4f, %.4f, %.3f deg), inliers %zu/%zu (%.1f %%), rms %.4f m, "
		"%d iterations in %d stages%s, min eigenvalue %.4f%s",
		pose.x, pose.y, mrpt::RAD2DEG(pose.phi), n_inliers, n_points,
		100 * inlier_ratio, rms, iterations, stages,
		converged ? "" : " (not converged)", degeneracy.eigenvalues[0],
		degeneracy.degenerate ? " DEGENERATE" : "");
	return buf;
}

}  // namespace mrpt_rpv
