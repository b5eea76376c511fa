#pragma once

// Stage two of parsing: the tape builder. Reads a parameter list, nested lists and typed
// parameters included, onto the tape (brepscope/step/detail/tape.hpp) with an explicit
// stack; a list that fails is rolled back, so the tape holds whole instances only.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "values.hpp"

namespace brepscope::step::detail {

class TapeBuilder : public ValueReader {
  public:
    using ValueReader::ValueReader;

  protected:
    struct Frame {
        std::size_t start;     // first scratch slot of this list's elements
        std::uint32_t symbol;  // typed parameter's type
        bool typed;
    };

    // ---------------------------------------------------------------- parameter lists

    bool push_frame(const char* at, bool typed, std::uint32_t symbol);

    // Closes the innermost list or typed parameter. Returns true when that was the
    // outermost list, whose word is then in `out`; else its word joins the enclosing list.
    bool close_frame(std::uint64_t& out);

    // Parses the list at p_ (which is '(') with an explicit stack, so nesting depth costs
    // heap, not call stack. On failure the caller rolls the tape back.
    bool parse_list(std::uint64_t& out);

    // "parameter 3 of #12 ADVANCED_FACE" or "element 2 of parameter 3 of ...".
    std::string position(bool after) const override;

    // The tape's, arena's and wide words' sizes, to roll a failed instance back to.
    struct Marks {
        std::size_t tape, arena, wide;
    };
    Marks marks() const { return {st_.tape.size(), st_.arena.size(), st_.wide.size()}; }
    void rollback(const Marks& m) {
        st_.tape.truncate(m.tape);
        st_.arena.truncate(m.arena);
        st_.wide.truncate(m.wide);
    }

    std::vector<Frame> frames_;
};

}  // namespace brepscope::step::detail
