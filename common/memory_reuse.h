// keep_freed_memory(): glibc returns a freed block of more than 128 KB to the
// system (one mmap per large block, the heap's top trimmed), so the next image
// of that size faults in and zeroes fresh pages. The metrics allocate
// image-sized planes by the dozen per row: on the development VM the faults
// took a fifth of AO scoring and over half of shaded scoring. Call it first
// in main(). A process then keeps its high-water mark instead of handing
// memory back (the quick study peaked at 245 MB, the full one at 754 MB).
#pragma once

namespace ssao {

void keep_freed_memory();

} // namespace ssao
