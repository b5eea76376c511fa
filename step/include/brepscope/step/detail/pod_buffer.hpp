#pragma once

// A growable array of trivially copyable values: appends are a bounds check and a store,
// bulk appends a memcpy. Small buffers live on malloc; from 32 MB on they are mapped
// directly with transparent huge pages requested and grow by mremap, because for a big file
// first-touch page faults on 4 KB pages would otherwise cost more than the parsing.

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

namespace brepscope::step::detail {

/// Storage for PodBuffer: (re)allocates `new_bytes` keeping the first `keep_bytes` of `old`;
/// `mapped` says whether the block is an mmap (in and out). Throws std::bad_alloc.
void* pod_reallocate(void* old, std::size_t old_bytes, std::size_t keep_bytes,
                     std::size_t new_bytes, bool& mapped);
void pod_free(void* p, std::size_t bytes, bool mapped) noexcept;

template <class T>
class PodBuffer {
    static_assert(std::is_trivially_copyable_v<T>);

  public:
    PodBuffer() = default;
    PodBuffer(const PodBuffer&) = delete;
    PodBuffer& operator=(const PodBuffer&) = delete;
    PodBuffer(PodBuffer&& o) noexcept
        : data_(std::exchange(o.data_, nullptr)),
          size_(std::exchange(o.size_, 0)),
          capacity_(std::exchange(o.capacity_, 0)),
          mapped_(std::exchange(o.mapped_, false)) {}
    PodBuffer& operator=(PodBuffer&& o) noexcept {
        if (this != &o) {
            pod_free(data_, capacity_ * sizeof(T), mapped_);
            data_ = std::exchange(o.data_, nullptr);
            size_ = std::exchange(o.size_, 0);
            capacity_ = std::exchange(o.capacity_, 0);
            mapped_ = std::exchange(o.mapped_, false);
        }
        return *this;
    }
    ~PodBuffer() { pod_free(data_, capacity_ * sizeof(T), mapped_); }

    T* data() { return data_; }
    const T* data() const { return data_; }
    std::size_t size() const { return size_; }
    std::size_t capacity() const { return capacity_; }
    bool empty() const { return size_ == 0; }
    T& operator[](std::size_t i) { return data_[i]; }
    const T& operator[](std::size_t i) const { return data_[i]; }
    T& back() { return data_[size_ - 1]; }
    T* begin() { return data_; }
    T* end() { return data_ + size_; }
    const T* begin() const { return data_; }
    const T* end() const { return data_ + size_; }

    void reserve(std::size_t n) {
        if (n > capacity_)
            reallocate(n);
    }
    void clear() { size_ = 0; }
    /// Shrinks only (rollback); growing would leave values unset.
    void truncate(std::size_t n) {
        if (n < size_)
            size_ = n;
    }
    void push_back(const T& v) {
        if (size_ == capacity_)
            grow(1);
        data_[size_++] = v;
    }
    void pop_back() { --size_; }
    void append(const T* p, std::size_t n) {
        if (capacity_ - size_ < n)
            grow(n);
        if (n <= 8) {  // the usual case: a call to memcpy would cost more than the copy
            for (std::size_t i = 0; i < n; ++i)
                data_[size_ + i] = p[i];
        } else {
            std::memcpy(data_ + size_, p, n * sizeof(T));
        }
        size_ += n;
    }
    void assign(std::size_t n, const T& v) {
        size_ = 0;
        reserve(n);
        for (std::size_t i = 0; i < n; ++i)
            data_[i] = v;
        size_ = n;
    }

  private:
    void grow(std::size_t extra) {
        std::size_t want = capacity_ < 16 ? 16 : capacity_ * 2;
        if (want - size_ < extra)
            want = size_ + extra;
        reallocate(want);
    }
    void reallocate(std::size_t n) {
        if (n > static_cast<std::size_t>(-1) / sizeof(T))
            throw std::bad_alloc();
        data_ = static_cast<T*>(pod_reallocate(data_, capacity_ * sizeof(T), size_ * sizeof(T),
                                               n * sizeof(T), mapped_));
        capacity_ = n;
    }

    T* data_ = nullptr;
    std::size_t size_ = 0;
    std::size_t capacity_ = 0;
    bool mapped_ = false;
};

}  // namespace brepscope::step::detail
