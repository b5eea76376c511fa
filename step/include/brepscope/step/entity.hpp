#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "brepscope/step/value.hpp"

namespace brepscope::step {

/// One partial instance: the whole of a simple instance `#1=A(...)`, or one `B(...)` of a
/// complex instance `#2=(A(...)B(...))`.
struct Partial {
    Symbol type;
    std::string_view type_name;
    List parameters;
};

/// An entity instance of an EntityTable: a view, valid while the table lives.
class Entity {
  public:
    Entity(const detail::TableStorage* storage, EntityIndex index) : st_(storage), i_(index) {}

    EntityIndex index() const { return i_; }
    EntityId id() const { return slot().id; }
    /// 1-based line of its `#`.
    std::uint32_t line() const { return slot().line; }
    std::uint64_t source_offset() const { return slot().source_offset; }

    /// The type of a simple instance; the first partial's type for a complex one; empty when
    /// the entity was malformed before its type name.
    std::string_view type() const {
        return slot().partials == 0 ? std::string_view{} : st_->symbols.name(slot().type);
    }
    Symbol type_symbol() const { return slot().type; }
    bool is_complex() const { return (slot().flags & detail::entity_complex) != 0; }
    /// Had a syntax error (reported as a diagnostic); its parameters were dropped but its id
    /// and, if read, its type are kept so references to it still resolve.
    bool is_malformed() const { return (slot().flags & detail::entity_malformed) != 0; }

    /// A simple instance's parameters; empty for complex instances (use partial()).
    List parameters() const {
        if (is_complex())
            return {};
        const std::uint64_t* block = st_->tape.data() + detail::payload_of(slot().block);
        return List(st_, block + 1, static_cast<std::size_t>(block[0]));
    }
    Value parameter(std::size_t i) const { return parameters().at(i); }

    std::size_t partial_count() const { return slot().partials; }
    Partial partial(std::size_t i) const;
    std::optional<Partial> find_partial(Symbol type) const;
    std::optional<Partial> find_partial(std::string_view type) const;

  private:
    const detail::EntitySlot& slot() const { return st_->entities[i_]; }
    const detail::TableStorage* st_;
    EntityIndex i_;
};

inline std::optional<Entity> Value::referenced_entity() const {
    if (auto i = referenced_index())
        return Entity(st_, *i);
    return std::nullopt;
}

}  // namespace brepscope::step
