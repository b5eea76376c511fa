// brepscope's native file: exact round trips (STEP → model → file → model keeps every arena
// bit for bit, file → model → file keeps every byte), versions, and every kind of damage
// refused with the section and offset named, never a crash.
#include <sys/mman.h>
#include <sys/stat.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>

#include "brepscope/fixtures/builders/every_geometry_kind.hpp"
#include "brepscope/kernel/native/crc32c.hpp"
#include "brepscope/kernel/native/model_codec.hpp"
#include "brepscope/kernel/native/native_file.hpp"
#include "brepscope/kernel/native/prefault.hpp"
#include "brepscope/kernel/topology/builders.hpp"
#include "brepscope/step/import.hpp"
#include "brepscope/step/mapped_file.hpp"
#include "brepscope/step/native_document.hpp"
#include "import/step_text.hpp"
#include "support/corpus.hpp"
#include "support/native_bytes.hpp"
#include "support/same_model.hpp"

using namespace brepscope;
using brepscope::test_support::model_difference;

namespace {

std::filesystem::path fixture_dir() {
    return test_support::source_dir() / "fixtures";
}

std::string read_bytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    REQUIRE(in);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

using test_support::put_u32;
using test_support::put_u64;
using test_support::reseal;

// (offset, length) of a section that must be there.
std::pair<std::uint64_t, std::uint64_t> section_at(const std::string& b, std::string_view tag) {
    const auto at = test_support::section_at(b, tag);
    REQUIRE(at);
    return *at;
}

// The one error a native file that cannot be read gives.
std::string native_error(const step::ImportResult& r) {
    REQUIRE_FALSE(r.has_brep());
    REQUIRE(r.diagnostics.size() == 1);
    CHECK(r.diagnostics[0].kind == step::ImportDiagnosticKind::native_format);
    CHECK(r.diagnostics[0].severity == step::Severity::error);
    return r.diagnostics[0].message;
}

void check_same_import(const step::ImportResult& a, const step::ImportResult& b) {
    CHECK(model_difference(a.model, b.model) == "");
    CHECK(a.source == b.source);
    CHECK(a.schema == b.schema);
    CHECK(std::bit_cast<std::uint64_t>(a.length_unit_m) ==
          std::bit_cast<std::uint64_t>(b.length_unit_m));
    CHECK(a.tolerance.linear() == b.tolerance.linear());
    CHECK(a.entity_count == b.entity_count);
    CHECK(a.skipped == b.skipped);
    CHECK(a.not_brep == b.not_brep);
    CHECK(a.header.name == b.header.name);
    CHECK(a.header.originating_system == b.header.originating_system);
    REQUIRE(a.diagnostics.size() == b.diagnostics.size());
    for (std::size_t i = 0; i < a.diagnostics.size(); ++i) {
        CHECK(step::to_string(a.diagnostics[i]) == step::to_string(b.diagnostics[i]));
        CHECK(a.diagnostics[i].root_cause == b.diagnostics[i].root_cause);
    }
    REQUIRE(a.solids.size() == b.solids.size());
    for (std::size_t i = 0; i < a.solids.size(); ++i) {
        CHECK(a.solids[i].solid == b.solids[i].solid);
        CHECK(a.solids[i].instance == b.solids[i].instance);
        CHECK(a.solids[i].step_id == b.solids[i].step_id);
        CHECK(a.solids[i].name == b.solids[i].name);
        CHECK(a.solids[i].placement.matrix() == b.solids[i].placement.matrix());
        CHECK(a.solids[i].placements == b.solids[i].placements);
    }
    CHECK(a.free_shells.size() == b.free_shells.size());
    CHECK(a.every_placement == b.every_placement);
    CHECK(a.assembly.placements == b.assembly.placements);
    CHECK(a.assembly.roots == b.assembly.roots);
    REQUIRE(a.assembly.nodes.size() == b.assembly.nodes.size());
    for (std::size_t i = 0; i < a.assembly.nodes.size(); ++i) {
        const step::AssemblyNode &x = a.assembly.nodes[i], &y = b.assembly.nodes[i];
        CHECK(x.step_id == y.step_id);
        CHECK(x.name == y.name);
        CHECK(x.breps == y.breps);
        CHECK(x.placements == y.placements);
        CHECK(x.instances == y.instances);
        REQUIRE(x.uses.size() == y.uses.size());
        for (std::size_t k = 0; k < x.uses.size(); ++k) {
            CHECK(x.uses[k].node == y.uses[k].node);
            CHECK(x.uses[k].via == y.uses[k].via);
            CHECK(x.uses[k].placement.matrix() == y.uses[k].placement.matrix());
        }
    }
    CHECK(a.entity_lines == b.entity_lines);
}

// STEP → model → file → model → file, on one file.
void round_trip(const std::filesystem::path& path) {
    INFO(path.string());
    step::ImportOptions lines;
    lines.entity_lines = true;
    const step::ImportResult from_step = step::import_file(path, lines);
    const std::string bytes = step::write_native(from_step);
    REQUIRE(native::is_native(bytes));
    const step::ImportResult from_file = step::read_native(bytes, "x.bsm", lines);
    REQUIRE(from_file.has_brep() == from_step.has_brep());
    check_same_import(from_step, from_file);
    CHECK(step::write_native(from_file) == bytes);
}

}  // namespace

TEST_CASE("CRC-32C gives its published check value in hardware and software alike", "[native]") {
    CHECK(native::crc32c("123456789") == 0xE3069283u);
    CHECK(native::crc32c_portable("123456789") == 0xE3069283u);
    CHECK(native::crc32c("") == 0u);
    std::mt19937 rng(7);
    std::string bytes(100003, '\0');
    for (char& c : bytes) {
        c = static_cast<char>(rng());
    }
    // Lengths about the hardware path's three-stream rounds (3 x 256 and 3 x 8192 bytes),
    // whose registers are joined by shifting: a wrong shift breaks every one past 767.
    for (const std::size_t n : {1u, 7u, 8u, 9u, 63u, 1000u, 767u, 768u, 769u, 1543u, 24575u, 24576u,
                                24577u, 49153u, 100003u}) {
        const std::string_view s = std::string_view(bytes).substr(0, n);
        CHECK(native::crc32c(s) == native::crc32c_portable(s));
        // A running checksum continues across pieces.
        CHECK(native::crc32c(s.substr(n / 2), native::crc32c(s.substr(0, n / 2))) ==
              native::crc32c(s));
    }
    std::string flipped = bytes;
    flipped[500] = static_cast<char>(flipped[500] ^ 0x10);
    CHECK(native::crc32c(flipped) != native::crc32c(bytes));
}

namespace {

// The Rss and AnonHugePages (kB) of the mappings of this process inside [p, p + bytes), from
// /proc/self/smaps; nullopt where there is no such file.
std::optional<std::pair<long, long>> resident_kb(const char* p, std::size_t bytes) {
    std::ifstream smaps("/proc/self/smaps");
    if (!smaps) {
        return std::nullopt;
    }
    const auto begin = reinterpret_cast<std::uintptr_t>(p), end = begin + bytes;
    bool inside = false, any = false;
    long rss = 0, huge = 0;
    for (std::string line; std::getline(smaps, line);) {
        std::uintptr_t lo = 0, hi = 0;
        char dash = 0;
        std::istringstream head(line);
        if (head >> std::hex >> lo >> dash >> hi && dash == '-') {
            inside = begin <= lo && hi <= end;
            any = any || inside;
        } else if (inside && line.rfind("Rss:", 0) == 0) {
            rss += std::stol(line.substr(4));
        } else if (inside && line.rfind("AnonHugePages:", 0) == 0) {
            huge += std::stol(line.substr(14));
        }
    }
    if (!any) {
        return std::nullopt;
    }
    return std::pair{rss, huge};
}

}  // namespace

TEST_CASE("fresh memory about to be decoded into is backed at once, by 2 MB pages where it can be",
          "[native]") {
    // A block never touched, as the arenas of a fresh model are, between two inaccessible
    // pages (so that no neighbouring mapping merges with it).
    constexpr std::size_t kPage = 4096, kBytes = std::size_t{16} << 20;
    void* const map =
        ::mmap(nullptr, kBytes + 2 * kPage, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    REQUIRE(map != MAP_FAILED);
    char* const block = static_cast<char*>(map) + kPage;
    REQUIRE(::mprotect(block, kBytes, PROT_READ | PROT_WRITE) == 0);
    const auto before = resident_kb(block, kBytes);
    if (!before) {
        ::munmap(map, kBytes + 2 * kPage);
        WARN("no /proc/self/smaps here: the check needs Linux");
        return;
    }
    CHECK(before->first == 0);
    native::prefault_for_writing(block + 100, kBytes - 200);
    const auto after = resident_kb(block, kBytes);
    ::munmap(map, kBytes + 2 * kPage);
    REQUIRE(after);
    // Every whole page inside the block before anything wrote (the partial pages at its ends
    // may belong to others: only a 2 MB page taken whole may hold them).
    CHECK(after->first >= static_cast<long>(kBytes / 1024) - 8);
    CHECK(after->first <= static_cast<long>(kBytes / 1024));
    std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string modes;
    std::getline(thp, modes);
    if (modes.find("[madvise]") != std::string::npos ||
        modes.find("[always]") != std::string::npos) {
        // At least seven whole 2 MB pages lie inside any 16 MB block less its ends.
        CHECK(after->second >= 7 * 2048);
    } else {
        WARN("transparent huge pages are '" << modes << "' here: only the backing is checked");
    }
}

TEST_CASE("every curve, surface and p-curve kind comes back bit for bit", "[native]") {
    topology::Model m;
    fixtures::add_every_geometry_kind(m);
    const std::string bytes = native::write_model_file(m, Tolerance(1e-4, 1e-10, 1e-11));
    const native::ModelFile back = native::read_model_file(bytes);
    CHECK(model_difference(m, back.model) == "");
    CHECK(back.tolerance.linear() == 1e-4);
    CHECK(back.tolerance.angular() == 1e-10);
    CHECK(back.tolerance.parametric() == 1e-11);
    CHECK(native::write_model_file(back.model, back.tolerance) == bytes);
    // The comparison itself sees a one-ulp change in a frame.
    topology::Model moved;
    fixtures::add_every_geometry_kind(moved);
    moved.replace_curve(topology::CurveId::from_index(2),
                        Circle(Frame(Point3(1, 2, std::nextafter(3.0, 4.0)), Vector3(0.2, 0.3, 1.0),
                                     Vector3(1, 0, 0)),
                               2.5));
    CHECK(model_difference(m, moved) == "curve 2 differs");
}

TEST_CASE("removed entities, STEP #ids and instances survive the native file", "[native]") {
    topology::Model m;
    const topology::SolidId solid = topology::make_box(m, Frame(), 2, 3, 4);
    const topology::EdgeId e = *m.edges().begin();
    m.split_edge(e, 0.5 * (m.edge(e).range.lo + m.edge(e).range.hi));
    // A removed face leaves tombstones in the face, loop and half-edge arenas.
    topology::Model cut = m;
    cut.remove_face(*cut.faces().begin());
    CHECK(model_difference(cut, native::read_model_file(native::write_model_file(cut, {})).model) ==
          "");
    m.add_instance(solid, Transform(Eigen::Translation3d(10, 0, 0)), "second");
    m.add_instance(solid, Transform::Identity(), "gone");
    m.remove_instance(topology::InstanceId::from_index(m.instance_capacity() - 1));
    m.set_source_id(topology::ref(topology::FaceId::from_index(2)), 4711);
    m.set_source_id(topology::ref(topology::VertexId::from_index(0)), 12);
    const std::string bytes = native::write_model_file(m, Tolerance{});
    const native::ModelFile back = native::read_model_file(bytes);
    CHECK(model_difference(m, back.model) == "");
    CHECK_FALSE(back.model.contains(topology::InstanceId::from_index(m.instance_capacity() - 1)));
    CHECK(back.model.source_id(topology::ref(topology::FaceId::from_index(2))) == 4711);
}

TEST_CASE("STEP → native → model keeps every arena bit for bit on every fixture",
          "[native][fixtures]") {
    const auto files = test_support::step_files_in(fixture_dir() / "step");
    REQUIRE(files.size() >= 30);
    for (const auto& f : files) {
        round_trip(f);
    }
}

TEST_CASE("STEP → native → model keeps every arena bit for bit on the corpus", "[native][corpus]") {
    const auto files = test_support::corpus_step_files();
    if (files.empty()) {
        WARN("SKIP: ../shared/corpus not present");
        return;
    }
    for (const auto& f : files) {
        round_trip(f);
    }
}

TEST_CASE("import_file reads a native file as it reads STEP", "[native]") {
    const auto step_file = fixture_dir() / "step" / "flange_3.step";
    const step::ImportResult a = step::import_file(step_file);
    const auto tmp = std::filesystem::temp_directory_path() / "brepscope_native_flange_3.bsm";
    step::write_native(a, tmp);
    const step::ImportResult b = step::import_file(tmp);
    CHECK(b.file == tmp.string());
    CHECK(b.source == step_file.string());
    check_same_import(a, b);
    std::filesystem::remove(tmp);
}

TEST_CASE("import_file maps a big native file and reads it as it reads a small one", "[native]") {
    using namespace step::test_text;
    // 2^12 placements: a file past the size from which import_file maps instead of reading.
    const step::ImportResult a = step::import_part21(file(nested(12, 2)), "asm12.stp");
    REQUIRE(a.placements_total() == 4096);
    const std::string bytes = step::write_native(a);
    REQUIRE(bytes.size() > (std::size_t{256} << 10));
    const auto tmp = std::filesystem::temp_directory_path() / "brepscope_native_asm12.bsm";
    std::ofstream(tmp, std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    const step::ImportResult b = step::import_file(tmp);
    CHECK(b.file == tmp.string());
    check_same_import(a, b);
    CHECK(step::write_native(b) == bytes);
    // Cut short, the mapped file is refused as a truncated one, like the bytes it holds.
    std::filesystem::resize_file(tmp, bytes.size() - 1000);
    const step::ImportResult cut = step::import_file(tmp);
    REQUIRE_FALSE(cut.has_brep());
    CHECK_THAT(cut.diagnostics.at(0).message, Catch::Contains("(truncated)"));
    std::filesystem::remove(tmp);
}

TEST_CASE("a native file written over one being read leaves the reader's bytes whole", "[native]") {
    const auto dir = std::filesystem::temp_directory_path() / "brepscope_native_overwrite";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const auto path = dir / "part.bsm";
    const step::ImportResult big = step::import_file(fixture_dir() / "step" / "flange_12.step");
    const step::ImportResult small = step::import_file(fixture_dir() / "step" / "cube.step");
    step::write_native(big, path);
    const std::string before = step::write_native(big);
    const step::MappedFile mapped(path);
    REQUIRE(mapped.ok());
    // Truncated in place, the mapped pages past the new end would fault on the next read.
    step::write_native(small, path);
    CHECK(mapped.bytes() == before);
    CHECK(step::write_native(step::import_file(path)) == step::write_native(small));
    std::size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        CHECK(e.path().filename() == "part.bsm");  // no partial file left behind
        ++files;
    }
    CHECK(files == 1);
    std::filesystem::remove_all(dir);
}

TEST_CASE("a STEP or native file given as a pipe is read once, whole", "[native]") {
    // As `brepscope info <(zcat part.bsm.gz)` gives it: a FIFO can be read only once, so
    // looking at its first bytes to tell the kinds apart must not lose them.
    const auto step_file = fixture_dir() / "step" / "flange_3.step";
    const step::ImportResult a = step::import_file(step_file);
    std::ifstream in(step_file, std::ios::binary);
    const std::string step_bytes((std::istreambuf_iterator<char>(in)),
                                 std::istreambuf_iterator<char>());
    const auto dir = std::filesystem::temp_directory_path() / "brepscope_native_pipe";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    for (const std::string& bytes : {step_bytes, step::write_native(a)}) {
        const auto fifo = dir / "part";
        REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
        std::thread writer([&] {
            std::ofstream(fifo, std::ios::binary)
                .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        });
        const step::ImportResult b = step::import_file(fifo);
        writer.join();
        INFO(step::test_text::diagnostics_text(b));
        REQUIRE(b.has_brep());
        step::ImportResult expected = a;
        if (!native::is_native(bytes)) {
            expected.source = fifo.string();  // read as STEP, the pipe is the source
        }
        check_same_import(expected, b);
        std::filesystem::remove(fifo);
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("the committed version-1 file still reads", "[native]") {
    // Written by `brepscope convert fixtures/step/flange_3.step fixtures/native/flange_3_v1.bsm`
    // with format 1.0 and never regenerated: the reader must keep reading what it once wrote.
    const std::string bytes = read_bytes(fixture_dir() / "native" / "flange_3_v1.bsm");
    const native::FileReader file(bytes);
    CHECK(file.major_version() == 1);
    CHECK(file.minor_version() == 0);
    const step::ImportResult r = step::read_native(bytes, "flange_3_v1.bsm");
    REQUIRE(r.has_brep());
    CHECK(r.diagnostics.empty());
    CHECK(r.source == "fixtures/step/flange_3.step");
    // The same model the STEP file imports to today (should the importer change, compare
    // with the figures of this file instead: it is the reader that is under test).
    const step::ImportResult today = step::import_file(fixture_dir() / "step" / "flange_3.step");
    CHECK(model_difference(r.model, today.model) == "");
}

TEST_CASE("an assembly's structure and listing survive the native file", "[native]") {
    using namespace step::test_text;
    const std::string data = file(nested(6, 2));
    step::ImportOptions first_only;
    first_only.placements = step::PlacementListing::first;
    for (const bool every : {true, false}) {
        INFO((every ? "every placement" : "first placements"));
        const step::ImportResult a =
            step::import_part21(data, "asm6.stp", every ? step::ImportOptions{} : first_only);
        REQUIRE(a.assembly.nodes.size() == 7);
        REQUIRE(a.solids.size() == (every ? 64u : 1u));
        const std::string bytes = step::write_native(a);
        CHECK(native::FileReader(bytes).minor_version() == 1);
        const step::ImportResult b = step::read_native(bytes, "asm6.bsm");
        check_same_import(a, b);
        CHECK(step::write_native(b) == bytes);
        // Read by definition, a file that lists every placement lists each B-Rep once,
        // standing for all of them, at its first.
        const step::ImportResult c = step::read_native(bytes, "asm6.bsm", first_only);
        CHECK_FALSE(c.every_placement);
        REQUIRE(c.solids.size() == 1);
        CHECK(c.solids[0].placements == 64);
        CHECK(c.solids[0].placement.matrix() == a.solids[0].placement.matrix());
        CHECK(c.placements_total() == 64);
    }
}

TEST_CASE("a file of format 1.0 has no assembly section: every placement, no structure",
          "[native]") {
    const step::ImportResult r =
        step::read_native(read_bytes(fixture_dir() / "native" / "flange_3_v1.bsm"), "v1.bsm");
    REQUIRE(r.has_brep());
    CHECK(r.every_placement);
    CHECK(r.assembly.empty());
    CHECK(r.placements_total() == r.solids.size());
}

TEST_CASE("a newer major version is refused; a newer minor's unknown sections are skipped",
          "[native]") {
    const step::ImportResult a = step::import_file(fixture_dir() / "step" / "cube.step");
    const std::string bytes = step::write_native(a);
    {
        std::string newer = bytes;
        put_u32(newer, 8, 2u | (0u << 16));
        reseal(newer);
        const std::string why = native_error(step::read_native(newer, "newer.bsm"));
        CHECK_THAT(why, Catch::Contains("header at byte 8") &&
                            Catch::Contains("version 2.0 is newer than this reader (1.1)"));
    }
    {
        // Format 1.3, as a later brepscope might write it: every 1.1 section plus one more.
        const native::FileReader old(bytes);
        native::FileWriter w;
        for (const native::SectionEntry& e : old.sections()) {
            w.add(e.tag, std::string(old.payload(e.tag)));
        }
        w.add("ZZZZ", "a section this reader does not know");
        std::string later = w.finish();
        put_u32(later, 8, 1u | (3u << 16));
        reseal(later);
        const step::ImportResult b = step::read_native(later, "later.bsm");
        REQUIRE(b.has_brep());
        CHECK(model_difference(a.model, b.model) == "");
    }
}

TEST_CASE("a truncated native file is refused at every length, naming where it stopped",
          "[native]") {
    const step::ImportResult a = step::import_file(fixture_dir() / "step" / "cylinder.step");
    const std::string bytes = step::write_native(a);
    for (std::size_t n = 0; n < bytes.size(); n += 37) {
        INFO("length " << n);
        const step::ImportResult r = step::read_native(bytes.substr(0, n), "cut.bsm");
        REQUIRE_FALSE(r.has_brep());
        if (n < native::kHeaderBytes) {
            CHECK_THAT(r.diagnostics.at(0).message, Catch::Contains("header"));
        } else {
            CHECK_THAT(r.diagnostics.at(0).message, Catch::Contains("(truncated)"));
        }
    }
}

TEST_CASE("one flipped bit anywhere in a native file is caught", "[native]") {
    const step::ImportResult a = step::import_file(fixture_dir() / "step" / "torus.step");
    const std::string bytes = step::write_native(a);
    // Each section's first byte, and bytes spread through the file.
    const native::FileReader file(bytes);
    for (const native::SectionEntry& e : file.sections()) {
        if (e.length == 0) {
            continue;
        }
        std::string bad = bytes;
        bad[e.offset] = static_cast<char>(bad[e.offset] ^ 0x04);
        const std::string why = native_error(step::read_native(bad, "bad.bsm"));
        CHECK_THAT(why, Catch::Contains(e.tag + " at byte " + std::to_string(e.offset) +
                                        ": section checksum mismatch"));
    }
    for (std::size_t at = 0; at < bytes.size(); at += 53) {
        std::string bad = bytes;
        bad[at] = static_cast<char>(bad[at] ^ 0x01);
        const step::ImportResult r = step::read_native(bad, "bad.bsm");
        // Padding between sections is not checksummed; every byte that carries data is.
        if (r.has_brep()) {
            CHECK(model_difference(r.model, a.model) == "");
        }
    }
}

TEST_CASE("damage behind valid checksums is refused by the reader's own checks", "[native]") {
    const step::ImportResult a = step::import_file(fixture_dir() / "step" / "cube.step");
    const std::string bytes = step::write_native(a);
    const auto refused = [&](const char* tag, std::size_t record_offset, std::uint32_t value) {
        std::string bad = bytes;
        const auto [offset, length] = section_at(bad, tag);
        REQUIRE(record_offset + 4 <= length);
        put_u32(bad, offset + record_offset, value);
        reseal(bad);
        return native_error(step::read_native(bad, "bad.bsm"));
    };
    SECTION("an id beyond its arena") {
        // HALF: u64 count, then records of six u32 ids and a flag byte; the first id is the edge.
        const std::string why = refused("HALF", 8, 100000);
        CHECK_THAT(why,
                   Catch::Contains("HALF at byte") && Catch::Contains("edge id 100000 beyond the"));
    }
    SECTION("a count larger than the section") {
        std::string bad = bytes;
        const auto [offset, length] = section_at(bad, "VERT");
        put_u64(bad, offset, 1ull << 60);
        reseal(bad);
        const std::string why = native_error(step::read_native(bad, "bad.bsm"));
        CHECK_THAT(why, Catch::Contains("VERT at byte " + std::to_string(offset)) &&
                            Catch::Contains("does not fit"));
    }
    SECTION("a loop whose next link leaves its cycle") {
        // The first half-edge's `next` (third id) pointed at itself: ids in range, cycles
        // broken. The structural rules find it.
        const std::string why = refused("HALF", 8 + 8, 0);
        CHECK_THAT(why, Catch::Contains("the topology is inconsistent"));
    }
    SECTION("an edge that runs a million turns of its circle") {
        // EDGE: u64 count, then start, end, curve (u32), range lo, hi (f64), ...; the
        // cube's edges are lines (unbounded), the torus's circles.
        const step::ImportResult t = step::import_file(fixture_dir() / "step" / "torus.step");
        std::string bad = step::write_native(t);
        const auto [offset, length] = section_at(bad, "EDGE");
        const double far = 1e6 * 2 * std::numbers::pi;
        std::memcpy(bad.data() + offset + 8 + 12 + 8, &far, 8);
        reseal(bad);
        CHECK_THAT(native_error(step::read_native(bad, "bad.bsm")),
                   Catch::Contains("runs more than one turn of its periodic curve"));
    }
    SECTION("a vertex at 1e300, which the STEP import refuses too") {
        std::string bad = bytes;
        const auto [offset, length] = section_at(bad, "VERT");
        const double far = 1e300;
        std::memcpy(bad.data() + offset + 8, &far, 8);
        reseal(bad);
        CHECK_THAT(native_error(step::read_native(bad, "bad.bsm")),
                   Catch::Contains("model: vertex 0 is defined with a length of 1e+300, beyond "
                                   "the 2.81475e+08 at which") &&
                       Catch::Contains("at which doubles resolve the tolerance"));
    }
    SECTION("an assembly root beyond the assembly's nodes") {
        // ASMB ends with the roots (u64 count, u32 each) and the u64 placement count.
        std::string bad = bytes;
        const auto [offset, length] = section_at(bad, "ASMB");
        put_u32(bad, offset + length - 12, 7);
        reseal(bad);
        CHECK_THAT(native_error(step::read_native(bad, "bad.bsm")),
                   Catch::Contains("ASMB at byte " + std::to_string(offset + length - 12)) &&
                       Catch::Contains("an assembly root names node 7 beyond the 1 in the file"));
    }
    SECTION("a solid whose shell list names a shell that is not its own") {
        // SHEL: u64 count, then the solid id first: the cube's shell made a free shell.
        const std::string why = refused("SHEL", 8, 0xFFFFFFFFu);
        CHECK_THAT(why, Catch::Contains("SOLD at byte") &&
                            Catch::Contains("solid 0's shell list does not end in its own"));
    }
    SECTION("an unknown flag bit") {
        std::string bad = bytes;
        const auto [offset, length] = section_at(bad, "SOLD");
        bad[offset + 8 + 4] = 0x7f;
        reseal(bad);
        CHECK_THAT(native_error(step::read_native(bad, "bad.bsm")),
                   Catch::Contains("unknown flag bits"));
    }
    SECTION("a circle radius of zero") {
        // torus.step has circles; replace the first circle's radius by 0.
        const step::ImportResult t = step::import_file(fixture_dir() / "step" / "torus.step");
        std::string bad = step::write_native(t);
        const auto [offset, length] = section_at(bad, "CURV");
        std::size_t at = offset + 8;
        REQUIRE(bad[at] == 1);  // the torus's first curve is a circle: kind, frame, radius
        const double zero = 0.0;
        std::memcpy(bad.data() + at + 1 + 12 * 8, &zero, 8);
        reseal(bad);
        CHECK_THAT(native_error(step::read_native(bad, "bad.bsm")),
                   Catch::Contains("CURV at byte " + std::to_string(at)) &&
                       Catch::Contains("circle radius must be positive"));
    }
}

TEST_CASE("reading options: lines kept on request, other units refused, p-curves noted",
          "[native]") {
    step::ImportOptions lines;
    lines.entity_lines = true;
    const step::ImportResult a = step::import_file(fixture_dir() / "step" / "cube.step", lines);
    REQUIRE_FALSE(a.entity_lines.empty());
    const std::string bytes = step::write_native(a);
    CHECK(step::read_native(bytes, "c.bsm").entity_lines.empty());
    CHECK(step::read_native(bytes, "c.bsm", lines).entity_lines == a.entity_lines);

    step::ImportOptions metres;
    metres.target_length_unit_m = 1.0;
    CHECK_THAT(native_error(step::read_native(bytes, "c.bsm", metres)),
               Catch::Contains("converting units on reading is not supported"));
    step::ImportOptions millimetres;
    millimetres.target_length_unit_m = a.length_unit_m;
    CHECK(step::read_native(bytes, "c.bsm", millimetres).has_brep());

    step::ImportOptions pcurves;
    pcurves.attach_pcurves = true;
    const step::ImportResult b = step::read_native(bytes, "c.bsm", pcurves);
    REQUIRE(b.has_brep());
    REQUIRE(b.diagnostics.size() == a.diagnostics.size() + 1);
    CHECK(b.diagnostics.back().severity == step::Severity::warning);
    CHECK_THAT(b.diagnostics.back().message, Catch::Contains("without the file's p-curves"));
}

TEST_CASE("not a native file, and a file that is not there", "[native]") {
    CHECK_THAT(native_error(step::read_native("ISO-10303-21;\n", "t.bsm")),
               Catch::Contains("header at byte 0: not a brepscope native file"));
    const step::ImportResult r = step::import_file("/nonexistent/part.bsm");
    REQUIRE_FALSE(r.has_brep());
    REQUIRE_FALSE(r.diagnostics.empty());
    CHECK(r.diagnostics[0].kind_name() == "io_error");
}

TEST_CASE("varints and zigzag varints round-trip every width, and a 65-bit one is refused",
          "[native]") {
    const std::uint64_t unsigned_values[] = {0,
                                             1,
                                             127,
                                             128,
                                             16383,
                                             16384,
                                             (1ull << 63) - 1,
                                             1ull << 63,
                                             std::numeric_limits<std::uint64_t>::max()};
    const std::int64_t signed_values[] = {0,
                                          1,
                                          -1,
                                          63,
                                          -64,
                                          64,
                                          -65,
                                          std::numeric_limits<std::int64_t>::max(),
                                          std::numeric_limits<std::int64_t>::min()};
    native::SectionWriter w;
    for (const std::uint64_t v : unsigned_values) {
        w.varint(v);
    }
    for (const std::int64_t v : signed_values) {
        w.zigzag(v);
    }
    const std::string bytes = w.bytes();
    native::SectionReader r("TEST", bytes, 0);
    for (const std::uint64_t v : unsigned_values) {
        CHECK(r.varint() == v);
    }
    for (const std::int64_t v : signed_values) {
        CHECK(r.zigzag() == v);
    }
    CHECK(r.at_end());
    // One byte below 128 and for small magnitudes of either sign.
    native::SectionWriter small;
    small.varint(127);
    small.zigzag(-64);
    CHECK(small.size() == 2);

    // The reader holds a view: the bytes must outlive it.
    const std::string too_long = std::string(9, '\xff') + std::string(1, '\x02');
    native::SectionReader bad("TEST", too_long, 100);
    CHECK_THROWS_WITH(bad.varint(), Catch::Contains("TEST at byte 100: a varint beyond 64 bits"));
    const std::string unfinished("\x80\x80", 2);
    native::SectionReader cut("TEST", unfinished, 0);
    CHECK_THROWS_WITH(cut.varint(), Catch::Contains("the section ends inside a varint"));
}
