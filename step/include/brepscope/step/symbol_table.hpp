#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace brepscope::step {

/// An interned upper-case name: an entity type (`CARTESIAN_POINT`), a typed parameter's type
/// (`LENGTH_MEASURE`) or an enumeration value (`T`, `MILLI`). Comparing symbols of one table
/// is comparing names.
struct Symbol {
    std::uint32_t index = 0;
    friend bool operator==(Symbol, Symbol) = default;
    friend auto operator<=>(Symbol, Symbol) = default;
};

/// Names interned in first-seen order (so symbol numbers are deterministic), with O(1) lookup.
class SymbolTable {
  public:
    SymbolTable();

    /// The symbol of `name`, adding it if new; `hash` must be SymbolTable::hash(name).
    Symbol intern(std::string_view name, std::uint64_t hash);
    Symbol intern(std::string_view name) { return intern(name, hash(name)); }

    std::optional<Symbol> find(std::string_view name) const;
    std::string_view name(Symbol s) const {
        const Span sp = spans_[s.index];
        return {chars_.data() + sp.offset, sp.length};
    }
    std::size_t size() const { return spans_.size(); }
    std::size_t memory_bytes() const;

    /// The hash used by intern; exposed so a lexer can compute it while it scans.
    static constexpr std::uint64_t hash_seed = 0x9E3779B97F4A7C15ULL;
    static constexpr std::uint64_t hash_step(std::uint64_t h, unsigned char c) {
        return (h ^ c) * 0x100000001B3ULL;
    }
    static std::uint64_t hash(std::string_view name) {
        std::uint64_t h = hash_seed;
        for (char c : name)
            h = hash_step(h, static_cast<unsigned char>(c));
        return h;
    }

  private:
    struct Span {
        std::uint32_t offset;
        std::uint32_t length;
    };
    void grow();

    std::vector<char> chars_;
    std::vector<Span> spans_;
    std::vector<std::uint64_t> hashes_;
    std::vector<std::uint32_t> buckets_;  // symbol index + 1, 0 = empty; power-of-two size
};

}  // namespace brepscope::step
