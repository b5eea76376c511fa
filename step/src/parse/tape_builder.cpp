#include "tape_builder.hpp"

namespace brepscope::step::detail {

std::string TapeBuilder::position(bool after) const {
    if (frames_.empty())
        return context();
    const std::size_t top_end = frames_.size() > 1 ? frames_[1].start : scratch_.size();
    const std::size_t top = top_end - frames_[0].start;
    if (frames_.size() == 1)
        return "parameter " + std::to_string(after ? top : top + 1) + " of " + context();
    const Frame& f = frames_.back();
    const std::size_t k = scratch_.size() - f.start;
    std::string inner =
        f.typed ? "the value of " + std::string(st_.symbols.name(Symbol{f.symbol})) + "(...)"
                : "element " + std::to_string(after ? k : k + 1);
    return inner + " of parameter " + std::to_string(top + 1) + " of " + context();
}

bool TapeBuilder::push_frame(const char* at, bool typed, std::uint32_t symbol) {
    if (frames_.size() >= opt_.max_nesting_depth) {
        error(DiagnosticKind::nesting_too_deep, at, [&] {
            return "lists nested deeper than " + std::to_string(opt_.max_nesting_depth) +
                   " levels in " + context();
        });
        return false;
    }
    frames_.push_back({scratch_.size(), symbol, typed});
    return true;
}

bool TapeBuilder::close_frame(std::uint64_t& out) {
    const Frame f = frames_.back();
    frames_.pop_back();
    auto& tape = st_.tape;
    std::uint64_t w;
    if (f.typed) {
        const std::uint64_t block = tape.size();
        tape.push_back(f.symbol);
        tape.push_back(scratch_.back());
        scratch_.pop_back();
        w = box(Tag::typed, block);
    } else if (scratch_.size() == f.start) {
        w = box(Tag::list, 0);
    } else {
        const std::uint64_t block = tape.size();
        tape.push_back(scratch_.size() - f.start);
        tape.append(scratch_.data() + f.start, scratch_.size() - f.start);
        scratch_.truncate(f.start);
        w = box(Tag::list, block);
    }
    if (frames_.empty()) {
        out = w;
        return true;
    }
    scratch_.push_back(w);
    return false;
}

bool TapeBuilder::parse_list(std::uint64_t& out) {
    frames_.clear();
    scratch_.clear();
    if (!push_frame(p_, false, 0))
        return false;
    ++p_;
    bool want_value = true;
    for (;;) {
        if (p_ == end_)
            return eof_error();
        if (is(*p_, c_blank)) {
            skip_ws();
            if (p_ == end_)
                return eof_error();
        }
        const char c = *p_;
        if (!want_value) {
            if (c == ',') {
                if (frames_.back().typed) {
                    error(DiagnosticKind::syntax_error, p_,
                          [&] { return "expected ')' after " + position(true) + ", found ','"; });
                    return false;
                }
                ++p_;
                want_value = true;
                continue;
            }
            if (c == ')') {
                ++p_;
                if (close_frame(out))
                    return true;
                continue;
            }
            error(DiagnosticKind::syntax_error, p_, [&] {
                return std::string(frames_.back().typed ? "expected ')'" : "expected ',' or ')'") +
                       " after " + position(true) + ", found " + describe(p_);
            });
            return false;
        }
        switch (c) {
            case '#': {
                const char* at = p_++;
                EntityId id = 0;
                if (!read_id(id, at, false))
                    return false;
                scratch_.push_back(id <= kPayloadMask ? box(Tag::reference, id)
                                                      : wide_word(Tag::wide_reference,
                                                                  static_cast<std::int64_t>(id)));
                break;
            }
            case '\'':
                if (!string_value())
                    return false;
                break;
            case '+':
            case '-':
                if (!number_value())
                    return false;
                break;
            case '.':
                if (!enumeration_value())
                    return false;
                break;
            case '$':
                ++p_;
                scratch_.push_back(box(Tag::omitted, 0));
                break;
            case '*':
                ++p_;
                scratch_.push_back(box(Tag::derived, 0));
                break;
            case '"':
                if (!binary_value())
                    return false;
                break;
            case '(':
                if (!push_frame(p_, false, 0))
                    return false;
                ++p_;
                continue;
            case ')': {
                const Frame& f = frames_.back();
                if (!f.typed && scratch_.size() == f.start) {
                    ++p_;
                    if (close_frame(out))
                        return true;
                    want_value = false;
                    continue;
                }
                error(DiagnosticKind::syntax_error, p_,
                      [&] { return "expected " + position(false) + ", found ')'"; });
                return false;
            }
            default:
                if (is(c, c_digit)) {
                    if (!number_value())
                        return false;
                } else if (is(c, c_keyword_start)) {
                    const char* at = p_;
                    Symbol s;
                    if (!keyword_symbol(s))
                        return false;
                    skip_ws();
                    if (at_end())
                        return eof_error();
                    if (*p_ != '(') {
                        error(DiagnosticKind::syntax_error, p_, [&] {
                            return "expected '(' after the type name '" +
                                   std::string(st_.symbols.name(s)) + "' in " + position(false) +
                                   ", found " + describe(p_);
                        });
                        return false;
                    }
                    if (!push_frame(at, true, s.index))
                        return false;
                    ++p_;
                    continue;
                } else {
                    error(DiagnosticKind::syntax_error, p_, [&] {
                        return "expected " + position(false) + ", found " + describe(p_);
                    });
                    return false;
                }
        }
        want_value = false;
    }
}

}  // namespace brepscope::step::detail
