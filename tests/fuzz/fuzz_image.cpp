// libFuzzer target: see harness.h (rpv_fuzz::image).
#include "harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
	rpv_fuzz::image(data, size);
	return 0;
}
