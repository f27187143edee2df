// The memory a command may commit to one input (docs/reliability.md, "Limits"): every
// loader and the renderer compute what an allocation would take and check it here first, so
// that a file that claims gigabytes is refused with a message (exit 2) instead of being met
// by the kernel's OOM killer or a std::bad_alloc.
//
// Implements: the limit (`--max-memory`, default defaultMemoryLimit()), `require` (would this
// fit?) and `charge` (it fits, and it stays: loaded buffers, meshes, textures), overflow-free
// byte arithmetic, and the message naming what needed the memory and the flag that raises it.
// Does not implement: measuring what is really allocated (the figures are what the data
// structures take, computed from their element sizes; docs/reliability.md says how close
// they come), or releasing charges (a command loads once, renders, and exits).
#pragma once

#include <cstdint>
#include <string>

namespace rasterpipe {

// a · b, or UINT64_MAX when that overflows: a size that large fails every check.
std::uint64_t multiplyBytes(std::uint64_t a, std::uint64_t b);
std::uint64_t addBytes(std::uint64_t a, std::uint64_t b);

// "1.50 GiB", "12.0 MiB", "512 bytes".
std::string formatBytes(std::uint64_t bytes);

// Parses a --max-memory value: a number with an optional unit K, M, G, T (powers of 1024,
// an optional "iB" or "B" after it), e.g. "512M", "2GiB", "1.5G", "1073741824". Throws
// InputError naming `option`.
std::uint64_t parseByteSize(const std::string& option, const std::string& text);

// Three quarters of the smallest of: physical memory, the cgroup's memory.max (cgroup v2)
// and the address-space limit (RLIMIT_AS) — the head-room is for what the estimates leave
// out (the program itself, allocator slack, the threads' stacks).
std::uint64_t defaultMemoryLimit();

class MemoryBudget {
public:
    explicit MemoryBudget(std::uint64_t limitBytes) : limit_(limitBytes) {}

    std::uint64_t limit() const { return limit_; }
    std::uint64_t charged() const { return charged_; }

    // Throws InputError(file, place, …) unless `bytes` more fit beside what is charged. `what`
    // says what needs them ("the framebuffer (16384 × 16384 pixels × 4 samples × 20 bytes)").
    void require(std::uint64_t bytes, const std::string& what, const std::string& file, const std::string& place) const;

    // require, then keeps `bytes` charged.
    void charge(std::uint64_t bytes, const std::string& what, const std::string& file, const std::string& place);

private:
    std::uint64_t limit_;
    std::uint64_t charged_ = 0;
};

}  // namespace rasterpipe
