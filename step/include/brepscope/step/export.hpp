#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::step {

/// The application protocol an exported file declares (its FILE_SCHEMA).
enum class Schema : std::uint8_t {
    ap214,  ///< AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }
    ap203,  ///< CONFIG_CONTROL_DESIGN
};
/// "AUTOMOTIVE_DESIGN" or "CONFIG_CONTROL_DESIGN".
std::string_view schema_name(Schema schema);

/// What the kernel model does not carry itself: its length unit, its tolerance, names.
struct WriteOptions {
    /// The model's length unit in metres (ImportResult::length_unit_m): millimetres, metres,
    /// centimetres, micrometres and kilometres are written as SI units, inches and feet as
    /// CONVERSION_BASED_UNITs, anything else as a conversion-based unit named 'UNIT'.
    double length_unit_m = 1e-3;
    /// UNCERTAINTY_MEASURE_WITH_UNIT is tolerance.linear() in the length unit.
    Tolerance tolerance;
    /// PRODUCT id and name, and the shape representation's name.
    std::string product_name = "brepscope";
    /// FILE_NAME name and time stamp (fixed by default, so output is byte-deterministic).
    std::string file_name = "brepscope.stp";
    std::string time_stamp = "1970-01-01T00:00:00";
};

/// The model as an ISO 10303-21 exchange structure: units and uncertainty, one PRODUCT with
/// a PRODUCT_DEFINITION whose SHAPE_DEFINITION_REPRESENTATION is an
/// ADVANCED_BREP_SHAPE_REPRESENTATION holding every solid (MANIFOLD_SOLID_BREP, or
/// BREP_WITH_VOIDS with ORIENTED_CLOSED_SHELL voids). Solids placed by instances other than
/// a single identity placement are written once each, in their own representation, and
/// placed by MAPPED_ITEMs. Free shells go in a SHELL_BASED_SURFACE_MODEL of a
/// MANIFOLD_SURFACE_SHAPE_REPRESENTATION related to the main one.
///
/// Every curve and surface kind is written (rational B-splines as complex instances); edges
/// as EDGE_CURVE on their 3D curve with same_sense; half-edges as ORIENTED_EDGEs. Degenerate
/// edges (poles) have no STEP counterpart and are left out of their loops, which then pass
/// through the pole vertex, as most exporters write it; a loop of degenerate edges only
/// becomes a VERTEX_LOOP. Half-edges' p-curves are written as PCURVEs of a SURFACE_CURVE
/// (SEAM_CURVE for a seam) on the face's surface: 2D LINE, CIRCLE / ELLIPSE (when they turn
/// counter-clockwise in (u, v), as a STEP 2D placement does; others are left out) and
/// B-splines, in radians and model units, same-parameter with the edge's 3D curve.
///
/// Deterministic: entity ids follow the model's arena order (geometry, then vertices, edges,
/// faces, shells, solids), so the same model gives the same bytes. Throws
/// std::invalid_argument when the model holds geometry STEP cannot express (non-finite
/// coordinates) or the length unit is not positive.
std::string write_string(const topology::Model& model, Schema schema,
                         const WriteOptions& options = {});

/// write_string() to a file; throws std::runtime_error when the file cannot be written.
void write(const topology::Model& model, const std::filesystem::path& path,
           Schema schema = Schema::ap214, const WriteOptions& options = {});

}  // namespace brepscope::step
