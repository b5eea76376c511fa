#include "fuzz_native.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>

#include "brepscope/kernel/topology/validator.hpp"
#include "brepscope/step/import.hpp"
#include "brepscope/step/native_document.hpp"
#include "support/native_bytes.hpp"
#include "support/same_model.hpp"

namespace brepscope::fuzz {

namespace {

[[noreturn]] void finding(const std::string& what) {
    std::fprintf(stderr, "fuzz_native: finding: %s\n", what.c_str());
    std::abort();
}

void run_one(std::string_view bytes, NativeCounts& counts, bool validate) {
    step::ImportResult r;
    try {
        r = step::read_native(bytes, "fuzz.bsm");
    } catch (const std::exception& e) {
        finding(std::string("read_native threw: ") + e.what());
    }
    // A refusal is read_native's own: no model and its one native_format error. Anything
    // else loaded, whatever the diagnostics its DIAG section carries (a mutated one may
    // hold any), and goes through every check below, placed solids or not.
    const bool refused = !r.has_brep() && r.model.vertex_capacity() == 0 &&
                         r.model.face_capacity() == 0 && r.diagnostics.size() == 1 &&
                         r.diagnostics[0].kind == step::ImportDiagnosticKind::native_format &&
                         r.diagnostics[0].message.starts_with("cannot read the native file");
    if (refused) {
        return;
    }
    ++counts.loaded;
    // The rules themselves, not check_structure(): the loader already went through its
    // screen, and a screen that passed a broken model must not be the judge of it.
    topology::CheckOptions rules_only;
    rules_only.geometry = false;
    for (const topology::Diagnostic& d : topology::check(r.model, r.tolerance, rules_only)) {
        if (d.kind != topology::DiagnosticKind::loop_vertex_gap) {
            finding("a loaded model breaks a structural rule: " + topology::format(d));
        }
    }
    const std::string again = step::write_native(r);
    const step::ImportResult back = step::read_native(again, "fuzz.bsm");
    if (!back.has_brep() && r.has_brep()) {
        finding("a loaded model, written again, does not load: " +
                (back.diagnostics.empty() ? std::string() : back.diagnostics.back().message));
    }
    const std::string difference = test_support::model_difference(r.model, back.model);
    if (!difference.empty()) {
        finding("a loaded model, written and read again, changed: " + difference);
    }
    if (step::write_native(back) != again) {
        finding("writing a loaded model is not a fixpoint");
    }
    if (!validate) {
        return;
    }
    try {
        (void)topology::check(r.model, r.tolerance);
    } catch (const std::exception&) {
        ++counts.validator_errors;
    }
}

}  // namespace

std::vector<std::string> native_seeds(const std::string& fixture_dir) {
    std::vector<std::string> seeds;
    for (const char* name :
         {"cube.step", "cylinder.step", "cone_apex_vertex_loop.step", "sphere_vertex_loop.step",
          "torus.step", "cylinder_half_nurbs.step", "tetrahedron.step", "flange_3.step"}) {
        const step::ImportResult r = step::import_file(std::filesystem::path(fixture_dir) / name);
        if (r.has_brep()) {
            seeds.push_back(step::write_native(r));
        }
    }
    return seeds;
}

void run_native(std::string_view bytes, NativeCounts& counts, bool validate) {
    ++counts.runs;
    run_one(bytes, counts, validate);
    std::string resealed(bytes);
    test_support::reseal(resealed);
    if (resealed != bytes) {
        run_one(resealed, counts, validate);
    }
}

std::string mutate_native(const std::vector<std::string>& seeds, std::mt19937_64& rng) {
    std::string b = seeds[rng() % seeds.size()];
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits && !b.empty(); ++k) {
        // Past the header most of the time: that is where the decoders are.
        const std::size_t at =
            b.size() > 48 && rng() % 8 != 0 ? 40 + rng() % (b.size() - 40) : rng() % b.size();
        switch (rng() % 6) {
            case 0:
                b[at] = static_cast<char>(b[at] ^ (1 << (rng() % 8)));
                break;
            case 1: {
                static const std::uint32_t ids[] = {0u, 1u,          2u,          3u,
                                                    7u, 0x7FFFFFFFu, 0xFFFFFFFEu, 0xFFFFFFFFu};
                if (at + 4 <= b.size()) {
                    test_support::put_u32(b, at, ids[rng() % std::size(ids)]);
                }
                break;
            }
            case 2: {
                static const double reals[] = {0.0,
                                               -0.0,
                                               1.0,
                                               -1.0,
                                               1e308,
                                               -1e308,
                                               5e-324,
                                               std::numeric_limits<double>::infinity(),
                                               std::numeric_limits<double>::quiet_NaN(),
                                               1e-300,
                                               3.141592653589793};
                if (at + 8 <= b.size()) {
                    std::memcpy(b.data() + at, &reals[rng() % std::size(reals)], 8);
                }
                break;
            }
            case 3: {
                static const std::uint64_t counts[] = {0ull,       1ull,       2ull, 1000ull,
                                                       1ull << 32, 1ull << 60, ~0ull};
                if (at + 8 <= b.size()) {
                    test_support::put_u64(b, at, counts[rng() % std::size(counts)]);
                }
                break;
            }
            case 4:
                b.resize(at);
                break;
            default: {
                const std::size_t n = 1 + rng() % 64;
                if (at + n <= b.size()) {
                    b.insert(at, b.substr(at, n));
                }
                break;
            }
        }
    }
    if (rng() % 10 != 0) {
        test_support::reseal(b);
    }
    return b;
}

}  // namespace brepscope::fuzz
