// CSegmentMap files: write (atomic, gzip by extension) and read (bounded,
// every failure an InputError).
#include <mrpt_rpv/io/atomic_file.h>
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/outputs.h>
#include <mrpt_rpv/io/segment_map_file.h>

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <cctype>

#include "file_bytes.h"
#include "text_util.h"

namespace mrpt_rpv::io
{
using namespace detail;

void writeSegmentMapFile(const std::string& path, const CSegmentMap& map)
{
	mrpt::io::CMemoryStream mem;
	mrpt::serialization::archiveFrom(mem) << map;
	const auto* p = static_cast<const uint8_t*>(mem.getRawBufferData());
	const std::vector<uint8_t> bytes(p, p + mem.getTotalBytesCount());
	if (endsWithNoCase(path, ".gz"))
		writeGzipAtomically(path, bytes);
	else
		writeBytesAtomically(path, bytes);
}

CSegmentMap readSegmentMapFile(const std::string& path, uint64_t max_bytes)
{
	registerSegmentMapClasses();
	ByteSource bytes(path);
	bytes.readAll(max_bytes, "more than " + std::to_string(max_bytes) + " bytes of data: not a segment map this reader accepts");
	if (bytes.size() == 0) throw InputError(path, "empty file: not a segment map");
	// The class name first: MRPT would deserialize whatever class the file
	// names (a crafted grid claiming a billion cells, ...). An archive starts
	// with the name's length | 0x80, then the name.
	const std::string name = CSegmentMap::GetRuntimeClassIdStatic().className;
	const auto& b = bytes.data();
	if (b.size() < 1 + name.size() || b[0] != uint8_t(name.size() | 0x80) ||
		std::string(b.begin() + 1, b.begin() + 1 + long(name.size())) != name)
	{
		std::string claimed;
		if (!b.empty() && (b[0] & 0x80) && b.size() >= 1 + size_t(b[0] & 0x7f))
			claimed = std::string(b.begin() + 1, b.begin() + 1 + (b[0] & 0x7f));
		const bool printable = !claimed.empty() && std::all_of(claimed.begin(), claimed.end(), [](char c) {
			return std::isalnum(static_cast<unsigned char>(c)) || c == ':' || c == '_';
		});
		throw InputError(path, printable ? "holds a " + claimed + ", not a " + name
										 : "not an MRPT archive of a " + name + " (corrupt, or another kind of file)");
	}
	mrpt::serialization::CSerializable::Ptr obj;
	size_t end = 0;
	try
	{
		mrpt::io::CMemoryStream mem;
		mem.assignMemoryNotOwn(bytes.data().data(), bytes.size());
		obj = mrpt::serialization::archiveFrom(mem).ReadObject();
		end = size_t(mem.getPosition());
	}
	catch (const std::exception& e)
	{
		throw InputError(path, "truncated or corrupt segment map (" + exceptionReason(e) + ")");
	}
	auto map = std::dynamic_pointer_cast<CSegmentMap>(obj);
	if (!map)
		throw InputError(path, std::string("holds a ") + (obj ? obj->GetRuntimeClass()->className : "null object") +
								   ", not a mrpt_rpv::CSegmentMap");
	if (end < bytes.size())
		throw InputError(path, "damaged segment map: junk after the map (which ends at byte " + std::to_string(end) + ")");
	return *map;
}

CSegmentMap segmentMapOf(const ExportData& data)
{
	CSegmentMap m(data.frame.apply(data.segments));
	if (data.structure)
	{
		SegmentMapGraph g = SegmentMapGraph::FromStructure(*data.structure);
		for (auto& v : g.vertices) v = data.frame.apply(v);
		m.setGraph(std::move(g));
	}
	return m;
}

void writeSegmentMap(const std::string& path, const ExportData& data)
{
	writeSegmentMapFile(path, segmentMapOf(data));
}

}  // namespace mrpt_rpv::io
