// CPU time of the whole process, every thread (llvmpipe's rasterizer
// threads too), in ms: the work a frame costs, which time taken by other
// programs on a shared machine inflates less than wall time. Used by
// `lightlab bench` (src/app/bench_command.cpp) and its baseline
// (bench/baseline.cpp) alike.
#pragma once

#include <sys/resource.h>

namespace lightlab {

inline double process_cpu_ms() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return (double(u.ru_utime.tv_sec) + double(u.ru_stime.tv_sec)) * 1e3 +
           (double(u.ru_utime.tv_usec) + double(u.ru_stime.tv_usec)) * 1e-3;
}

}  // namespace lightlab
