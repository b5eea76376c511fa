#pragma once

#include <span>
#include <string_view>

namespace brepscope::cli {

/// Readies the process heap for a command over the files among `args`: freed blocks are kept
/// for reuse rather than handed back to the system, and about what the command will allocate
/// (kHeapPerInputByte per byte of input) is backed with pages at once. On a virtual machine
/// whose page faults are dear that is a tenth of an analysis. Nothing happens outside glibc.
void reserve_heap(std::span<const std::string_view> args);

}  // namespace brepscope::cli
