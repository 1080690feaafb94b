// ParticleLocalizer: MRPT's Monte Carlo localization on any CMetricMap, and
// its [LOCALIZE] options.
#include <mrpt_rpv/maps/localization.h>

#include <mrpt/bayes/CParticleFilter.h>
#include <mrpt/core/bits_math.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/random/RandomGenerators.h>
#include <mrpt/slam/CMonteCarloLocalization2D.h>

#include <stdexcept>

#include "detail/ini_util.h"

namespace mrpt_rpv
{
using namespace detail;

namespace
{
using O = LocalizationOptions;

const std::vector<IniKey<O>>& defs()
{
	static const std::vector<IniKey<O>> d = {
		iniKey("particles", &O::particles, "sample size"),
		iniKey("init_spread_xy", &O::init_spread_xy, "start from a pose: half width of the box of particles, m"),
		iniKey("init_spread_phi_deg", &O::init_spread_phi_deg, "... and of their headings, degrees"),
		iniKey("motion_a1", &O::motion_a1, "odometry model: m of std per m travelled"),
		iniKey("motion_a2", &O::motion_a2, "odometry model: m of std per degree turned"),
		iniKey("motion_a3", &O::motion_a3, "odometry model: degrees of std per m travelled"),
		iniKey("motion_a4", &O::motion_a4, "odometry model: degrees of std per degree turned"),
		iniKey("motion_min_std_xy", &O::motion_min_std_xy, "odometry model: least std, m"),
		iniKey("motion_min_std_phi_deg", &O::motion_min_std_phi_deg, "odometry model: least std, degrees"),
		iniKey("resample_below_ess", &O::resample_below_ess, "resample when the effective sample size falls below this fraction"),
		iniStringKey("resampling", &O::resampling, "multinomial | residual | stratified | systematic"),
		iniKey("pow_factor", &O::pow_factor, "likelihoods raised to this power (0, 1]"),
		iniKey("seed", &O::seed, "seed of MRPT's random generator"),
	};
	return d;
}

mrpt::bayes::CParticleFilter::TParticleResamplingAlgorithm resamplingOf(const std::string& s)
{
	using P = mrpt::bayes::CParticleFilter;
	if (s == "multinomial") return P::prMultinomial;
	if (s == "residual") return P::prResidual;
	if (s == "stratified") return P::prStratified;
	if (s == "systematic") return P::prSystematic;
	throw std::invalid_argument("resampling: '" + s + "' is not one of: multinomial, residual, stratified, systematic");
}
}  // namespace

void LocalizationOptions::loadFromConfigFile(const mrpt::config::CConfigFileBase& source, const std::string& section)
{
	loadIni(*this, defs(), source, section);
	validate();
}

void LocalizationOptions::saveToConfigFile(mrpt::config::CConfigFileBase& target, const std::string& section) const
{
	saveIni(*this, defs(), target, section);
}

const std::vector<std::string>& LocalizationOptions::keys()
{
	static const std::vector<std::string> k = iniKeyNames(defs());
	return k;
}

void LocalizationOptions::validate() const
{
	requireOption(particles >= 1 && particles <= 10000000, "particles", "must be in [1, 10^7]");
	requireOption(finiteIn(init_spread_xy, 0, 1e4), "init_spread_xy", "must be in [0, 10^4] m");
	requireOption(finiteIn(init_spread_phi_deg, 0, 180), "init_spread_phi_deg", "must be in [0, 180] degrees");
	for (auto [v, k] : {std::pair{motion_a1, "motion_a1"}, {motion_a2, "motion_a2"}, {motion_a3, "motion_a3"},
			 {motion_a4, "motion_a4"}, {motion_min_std_xy, "motion_min_std_xy"},
			 {motion_min_std_phi_deg, "motion_min_std_phi_deg"}})
		requireOption(finiteIn(v, 0, 100), k, "must be in [0, 100]");
	requireOption(finiteIn(resample_below_ess, 0, 1), "resample_below_ess", "must be in [0, 1]");
	resamplingOf(resampling);
	requireOption(finiteIn(pow_factor, 1e-6, 1), "pow_factor", "must be in (0, 1]");
}

struct ParticleLocalizer::Impl
{
	LocalizationOptions o;
	mrpt::slam::CMonteCarloLocalization2D pdf;
	mrpt::bayes::CParticleFilter pf;
	mrpt::obs::CActionRobotMovement2D::TMotionModelOptions motion;
};

ParticleLocalizer::ParticleLocalizer(mrpt::maps::CMetricMap::ConstPtr map, const LocalizationOptions& options)
	: m(std::make_unique<Impl>())
{
	options.validate();
	if (!map) throw std::invalid_argument("ParticleLocalizer: no map");
	m->o = options;
	mrpt::random::getRandomGenerator().randomize(static_cast<uint32_t>(options.seed ^ (options.seed >> 32)));
	m->pdf.options.metricMap = std::move(map);
	m->pf.m_options.PF_algorithm = mrpt::bayes::CParticleFilter::pfStandardProposal;
	m->pf.m_options.resamplingMethod = resamplingOf(options.resampling);
	m->pf.m_options.BETA = options.resample_below_ess;
	m->pf.m_options.adaptiveSampleSize = false;
	m->pf.m_options.sampleSize = options.particles;
	m->pf.m_options.powFactor = options.pow_factor;
	auto& g = m->motion.gaussianModel;
	m->motion.modelSelection = mrpt::obs::CActionRobotMovement2D::mmGaussian;
	g.a1 = options.motion_a1;
	g.a2 = options.motion_a2;
	g.a3 = options.motion_a3;
	g.a4 = options.motion_a4;
	g.minStdXY = options.motion_min_std_xy;
	g.minStdPHI = mrpt::DEG2RAD(options.motion_min_std_phi_deg);
	m->pdf.resetDeterministic({0, 0, 0}, options.particles);
}

ParticleLocalizer::~ParticleLocalizer() = default;

void ParticleLocalizer::initAround(const mrpt::math::TPose2D& p)
{
	const double s = m->o.init_spread_xy, a = mrpt::DEG2RAD(m->o.init_spread_phi_deg);
	m->pdf.resetUniform(p.x - s, p.x + s, p.y - s, p.y + s, p.phi - a, p.phi + a, static_cast<int>(m->o.particles));
}

void ParticleLocalizer::initUniform(double x0, double x1, double y0, double y1)
{
	if (!(x1 >= x0) || !(y1 >= y0)) throw std::invalid_argument("ParticleLocalizer::initUniform: an empty area");
	m->pdf.resetUniform(x0, x1, y0, y1, -M_PI, M_PI, static_cast<int>(m->o.particles));
}

LocalizationEstimate ParticleLocalizer::step(
	const mrpt::math::TPose2D& odometry, const mrpt::obs::CObservation2DRangeScan::Ptr& scan)
{
	if (!scan) throw std::invalid_argument("ParticleLocalizer::step: no scan");
	mrpt::obs::CActionRobotMovement2D act;
	act.computeFromOdometry(mrpt::poses::CPose2D(odometry), m->motion);
	mrpt::obs::CActionCollection acts;
	acts.insert(act);
	mrpt::obs::CSensoryFrame sf;
	sf.insert(scan);
	m->pf.executeOn(m->pdf, &acts, &sf);
	return estimate();
}

LocalizationEstimate ParticleLocalizer::estimate() const
{
	LocalizationEstimate e;
	const auto [cov, mean] = m->pdf.getCovarianceAndMean();
	e.mean = mean.asTPose();
	e.covariance = cov;
	e.particles = m->pdf.size();
	e.ess = m->pdf.ESS();
	return e;
}

}  // namespace mrpt_rpv
