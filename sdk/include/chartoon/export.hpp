// Symbol visibility for the SDK: everything is hidden unless marked CHARTOON_API.
#pragma once

#if defined(CHARTOON_SDK_BUILDING)
#define CHARTOON_API __attribute__((visibility("default")))
#else
#define CHARTOON_API
#endif
