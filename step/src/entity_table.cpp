#include "brepscope/step/entity_table.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace brepscope::step {

std::string_view to_string(ValueKind kind) {
    switch (kind) {
        case ValueKind::integer:
            return "integer";
        case ValueKind::real:
            return "real";
        case ValueKind::string:
            return "string";
        case ValueKind::enumeration:
            return "enumeration";
        case ValueKind::binary:
            return "binary";
        case ValueKind::reference:
            return "reference";
        case ValueKind::omitted:
            return "omitted ($)";
        case ValueKind::derived:
            return "derived (*)";
        case ValueKind::list:
            return "list";
        case ValueKind::typed:
            return "typed parameter";
    }
    return "unknown";
}

ValueKindError::ValueKindError(ValueKind e, ValueKind a)
    : std::runtime_error("expected " + std::string(to_string(e)) + ", found " +
                         std::string(to_string(a))),
      expected(e),
      actual(a) {}

std::optional<Logical> Value::as_logical() const {
    const std::string_view n = as_enumeration();
    if (n == "T" || n == "TRUE")
        return Logical::true_value;
    if (n == "F" || n == "FALSE")
        return Logical::false_value;
    if (n == "U" || n == "UNKNOWN")
        return Logical::unknown;
    return std::nullopt;
}

Value List::at(std::size_t i) const {
    if (i >= size_)
        throw std::out_of_range("parameter index " + std::to_string(i) + " out of range (" +
                                std::to_string(size_) + " values)");
    return (*this)[i];
}

Partial Entity::partial(std::size_t i) const {
    const detail::EntitySlot& s = slot();
    if (i >= s.partials)
        throw std::out_of_range("partial " + std::to_string(i) + " out of range (" +
                                std::to_string(s.partials) + " partials)");
    if (!is_complex())
        return Partial{s.type, st_->symbols.name(s.type), parameters()};
    const std::uint64_t* block = st_->tape.data() + s.block;
    const Symbol type{static_cast<std::uint32_t>(block[1 + 2 * i])};
    const std::uint64_t* list = st_->tape.data() + detail::payload_of(block[2 + 2 * i]);
    return Partial{type, st_->symbols.name(type),
                   List(st_, list + 1, static_cast<std::size_t>(list[0]))};
}

std::optional<Partial> Entity::find_partial(Symbol type) const {
    for (std::size_t i = 0; i < partial_count(); ++i) {
        Partial p = partial(i);
        if (p.type == type)
            return p;
    }
    return std::nullopt;
}

std::optional<Partial> Entity::find_partial(std::string_view type) const {
    if (auto s = st_->symbols.find(type))
        return find_partial(*s);
    return std::nullopt;
}

EntityTable::EntityTable() : st_(std::make_unique<detail::TableStorage>()) {
    st_->tape.assign(1, 0);
    st_->arena.assign(1, 0);
}
EntityTable::EntityTable(EntityTable&&) noexcept = default;
EntityTable& EntityTable::operator=(EntityTable&&) noexcept = default;
EntityTable::~EntityTable() = default;

Entity EntityTable::at(EntityIndex i) const {
    if (i >= size())
        throw std::out_of_range("entity index " + std::to_string(i) + " out of range (" +
                                std::to_string(size()) + " entities)");
    return (*this)[i];
}

std::vector<std::pair<std::string, std::size_t>> EntityTable::type_counts() const {
    std::map<std::string, std::size_t> counts;
    for (Entity e : *this) {
        if (e.partial_count() == 0)
            continue;
        if (!e.is_complex()) {
            ++counts[std::string(e.type())];
            continue;
        }
        std::string key = "(";
        for (std::size_t i = 0; i < e.partial_count(); ++i) {
            if (i)
                key += ' ';
            key += e.partial(i).type_name;
        }
        key += ')';
        ++counts[key];
    }
    return {counts.begin(), counts.end()};
}

std::size_t EntityTable::memory_bytes() const {
    return st_->tape.size() * sizeof(std::uint64_t) + st_->arena.size() +
           st_->wide.size() * sizeof(std::int64_t) + st_->symbols.memory_bytes() +
           st_->entities.size() * sizeof(detail::EntitySlot) + st_->ids.memory_bytes();
}

}  // namespace brepscope::step
