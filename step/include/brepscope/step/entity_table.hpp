#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "brepscope/step/entity.hpp"

namespace brepscope::step {

namespace detail {
struct TableAccess;
}  // namespace detail

/// The DATA sections of a file: entities in file order, each with its interned type name(s)
/// and its parameters on a shared tape, with O(1) lookup by `#id`. Immutable once read;
/// moving it keeps every Value, List and Entity view valid.
class EntityTable {
  public:
    EntityTable();
    EntityTable(EntityTable&&) noexcept;
    EntityTable& operator=(EntityTable&&) noexcept;
    ~EntityTable();

    std::size_t size() const { return st_->entities.size(); }
    bool empty() const { return size() == 0; }
    Entity operator[](EntityIndex i) const { return Entity(st_.get(), i); }
    /// Bounds-checked; throws std::out_of_range.
    Entity at(EntityIndex i) const;
    /// The entity `#id` (the first one, if the id was duplicated).
    std::optional<Entity> find(EntityId id) const {
        const std::uint32_t i = st_->ids.find(id);
        if (i == detail::IdIndex::npos)
            return std::nullopt;
        return Entity(st_.get(), i);
    }

    class iterator {
      public:
        using iterator_category = std::forward_iterator_tag;
        using value_type = Entity;
        using difference_type = std::ptrdiff_t;
        using pointer = void;
        using reference = Entity;
        iterator() = default;
        iterator(const detail::TableStorage* st, EntityIndex i) : st_(st), i_(i) {}
        Entity operator*() const { return Entity(st_, i_); }
        iterator& operator++() {
            ++i_;
            return *this;
        }
        iterator operator++(int) {
            iterator t = *this;
            ++i_;
            return t;
        }
        friend bool operator==(const iterator& a, const iterator& b) { return a.i_ == b.i_; }

      private:
        const detail::TableStorage* st_ = nullptr;
        EntityIndex i_ = 0;
    };
    iterator begin() const { return {st_.get(), 0}; }
    iterator end() const { return {st_.get(), static_cast<EntityIndex>(size())}; }

    const SymbolTable& symbols() const { return st_->symbols; }
    /// The symbol of an upper-case name, if any entity, typed parameter or enumeration uses it.
    std::optional<Symbol> symbol(std::string_view name) const { return st_->symbols.find(name); }
    std::string_view name(Symbol s) const { return st_->symbols.name(s); }

    /// Instance count per type, sorted by name. A complex instance counts under its partial
    /// types joined as written, in parentheses: `(BOUNDED_CURVE B_SPLINE_CURVE ...)`.
    std::vector<std::pair<std::string, std::size_t>> type_counts() const;

    /// Bytes in use (tape, strings, symbols, entities, id index). Reserved capacity beyond
    /// that is address space that is never touched, so it is not counted.
    std::size_t memory_bytes() const;

  private:
    friend struct detail::TableAccess;
    std::unique_ptr<detail::TableStorage> st_;
};

}  // namespace brepscope::step
