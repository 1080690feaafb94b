// The fuzz harnesses of mrpt_rpv's parsers, shared by the libFuzzer targets
// (fuzz_<name>.cpp) and the regression test of the normal suite
// (regressions_test.cpp), which replays every committed crash input and
// seed corpus through the same code.
//
// Each harness writes the bytes to a file in a private temporary folder (the
// loaders read files), calls the loader, and accepts the documented
// failures (mrpt_rpv::io::InputError; std::invalid_argument for options).
// Anything else — another exception type, a crash, a sanitizer report, a
// hang, a huge allocation — is a bug: an unexpected exception calls
// abort() so that libFuzzer records the input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace rpv_fuzz
{
using Harness = void (*)(const uint8_t* data, size_t size);

/** ROS map_server YAML + image: the input is the YAML text, then
 * kImageSeparator, then the image bytes (written as map.pgm next to the
 * YAML); without the separator, the whole input is the YAML and the image
 * is a fixed 8 x 8 PGM. */
void rosYaml(const uint8_t* data, size_t size);
inline const char* kImageSeparator = "\n#--image--\n";
/** An MRPT .gridmap or .gridmap.gz (detected by content). */
void gridmap(const uint8_t* data, size_t size);
/** An MRPT .simplemap[.gz] through mrpt_rpv::io::loadSimpleMap() (what
 * rpv-slam-post, rpv-match and rpv-merge call). */
void simplemap(const uint8_t* data, size_t size);
/** An MRPT .rawlog[.gz] through mrpt_rpv::io::loadRawlog(), strict and with
 * accept_truncated (what rpv-slam-post and rpv-match call); what it returns
 * must pass checkRawlog() and rawlogScans(). */
void rawlog(const uint8_t* data, size_t size);
/** A plain image map (PNG, PGM, BMP, JPG, TIFF) at 0.05 m/pixel. */
void image(const uint8_t* data, size_t size);
/** An INI file: mrpt_rpv::io::loadOptionsFile() (section [RPV]; InputError
 * for bad keys and values), then validate() (std::invalid_argument); a valid
 * result must survive saveToConfigFile() and a reload unchanged. */
void iniOptions(const uint8_t* data, size_t size);
/** Our CSV vector maps: readSegmentsCsv(); what it reads must survive
 * writeSegmentsCsv() and a reread. */
void csv(const uint8_t* data, size_t size);
/** Our GeoJSON vector maps: readSegmentsGeoJson(), then the same round
 * trip. */
void geojson(const uint8_t* data, size_t size);
/** A .segmentmap[.gz] through mrpt_rpv::io::readSegmentMapFile(); what it
 * reads must write and read back the same. */
void segmentmap(const uint8_t* data, size_t size);

struct Target
{
	const char* name;
	Harness run;
};
/** GoogleTest prints a Target by its name (stable test names in ctest). */
inline void PrintTo(const Target& t, std::ostream* os) { *os << t.name; }

/** Every target, by the name of its folder in corpus/ and regressions/. */
const std::vector<Target>& targets();

/** The cell limit the harnesses load with: small enough that a fuzzed
 * header cannot make an honest allocation look like an out-of-memory. */
constexpr uint64_t kFuzzMaxCells = uint64_t(1) << 22;

}  // namespace rpv_fuzz
