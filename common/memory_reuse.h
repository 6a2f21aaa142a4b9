// keep_freed_memory(): glibc returns a freed block of more than 128 KB to the
// system (one mmap per large block, the heap's top trimmed), so the next image
// of that size faults in and zeroes fresh pages. The metrics allocate
// image-sized planes by the dozen per row: on the development VM the faults
// took a fifth of AO scoring and half of shaded scoring. Call it first in
// main(); peak memory does not grow, freed blocks are reused instead.
#pragma once

namespace ssao {

void keep_freed_memory();

} // namespace ssao
