// KINESIM_CVODE_API marks what libkinesim_cvode exports. The library is built
// with hidden visibility so that the SUNDIALS code linked into it stays
// private (see docs: Simbody's libSimTKmath exports functions with the same
// names as SUNDIALS 6); only declarations marked here are visible outside.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define KINESIM_CVODE_API __attribute__((visibility("default")))
#else
#define KINESIM_CVODE_API
#endif
