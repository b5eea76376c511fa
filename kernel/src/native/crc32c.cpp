#include "brepscope/kernel/native/crc32c.hpp"

#include <array>
#include <cstring>

namespace brepscope::native {

namespace {

constexpr std::uint32_t kPolynomial = 0x82F63B78u;

// Slicing-by-8 tables: table[k][b] is the CRC of byte b followed by k zero bytes.
constexpr std::array<std::array<std::uint32_t, 256>, 8> make_tables() {
    std::array<std::array<std::uint32_t, 256>, 8> t{};
    for (std::uint32_t b = 0; b < 256; ++b) {
        std::uint32_t c = b;
        for (int k = 0; k < 8; ++k) {
            c = (c & 1u) ? (c >> 1) ^ kPolynomial : c >> 1;
        }
        t[0][b] = c;
    }
    for (std::size_t k = 1; k < 8; ++k) {
        for (std::size_t b = 0; b < 256; ++b) {
            t[k][b] = (t[k - 1][b] >> 8) ^ t[0][t[k - 1][b] & 0xFFu];
        }
    }
    return t;
}

constexpr auto kTables = make_tables();

// Feeding n zero bytes to the CRC register is linear over GF(2): a 32x32 bit matrix, here
// as its 32 columns (the image of each single bit).
using Operator = std::array<std::uint32_t, 32>;

constexpr std::uint32_t apply(const Operator& m, std::uint32_t x) {
    std::uint32_t y = 0;
    for (int i = 0; x != 0; ++i, x >>= 1) {
        if (x & 1u) {
            y ^= m[static_cast<std::size_t>(i)];
        }
    }
    return y;
}

constexpr Operator compose(const Operator& a, const Operator& b) {  // a after b
    Operator c{};
    for (std::size_t i = 0; i < 32; ++i) {
        c[i] = apply(a, b[i]);
    }
    return c;
}

// Table form of "feed `bytes` zero bytes", byte by byte of the register: shift[k][b] is the
// register after the zeros when it held b << 8k.
using ShiftTable = std::array<std::array<std::uint32_t, 256>, 4>;

constexpr ShiftTable zeros_shift(std::size_t bytes) {
    Operator one_bit{};  // one zero bit: the reflected register shifts right, folding x^32
    one_bit[0] = kPolynomial;
    for (std::size_t i = 1; i < 32; ++i) {
        one_bit[i] = 1u << (i - 1);
    }
    Operator op = one_bit;  // square up to one byte (8 bits), then to `bytes` (a power of 2)
    for (int i = 0; i < 3; ++i) {
        op = compose(op, op);
    }
    for (std::size_t n = 1; n < bytes; n *= 2) {
        op = compose(op, op);
    }
    ShiftTable t{};
    for (std::size_t k = 0; k < 4; ++k) {
        for (std::uint32_t b = 0; b < 256; ++b) {
            t[k][b] = apply(op, b << (8 * k));
        }
    }
    return t;
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
// The crc32 instruction has a latency of three cycles and a throughput of one: three
// independent streams over consecutive blocks keep it busy, and the three registers are
// joined by shifting the earlier ones over the later blocks' length (zeros_shift), as in
// Intel's white paper on CRC-32C (Gopal et al., 2011).
constexpr std::size_t kLongBlock = 8192, kShortBlock = 256;
constexpr auto kShiftLong = zeros_shift(kLongBlock);
constexpr auto kShiftShort = zeros_shift(kShortBlock);

std::uint32_t shift(const ShiftTable& t, std::uint32_t c) {
    return t[0][c & 0xFFu] ^ t[1][(c >> 8) & 0xFFu] ^ t[2][(c >> 16) & 0xFFu] ^ t[3][c >> 24];
}

__attribute__((target("sse4.2"))) std::uint64_t three_streams(const unsigned char*& p,
                                                              std::size_t& n, std::uint64_t c,
                                                              std::size_t block,
                                                              const ShiftTable& shift_table) {
    while (n >= 3 * block) {
        std::uint64_t c1 = 0, c2 = 0;
        for (std::size_t i = 0; i < block; i += 8) {
            std::uint64_t v0, v1, v2;
            std::memcpy(&v0, p + i, 8);
            std::memcpy(&v1, p + block + i, 8);
            std::memcpy(&v2, p + 2 * block + i, 8);
            c = __builtin_ia32_crc32di(c, v0);
            c1 = __builtin_ia32_crc32di(c1, v1);
            c2 = __builtin_ia32_crc32di(c2, v2);
        }
        c = shift(shift_table, static_cast<std::uint32_t>(c)) ^ static_cast<std::uint32_t>(c1);
        c = shift(shift_table, static_cast<std::uint32_t>(c)) ^ static_cast<std::uint32_t>(c2);
        p += 3 * block;
        n -= 3 * block;
    }
    return c;
}

__attribute__((target("sse4.2"))) std::uint32_t hardware(std::string_view bytes,
                                                         std::uint32_t crc) {
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
    std::size_t n = bytes.size();
    std::uint64_t c = ~crc;
    c = three_streams(p, n, c, kLongBlock, kShiftLong);
    c = three_streams(p, n, c, kShortBlock, kShiftShort);
    while (n >= 8) {
        std::uint64_t v;
        std::memcpy(&v, p, 8);
        c = __builtin_ia32_crc32di(c, v);
        p += 8;
        n -= 8;
    }
    auto c32 = static_cast<std::uint32_t>(c);
    while (n-- > 0) {
        c32 = __builtin_ia32_crc32qi(c32, *p++);
    }
    return ~c32;
}
const bool kHasHardware = __builtin_cpu_supports("sse4.2");
#endif

}  // namespace

std::uint32_t crc32c(std::string_view bytes, std::uint32_t crc) {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
    if (kHasHardware) {
        return hardware(bytes, crc);
    }
#endif
    return crc32c_portable(bytes, crc);
}

std::uint32_t crc32c_portable(std::string_view bytes, std::uint32_t crc) {
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
    std::size_t n = bytes.size();
    crc = ~crc;
    while (n >= 8) {
        // Little-endian load of eight bytes, assembled byte by byte so the result does not
        // depend on the host's byte order.
        const std::uint32_t lo =
            (static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
             (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24)) ^
            crc;
        crc = kTables[7][lo & 0xFFu] ^ kTables[6][(lo >> 8) & 0xFFu] ^
              kTables[5][(lo >> 16) & 0xFFu] ^ kTables[4][lo >> 24] ^ kTables[3][p[4]] ^
              kTables[2][p[5]] ^ kTables[1][p[6]] ^ kTables[0][p[7]];
        p += 8;
        n -= 8;
    }
    while (n-- > 0) {
        crc = (crc >> 8) ^ kTables[0][(crc ^ *p++) & 0xFFu];
    }
    return ~crc;
}

}  // namespace brepscope::native
