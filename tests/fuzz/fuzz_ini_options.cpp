// libFuzzer target: see harness.h (rpv_fuzz::iniOptions).
#include "harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
	rpv_fuzz::iniOptions(data, size);
	return 0;
}
