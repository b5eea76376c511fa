#pragma once

// The arrays behind an EntityTable; views (Value, List, Entity) point into them.

#include <cstdint>
#include <vector>

#include "brepscope/step/detail/id_index.hpp"
#include "brepscope/step/detail/pod_buffer.hpp"
#include "brepscope/step/diagnostic.hpp"
#include "brepscope/step/symbol_table.hpp"

namespace brepscope::step::detail {

enum EntityFlags : std::uint32_t {
    entity_complex = 1,    // written `#id=(A(...)B(...));`
    entity_malformed = 2,  // had a syntax error; parameters were dropped
};

struct EntitySlot {
    EntityId id = 0;
    std::uint64_t source_offset = 0;  // byte offset of the `#`
    std::uint64_t tape_begin = 0;     // this entity's words are [tape_begin, next's tape_begin)
    std::uint64_t block = 0;          // simple: its list word; complex: offset of complex block
    Symbol type{};                    // simple: the type; complex: the first partial's type
    std::uint32_t line = 0;
    std::uint32_t partials = 0;  // 1 for simple instances; 0 when malformed before a type name
    std::uint32_t flags = 0;
};

struct TableStorage {
    PodBuffer<std::uint64_t> tape;   // tape[0] == 0: the shared empty list block
    PodBuffer<unsigned char> arena;  // arena[0] == 0: the shared empty string
    PodBuffer<std::int64_t> wide;
    SymbolTable symbols;
    PodBuffer<EntitySlot> entities;  // in file order
    IdIndex ids;
};

}  // namespace brepscope::step::detail
