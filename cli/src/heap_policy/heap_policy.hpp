#pragma once
/// \file heap_policy.hpp
/// The heap policy of isopeel's programs (the CLI, the benches): large inputs build and free
/// arrays of tens of megabytes one after another (the Delaunay triangulation's cells, the
/// simplex lists, the complex, the topology pass).

namespace isopeel {

/// Process-wide, with glibc (a no-op elsewhere): serve allocations up to 32 MiB (glibc's
/// largest M_MMAP_THRESHOLD) from the heap and keep up to 1 GiB of freed heap memory instead
/// of returning it to the system. By default glibc maps each allocation above a threshold
/// (128 KiB, raised as such blocks are freed) with its own mmap and unmaps it when freed, so
/// the next array of that size takes its page faults again (measurements: docs/performance.md,
/// "Heap policy").
///
/// Call it once, first thing in main(), before any large allocation; libraries never call
/// it. Returns whether glibc accepted both settings.
bool use_large_array_allocator_policy() noexcept;

}  // namespace isopeel
