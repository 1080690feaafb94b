// mrpt_rpv::io: CSegmentMap files (.segmentmap.gz, .segmentmap): one
// serialized mrpt_rpv::CSegmentMap, as MRPT's own map files hold one map.
#pragma once

#include <mrpt_rpv/maps/CSegmentMap.h>

#include <cstdint>
#include <string>

namespace mrpt_rpv::io
{
/** Default limit of readSegmentMapFile(): 1 GiB of (uncompressed) data. */
constexpr uint64_t kDefaultMaxSegmentMapBytes = uint64_t(1) << 30;

/** Writes `map` to `path` as MRPT writes a serializable object (the same
 * bytes as CFileGZOutputStream + archiveFrom(f) << map): gzip-compressed if
 * the path ends in .gz, plain otherwise; atomically, every write checked.
 * Throws OutputError. */
void writeSegmentMapFile(const std::string& path, const CSegmentMap& map);

/** Reads a .segmentmap.gz or .segmentmap (gzip detected by content): one
 * mrpt_rpv::CSegmentMap. Throws InputError naming the path and the problem:
 * not a regular file, more than max_bytes of data, not an MRPT archive,
 * another class, truncated or corrupt (counts, indices and coordinates are
 * checked against what the file holds), junk after the map. */
CSegmentMap readSegmentMapFile(const std::string& path, uint64_t max_bytes = kDefaultMaxSegmentMapBytes);

}  // namespace mrpt_rpv::io
