#include "brepscope/step/reader.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

#include "brepscope/step/mapped_file.hpp"
#include "header_extraction.hpp"
#include "line_counter.hpp"
#include "parser.hpp"
#include "table_access.hpp"

namespace brepscope::step {

namespace {

std::uint32_t saturate32(std::uint64_t v) {
    return static_cast<std::uint32_t>(std::min<std::uint64_t>(v, UINT32_MAX));
}

std::string entity_label(const detail::TableStorage& st, const detail::EntitySlot& e) {
    std::string s = "#" + std::to_string(e.id);
    if (e.partials != 0) {
        s += ' ';
        s += st.symbols.name(e.type);
    }
    return s;
}

// Builds the id index (reporting duplicates), then turns every reference on the tape into
// an entity index (reporting dangling ones). One linear pass over the tape: each entity's
// words are the contiguous range [tape_begin, next entity's tape_begin).
void index_and_resolve(detail::TableStorage& st, detail::DiagnosticSink& sink) {
    using detail::Tag;
    auto& entities = st.entities;
    EntityId max_id = 0;
    for (const auto& e : entities)
        max_id = std::max(max_id, e.id);
    st.ids.reset(max_id, entities.size());
    for (std::uint32_t i = 0; i < entities.size(); ++i) {
        const std::uint32_t first = st.ids.insert(entities[i].id, i);
        if (first != detail::IdIndex::npos) {
            const auto& e = entities[i];
            if (!sink.accepting()) {
                sink.count_suppressed(Severity::error);
                continue;
            }
            sink.add(DiagnosticKind::duplicate_id, Severity::error, e.source_offset, e.id,
                     "duplicate entity id #" + std::to_string(e.id) + "; references use the " +
                         "first definition, " + entity_label(st, entities[first]));
        }
    }
    auto& tape = st.tape;
    std::vector<EntityId> reported;  // dangling ids already reported for this entity
    for (std::size_t k = 0; k < entities.size(); ++k) {
        const std::uint64_t begin = entities[k].tape_begin;
        const std::uint64_t end =
            k + 1 < entities.size() ? entities[k + 1].tape_begin : tape.size();
        reported.clear();
        for (std::uint64_t t = begin; t < end; ++t) {
            const std::uint64_t w = tape[t];
            const Tag tag = detail::tag_of(w);
            if (tag != Tag::reference && tag != Tag::wide_reference)
                continue;
            const EntityId id = tag == Tag::reference
                                    ? detail::payload_of(w)
                                    : static_cast<EntityId>(st.wide[detail::payload_of(w)]);
            const std::uint32_t target = st.ids.find(id);
            if (target != detail::IdIndex::npos) {
                tape[t] = detail::box(Tag::entity, target);
                continue;
            }
            if (std::find(reported.begin(), reported.end(), id) != reported.end())
                continue;  // once per entity and id
            reported.push_back(id);
            const auto& e = entities[k];
            if (!sink.accepting()) {
                sink.count_suppressed(Severity::error);
                continue;
            }
            sink.add(DiagnosticKind::dangling_reference, Severity::error, e.source_offset, e.id,
                     entity_label(st, e) + " refers to #" + std::to_string(id) +
                         ", which is not defined");
        }
    }
}

}  // namespace

std::size_t ReadResult::error_count() const {
    return static_cast<std::size_t>(
        std::count_if(diagnostics.begin(), diagnostics.end(),
                      [](const Diagnostic& d) { return d.severity == Severity::error; }));
}

void ReadResult::throw_if_errors() const {
    if (error_count() != 0)
        throw ReadError(diagnostics);
}

namespace {
std::string summarize(const std::vector<Diagnostic>& ds) {
    std::size_t errors = 0;
    const Diagnostic* first = nullptr;
    for (const Diagnostic& d : ds) {
        if (d.severity != Severity::error)
            continue;
        if (!first)
            first = &d;
        ++errors;
    }
    if (!first)
        return "STEP read failed";
    std::string s = to_string(*first);
    if (errors > 1)
        s += " (and " + std::to_string(errors - 1) + " more errors)";
    return s;
}
}  // namespace

ReadError::ReadError(std::vector<Diagnostic> ds)
    : std::runtime_error(summarize(ds)), diagnostics(std::move(ds)) {}

ReadResult read_part21(std::string_view bytes, std::string_view file_name,
                       const ReadOptions& options) {
    ReadResult r;
    r.bytes = bytes.size();
    detail::TableStorage& st = detail::TableAccess::storage(r.entities);
    detail::DiagnosticSink sink(options.max_diagnostics);
    detail::ParseSummary summary;
    detail::parse_exchange_structure(bytes, options, st, summary, sink);
    r.header = detail::extract_header(st, summary, sink);
    index_and_resolve(st, sink);

    {
        detail::LineCounter lines(bytes);
        for (auto& e : st.entities)
            e.line = saturate32(lines.line_at(e.source_offset));
    }

    // Locate diagnostics in one sweep in offset order; report them in the order found.
    auto& raw = sink.list();
    std::vector<std::size_t> order(raw.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return raw[a].offset < raw[b].offset; });
    r.diagnostics.resize(raw.size());
    detail::LineCounter lines(bytes);
    for (std::size_t i : order) {
        Diagnostic& d = r.diagnostics[i];
        d.kind = raw[i].kind;
        d.severity = raw[i].severity;
        d.message = std::move(raw[i].message);
        d.file = std::string(file_name);
        d.offset = raw[i].offset;
        d.line = lines.line_at(raw[i].offset);
        d.column = lines.column_of(std::min<std::uint64_t>(raw[i].offset, bytes.size()));
        d.entity = raw[i].entity;
    }
    r.suppressed_diagnostics = sink.suppressed();
    if (sink.suppressed() != 0) {
        Diagnostic d;
        d.kind = DiagnosticKind::too_many_diagnostics;
        d.severity = Severity::error;
        d.file = std::string(file_name);
        d.message = std::to_string(sink.suppressed()) +
                    " further diagnostics were not kept (limit " +
                    std::to_string(options.max_diagnostics) + ")";
        r.diagnostics.push_back(std::move(d));
    }
    return r;
}

ReadResult read_file(const std::filesystem::path& path, const ReadOptions& options) {
    const MappedFile file(path);
    return read_file(file, path, options);
}

ReadResult read_file(const MappedFile& file, const std::filesystem::path& path,
                     const ReadOptions& options) {
    if (!file.ok()) {
        ReadResult r;
        Diagnostic d;
        d.kind = DiagnosticKind::io_error;
        d.severity = Severity::error;
        d.file = path.string();
        d.message = file.error();
        r.diagnostics.push_back(std::move(d));
        return r;
    }
    return read_part21(file.bytes(), path.string(), options);
}

}  // namespace brepscope::step
