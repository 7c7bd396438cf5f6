#pragma once
// Lets the allocator's heaps be backed by transparent huge pages (Linux with glibc; elsewhere,
// and under a sanitizer, a no-op). First-touched memory is the largest cost of reading big
// files here: a 4 KiB page fault costs microseconds, and one 2 MiB page replaces 512 of them
// (`motbench eval` of AB3DMOT's KITTI val output: 2,000-2,100 -> 750-1,160 page faults; 14-19 %
// less time on one machine, within the noise on another, 2 +- 16 %).

namespace motbench::cli {

// Call once at the start of main: heaps grow in 32 MiB steps, blocks up to 16 MiB come from
// them, and huge pages are advised on the main thread's heap and on the heap of each oneTBB
// worker thread as it joins the main thread's arena. Memory contents and results are unchanged.
void use_huge_pages_for_heap();

}  // namespace motbench::cli
