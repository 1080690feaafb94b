// rpv_pch.h and GoogleTest: the precompiled header of the test programs
// (see rpv_pch.h).
#pragma once
#include "rpv_pch.h"

#include <gtest/gtest.h>
