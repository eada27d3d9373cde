// TALUS_SDK_INDEPENDENT_LOOP marks a loop over the elements (or points) of a block whose
// iterations are independent, no aliasing between the rows it reads and writes, so that the
// compiler may vectorise it without run-time alias checks: g++'s `#pragma GCC ivdep`. clang (the
// fuzz build) knows no ivdep, and its `loop vectorize(assume_safety)` warns wherever it cannot
// vectorise, so under clang, and any other compiler, the mark is empty: g++ is the compiler
// Talus is tuned with. A plugin may define the macro itself before including this header (empty,
// to rule out the assumption while looking for an aliasing bug).
// Put it right before the `for` it marks, also between an outer loop's header and the inner loop.
#pragma once

#ifndef TALUS_SDK_INDEPENDENT_LOOP
#if defined(__GNUC__) && !defined(__clang__)
#define TALUS_SDK_INDEPENDENT_LOOP _Pragma("GCC ivdep")
#else
#define TALUS_SDK_INDEPENDENT_LOOP
#endif
#endif
