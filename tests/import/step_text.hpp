// Hand-written STEP text for the import tests: a file around DATA entities, a units
// context, a small faceted tetrahedron, and the diagnostics as text.
#pragma once

#include <catch2/catch.hpp>

#include <optional>
#include <string>
#include <string_view>

#include "brepscope/step/import.hpp"

namespace brepscope::step::test_text {

inline std::string file(const std::string& data) {
    return "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\n"
           "FILE_NAME('t.stp','2024-01-01T00:00:00',(''),(''),'','','');\n"
           "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));\nENDSEC;\nDATA;\n" +
           data + "ENDSEC;\nEND-ISO-10303-21;\n";
}

// A representation context with the given length / angle unit entities (#900..#909).
inline std::string context(const std::string& length_unit, const std::string& angle_unit,
                           const std::string& uncertainty = "1.E-05") {
    return "#900=(GEOMETRIC_REPRESENTATION_CONTEXT(3) GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT((#903)) "
           "GLOBAL_UNIT_ASSIGNED_CONTEXT((#901,#902)) REPRESENTATION_CONTEXT('',''));\n" +
           length_unit + angle_unit + "#903=UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(" +
           uncertainty + "),#901,'distance_accuracy_value','');\n";
}
inline const std::string kMillimetre =
    "#901=(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MILLI.,.METRE.));\n";
inline const std::string kRadian = "#902=(NAMED_UNIT(*) PLANE_ANGLE_UNIT() SI_UNIT($,.RADIAN.));\n";

// A tetrahedron with corners o, o + s x, o + s y, o + s z, as FACE_SURFACEs on PLANEs bounded
// by POLY_LOOPs; ids from `base`. Returns the entity text; the shell is #base.
inline std::string tetra(int base, double s, double o) {
    auto id = [&](int k) { return "#" + std::to_string(base + k); };
    auto num = [](double v) {
        std::string t = std::to_string(v);
        return t;
    };
    std::string d;
    d += id(0) + "=CLOSED_SHELL('',(" + id(20) + "," + id(21) + "," + id(22) + "," + id(23) +
         "));\n";
    d += id(1) + "=CARTESIAN_POINT('',(" + num(o) + "," + num(o) + "," + num(o) + "));\n";
    d += id(2) + "=CARTESIAN_POINT('',(" + num(o + s) + "," + num(o) + "," + num(o) + "));\n";
    d += id(3) + "=CARTESIAN_POINT('',(" + num(o) + "," + num(o + s) + "," + num(o) + "));\n";
    d += id(4) + "=CARTESIAN_POINT('',(" + num(o) + "," + num(o) + "," + num(o + s) + "));\n";
    d += id(5) + "=DIRECTION('',(0.,0.,-1.));\n";
    d += id(6) + "=DIRECTION('',(0.,-1.,0.));\n";
    d += id(7) + "=DIRECTION('',(-1.,0.,0.));\n";
    d += id(8) + "=DIRECTION('',(1.,1.,1.));\n";
    d += id(9) + "=AXIS2_PLACEMENT_3D(''," + id(1) + "," + id(5) + ",$);\n";
    d += id(10) + "=AXIS2_PLACEMENT_3D(''," + id(1) + "," + id(6) + ",$);\n";
    d += id(11) + "=AXIS2_PLACEMENT_3D(''," + id(1) + "," + id(7) + ",$);\n";
    d += id(12) + "=AXIS2_PLACEMENT_3D(''," + id(2) + "," + id(8) + ",$);\n";
    for (int k = 0; k < 4; ++k)
        d += id(13 + k) + "=PLANE(''," + id(9 + k) + ");\n";
    const char* loops[4][3] = {{"1", "3", "2"}, {"1", "2", "4"}, {"1", "4", "3"}, {"2", "3", "4"}};
    for (int k = 0; k < 4; ++k) {
        d += id(30 + k) + "=POLY_LOOP('',(" + id(std::stoi(loops[k][0])) + "," +
             id(std::stoi(loops[k][1])) + "," + id(std::stoi(loops[k][2])) + "));\n";
        d += id(40 + k) + "=FACE_OUTER_BOUND(''," + id(30 + k) + ",.T.);\n";
        d += id(20 + k) + "=FACE_SURFACE('',(" + id(40 + k) + ")," + id(13 + k) + ",.T.);\n";
    }
    return d;
}

// A tetrahedron part (#1 in representation #2) and two placements: #500 at the origin,
// #503 at x = 10.
inline std::string part_and_placements() {
    return context(kMillimetre, kRadian) + "#1=MANIFOLD_SOLID_BREP('tet',#100);\n" +
           tetra(100, 1.0, 0.0) +
           "#2=ADVANCED_BREP_SHAPE_REPRESENTATION('part',(#1,#500),#900);\n"
           "#510=CARTESIAN_POINT('',(0.,0.,0.));\n#512=CARTESIAN_POINT('',(10.,0.,0.));\n"
           "#513=DIRECTION('',(0.,0.,1.));\n#514=DIRECTION('',(1.,0.,0.));\n"
           "#500=AXIS2_PLACEMENT_3D('',#510,#513,#514);\n"
           "#503=AXIS2_PLACEMENT_3D('',#512,#513,#514);\n";
}

// `levels` representations #1000, #1010, ...: each places the next `uses` times (the
// first at the origin, the others at x = 10), the last places the part.
inline std::string nested(int levels, int uses) {
    std::string d = part_and_placements();
    for (int k = 0; k < levels; ++k) {
        const int base = 1000 + 10 * k;
        const int child = k + 1 < levels ? base + 10 : 2;
        const std::string map = "#" + std::to_string(base + 1);
        d += map + "=REPRESENTATION_MAP(#500,#" + std::to_string(child) + ");\n";
        std::string items = "#500";
        for (int u = 0; u < uses; ++u) {
            const std::string item = "#" + std::to_string(base + 2 + u);
            d += item + "=MAPPED_ITEM(''," + map + "," + (u == 0 ? "#500" : "#503") + ");\n";
            items += "," + item;
        }
        d += "#" + std::to_string(base) + "=SHAPE_REPRESENTATION('L" + std::to_string(k) + "',(" +
             items + "),#900);\n";
    }
    return d;
}

inline const ImportedSolid& only_solid(const ImportResult& r) {
    REQUIRE(r.solids.size() == 1);
    return r.solids.front();
}

inline std::string diagnostics_text(const ImportResult& r) {
    std::string s;
    for (const auto& d : r.diagnostics)
        s += to_string(d) + "\n";
    return s;
}

// How many of the import's diagnostics are of `kind` and say `text` (at `id`, when given).
inline std::size_t diagnostics_saying(const ImportResult& r, ImportDiagnosticKind kind,
                                      std::string_view text,
                                      std::optional<EntityId> id = std::nullopt) {
    std::size_t n = 0;
    for (const ImportDiagnostic& d : r.diagnostics)
        if (d.kind == kind && d.message.find(text) != std::string::npos && (!id || d.step_id == id))
            ++n;
    return n;
}

}  // namespace brepscope::step::test_text
