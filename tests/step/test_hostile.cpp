// Hostile input: every case ends in a clear diagnostic, with bounded memory and no recursion.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>

#include "brepscope/step/part21_writer.hpp"
#include "step_test_support.hpp"

using namespace step_test;

namespace {

// Peak resident memory of this process, reset before a read: bounds what one read costs.
class PeakMemory {
  public:
    PeakMemory() {
        std::ofstream clear("/proc/self/clear_refs");
        clear << "5";  // resets VmHWM to the current RSS
        clear.flush();
        supported_ = static_cast<bool>(clear);
        base_ = field("VmRSS:");
    }
    bool supported() const { return supported_ && base_ != 0; }
    /// Growth of the peak since construction, in bytes.
    std::uint64_t growth() const {
        const std::uint64_t peak = field("VmHWM:");
        return peak > base_ ? peak - base_ : 0;
    }

  private:
    static std::uint64_t field(const char* name) {
        std::ifstream status("/proc/self/status");
        std::string line;
        while (std::getline(status, line)) {
            if (line.rfind(name, 0) == 0)
                return std::stoull(line.substr(std::strlen(name))) * 1024;
        }
        return 0;
    }
    bool supported_ = false;
    std::uint64_t base_ = 0;
};

// Reads `input` and checks that the peak memory grew by at most 64 MB + 16 x the input.
ReadResult read_bounded(const std::string& input, const ReadOptions& options = {}) {
    PeakMemory peak;
    ReadResult r = read_part21(input, "hostile.stp", options);
    if (peak.supported()) {
        const std::uint64_t bound = (std::uint64_t{64} << 20) + 16 * input.size();
        INFO("peak growth " << peak.growth() << " bytes for " << input.size() << " input bytes");
        CHECK(peak.growth() <= bound);
    } else {
        WARN("peak memory not measurable here (/proc/self/clear_refs); bound unchecked");
    }
    return r;
}

const std::string kSample = wrap(
    "#1=CARTESIAN_POINT('origin',(0.,0.,0.));\n"
    "#2=DIRECTION('z',(0.,0.,1.));\n"
    "#3=AXIS2_PLACEMENT_3D('',#1,#2,$);\n"
    "#4=(NAMED_UNIT(*)SI_UNIT(.MILLI.,.METRE.)LENGTH_UNIT());\n"
    "#5=MEASURE_WITH_UNIT(LENGTH_MEASURE(2.5),#4);\n"
    "#6=B_SPLINE_CURVE_WITH_KNOTS('',3,(#1,#1,#1,#1),.UNSPECIFIED.,.F.,.F.,(4,4),(0.,1.),"
    ".UNSPECIFIED.);\n"
    "#7=PRODUCT('caf\\X2\\00E9\\X0\\','n','',(#3));\n");

}  // namespace

TEST_CASE("a file cut at any byte keeps every complete entity", "[step][hostile]") {
    const ReadResult full = read_part21(kSample);
    REQUIRE(full.diagnostics.empty());
    std::string expected_all;
    for (Entity e : full.entities)
        write_entity(e, expected_all);
    for (std::size_t cut = 0; cut < kSample.size() - 1; ++cut) {
        const std::string prefix = kSample.substr(0, cut);
        const ReadResult r = read_part21(prefix);
        INFO("cut at " << cut << "\n" << dump(r));
        CHECK(r.has_errors());
        for (Entity e : full.entities) {
            const std::uint64_t end = kSample.find(";\n", e.source_offset());
            if (end + 1 > cut)
                continue;  // not complete in the prefix
            const auto got = r.entities.find(e.id());
            REQUIRE(got.has_value());
            CHECK_FALSE(got->is_malformed());
            std::string a, b;
            write_entity(e, a);
            write_entity(*got, b);
            CHECK(a == b);
        }
    }
}

TEST_CASE("a truncated entity gives one unexpected_end naming it", "[step][hostile]") {
    const std::size_t cut = kSample.find("(0.,0.,1.)") + 4;
    const ReadResult r = read_part21(kSample.substr(0, cut), "cut.stp");
    INFO(dump(r));
    REQUIRE(r.diagnostics.size() == 1);
    const Diagnostic& d = r.diagnostics[0];
    CHECK(d.kind == DiagnosticKind::unexpected_end);
    CHECK(d.entity == EntityId{2});
    CHECK(d.message == "the input ends inside #2 DIRECTION; the file is truncated");
    CHECK(d.line == kFirstDataLine + 1);
    CHECK(r.entities.size() == 2);
    CHECK(r.entities.find(2)->is_malformed());
}

TEST_CASE("binary garbage is rejected at once", "[step][hostile]") {
    std::mt19937 rng(99);
    std::string garbage(1 << 20, '\0');
    for (char& c : garbage)
        c = static_cast<char>(rng());
    garbage[0] = '\x7F';
    const ReadResult r = read_bounded(garbage);
    REQUIRE(r.diagnostics.size() == 1);
    CHECK(r.diagnostics[0].kind == DiagnosticKind::not_step);
    CHECK(r.diagnostics[0].message ==
          "not a STEP file: expected 'ISO-10303-21;' at the start, found byte 0x7F");
    CHECK(r.diagnostics[0].line == 1);
    CHECK(r.entities.empty());
}

TEST_CASE("garbage inside the DATA section costs bounded diagnostics", "[step][hostile]") {
    std::mt19937 rng(5);
    std::string garbage(4 << 20, '\0');
    for (char& c : garbage)
        c = static_cast<char>(rng());
    const ReadResult r = read_bounded(wrap(garbage + "\n#1=A();\n"));
    CHECK(r.diagnostics.size() <= 1001);
    CHECK(r.has_errors());
    for (const Diagnostic& d : r.diagnostics)
        if (d.kind != DiagnosticKind::too_many_diagnostics)
            CHECK(d.line >= kFirstDataLine);
}

TEST_CASE("10^6 nested '(' stop at the nesting limit, without recursion", "[step][hostile]") {
    const std::size_t depth = 1'000'000;
    const std::string deep =
        "#1=A(" + std::string(depth, '(') + "1" + std::string(depth, ')') + ");\n#2=B(1);\n";
    const ReadResult r = read_bounded(wrap(deep));
    INFO(dump(r));
    REQUIRE(r.diagnostics.size() == 1);
    CHECK(r.diagnostics[0].kind == DiagnosticKind::nesting_too_deep);
    CHECK(r.diagnostics[0].message == "lists nested deeper than 1024 levels in #1 A");
    CHECK(r.diagnostics[0].line == kFirstDataLine);
    CHECK(r.diagnostics[0].column == 5 + 1024);  // the 1024th '(' inside A's own
    CHECK(r.entities.find(1)->is_malformed());
    CHECK(r.entities.find(2)->parameter(0).as_integer() == 1);
}

TEST_CASE("10^6 nested lists read and write back when the limit allows", "[step][hostile]") {
    const std::size_t depth = 1'000'000;
    const std::string body =
        "#1=A(" + std::string(depth, '(') + "7" + std::string(depth, ')') + ");\n";
    ReadOptions options;
    options.max_nesting_depth = depth + 1;
    const ReadResult r = read_bounded(wrap(body), options);
    INFO(dump(r));
    REQUIRE(r.diagnostics.empty());
    Value v = r.entities.find(1)->parameter(0);
    std::size_t levels = 0;
    while (v.is_list()) {
        v = v.as_list()[0];
        ++levels;
    }
    CHECK(levels == depth);
    CHECK(v.as_integer() == 7);
    std::string text;
    write_entity(*r.entities.find(1), text);
    CHECK(text == body);
}

TEST_CASE("10^6 nested typed parameters stop at the limit too", "[step][hostile]") {
    std::string deep = "#1=A(";
    for (int i = 0; i < 1'000'000; ++i)
        deep += "T(";
    deep += ";\n#2=B();\n";
    const ReadResult r = read_bounded(wrap(deep));
    INFO(dump(r));
    REQUIRE(r.diagnostics.size() == 1);
    CHECK(r.diagnostics[0].kind == DiagnosticKind::nesting_too_deep);
    CHECK(r.entities.size() == 2);
}

TEST_CASE("a string that never ends is one diagnostic at its opening quote", "[step][hostile]") {
    const std::string file = std::string(kHeader) +
                             "#1=A('ok');\n#2=B(1,'runs away);\n#3=C();\nENDSEC;\n" +
                             std::string(1 << 20, 'x');
    const ReadResult r = read_bounded(file);
    INFO(dump(r));
    REQUIRE(r.diagnostics.size() == 1);
    CHECK(r.diagnostics[0].kind == DiagnosticKind::unterminated_string);
    CHECK(r.diagnostics[0].message == "string in parameter 2 of #2 B never ends: no closing quote");
    CHECK(r.diagnostics[0].line == kFirstDataLine + 1);
    CHECK(r.diagnostics[0].column == 8);
    CHECK(r.diagnostics[0].entity == EntityId{2});
    CHECK(r.entities.find(1)->parameter(0).as_string() == "ok");
}

TEST_CASE("a comment or binary that never ends", "[step][hostile]") {
    const ReadResult c = read_part21(wrap("#1=A(); /* open\n#2=B();\n"));
    INFO(dump(c));
    REQUIRE(c.diagnostics.size() == 1);
    CHECK(c.diagnostics[0].kind == DiagnosticKind::unterminated_comment);
    CHECK(c.diagnostics[0].line == kFirstDataLine);
    CHECK(c.diagnostics[0].column == 9);
    const ReadResult b = read_part21(std::string(kHeader) + "#1=A(\"0FFF");
    INFO(dump(b));
    REQUIRE(b.diagnostics.size() == 1);
    CHECK(b.diagnostics[0].kind == DiagnosticKind::invalid_binary);
    CHECK(b.diagnostics[0].message == "binary in parameter 1 of #1 A never ends: no closing '\"'");
}

TEST_CASE("ids beyond 2^63 - 1 are errors; 2^63 - 1 itself is fine", "[step][hostile]") {
    const ReadResult r = read_body(
        "#9223372036854775808=A();\n"
        "#1=B(#99999999999999999999999999999999);\n"
        "#9223372036854775807=C(#9223372036854775807);\n");
    INFO(dump(r));
    REQUIRE(r.diagnostics.size() == 2);
    CHECK(r.diagnostics[0].kind == DiagnosticKind::id_out_of_range);
    CHECK(r.diagnostics[0].message ==
          "entity id #9223372036854775808 is beyond the largest id, 2^63 - 1");
    CHECK_FALSE(r.diagnostics[0].entity.has_value());
    CHECK(r.diagnostics[1].kind == DiagnosticKind::id_out_of_range);
    CHECK(r.diagnostics[1].message ==
          "entity id #99999999999999999999999999999999 in parameter 1 of #1 B is beyond the "
          "largest id, 2^63 - 1");
    CHECK(r.diagnostics[1].entity == EntityId{1});
    CHECK(r.entities.size() == 2);
    const Entity c = *r.entities.find(9223372036854775807ULL);
    CHECK(c.parameter(0).referenced_entity()->id() == 9223372036854775807ULL);
}

TEST_CASE("NaN and infinity literals are not reals", "[step][hostile]") {
    struct Case {
        const char* value;
        DiagnosticKind kind;
        const char* message;
    };
    const Case cases[] = {
        {"NAN", DiagnosticKind::syntax_error,
         "expected '(' after the type name 'NAN' in parameter 1 of #1 A, found ')'"},
        {"nan", DiagnosticKind::syntax_error,
         "expected '(' after the type name 'NAN' in parameter 1 of #1 A, found ')'"},
        {"INF", DiagnosticKind::syntax_error,
         "expected '(' after the type name 'INF' in parameter 1 of #1 A, found ')'"},
        {"-INF", DiagnosticKind::syntax_error,
         "expected a digit after the sign in parameter 1 of #1 A, found 'INF'"},
        {"+Infinity", DiagnosticKind::syntax_error,
         "expected a digit after the sign in parameter 1 of #1 A, found 'Infinity'"},
        {"1.#INF", DiagnosticKind::syntax_error,
         "expected ',' or ')' after parameter 1 of #1 A, found '#'"},
        {"1.#QNAN", DiagnosticKind::syntax_error,
         "expected ',' or ')' after parameter 1 of #1 A, found '#'"},
        {"1.E309", DiagnosticKind::number_out_of_range,
         "real '1.E309' in parameter 1 of #1 A is beyond the range of a double"},
        {"-1.8E308", DiagnosticKind::number_out_of_range,
         "real '-1.8E308' in parameter 1 of #1 A is beyond the range of a double"},
    };
    for (const Case& c : cases) {
        const ReadResult r = read_body(std::string("#1=A(") + c.value + ");\n");
        INFO(c.value << "\n" << dump(r));
        REQUIRE(r.diagnostics.size() == 1);
        CHECK(r.diagnostics[0].kind == c.kind);
        CHECK(r.diagnostics[0].message == c.message);
        CHECK(r.entities.find(1)->is_malformed());
    }
    // `.NAN.` is a well-formed enumeration: never a real.
    const ReadResult e = read_body("#1=A(.NAN.);\n");
    REQUIRE(e.diagnostics.empty());
    CHECK(e.entities.find(1)->parameter(0).as_enumeration() == "NAN");
    CHECK_FALSE(e.entities.find(1)->parameter(0).is_real());
}

TEST_CASE("a name longer than the limit is rejected", "[step][hostile]") {
    const ReadResult r = read_bounded(wrap("#1=" + std::string(1'000'000, 'A') + "();\n#2=B();\n"));
    INFO(dump(r));
    REQUIRE(r.diagnostics.size() == 1);
    CHECK(r.diagnostics[0].kind == DiagnosticKind::token_too_long);
    CHECK(r.diagnostics[0].column == 4);
    CHECK(r.entities.find(2).has_value());
}

TEST_CASE("a million stray semicolons cost bounded memory and diagnostics", "[step][hostile]") {
    const ReadResult r = read_bounded(wrap(std::string(1'000'000, ';') + "\n#1=A();\n"));
    REQUIRE(r.diagnostics.size() == 1001);
    CHECK(r.suppressed_diagnostics == 999'000);
    CHECK(r.diagnostics.back().kind == DiagnosticKind::too_many_diagnostics);
    CHECK(r.entities.size() == 1);
}

TEST_CASE("a 2 GB file of one long line is read in bounded memory", "[step][hostile]") {
    // A sparse file: a valid header, then `#1=A(` and 2 GB of NUL bytes with no line end.
    const auto path = std::filesystem::temp_directory_path() /
                      ("brepscope_long_line_" + std::to_string(::getpid()) + ".stp");
    const std::string head = std::string(kHeader) + "#1=A(";
    const std::uint64_t size = std::uint64_t{2} << 30;
    {
        const int fd = ::open(path.c_str(), O_CREAT | O_TRUNC | O_WRONLY, 0600);
        REQUIRE(fd >= 0);
        const bool ok =
            ::write(fd, head.data(), head.size()) == static_cast<ssize_t>(head.size()) &&
            ::ftruncate(fd, static_cast<off_t>(size)) == 0;
        ::close(fd);
        if (!ok) {
            std::filesystem::remove(path);
            WARN("cannot create a 2 GB sparse file in " << path.parent_path() << "; skipped");
            return;
        }
    }
    const auto start = std::chrono::steady_clock::now();
    const ReadResult r = read_file(path);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::filesystem::remove(path);
    INFO(dump(r) << "read in " << seconds << " s");
    REQUIRE(r.diagnostics.size() == 2);
    CHECK(r.diagnostics[0].message == "expected parameter 1 of #1 A, found byte 0x00");
    CHECK(r.diagnostics[0].line == kFirstDataLine);
    CHECK(r.diagnostics[1].kind == DiagnosticKind::unexpected_end);
    CHECK(r.diagnostics[1].message == "the DATA section is not closed by ENDSEC; (truncated?)");
    CHECK(r.diagnostics[1].line == kFirstDataLine);
    CHECK(r.diagnostics[1].column == size - (head.size() - 5) + 1);  // beyond 2^31
    CHECK(r.bytes == size);
    CHECK(r.entities.size() == 1);
    // The mapped file's pages are page cache, not the reader's: heap stays small.
    CHECK(r.entities.memory_bytes() < (std::uint64_t{64} << 20));
}
