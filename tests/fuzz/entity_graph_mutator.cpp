#include "entity_graph_mutator.hpp"

#include <algorithm>
#include <array>
#include <cctype>

namespace brepscope::fuzz {

namespace {

bool word_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' ||
           c == '+';
}

std::vector<std::string> tokenize(std::string_view s) {
    std::vector<std::string> out;
    std::size_t i = 0;
    while (i < s.size()) {
        const char c = s[i];
        if (std::isspace(static_cast<unsigned char>(c))) {
            ++i;
        } else if (c == '\'') {
            std::size_t j = i + 1;
            while (j < s.size()) {
                if (s[j] == '\'' && j + 1 < s.size() && s[j + 1] == '\'')
                    j += 2;
                else if (s[j] == '\'')
                    break;
                else
                    ++j;
            }
            out.emplace_back(s.substr(i, std::min(j + 1, s.size()) - i));
            i = j + 1;
        } else if (c == '#') {
            std::size_t j = i + 1;
            while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j])))
                ++j;
            out.emplace_back(s.substr(i, j - i));
            i = j;
        } else if (c == '(' || c == ')' || c == ',' || c == '$' || c == '*') {
            out.emplace_back(1, c);
            ++i;
        } else {
            std::size_t j = i;
            while (j < s.size() && word_char(s[j]))
                ++j;
            if (j == i)
                j = i + 1;  // anything else stands alone
            out.emplace_back(s.substr(i, j - i));
            i = j;
        }
    }
    return out;
}

bool is_number(const std::string& t) {
    return !t.empty() && (std::isdigit(static_cast<unsigned char>(t[0])) ||
                          ((t[0] == '-' || t[0] == '+') && t.size() > 1));
}
bool is_ref(const std::string& t) {
    return t.size() > 1 && t[0] == '#';
}
bool is_enum(const std::string& t) {
    return t.size() > 2 && t.front() == '.' && t.back() == '.';
}

struct Site {
    std::size_t instance, token;
};

template <class Pred>
std::vector<Site> sites(const EntityGraph& g, Pred pred) {
    std::vector<Site> out;
    for (std::size_t i = 0; i < g.instances.size(); ++i)
        for (std::size_t t = 0; t < g.instances[i].tokens.size(); ++t)
            if (pred(g.instances[i].tokens, t))
                out.push_back({i, t});
    return out;
}

constexpr std::array<std::string_view, 22> kHostileNumbers = {
    "0.",      "-0.",    "-1.", "1.E300",     "-1.E300", "1.E-300", "1.E308",
    "5.E-324", "1.E400", "2.",  "0.5",        "1.E-7",   "1.E7",    "3.14159265358979",
    "-7.",     "0",      "-1",  "2147483648", "99",      "1",       "7",
    "31"};
constexpr std::array<std::string_view, 6> kEnums = {".T.", ".F.",       ".UNSPECIFIED.",
                                                    ".U.", ".FURLONG.", ".GRADIAN."};

}  // namespace

EntityGraph parse_graph(std::string_view text) {
    EntityGraph g;
    const std::size_t data = text.find("DATA;");
    if (data == std::string_view::npos) {
        g.header = std::string(text);
        return g;
    }
    g.header = std::string(text.substr(0, data + 5));
    std::size_t pos = data + 5;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos)
            end = text.size();
        std::string_view line = text.substr(pos, end - pos);
        pos = end + 1;
        if (line.empty() || line[0] != '#')
            continue;  // ENDSEC; and the trailer are written back by write_graph
        const std::size_t eq = line.find('=');
        if (eq == std::string_view::npos)
            continue;
        Instance in;
        in.id = std::strtoull(std::string(line.substr(1, eq - 1)).c_str(), nullptr, 10);
        std::string_view rest = line.substr(eq + 1);
        while (!rest.empty() && (rest.back() == ';' || rest.back() == '\r'))
            rest.remove_suffix(1);
        in.tokens = tokenize(rest);
        g.instances.push_back(std::move(in));
    }
    return g;
}

std::string write_graph(const EntityGraph& g) {
    std::string out = g.header + "\n";
    for (const Instance& in : g.instances) {
        out += "#" + std::to_string(in.id) + "=";
        bool prev_word = false;
        for (const std::string& t : in.tokens) {
            const bool word = !t.empty() && word_char(t[0]);
            if (word && prev_word)
                out += ' ';
            out += t;
            prev_word = word;
        }
        out += ";\n";
    }
    return out + "ENDSEC;\nEND-ISO-10303-21;\n";
}

std::string mutate(std::span<const EntityGraph> bases, std::span<const std::uint8_t> bytes) {
    if (bases.empty())
        return {};
    if (bytes.empty())
        return write_graph(bases.front());
    EntityGraph g = bases[bytes[0] % bases.size()];
    constexpr std::size_t kMaxEdits = 8;
    for (std::size_t at = 1, edits = 0; at + 3 <= bytes.size() && edits < kMaxEdits;
         at += 3, ++edits) {
        const std::uint8_t op = bytes[at];
        const std::size_t pick = (static_cast<std::size_t>(bytes[at + 1]) << 8) | bytes[at + 2];
        const std::uint8_t choice = bytes[at + 2];
        if (g.instances.empty())
            break;
        switch (op % 8) {
            case 0: {  // a number made hostile
                const auto s =
                    sites(g, [](const auto& ts, std::size_t t) { return is_number(ts[t]); });
                if (!s.empty()) {
                    const Site x = s[pick % s.size()];
                    g.instances[x.instance].tokens[x.token] =
                        std::string(kHostileNumbers[(op >> 3) % kHostileNumbers.size()]);
                }
                break;
            }
            case 1: {  // a reference to another instance, a missing one, or itself
                const auto s =
                    sites(g, [](const auto& ts, std::size_t t) { return is_ref(ts[t]); });
                if (!s.empty()) {
                    const Site x = s[pick % s.size()];
                    const std::uint8_t how = op >> 3;
                    std::uint64_t to = g.instances[(how * 131u + choice) % g.instances.size()].id;
                    if (how % 7 == 0)
                        to = 999999;
                    else if (how % 7 == 1)
                        to = g.instances[x.instance].id;
                    g.instances[x.instance].tokens[x.token] = "#" + std::to_string(to);
                }
                break;
            }
            case 2: {  // a boolean or enumeration flipped
                const auto s =
                    sites(g, [](const auto& ts, std::size_t t) { return is_enum(ts[t]); });
                if (!s.empty()) {
                    const Site x = s[pick % s.size()];
                    std::string& t = g.instances[x.instance].tokens[x.token];
                    t = t == ".T."   ? ".F."
                        : t == ".F." ? ".T."
                                     : std::string(kEnums[(op >> 3) % kEnums.size()]);
                }
                break;
            }
            case 3:
            case 4: {  // a list item dropped or repeated
                // Items of a list parameter (inside a second parenthesis), so that the
                // instance keeps its arity.
                const auto s = sites(g, [](const auto& ts, std::size_t t) {
                    int depth = 0;
                    for (std::size_t k = 0; k < t; ++k)
                        depth += ts[k] == "(" ? 1 : ts[k] == ")" ? -1 : 0;
                    return is_ref(ts[t]) && depth >= 2 && t + 1 < ts.size() &&
                           (ts[t - 1] == "(" || ts[t - 1] == ",") &&
                           (ts[t + 1] == ")" || ts[t + 1] == ",");
                });
                if (!s.empty()) {
                    const Site x = s[pick % s.size()];
                    auto& ts = g.instances[x.instance].tokens;
                    const auto it = ts.begin() + static_cast<std::ptrdiff_t>(x.token);
                    if (op % 8 == 4) {
                        const std::string item = *it;
                        ts.insert(it + 1, {",", item});
                    } else if (ts[x.token + 1] == ",") {
                        ts.erase(it, it + 2);
                    } else if (ts[x.token - 1] == ",") {
                        ts.erase(it - 1, it + 1);
                    } else {
                        ts.erase(it);  // the only item: an empty list
                    }
                }
                break;
            }
            case 5:  // an instance removed: its referrers dangle
                g.instances.erase(g.instances.begin() +
                                  static_cast<std::ptrdiff_t>(pick % g.instances.size()));
                break;
            case 6: {  // an instance duplicated under a new id, and one reference moved to it
                const Instance& src = g.instances[pick % g.instances.size()];
                Instance copy = src;
                std::uint64_t top = 0;
                for (const Instance& in : g.instances)
                    top = std::max(top, in.id);
                copy.id = top + 1;
                const std::string old_ref = "#" + std::to_string(src.id);
                g.instances.push_back(copy);
                const auto s =
                    sites(g, [&](const auto& ts, std::size_t t) { return ts[t] == old_ref; });
                if (!s.empty()) {
                    const Site x = s[(op >> 3) % s.size()];
                    g.instances[x.instance].tokens[x.token] = "#" + std::to_string(copy.id);
                }
                break;
            }
            default: {  // two numbers of one instance swapped (radii, knots, coordinates)
                Instance& in = g.instances[pick % g.instances.size()];
                std::vector<std::size_t> nums;
                for (std::size_t t = 0; t < in.tokens.size(); ++t)
                    if (is_number(in.tokens[t]))
                        nums.push_back(t);
                if (nums.size() >= 2) {
                    const std::size_t a = nums[(op >> 3) % nums.size()];
                    const std::size_t b = nums[((op >> 3) + 1) % nums.size()];
                    std::swap(in.tokens[a], in.tokens[b]);
                }
                break;
            }
        }
    }
    return write_graph(g);
}

}  // namespace brepscope::fuzz
