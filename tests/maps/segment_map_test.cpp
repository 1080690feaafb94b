// CSegmentMap (issue 15): the vector map as an MRPT CMetricMap, tested
// against brute force and against the grid it stands for.
#include <mrpt_rpv/align/matching.h>
#include <mrpt_rpv/maps/CSegmentMap.h>
#include <mrpt_rpv/maps/localization.h>

#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/maps/CMultiMetricMap.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/opengl/CSetOfTriangles.h>
#include <mrpt/poses/CPosePDF.h>
#include <mrpt/random/RandomGenerators.h>
#include <mrpt/rtti/CObject.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/slam/CICP.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

using mrpt::math::TPoint2D;
using mrpt::math::TSegment2D;
using mrpt_rpv::CSegmentMap;

namespace
{
/** An L-shaped flat of three rooms, 12 x 8 m, with a pillar: walls in
 * several directions so that a scan pins down x, y and heading. */
std::vector<TSegment2D> flat()
{
	std::vector<std::array<double, 4>> w = {
		{0, 0, 12, 0}, {12, 0, 12, 5}, {12, 5, 7, 8}, {7, 8, 0, 8}, {0, 8, 0, 0},
		{5, 0, 5, 3}, {5, 4.2, 5, 8}, {5, 5, 8, 5}, {9, 5, 12, 5},
		{2, 2, 2.5, 2}, {2.5, 2, 2.5, 2.5}, {2.5, 2.5, 2, 2.5}, {2, 2.5, 2, 2},
	};
	std::vector<TSegment2D> s;
	for (const auto& a : w) s.emplace_back(TPoint2D(a[0], a[1]), TPoint2D(a[2], a[3]));
	return s;
}

/** The grid the segments stand for: free inside, walls drawn every res/4
 * (the cells of a wall at x = k res are [k res, (k+1) res): see centred()). */
mrpt::maps::COccupancyGridMap2D gridOf(const std::vector<TSegment2D>& segs, double res = 0.05)
{
	mrpt::maps::COccupancyGridMap2D g(-1, 13, -1, 9, static_cast<float>(res));
	g.fill(0.9f);  // free
	for (const auto& s : segs)
	{
		const double len = s.length();
		const int n = std::max(1, static_cast<int>(std::ceil(len / (res / 4))));
		for (int i = 0; i <= n; i++)
		{
			const double t = static_cast<double>(i) / n;
			g.setPos(static_cast<float>(s.point1.x + t * (s.point2.x - s.point1.x)),
				static_cast<float>(s.point1.y + t * (s.point2.y - s.point1.y)), 0.05f);
		}
	}
	return g;
}

/** The segments as the vectorizer finds them in gridOf(segs): through the
 * centres of the wall cells, half a cell up and right of the drawn lines. */
std::vector<TSegment2D> centred(std::vector<TSegment2D> segs, double res = 0.05)
{
	for (auto& s : segs)
	{
		s.point1 += TPoint2D(res / 2, res / 2);
		s.point2 += TPoint2D(res / 2, res / 2);
	}
	return segs;
}

/** A 360-degree scan of `grid` from `pose`, noise-free. */
mrpt::obs::CObservation2DRangeScan simulateScan(
	const mrpt::maps::COccupancyGridMap2D& grid, const mrpt::poses::CPose2D& pose)
{
	mrpt::obs::CObservation2DRangeScan scan;
	scan.aperture = static_cast<float>(2 * M_PI - 2 * M_PI / 360);
	scan.maxRange = 20;
	scan.rightToLeft = true;
	grid.laserScanSimulator(scan, pose, 0.5f, 360);
	return scan;
}

std::vector<uint8_t> serialize(const mrpt::serialization::CSerializable& o)
{
	mrpt::io::CMemoryStream buf;
	auto a = mrpt::serialization::archiveFrom(buf);
	a << o;
	const auto* p = static_cast<const uint8_t*>(buf.getRawBufferData());
	return {p, p + buf.getTotalBytesCount()};
}

mrpt::serialization::CSerializable::Ptr deserialize(const std::vector<uint8_t>& bytes)
{
	mrpt::io::CMemoryStream buf;
	buf.assignMemoryNotOwn(bytes.data(), bytes.size());
	auto a = mrpt::serialization::archiveFrom(buf);
	return a.ReadObject();
}

CSegmentMap sampleMap()
{
	CSegmentMap m(flat());
	mrpt_rpv::SegmentMapGraph g;
	g.vertices = {{0, 0}, {12, 0}, {12, 5}, {5, 3}, {5, 4.2}};
	g.walls = {{0, 1}, {1, 2}};
	g.doors = {{3, 4}};
	m.setGraph(g);
	m.likelihoodOptions.LF_stdHit = 0.2;
	m.likelihoodOptions.LF_decimation = 3;
	m.renderOptions.wall_height = 2.5;
	m.genericMapParams.enableObservationLikelihood = false;
	return m;
}

/** Brute force: nearest point on any segment. */
std::pair<size_t, double> nearestBrute(const std::vector<TSegment2D>& segs, const TPoint2D& p)
{
	size_t best = 0;
	double d = std::numeric_limits<double>::infinity();
	for (size_t i = 0; i < segs.size(); i++)
	{
		const double di = segs[i].distance(p);
		if (di < d)
		{
			d = di;
			best = i;
		}
	}
	return {best, d};
}
}  // namespace

TEST(SegmentMap, RoundTripsThroughAnArchiveBitForBit)
{
	const CSegmentMap m = sampleMap();
	const auto bytes = serialize(m);
	const auto obj = deserialize(bytes);
	const auto back = std::dynamic_pointer_cast<CSegmentMap>(obj);
	ASSERT_TRUE(back);
	EXPECT_EQ(back->segments(), m.segments());
	EXPECT_TRUE(back->graph() == m.graph());
	EXPECT_EQ(back->likelihoodOptions.LF_stdHit, 0.2);
	EXPECT_EQ(back->likelihoodOptions.LF_decimation, 3u);
	EXPECT_EQ(back->renderOptions.wall_height, 2.5);
	EXPECT_FALSE(back->genericMapParams.enableObservationLikelihood);
	EXPECT_EQ(serialize(*back), bytes);
}

TEST(SegmentMap, IsKnownToMrptsClassAndMapRegistries)
{
	const auto obj = mrpt::rtti::classFactory("mrpt_rpv::CSegmentMap");
	ASSERT_TRUE(obj);
	EXPECT_TRUE(std::dynamic_pointer_cast<CSegmentMap>(obj));
	EXPECT_STREQ(CSegmentMap().GetRuntimeClass()->className, "mrpt_rpv::CSegmentMap");
	const std::unique_ptr<mrpt::maps::TMetricMapInitializer> def(
		mrpt::maps::TMetricMapInitializer::factory("mrpt_rpv::CSegmentMap"));
	ASSERT_TRUE(def);
}

TEST(SegmentMap, ACMultiMetricMapFromAnIniHoldsOneWithItsOptions)
{
	for (const std::string name : {"mrpt_rpv::CSegmentMap", "segmentMap"})
	{
		mrpt::config::CConfigFileMemory ini;
		ini.write("MetricMap", name + "_count", 1);
		ini.write("MetricMap", "CSimplePointsMap_count", 1);
		ini.write("MetricMap_" + name + "_00_likelihoodOpts", "LF_stdHit", 0.12);
		ini.write("MetricMap_" + name + "_00_renderOpts", "wall_height", 1.5);
		mrpt::maps::TSetOfMetricMapInitializers inits;
		inits.loadFromConfigFile(ini, "MetricMap");
		mrpt::maps::CMultiMetricMap mm(inits);
		ASSERT_EQ(mm.maps.size(), 2u) << name;
		const auto seg = mm.mapByClass<CSegmentMap>();
		ASSERT_TRUE(seg) << name;
		EXPECT_DOUBLE_EQ(seg->likelihoodOptions.LF_stdHit, 0.12);
		EXPECT_DOUBLE_EQ(seg->renderOptions.wall_height, 1.5);
	}
}

TEST(SegmentMap, AnInvalidIniValueNamesItsKey)
{
	mrpt::config::CConfigFileMemory ini;
	ini.write("L", "LF_stdHit", -1.0);
	mrpt_rpv::SegmentMapLikelihoodOptions o;
	try
	{
		o.loadFromConfigFile(ini, "L");
		FAIL() << "no throw";
	}
	catch (const std::invalid_argument& e)
	{
		EXPECT_NE(std::string(e.what()).find("LF_stdHit"), std::string::npos) << e.what();
	}
	mrpt::config::CConfigFileMemory ini2;
	ini2.write("L", "LF_stdhit", 0.3);	// a typo
	EXPECT_THROW(o.loadFromConfigFile(ini2, "L"), std::invalid_argument);
	mrpt::config::CConfigFileMemory ini3;
	ini3.write("R", "r", 1.5);
	mrpt_rpv::SegmentMapRenderOptions r;
	EXPECT_THROW(r.loadFromConfigFile(ini3, "R"), std::invalid_argument);
}

TEST(SegmentMap, OptionsSaveAndLoadBackTheSame)
{
	mrpt_rpv::SegmentMapLikelihoodOptions o;
	o.LF_zHit = 0.8;
	o.LF_useSquareDist = true;
	o.LF_decimation = 7;
	mrpt::config::CConfigFileMemory ini;
	o.saveToConfigFile(ini, "L");
	mrpt_rpv::SegmentMapLikelihoodOptions back;
	back.loadFromConfigFile(ini, "L");
	EXPECT_EQ(back.LF_zHit, 0.8);
	EXPECT_TRUE(back.LF_useSquareDist);
	EXPECT_EQ(back.LF_decimation, 7u);
	std::vector<std::string> keys;
	ini.getAllKeys("L", keys);
	EXPECT_EQ(keys.size(), mrpt_rpv::SegmentMapLikelihoodOptions::keys().size());
}

TEST(SegmentMap, EveryTruncationOfAnArchiveThrowsAndNeverCrashes)
{
	const auto bytes = serialize(sampleMap());
	for (size_t n = 0; n < bytes.size(); n++)
	{
		const std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<long>(n));
		EXPECT_ANY_THROW(deserialize(cut)) << "truncated at " << n << " of " << bytes.size();
	}
}

TEST(SegmentMap, CorruptCountsIndicesAndCoordinatesAreClearErrors)
{
	const CSegmentMap m(flat());
	const auto good = serialize(m);
	// The segment count follows the class name, the version byte and the
	// generic parameters: find it as the first uint32 equal to the count.
	const uint32_t n = static_cast<uint32_t>(m.size());
	size_t at = 0;
	for (size_t i = 0; i + 4 <= good.size(); i++)
		if (std::memcmp(&good[i], &n, 4) == 0)
		{
			at = i;
			break;
		}
	ASSERT_GT(at, 0u);
	auto huge = good;
	const uint32_t big = 0xFFFFFFF0u;
	std::memcpy(&huge[at], &big, 4);
	try
	{
		deserialize(huge);
		FAIL() << "no throw";
	}
	catch (const std::exception& e)
	{
		EXPECT_NE(std::string(e.what()).find("count"), std::string::npos) << e.what();
	}
	// A count the stream does not hold: ends at the end of the stream.
	auto lying = good;
	const uint32_t more = 1000000;
	std::memcpy(&lying[at], &more, 4);
	EXPECT_ANY_THROW(deserialize(lying));
	// A NaN coordinate.
	auto nan = good;
	const double q = std::numeric_limits<double>::quiet_NaN();
	std::memcpy(&nan[at + 4], &q, 8);
	EXPECT_ANY_THROW(deserialize(nan));
	// A wall naming a vertex that does not exist.
	CSegmentMap g = sampleMap();
	auto bytes = serialize(g);
	const uint32_t walls = 2, a = 0, b = 1;
	for (size_t i = 0; i + 12 <= bytes.size(); i++)
		if (std::memcmp(&bytes[i], &walls, 4) == 0 && std::memcmp(&bytes[i + 4], &a, 4) == 0 &&
			std::memcmp(&bytes[i + 8], &b, 4) == 0)
		{
			const uint32_t bad = 99;
			std::memcpy(&bytes[i + 8], &bad, 4);
			EXPECT_ANY_THROW(deserialize(bytes));
			return;
		}
	FAIL() << "wall list not found in the archive";
}

TEST(SegmentMap, AFailedReadLeavesTheMapAsItWas)
{
	CSegmentMap target(flat());
	const auto bytes = serialize(sampleMap());
	// Cut inside the data (a cut in MRPT's end-of-object flag is seen by
	// MRPT only after the object has been read).
	const std::vector<uint8_t> cut(bytes.begin(), bytes.end() - 13);
	mrpt::io::CMemoryStream buf;
	buf.assignMemoryNotOwn(cut.data(), cut.size());
	auto a = mrpt::serialization::archiveFrom(buf);
	EXPECT_ANY_THROW(a.ReadObject(&target));
	EXPECT_EQ(target.segments(), flat());
	EXPECT_TRUE(target.graph().empty());
}

TEST(SegmentMap, MatchingAgreesWithBruteForce)
{
	auto& rng = mrpt::random::getRandomGenerator();
	rng.randomize(7);
	std::vector<TSegment2D> segs;
	for (int i = 0; i < 60; i++)
		segs.emplace_back(TPoint2D(rng.drawUniform(0, 20), rng.drawUniform(0, 20)),
			TPoint2D(rng.drawUniform(0, 20), rng.drawUniform(0, 20)));
	segs.emplace_back(TPoint2D(3, 3), TPoint2D(3, 3));	// a point
	const CSegmentMap m(segs);
	mrpt::maps::CSimplePointsMap pts;
	for (int i = 0; i < 400; i++)
		pts.insertPoint(static_cast<float>(rng.drawUniform(-2, 18)), static_cast<float>(rng.drawUniform(-2, 18)));
	const mrpt::poses::CPose2D pose(1.5, -0.5, 0.3);
	for (const float gate : {0.1f, 0.5f, 2.0f})
	{
		mrpt::maps::TMatchingParams params;
		params.maxDistForCorrespondence = gate;
		mrpt::tfest::TMatchingPairList corrs;
		mrpt::maps::TMatchingExtraResults extra;
		m.determineMatching2D(&pts, pose, corrs, params, extra);
		size_t expected = 0;
		for (size_t i = 0; i < pts.size(); i++)
		{
			float x, y;
			pts.getPoint(i, x, y);
			double gx, gy;
			pose.composePoint(x, y, gx, gy);
			if (nearestBrute(segs, {gx, gy}).second < gate) expected++;
		}
		ASSERT_EQ(corrs.size(), expected) << "gate " << gate;
		for (const auto& c : corrs)
		{
			double gx, gy;
			pose.composePoint(c.local.x, c.local.y, gx, gy);
			const auto [best, d] = nearestBrute(segs, {gx, gy});
			EXPECT_NEAR(std::sqrt(c.errorSquareAfterTransformation), d, 1e-4);
			EXPECT_NEAR(segs[c.globalIdx].distance({gx, gy}), d, 1e-6);
			EXPECT_NEAR(std::hypot(c.global.x - gx, c.global.y - gy), d, 1e-4);
			EXPECT_LT(segs[c.globalIdx].distance({c.global.x, c.global.y}), 1e-5);  // float
		}
		EXPECT_NEAR(extra.correspondencesRatio, static_cast<double>(expected) / pts.size(), 1e-6);
	}
}

TEST(SegmentMap, CicpAlignsAScanToTheVectorMapAsToTheGrid)
{
	const auto segs = flat();
	const CSegmentMap m(centred(segs));
	const auto grid = gridOf(segs);
	const mrpt::poses::CPose2D truth(3.2, 5.9, 0.4);
	const auto scan = simulateScan(grid, truth);
	mrpt::maps::CSimplePointsMap pts;
	pts.insertObservation(scan);
	ASSERT_GT(pts.size(), 200u);

	mrpt::slam::CICP icp;
	icp.options.maxIterations = 100;
	int ok_vector = 0, ok_grid = 0, trials = 0;
	for (const auto& off : {mrpt::poses::CPose2D(0.3, -0.2, 0.08), mrpt::poses::CPose2D(-0.25, 0.3, -0.1),
			 mrpt::poses::CPose2D(0.4, 0.2, 0.05), mrpt::poses::CPose2D(-0.1, -0.4, 0.12)})
	{
		const mrpt::poses::CPose2D guess = truth + off;
		trials++;
		for (int which = 0; which < 2; which++)
		{
			const mrpt::maps::CMetricMap* ref = which == 0 ? static_cast<const mrpt::maps::CMetricMap*>(&m)
														   : static_cast<const mrpt::maps::CMetricMap*>(&grid);
			const auto pdf = icp.Align(ref, &pts, guess);
			const auto est = pdf->getMeanVal();
			const bool ok = std::hypot(est.x() - truth.x(), est.y() - truth.y()) < 0.05 &&
							std::abs(mrpt::math::wrapToPi(est.phi() - truth.phi())) < 0.01;
			(which == 0 ? ok_vector : ok_grid) += ok;
			if (which == 0)
			{
				EXPECT_TRUE(ok) << "vector map: from " << guess << " to " << est << ", truth " << truth;
			}
		}
	}
	EXPECT_GE(ok_vector, ok_grid);
	EXPECT_EQ(ok_vector, trials);
}

TEST(SegmentMap, TheLikelihoodPeaksAtTheTruePoseAsTheGridsDoes)
{
	const auto segs = flat();
	const CSegmentMap m(centred(segs));
	auto grid = gridOf(segs);
	grid.likelihoodOptions.likelihoodMethod = mrpt::maps::COccupancyGridMap2D::lmLikelihoodField_Thrun;
	const mrpt::poses::CPose2D truth(8.5, 2.2, -0.7);
	const auto scan = simulateScan(grid, truth);
	ASSERT_TRUE(m.canComputeObservationLikelihood(scan));
	const double at_truth = m.computeObservationLikelihood(scan, mrpt::poses::CPose3D(truth));
	const double grid_truth = grid.computeObservationLikelihood(scan, mrpt::poses::CPose3D(truth));
	for (const auto& off : {mrpt::poses::CPose2D(0.2, 0, 0), mrpt::poses::CPose2D(0, -0.2, 0),
			 mrpt::poses::CPose2D(0, 0, 0.05), mrpt::poses::CPose2D(0.5, 0.5, 0.2)})
	{
		const mrpt::poses::CPose3D p(truth + off);
		EXPECT_GT(at_truth, m.computeObservationLikelihood(scan, p)) << off;
		EXPECT_GT(grid_truth, grid.computeObservationLikelihood(scan, p)) << off;
	}
	// The same model: at the true pose every point is (nearly) on a wall, and
	// both give about n * log(zRandom / maxRange + zHit).
	EXPECT_NEAR(at_truth, grid_truth, std::abs(grid_truth) * 0.1);
	// A tilted scan, another observation type: -10, as the grid.
	auto tilted = scan;
	tilted.sensorPose = mrpt::poses::CPose3D(0, 0, 0, 0, 0.3, 0);
	EXPECT_FALSE(m.canComputeObservationLikelihood(tilted));
	EXPECT_EQ(m.computeObservationLikelihood(tilted, mrpt::poses::CPose3D(truth)), -10);
}

TEST(SegmentMap, TheLikelihoodFieldIsTheFormulaOfItsOptions)
{
	const std::vector<TSegment2D> segs = {{{0, 0}, {4, 0}}, {{4, 0}, {4, 3}}};
	CSegmentMap m(segs);
	for (const bool squared : {false, true})
		for (const bool average : {false, true})
		{
			m.likelihoodOptions.LF_useSquareDist = squared;
			m.likelihoodOptions.LF_alternateAverageMethod = average;
			m.likelihoodOptions.LF_decimation = 2;
			mrpt::maps::CSimplePointsMap pts;
			for (int i = 0; i < 30; i++) pts.insertPoint(0.15f * i, 0.03f * (i % 7) - 0.05f);
			const mrpt::poses::CPose2D pose(0.2, 0.1, 0.05);
			const auto& o = m.likelihoodOptions;
			double sum = 0;
			int used = 0;
			for (size_t i = 0; i < pts.size(); i += o.LF_decimation)
			{
				float x, y;
				pts.getPoint(i, x, y);
				double gx, gy;
				pose.composePoint(x, y, gx, gy);
				const double d = std::min(o.LF_maxCorrsDistance, nearestBrute(segs, {gx, gy}).second);
				double d2 = d * d;
				if (squared) d2 *= d2;
				const double lik = o.LF_zRandom / o.LF_maxRange + o.LF_zHit * std::exp(-0.5 * d2 / (o.LF_stdHit * o.LF_stdHit));
				sum += average ? lik : std::log(lik);
				used++;
			}
			const double expected = average ? std::log(sum / used) : sum;
			// Distances are floats in the likelihood field's index.
			EXPECT_NEAR(m.computeLikelihoodField(pts, pose), expected, 1e-5) << squared << average;
		}
	mrpt::maps::CSimplePointsMap none;
	EXPECT_EQ(m.computeLikelihoodField(none, {}), -100);
	// Far away and absurd poses: every point at the capped distance.
	m.likelihoodOptions.LF_useSquareDist = false;
	m.likelihoodOptions.LF_alternateAverageMethod = false;
	mrpt::maps::CSimplePointsMap one;
	one.insertPoint(0.5f, 0.0f);
	const auto& o = m.likelihoodOptions;
	const double far = std::log(o.LF_zRandom / o.LF_maxRange +
								o.LF_zHit * std::exp(-0.5 * o.LF_maxCorrsDistance * o.LF_maxCorrsDistance / (o.LF_stdHit * o.LF_stdHit)));
	for (const double x : {1e6, -1e6, 1e30, -1e30})
		EXPECT_NEAR(m.computeLikelihoodField(one, mrpt::poses::CPose2D(x, x, 0)), far, 1e-5) << x;
}

TEST(SegmentMap, TheLikelihoodFieldAgreesWithBruteForceOnARandomMap)
{
	auto& rng = mrpt::random::getRandomGenerator();
	rng.randomize(11);
	std::vector<TSegment2D> segs;
	for (int i = 0; i < 150; i++)
	{
		const TPoint2D a(rng.drawUniform(-30, 30), rng.drawUniform(-20, 20));
		const double len = rng.drawUniform(0, 4), th = rng.drawUniform(-M_PI, M_PI);
		segs.emplace_back(a, TPoint2D(a.x + len * std::cos(th), a.y + len * std::sin(th)));
	}
	for (const double cap : {0.1, 0.3, 1.5})
	{
		CSegmentMap m(segs);
		m.likelihoodOptions.LF_maxCorrsDistance = cap;
		m.likelihoodOptions.LF_decimation = 1;
		const auto& o = m.likelihoodOptions;
		// One point at a time: the field at that point, against brute force.
		for (int i = 0; i < 3000; i++)
		{
			mrpt::maps::CSimplePointsMap one;
			const TPoint2D p(rng.drawUniform(-35, 35), rng.drawUniform(-25, 25));
			one.insertPoint(static_cast<float>(p.x), static_cast<float>(p.y));
			const double d = std::min(cap, nearestBrute(segs, {double(float(p.x)), double(float(p.y))}).second);
			const double expected = std::log(o.LF_zRandom / o.LF_maxRange + o.LF_zHit * std::exp(-0.5 * d * d / (o.LF_stdHit * o.LF_stdHit)));
			// Float distances relative to the index corner (up to 70 m away).
			ASSERT_NEAR(m.computeLikelihoodField(one, {}), expected, 1e-4) << "cap " << cap << " at " << p;
		}
	}
}

TEST(SegmentMap, RefusesObservationsAndClears)
{
	CSegmentMap m = sampleMap();
	EXPECT_FALSE(m.isEmpty());
	mrpt::obs::CObservation2DRangeScan scan;
	scan.resizeScan(3);
	EXPECT_FALSE(m.insertObservation(scan));
	EXPECT_EQ(m.size(), flat().size());
	m.clear();
	EXPECT_TRUE(m.isEmpty());
	EXPECT_TRUE(m.graph().empty());
	EXPECT_EQ(m.distanceToNearest({1, 1}), std::numeric_limits<double>::infinity());
}

TEST(SegmentMap, DistanceQueriesAgreeWithBruteForceNearAndFar)
{
	const auto segs = flat();
	const CSegmentMap m(segs);
	for (const TPoint2D p : {TPoint2D(1, 1), TPoint2D(6, 6.5), TPoint2D(-30, 4), TPoint2D(12.2, 5.1)})
	{
		EXPECT_NEAR(m.distanceToNearest(p), nearestBrute(segs, p).second, 1e-9) << p;
		const double d = nearestBrute(segs, p).second;
		EXPECT_NEAR(m.squareDistanceToClosestCorrespondence(static_cast<float>(p.x), static_cast<float>(p.y)), d * d,
			1e-3 * std::max(1.0, d * d));
	}
	mrpt::maps::CSimplePointsMap pts;
	pts.insertPoint(1, 0.05f);	// on a wall
	pts.insertPoint(1, 1);	// 1 m off
	mrpt::maps::TMatchingRatioParams rp;
	rp.maxDistForCorr = 0.1f;
	EXPECT_FLOAT_EQ(m.compute3DMatchingRatio(&pts, mrpt::poses::CPose3D(), rp), 0.5f);
	const CSegmentMap other(segs);
	EXPECT_THROW(m.compute3DMatchingRatio(&other, mrpt::poses::CPose3D(), rp), std::invalid_argument);
}

TEST(SegmentMap, DrawsWallsAsLinesOrFacesAndDoors)
{
	CSegmentMap m = sampleMap();
	m.renderOptions.wall_height = 0;
	mrpt::opengl::CSetOfObjects lines_scene;
	m.getVisualizationInto(lines_scene);
	ASSERT_EQ(lines_scene.size(), 2u);	// walls, doors
	const auto walls = std::dynamic_pointer_cast<mrpt::opengl::CSetOfLines>(*lines_scene.begin());
	ASSERT_TRUE(walls);
	EXPECT_EQ(walls->size(), m.size());
	m.renderOptions.wall_height = 2;
	mrpt::opengl::CSetOfObjects faces_scene;
	m.getVisualizationInto(faces_scene);
	const auto faces = std::dynamic_pointer_cast<mrpt::opengl::CSetOfTriangles>(*faces_scene.begin());
	ASSERT_TRUE(faces);
	EXPECT_EQ(faces->getTrianglesCount(), 2 * m.size());
}

TEST(SegmentMap, SavesItsSegmentsAsText)
{
	const auto dir = std::filesystem::temp_directory_path() / ("rpv_segmap_" + std::to_string(::getpid()));
	std::filesystem::create_directories(dir);
	const CSegmentMap m(flat());
	m.saveMetricMapRepresentationToFile((dir / "m").string());
	std::ifstream f(dir / "m_segments.txt");
	ASSERT_TRUE(f);
	std::string line;
	std::getline(f, line);	// header
	size_t n = 0;
	double x1, y1, x2, y2;
	while (f >> x1 >> y1 >> x2 >> y2)
	{
		EXPECT_EQ(TSegment2D(TPoint2D(x1, y1), TPoint2D(x2, y2)), m.segments()[n]);
		n++;
	}
	EXPECT_EQ(n, m.size());
	EXPECT_FALSE(std::filesystem::exists(dir / "m_segments.txt.tmp"));
	std::filesystem::remove_all(dir);
}

TEST(SegmentMap, RejectsNonFiniteSegmentsAndBadGraphs)
{
	std::vector<TSegment2D> bad = flat();
	bad[3].point2.x = std::numeric_limits<double>::infinity();
	EXPECT_THROW(CSegmentMap{bad}, std::invalid_argument);
	CSegmentMap m;
	mrpt_rpv::SegmentMapGraph g;
	g.vertices = {{0, 0}};
	g.walls = {{0, 1}};
	EXPECT_THROW(m.setGraph(g), std::invalid_argument);
}

namespace
{
/** A drive through the flat: true poses, noisy odometry increments, scans
 * simulated in the grid. */
struct Drive
{
	std::vector<mrpt::poses::CPose2D> truth;
	std::vector<mrpt::math::TPose2D> odometry;	// since the previous step
	std::vector<mrpt::obs::CObservation2DRangeScan::Ptr> scans;
};

Drive drive(const mrpt::maps::COccupancyGridMap2D& grid, int steps)
{
	auto& rng = mrpt::random::getRandomGenerator();
	rng.randomize(3);
	Drive d;
	mrpt::poses::CPose2D p(2.0, 6.0, -0.3);
	for (int k = 0; k < steps; k++)
	{
		// Along the left rooms, then through the gap at x = 5, into the right part.
		const mrpt::poses::CPose2D inc = k < 12 ? mrpt::poses::CPose2D(0.15, 0, -0.1) : mrpt::poses::CPose2D(0.2, 0, 0.04);
		const mrpt::poses::CPose2D next = p + inc;
		d.truth.push_back(next);
		d.odometry.push_back({inc.x() + rng.drawGaussian1D(0, 0.01), inc.y() + rng.drawGaussian1D(0, 0.01),
			inc.phi() + rng.drawGaussian1D(0, 0.005)});
		auto scan = std::make_shared<mrpt::obs::CObservation2DRangeScan>(simulateScan(grid, next));
		d.scans.push_back(scan);
		p = next;
	}
	return d;
}
}  // namespace

TEST(Localization, TracksTheRobotOnTheVectorMapAsWellAsOnTheGrid)
{
	const auto segs = flat();
	const auto grid = gridOf(segs);
	const Drive d = drive(grid, 30);
	// Mean position error after the first 10 steps, over three seeds, of the
	// same filter on the vector map (0) and on the grid it stands for (1).
	std::array<double, 2> mean_error{};
	for (uint64_t seed = 1; seed <= 3; seed++)
		for (int which = 0; which < 2; which++)
		{
			mrpt_rpv::LocalizationOptions o;
			o.particles = 400;
			o.init_spread_xy = 0.4;
			o.seed = seed;
			mrpt::maps::CMetricMap::ConstPtr map;
			if (which == 0)
				map = std::make_shared<CSegmentMap>(centred(segs));
			else
			{
				auto g = std::make_shared<mrpt::maps::COccupancyGridMap2D>(grid);
				g->likelihoodOptions.likelihoodMethod = mrpt::maps::COccupancyGridMap2D::lmLikelihoodField_Thrun;
				map = g;
			}
			mrpt_rpv::ParticleLocalizer loc(map, o);
			// Started 0.32 m and 6 degrees off.
			loc.initAround((mrpt::poses::CPose2D(2.0, 6.0, -0.3) + mrpt::poses::CPose2D(0.25, -0.2, 0.1)).asTPose());
			double worst = 0;
			for (size_t k = 0; k < d.scans.size(); k++)
			{
				const auto e = loc.step(d.odometry[k], d.scans[k]);
				EXPECT_GT(e.ess, 0);
				EXPECT_EQ(e.particles, o.particles);
				if (k < 10) continue;
				const double err = std::hypot(e.mean.x - d.truth[k].x(), e.mean.y - d.truth[k].y());
				mean_error[which] += err / (3 * 20);
				worst = std::max(worst, err);
			}
			EXPECT_LT(worst, 0.1) << (which == 0 ? "vector map" : "grid") << ", seed " << seed;
		}
	// The issue's target: within 10 % of the grid filter's error (+ 5 mm).
	EXPECT_LT(mean_error[0], mean_error[1] * 1.1 + 0.005) << mean_error[0] << " vs " << mean_error[1];
}

TEST(Localization, TheSameSeedGivesTheSamePath)
{
	const auto segs = flat();
	const auto grid = gridOf(segs);
	const Drive d = drive(grid, 8);
	mrpt_rpv::LocalizationOptions o;
	o.particles = 200;
	std::vector<mrpt::math::TPose2D> a, b;
	for (auto* out : {&a, &b})
	{
		mrpt_rpv::ParticleLocalizer loc(std::make_shared<CSegmentMap>(segs), o);
		loc.initAround({2.0, 6.0, -0.3});
		for (size_t k = 0; k < d.scans.size(); k++) out->push_back(loc.step(d.odometry[k], d.scans[k]).mean);
	}
	ASSERT_EQ(a.size(), b.size());
	for (size_t k = 0; k < a.size(); k++)
	{
		EXPECT_EQ(a[k].x, b[k].x);
		EXPECT_EQ(a[k].phi, b[k].phi);
	}
}

TEST(Localization, OptionsAreStrict)
{
	mrpt_rpv::LocalizationOptions o;
	o.resampling = "bogus";
	EXPECT_THROW(o.validate(), std::invalid_argument);
	mrpt::config::CConfigFileMemory ini;
	ini.write("LOCALIZE", "particles", 0);
	mrpt_rpv::LocalizationOptions p;
	try
	{
		p.loadFromConfigFile(ini, "LOCALIZE");
		FAIL() << "no throw";
	}
	catch (const std::invalid_argument& e)
	{
		EXPECT_NE(std::string(e.what()).find("particles"), std::string::npos);
	}
	EXPECT_THROW(mrpt_rpv::ParticleLocalizer(nullptr, {}), std::invalid_argument);
}
