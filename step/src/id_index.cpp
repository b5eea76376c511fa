#include "brepscope/step/detail/id_index.hpp"

#include <bit>

namespace brepscope::step::detail {

void IdIndex::reset(std::uint64_t max_id, std::size_t count) {
    dense_.clear();
    keys_.clear();
    values_.clear();
    // Dense when the array would be at most a few times the entity count: typical files
    // number 1..N, sometimes with gaps.
    dense_mode_ = max_id <= 4 * static_cast<std::uint64_t>(count) + 1024;
    if (dense_mode_) {
        dense_.assign(max_id + 1, npos);
    } else {
        const std::size_t capacity = std::bit_ceil(2 * count + 2);
        keys_.assign(capacity, 0);
        values_.assign(capacity, npos);
    }
}

std::uint32_t IdIndex::insert(std::uint64_t id, std::uint32_t index) {
    if (dense_mode_) {
        std::uint32_t& slot = dense_[id];
        if (slot != npos)
            return slot;
        slot = index;
        return npos;
    }
    const std::size_t mask = keys_.size() - 1;
    for (std::size_t i = mix(id) & mask;; i = (i + 1) & mask) {
        if (values_[i] == npos) {
            keys_[i] = id;
            values_[i] = index;
            return npos;
        }
        if (keys_[i] == id)
            return values_[i];
    }
}

}  // namespace brepscope::step::detail
