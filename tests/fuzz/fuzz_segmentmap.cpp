// libFuzzer target: see harness.h (rpv_fuzz::segmentmap).
#include "harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
	rpv_fuzz::segmentmap(data, size);
	return 0;
}
