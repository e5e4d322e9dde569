#pragma once
// The allocation tests (docs/style.md#no-allocation-in-a-step) link counting_allocator.cpp, which
// replaces every global operator new and delete of the test program with a counting one.

namespace usv::test {

/// Calls of any operator new so far, in this process.
long allocation_count();

}  // namespace usv::test
