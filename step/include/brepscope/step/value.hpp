#pragma once

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "brepscope/step/detail/table_storage.hpp"
#include "brepscope/step/detail/tape.hpp"

namespace brepscope::step {

/// Index of an entity in its EntityTable (file order), as opposed to its `#id`.
using EntityIndex = std::uint32_t;

class Entity;
class List;

/// The kinds of Part 21 parameter values.
enum class ValueKind : std::uint8_t {
    integer,      // 42
    real,         // 1.5, 1., -2.5E-3
    string,       // 'text', decoded to UTF-8
    enumeration,  // .T., .MILLI.
    binary,       // "0F3A": the hex digits as written
    reference,    // #123
    omitted,      // $
    derived,      // *
    list,         // (a, b, ...)
    typed,        // LENGTH_MEASURE(2.5)
};

std::string_view to_string(ValueKind kind);

/// Thrown by the `as_*` accessors when a value is not of the requested kind: a data error in
/// the file (an importer expecting a real found a reference), named precisely.
class ValueKindError : public std::runtime_error {
  public:
    ValueKindError(ValueKind expected, ValueKind actual);
    ValueKind expected;
    ValueKind actual;
};

/// EXPRESS LOGICAL / BOOLEAN, from `.T.`/`.TRUE.`, `.F.`/`.FALSE.`, `.U.`/`.UNKNOWN.`.
enum class Logical : std::uint8_t { false_value, true_value, unknown };

/// One parameter value: a view (two words) into an EntityTable, valid while the table lives.
class Value {
  public:
    Value(const detail::TableStorage* storage, std::uint64_t word) : st_(storage), w_(word) {}

    ValueKind kind() const {
        using detail::Tag;
        switch (detail::tag_of(w_)) {
            case Tag::real:
                return ValueKind::real;
            case Tag::integer:
            case Tag::wide_integer:
                return ValueKind::integer;
            case Tag::string:
                return ValueKind::string;
            case Tag::enumeration:
                return ValueKind::enumeration;
            case Tag::binary:
                return ValueKind::binary;
            case Tag::reference:
            case Tag::wide_reference:
            case Tag::entity:
                return ValueKind::reference;
            case Tag::omitted:
                return ValueKind::omitted;
            case Tag::derived:
                return ValueKind::derived;
            case Tag::list:
                return ValueKind::list;
            case Tag::typed:
                return ValueKind::typed;
        }
        return ValueKind::omitted;
    }
    bool is(ValueKind k) const { return kind() == k; }
    bool is_integer() const { return is(ValueKind::integer); }
    bool is_real() const { return detail::tag_of(w_) == detail::Tag::real; }
    bool is_number() const { return is_real() || is_integer(); }
    bool is_string() const { return is(ValueKind::string); }
    bool is_enumeration() const { return is(ValueKind::enumeration); }
    bool is_binary() const { return is(ValueKind::binary); }
    bool is_reference() const { return is(ValueKind::reference); }
    bool is_omitted() const { return is(ValueKind::omitted); }
    bool is_derived() const { return is(ValueKind::derived); }
    bool is_list() const { return is(ValueKind::list); }
    bool is_typed() const { return is(ValueKind::typed); }

    std::int64_t as_integer() const {
        using detail::Tag;
        const Tag t = detail::tag_of(w_);
        if (t == Tag::integer)
            return detail::inline_integer(w_);
        if (t == Tag::wide_integer)
            return st_->wide[detail::payload_of(w_)];
        throw ValueKindError(ValueKind::integer, kind());
    }
    double as_real() const {
        if (!is_real())
            throw ValueKindError(ValueKind::real, kind());
        return detail::word_real(w_);
    }
    /// A real, or an integer converted to double (EXPRESS NUMBER).
    double as_number() const {
        if (is_real())
            return detail::word_real(w_);
        if (is_integer())
            return static_cast<double>(as_integer());
        throw ValueKindError(ValueKind::real, kind());
    }
    /// The decoded UTF-8 text.
    std::string_view as_string() const {
        if (detail::tag_of(w_) != detail::Tag::string)
            throw ValueKindError(ValueKind::string, kind());
        return arena_text();
    }
    /// The hex digits between the quotes, as written (first digit: unused bits).
    std::string_view as_binary() const {
        if (detail::tag_of(w_) != detail::Tag::binary)
            throw ValueKindError(ValueKind::binary, kind());
        return arena_text();
    }
    Symbol enumeration_symbol() const {
        if (detail::tag_of(w_) != detail::Tag::enumeration)
            throw ValueKindError(ValueKind::enumeration, kind());
        return Symbol{static_cast<std::uint32_t>(detail::payload_of(w_))};
    }
    /// The enumeration's name without dots (`MILLI` for `.MILLI.`).
    std::string_view as_enumeration() const { return st_->symbols.name(enumeration_symbol()); }
    /// `.T.`, `.F.`, `.U.` and their long forms; nullopt for any other enumeration.
    std::optional<Logical> as_logical() const;

    /// The `#id` a reference names, whether or not that entity exists.
    EntityId reference_id() const {
        using detail::Tag;
        const Tag t = detail::tag_of(w_);
        if (t == Tag::entity)
            return st_->entities[detail::payload_of(w_)].id;
        if (t == Tag::reference)
            return detail::payload_of(w_);
        if (t == Tag::wide_reference)
            return static_cast<EntityId>(st_->wide[detail::payload_of(w_)]);
        throw ValueKindError(ValueKind::reference, kind());
    }
    /// The referenced entity's index, or nullopt for a dangling reference.
    std::optional<EntityIndex> referenced_index() const {
        if (detail::tag_of(w_) == detail::Tag::entity)
            return static_cast<EntityIndex>(detail::payload_of(w_));
        if (!is_reference())
            throw ValueKindError(ValueKind::reference, kind());
        return std::nullopt;
    }
    /// The referenced entity; nullopt for a dangling reference. Defined in entity.hpp.
    std::optional<Entity> referenced_entity() const;

    inline List as_list() const;

    Symbol typed_symbol() const {
        return Symbol{static_cast<std::uint32_t>(st_->tape[typed_block()])};
    }
    /// `LENGTH_MEASURE` for `LENGTH_MEASURE(2.5)`.
    std::string_view typed_name() const { return st_->symbols.name(typed_symbol()); }
    /// `2.5` for `LENGTH_MEASURE(2.5)`.
    Value typed_value() const { return Value(st_, st_->tape[typed_block() + 1]); }

    /// The tape word; equal words of one table are equal values (strings aside).
    std::uint64_t raw() const { return w_; }

  private:
    std::uint64_t typed_block() const {
        if (detail::tag_of(w_) != detail::Tag::typed)
            throw ValueKindError(ValueKind::typed, kind());
        return detail::payload_of(w_);
    }
    std::string_view arena_text() const {
        const unsigned char* p = st_->arena.data() + detail::payload_of(w_);
        std::uint64_t n = 0;
        for (int shift = 0;; shift += 7) {  // LEB128 length
            const unsigned char b = *p++;
            n |= std::uint64_t{b & 0x7Fu} << shift;
            if ((b & 0x80u) == 0)
                break;
        }
        return {reinterpret_cast<const char*>(p), static_cast<std::size_t>(n)};
    }

    const detail::TableStorage* st_;
    std::uint64_t w_;
};

/// A parameter list (an entity's parameters or a nested aggregate); O(1) random access.
class List {
  public:
    List() = default;
    List(const detail::TableStorage* storage, const std::uint64_t* words, std::size_t size)
        : st_(storage), words_(words), size_(size) {}

    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    Value operator[](std::size_t i) const { return Value(st_, words_[i]); }
    /// Bounds-checked access; throws std::out_of_range naming the index and the size.
    Value at(std::size_t i) const;

    class iterator {
      public:
        using iterator_category = std::forward_iterator_tag;
        using value_type = Value;
        using difference_type = std::ptrdiff_t;
        using pointer = void;
        using reference = Value;
        iterator() = default;
        iterator(const detail::TableStorage* st, const std::uint64_t* p) : st_(st), p_(p) {}
        Value operator*() const { return Value(st_, *p_); }
        iterator& operator++() {
            ++p_;
            return *this;
        }
        iterator operator++(int) {
            iterator t = *this;
            ++p_;
            return t;
        }
        friend bool operator==(const iterator& a, const iterator& b) { return a.p_ == b.p_; }

      private:
        const detail::TableStorage* st_ = nullptr;
        const std::uint64_t* p_ = nullptr;
    };
    iterator begin() const { return {st_, words_}; }
    iterator end() const { return {st_, words_ + size_}; }

  private:
    const detail::TableStorage* st_ = nullptr;
    const std::uint64_t* words_ = nullptr;
    std::size_t size_ = 0;
};

inline List Value::as_list() const {
    if (detail::tag_of(w_) != detail::Tag::list)
        throw ValueKindError(ValueKind::list, kind());
    const std::uint64_t* block = st_->tape.data() + detail::payload_of(w_);
    return List(st_, block + 1, static_cast<std::size_t>(block[0]));
}

}  // namespace brepscope::step
