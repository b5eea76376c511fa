#pragma once

#include "brepscope/step/entity_table.hpp"

namespace brepscope::step::detail {

/// The library's own access to an EntityTable's arrays (reader, writer, cycle finder).
struct TableAccess {
    static TableStorage& storage(EntityTable& t) { return *t.st_; }
    static const TableStorage& storage(const EntityTable& t) { return *t.st_; }
};

}  // namespace brepscope::step::detail
