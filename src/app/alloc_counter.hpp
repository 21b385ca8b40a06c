// Counts heap allocations made through C++ operator new in this process,
// for the bench command's "allocations per frame" (the steady state must be
// 0). The counting operators are in alloc_counter.cpp and replace the
// standard ones in any binary that calls heap_allocations(); allocations
// inside the GL driver (C malloc) are not seen.
#pragma once

#include <cstdint>

namespace lightlab {

std::uint64_t heap_allocations();

}  // namespace lightlab
