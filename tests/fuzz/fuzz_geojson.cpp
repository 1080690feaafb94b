// libFuzzer target: see harness.h (rpv_fuzz::geojson).
#include "harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
	rpv_fuzz::geojson(data, size);
	return 0;
}
