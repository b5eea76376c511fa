#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace brepscope::step::detail {

/// Entity id -> entity index in O(1): a direct array when ids are dense (the usual 1..N), an
/// open-addressing hash otherwise, so `#1 ... #9000000000000` costs no more than two entities.
class IdIndex {
  public:
    static constexpr std::uint32_t npos = std::numeric_limits<std::uint32_t>::max();

    /// Prepares for `count` ids no larger than `max_id`.
    void reset(std::uint64_t max_id, std::size_t count);
    /// Adds `id -> index`; returns the index already stored when `id` is a duplicate, else npos.
    std::uint32_t insert(std::uint64_t id, std::uint32_t index);

    std::uint32_t find(std::uint64_t id) const {
        if (dense_mode_)
            return id < dense_.size() ? dense_[id] : npos;
        if (keys_.empty())
            return npos;
        const std::size_t mask = keys_.size() - 1;
        for (std::size_t i = mix(id) & mask;; i = (i + 1) & mask) {
            if (values_[i] == npos)
                return npos;
            if (keys_[i] == id)
                return values_[i];
        }
    }
    std::size_t memory_bytes() const {
        return dense_.capacity() * 4 + keys_.capacity() * 8 + values_.capacity() * 4;
    }

  private:
    static std::uint64_t mix(std::uint64_t x) {
        x ^= x >> 33;
        x *= 0xFF51AFD7ED558CCDULL;
        x ^= x >> 33;
        return x;
    }
    bool dense_mode_ = true;
    std::vector<std::uint32_t> dense_;
    std::vector<std::uint64_t> keys_;
    std::vector<std::uint32_t> values_;
};

}  // namespace brepscope::step::detail
