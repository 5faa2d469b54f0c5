#pragma once
// Freed memory kept for reuse. By default glibc gives large freed blocks back to the system at
// once, and the next snapshot's arrays of the same size are paid for again page by page when
// first written (page faults: half of a million-contact sweep on a virtual machine,
// bench/RESULTS-analysis.md). Programs that analyse snapshot after snapshot call this once at
// start: blocks up to the allocator's largest mmap threshold (32 MiB) then come from the heap,
// and the heap is not trimmed. Peak memory is unchanged; the memory is just not returned early.
namespace gouge {

void keep_freed_memory_for_reuse();

// Asks for transparent huge pages in the main heap as it stands (since the call above): its
// pages not yet written are then paid one fault per 2 MiB instead of per 4 KiB. Called before
// each snapshot; a no-op without keep_freed_memory_for_reuse.
void advise_huge_pages_in_heap();

}  // namespace gouge
