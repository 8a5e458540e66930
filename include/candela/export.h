// CANDELA_API marks what libcandela exports; everything else in the library is hidden.
#pragma once

#if defined(_WIN32)
#define CANDELA_API
#else
#define CANDELA_API __attribute__((visibility("default")))
#endif
