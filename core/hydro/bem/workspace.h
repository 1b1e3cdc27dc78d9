#pragma once
// Memory and BLAS-thread helpers of the per-frequency work of the panel method.
//
// Measured on the project machine (a 2-core VM, perf, 3956 unknowns): first-touch page faults
// of the large per-frequency buffers took ~13 % of the CPU time when every frequency
// allocated its matrices afresh (553 000 minor faults in a two-frequency run), and the 4 KiB
// faults of a VM are slow. Reusing the buffers and backing them with huge pages took the
// 3956-unknown frequency from 3.77 s to 1.95 s wall.

#include <cstddef>

namespace davit::bem {

/// Asks the kernel to back [p, p + bytes) with transparent huge pages (Linux
/// madvise(MADV_HUGEPAGE); the system's THP mode "madvise" honours it). Call on freshly
/// allocated, not yet touched memory. No-op elsewhere or when the call fails: only speed
/// depends on it.
void adviseHugePages(void* p, std::size_t bytes) noexcept;

} // namespace davit::bem

#include <memory>
#include <new>
#include <type_traits>

namespace davit::bem {

/// An uninitialised array of an implicit-lifetime type T, 2 MiB aligned and advised for huge
/// pages; keeps its memory when resized to the same or a smaller size.
template <typename T> class HugeBuffer {
    static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                  "HugeBuffer holds implicit-lifetime types only");

public:
    void resize(std::size_t n)
    {
        if (n <= m_capacity) {
            m_size = n;
            return;
        }
        m_data.reset(static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(kAlign))));
        adviseHugePages(m_data.get(), n * sizeof(T));
        m_capacity = m_size = n;
    }
    std::size_t size() const { return m_size; }
    T& operator[](std::size_t i) { return m_data.get()[i]; }
    const T& operator[](std::size_t i) const { return m_data.get()[i]; }

private:
    static constexpr std::size_t kAlign = std::size_t(2) << 20;
    struct Free {
        void operator()(T* p) const { ::operator delete(p, std::align_val_t(kAlign)); }
    };
    std::unique_ptr<T, Free> m_data;
    std::size_t m_size = 0, m_capacity = 0;
};

} // namespace davit::bem
