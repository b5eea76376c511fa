#include "brepscope/step/symbol_table.hpp"

#include <cstring>
#include <stdexcept>

namespace brepscope::step {

SymbolTable::SymbolTable() : buckets_(64, 0) {}

Symbol SymbolTable::intern(std::string_view name, std::uint64_t h) {
    const std::size_t mask = buckets_.size() - 1;
    for (std::size_t i = h & mask;; i = (i + 1) & mask) {
        const std::uint32_t b = buckets_[i];
        if (b == 0)
            break;
        const std::uint32_t s = b - 1;
        if (hashes_[s] == h && spans_[s].length == name.size() &&
            std::memcmp(chars_.data() + spans_[s].offset, name.data(), name.size()) == 0)
            return Symbol{s};
    }
    if (chars_.size() + name.size() > UINT32_MAX || spans_.size() >= UINT32_MAX / 2)
        throw std::length_error("STEP symbol table is full");
    const auto index = static_cast<std::uint32_t>(spans_.size());
    spans_.push_back(
        {static_cast<std::uint32_t>(chars_.size()), static_cast<std::uint32_t>(name.size())});
    chars_.insert(chars_.end(), name.begin(), name.end());
    hashes_.push_back(h);
    if (2 * spans_.size() > buckets_.size()) {
        grow();
    } else {
        for (std::size_t i = h & mask;; i = (i + 1) & mask) {
            if (buckets_[i] == 0) {
                buckets_[i] = index + 1;
                break;
            }
        }
    }
    return Symbol{index};
}

void SymbolTable::grow() {
    std::vector<std::uint32_t> fresh(buckets_.size() * 2, 0);
    const std::size_t mask = fresh.size() - 1;
    for (std::uint32_t s = 0; s < spans_.size(); ++s) {
        for (std::size_t i = hashes_[s] & mask;; i = (i + 1) & mask) {
            if (fresh[i] == 0) {
                fresh[i] = s + 1;
                break;
            }
        }
    }
    buckets_.swap(fresh);
}

std::optional<Symbol> SymbolTable::find(std::string_view name) const {
    const std::uint64_t h = hash(name);
    const std::size_t mask = buckets_.size() - 1;
    for (std::size_t i = h & mask;; i = (i + 1) & mask) {
        const std::uint32_t b = buckets_[i];
        if (b == 0)
            return std::nullopt;
        const std::uint32_t s = b - 1;
        if (hashes_[s] == h && this->name(Symbol{s}) == name)
            return Symbol{s};
    }
}

std::size_t SymbolTable::memory_bytes() const {
    return chars_.capacity() + spans_.capacity() * sizeof(Span) +
           hashes_.capacity() * sizeof(std::uint64_t) + buckets_.capacity() * sizeof(std::uint32_t);
}

}  // namespace brepscope::step
