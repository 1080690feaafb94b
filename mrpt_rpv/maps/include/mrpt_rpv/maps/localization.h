// mrpt_rpv: particle-filter localization on any MRPT metric map (a
// CSegmentMap, or a COccupancyGridMap2D for comparison) with MRPT's own
// machinery: CMonteCarloLocalization2D, CParticleFilter and the Gaussian
// odometry motion model of CActionRobotMovement2D.
#pragma once

#include <mrpt/config/CLoadableOptions.h>
#include <mrpt/maps/CMetricMap.h>
#include <mrpt/math/CMatrixFixed.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mrpt_rpv
{
/** The options of ParticleLocalizer; INI section [LOCALIZE], strict (an
 * unknown key or a value out of range throws std::invalid_argument naming
 * the key). The motion model keys are MRPT's Gaussian odometry model
 * (CActionRobotMovement2D::TMotionModelOptions::TOptions_GaussianModel,
 * same defaults); the filter keys are those of
 * CParticleFilter::TParticleFilterOptions (standard proposal, fixed sample
 * size). */
struct LocalizationOptions : public mrpt::config::CLoadableOptions
{
	uint32_t particles = 2000;	//!< sample size
	/** A start from a known pose: particles uniform in a box of this half
	 * width around it, m and degrees. */
	double init_spread_xy = 0.5, init_spread_phi_deg = 10;
	double motion_a1 = 0.01;  //!< m of std per m travelled
	double motion_a2 = 0.05729577951308232;	//!< m of std per degree turned (MRPT: RAD2DEG(0.001))
	double motion_a3 = 0.017453292519943295;  //!< degrees of std per m travelled (MRPT: DEG2RAD(1))
	double motion_a4 = 0.05;  //!< degrees of std per degree turned
	double motion_min_std_xy = 0.01;  //!< m
	double motion_min_std_phi_deg = 0.2;  //!< degrees
	/** Resample when the effective sample size falls below this fraction. */
	double resample_below_ess = 0.5;
	/** multinomial | residual | stratified | systematic. */
	std::string resampling = "multinomial";
	/** Likelihoods are raised to this power (< 1 flattens an overconfident
	 * sensor model), CParticleFilter's powFactor. */
	double pow_factor = 1;
	/** Seed of MRPT's random generator (the filter draws from it). */
	uint64_t seed = 1;

	void loadFromConfigFile(
		const mrpt::config::CConfigFileBase& source,
		const std::string& section) override;
	void saveToConfigFile(
		mrpt::config::CConfigFileBase& target,
		const std::string& section) const override;
	void validate() const;
	static const std::vector<std::string>& keys();
};

/** What the filter believes after a step. */
struct LocalizationEstimate
{
	mrpt::math::TPose2D mean{0, 0, 0};
	mrpt::math::CMatrixDouble33 covariance;
	double ess = 0;	 //!< effective sample size / particles, after the step
	size_t particles = 0;
};

/** Monte Carlo localization of a robot in `map` (MRPT's
 * CMonteCarloLocalization2D). The map weighs each observation
 * (CMetricMap::computeObservationsLikelihood), so a CSegmentMap and a grid
 * are compared by the very same filter. Not thread-safe: the filter draws
 * from MRPT's global random generator, seeded at construction. */
class ParticleLocalizer
{
   public:
	/** Throws std::invalid_argument for invalid options or a null map. */
	ParticleLocalizer(mrpt::maps::CMetricMap::ConstPtr map, const LocalizationOptions& options);
	~ParticleLocalizer();
	ParticleLocalizer(const ParticleLocalizer&) = delete;
	ParticleLocalizer& operator=(const ParticleLocalizer&) = delete;

	/** Particles uniform in the box of init_spread_* around `pose`. */
	void initAround(const mrpt::math::TPose2D& pose);
	/** Particles uniform over [x0, x1] x [y0, y1] and every heading (global
	 * localization). */
	void initUniform(double x0, double x1, double y0, double y1);

	/** One filter step: the odometry increment since the previous step
	 * (robot frame) and the scan taken at the end of it. */
	LocalizationEstimate step(const mrpt::math::TPose2D& odometry, const mrpt::obs::CObservation2DRangeScan::Ptr& scan);
	LocalizationEstimate estimate() const;

   private:
	struct Impl;
	std::unique_ptr<Impl> m;
};

}  // namespace mrpt_rpv
