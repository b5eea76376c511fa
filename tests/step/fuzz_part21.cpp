// libFuzzer target over the Part 21 reader. Beyond "no crash, no sanitizer report", it checks
// invariants that would catch silent corruption:
//   - every diagnostic is located inside the input;
//   - every resolved reference points at an entity with that id;
//   - every decoded string is valid UTF-8;
//   - writing the table and reading it back is a fixpoint (write(read(write(x))) == write(x))
//     and adds no syntax errors.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "brepscope/step/part21_writer.hpp"
#include "brepscope/step/reader.hpp"
#include "brepscope/step/reference_cycles.hpp"

using namespace brepscope::step;

namespace {

[[noreturn]] void violated(const char* what) {
    __builtin_printf("invariant violated: %s\n", what);
    std::abort();
}

bool valid_utf8(std::string_view s) {
    std::size_t i = 0;
    while (i < s.size()) {
        const auto b = static_cast<unsigned char>(s[i]);
        std::size_t n = b < 0x80         ? 1
                        : (b >> 5) == 6  ? 2
                        : (b >> 4) == 14 ? 3
                        : (b >> 3) == 30 ? 4
                                         : 0;
        if (n == 0 || i + n > s.size())
            return false;
        for (std::size_t k = 1; k < n; ++k)
            if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80)
                return false;
        i += n;
    }
    return true;
}

void check_value(const Value& v, const EntityTable& t, int depth) {
    switch (v.kind()) {
        case ValueKind::string:
            if (!valid_utf8(v.as_string()))
                violated("string is not UTF-8");
            break;
        case ValueKind::reference:
            if (auto i = v.referenced_index()) {
                if (*i >= t.size())
                    violated("reference index out of range");
                if (t[*i].id() != v.reference_id())
                    violated("reference resolved to another id");
            } else if (t.find(v.reference_id())) {
                violated("dangling reference to an existing id");
            }
            break;
        case ValueKind::list:
            if (depth > 100)
                violated("nesting beyond the limit");
            for (Value e : v.as_list())
                check_value(e, t, depth + 1);
            break;
        case ValueKind::typed:
            check_value(v.typed_value(), t, depth + 1);
            break;
        default:
            break;
    }
}

bool syntax_kind(DiagnosticKind k) {
    return k != DiagnosticKind::dangling_reference && k != DiagnosticKind::duplicate_id &&
           k != DiagnosticKind::header_error && k != DiagnosticKind::too_many_diagnostics;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    ReadOptions options;
    options.max_nesting_depth = 64;
    options.max_diagnostics = 64;
    const ReadResult r = read_part21(input, "fuzz", options);
    for (const Diagnostic& d : r.diagnostics) {
        if (d.kind == DiagnosticKind::too_many_diagnostics)
            continue;
        if (d.offset > size || d.line == 0 || d.column == 0)
            violated("diagnostic outside input");
    }
    for (Entity e : r.entities) {
        for (std::size_t p = 0; p < e.partial_count(); ++p)
            for (Value v : e.partial(p).parameters)
                check_value(v, r.entities, 1);
        if (!r.entities.find(e.id()))
            violated("entity not found by its id");
    }
    (void)find_reference_cycles(r.entities, 8);

    const std::string once = write_part21(r.header, r.entities);
    const ReadResult again = read_part21(once, "rewritten", options);
    for (const Diagnostic& d : again.diagnostics)
        if (syntax_kind(d.kind)) {
            __builtin_printf("%s\n--- rewritten ---\n%s\n", to_string(d).c_str(), once.c_str());
            violated("the writer produced input the reader rejects");
        }
    if (again.entities.size() != r.entities.size())
        violated("rewrite changed the entity count");
    if (write_part21(again.header, again.entities) != once)
        violated("rewrite is not a fixpoint");
    return 0;
}
