// LightLab's entry point: everything is in the commands (app/cli.hpp).
#include "app/cli.hpp"

#include <malloc.h>

int main(int argc, char** argv) {
    // llvmpipe allocates each draw's vertex outputs anew: tens of MB for a
    // 1M-triangle mesh. Above glibc's mmap threshold (at most 32 MiB) each
    // is a fresh mmap, every page of it a page fault, and unmapped again at
    // the end of the draw. Kept in the heap, the next draw reuses the same
    // pages (docs/performance.md: large meshes' frames several times faster).
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    return lightlab::run_cli(argc, argv);
}
