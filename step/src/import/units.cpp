// The file's length and angle units, read from its representation contexts (ISO 10303-41
// SI and conversion-based units), and how large a length its tolerance resolves.

#include "importer.hpp"

#include <array>

namespace brepscope::step::import_detail {

namespace {

// The si_unit_name values of ISO 10303-41.
bool is_si_unit_name(std::string_view n) {
    static constexpr std::array<std::string_view, 28> kNames = {
        "METRE",   "GRAM",           "SECOND", "AMPERE", "KELVIN",    "MOLE",  "CANDELA",
        "RADIAN",  "STERADIAN",      "HERTZ",  "NEWTON", "PASCAL",    "JOULE", "WATT",
        "COULOMB", "VOLT",           "FARAD",  "OHM",    "SIEMENS",   "WEBER", "TESLA",
        "HENRY",   "DEGREE_CELSIUS", "LUMEN",  "LUX",    "BECQUEREL", "GRAY",  "SIEVERT"};
    return std::find(kNames.begin(), kNames.end(), n) != kNames.end();
}

double si_prefix(std::string_view p) {
    static constexpr std::pair<std::string_view, double> kPrefixes[] = {
        {"EXA", 1e18},  {"PETA", 1e15},  {"TERA", 1e12},   {"GIGA", 1e9},
        {"MEGA", 1e6},  {"KILO", 1e3},   {"HECTO", 1e2},   {"DECA", 1e1},
        {"DECI", 1e-1}, {"CENTI", 1e-2}, {"MILLI", 1e-3},  {"MICRO", 1e-6},
        {"NANO", 1e-9}, {"PICO", 1e-12}, {"FEMTO", 1e-15}, {"ATTO", 1e-18}};
    for (const auto& [name, f] : kPrefixes) {
        if (name == p)
            return f;
    }
    throw MapError{ImportDiagnosticKind::units, "unknown SI prefix ." + std::string(p) + "."};
}

std::string length_unit_label(double metres) {
    struct Named {
        double m;
        const char* name;
    };
    // Exact values of the units exporters use; compared relatively because a file's
    // conversion factor (25.4 mm) goes through one multiplication.
    static constexpr Named kNames[] = {
        {1.0, "metre"},   {1e-2, "centimetre"}, {1e-3, "millimetre"}, {1e-6, "micrometre"},
        {0.0254, "inch"}, {0.3048, "foot"},     {1e3, "kilometre"}};
    constexpr double kRelative = 1e-9;  // far above one rounding, far below any unit ratio
    for (const Named& n : kNames) {
        if (std::abs(metres - n.m) <= kRelative * n.m)
            return n.name;
    }
    return "unit of " + std::to_string(metres) + " m";
}

std::string_view unit_kind_name(UnitKind k) {
    switch (k) {
        case UnitKind::length:
            return "length";
        case UnitKind::angle:
            return "plane angle";
        case UnitKind::solid_angle:
            return "solid angle";
        default:
            return "other";
    }
}

}  // namespace

Unit Importer::unit(const Entity& e, int depth) {
    if (depth > kMaxNestingDepth)
        throw MapError{ImportDiagnosticKind::units, "unit conversion chain too deep (a cycle?)"};
    used_[e.index()] = 1;
    Unit u;
    auto has = [&](std::string_view type) {
        if (!e.is_complex())
            return e.type() == type;
        return e.find_partial(type).has_value();
    };
    if (has("LENGTH_UNIT"))
        u.kind = UnitKind::length;
    else if (has("PLANE_ANGLE_UNIT"))
        u.kind = UnitKind::angle;
    else if (has("SOLID_ANGLE_UNIT"))
        u.kind = UnitKind::solid_angle;
    else
        u.kind = UnitKind::other;
    if (has("SI_UNIT")) {
        const List p = partial_params(e, "SI_UNIT", 2);
        const double prefix = p[0].is_enumeration() ? si_prefix(p[0].as_enumeration()) : 1.0;
        if (!p[1].is_enumeration())
            throw MapError{ImportDiagnosticKind::units, "SI_UNIT name is not an enumeration"};
        const std::string_view name = p[1].as_enumeration();
        if (!is_si_unit_name(name))
            throw MapError{ImportDiagnosticKind::units,
                           "unknown SI unit name ." + std::string(name) + "."};
        // A unit declared a length (or plane angle) unit must be the metre (radian): a
        // .MILLI. prefix on another name is no millimetre.
        if ((u.kind == UnitKind::length && name != "METRE") ||
            (u.kind == UnitKind::angle && name != "RADIAN") ||
            (u.kind == UnitKind::solid_angle && name != "STERADIAN"))
            throw MapError{ImportDiagnosticKind::units, "a " + std::string(unit_kind_name(u.kind)) +
                                                            " unit named ." + std::string(name) +
                                                            "."};
        if (name == "METRE") {
            u.kind = UnitKind::length;
        } else if (name == "RADIAN") {
            u.kind = UnitKind::angle;
        } else if (name == "STERADIAN") {
            u.kind = UnitKind::solid_angle;
        }
        u.factor = prefix;
        u.name = std::string(name);
        return u;
    }
    if (has("CONVERSION_BASED_UNIT")) {
        const List p = partial_params(e, "CONVERSION_BASED_UNIT", 2);
        u.name = text(p[0]);
        const Entity m = deref(p[1], "conversion_factor");
        u.factor = measure(m, u.kind, depth + 1);
        if (!(u.factor > 0.0) || !std::isfinite(u.factor))
            throw MapError{ImportDiagnosticKind::units,
                           "conversion factor of unit '" + u.name + "' is not a positive number"};
        return u;
    }
    throw MapError{ImportDiagnosticKind::units,
                   "unit " + ref_name(e) + " is neither SI nor conversion based"};
}

double Importer::measure(const Entity& m, UnitKind expected, int depth) {
    used_[m.index()] = 1;
    List p = m.is_complex() ? partial_params(m, "MEASURE_WITH_UNIT", 2) : params(m, 2);
    const double value = number(p[0], "value_component");
    const Unit u = unit(deref(p[1], "unit_component"), depth + 1);
    if (expected != UnitKind::none && u.kind != expected && u.kind != UnitKind::other)
        throw MapError{ImportDiagnosticKind::units, "measure of the wrong unit kind"};
    return value * u.factor;
}

void Importer::resolve_context(const Entity& ctx) {
    used_[ctx.index()] = 1;
    if (!ctx.is_complex())
        return;
    std::optional<double> len, ang;
    bool unreadable = false;
    if (auto p = ctx.find_partial("GLOBAL_UNIT_ASSIGNED_CONTEXT"); p && !p->parameters.empty()) {
        for (const Value v : list(p->parameters[0], "units")) {
            unreadable |= !guarded(ctx, [&] {
                const Unit u = unit(deref(v, "unit"), 0);
                if (u.kind == UnitKind::length)
                    len = u.factor;
                else if (u.kind == UnitKind::angle)
                    ang = u.factor;
            });
        }
    }
    if (!units_resolved_) {
        units_resolved_ = true;
        const double file_m = len.value_or(1e-3);
        if (!len)
            diag(ImportDiagnosticKind::units, Severity::warning, ctx,
                 unreadable ? "its length unit could not be read (the error above); lengths "
                              "are taken as millimetres"
                            : "no LENGTH_UNIT in the representation context; assuming "
                              "millimetres");
        const double model_m = options_.target_length_unit_m.value_or(file_m);
        scale_ = file_m / model_m;
        r_.length_unit_m = model_m;
        r_.length_unit_name = length_unit_label(model_m);
        angle_ = ang.value_or(1.0);
        r_.file_angle_unit_rad = angle_;
        context_length_m_ = file_m;
        context_angle_rad_ = angle_;
        if (auto p = ctx.find_partial("GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT");
            p && !p->parameters.empty()) {
            for (const Value v : list(p->parameters[0], "uncertainty")) {
                guarded(ctx, [&] {
                    const Entity um = deref(v, "uncertainty");
                    if (kind_of(um) != K::uncertainty)
                        return;
                    const double metres = measure(um, UnitKind::length, 0);
                    if (!(metres > 0.0))
                        throw MapError{ImportDiagnosticKind::units, "uncertainty not positive"};
                    if (!r_.tolerance_from_file) {
                        r_.tolerance = r_.tolerance.with_linear(metres / model_m);
                        r_.tolerance_from_file = true;
                    }
                });
            }
        }
        return;
    }
    // Another context: warn when it disagrees (geometry is mapped with the first).
    constexpr double kRelative = 1e-9;  // unit factors agree exactly or differ by >= 10x
    if (len && context_length_m_ && std::abs(*len - *context_length_m_) > kRelative * *len)
        diag(ImportDiagnosticKind::units, Severity::warning, ctx,
             "representation context with a different length unit; geometry uses the first "
             "context's unit");
    if (ang && context_angle_rad_ && std::abs(*ang - *context_angle_rad_) > kRelative * *ang)
        diag(ImportDiagnosticKind::units, Severity::warning, ctx,
             "representation context with a different angle unit; geometry uses the first "
             "context's unit");
}

}  // namespace brepscope::step::import_detail

namespace brepscope::step {

double resolved_length_limit(const Tolerance& tolerance, double length_unit_m) {
    constexpr double kCoordinateResolution = 16.0;
    constexpr double kFinestResolvedLengthM = 1e-9;
    const double resolved = std::max(tolerance.linear(), kFinestResolvedLengthM / length_unit_m);
    return resolved / (kCoordinateResolution * std::numeric_limits<double>::epsilon());
}

}  // namespace brepscope::step
