// libFuzzer target: see harness.h (rpv_fuzz::simplemap).
#include "harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
	rpv_fuzz::simplemap(data, size);
	return 0;
}
