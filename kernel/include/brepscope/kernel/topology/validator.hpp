#pragma once

#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/diagnostic.hpp"
#include "brepscope/kernel/topology/loop_geometry.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::topology {

/// Points sampled along each edge for the edge-on-surface and p-curve rules (ends
/// included): an analytic curve off its surface deviates most at its middle or ends, and
/// nine points bound the deviation of a smooth curve to within a few percent.
inline constexpr int kDefaultSamplesPerEdge = 9;

struct CheckOptions {
    int samples_per_edge = kDefaultSamplesPerEdge;
    /// Run the geometric rules (off: structure only).
    bool geometry = true;
    /// Enclosed signed volume of a closed shell (positive when its faces point out of the
    /// region they bound). The measures issue provides it; with no hook the inverted-shell
    /// rule does not run. Outer shells must enclose positive volume, void shells negative.
    std::function<std::optional<double>(const Model&, ShellId)> shell_volume;
    /// Area of a face (its magnitude), for the zero-area rule: a caller that measures every
    /// face anyway (the analyses) gives its value here, so the face is not integrated a
    /// second time. Nullopt, or no hook, falls back to the kernel's own Green's-theorem area
    /// (face_area_estimate, then face_area near the limit).
    std::function<std::optional<double>(const Model&, FaceId)> face_area;
    /// The (u, v) image of an edge loop: a caller that images every face anyway (the
    /// analyses' face domains) gives it here, so the loop-crossing, orientation and
    /// zero-area rules read the same polygon the measures integrate, and no loop is imaged
    /// twice. Nullopt, or no hook, falls back to uv_loop().
    std::function<std::optional<UvLoop>(const Model&, LoopId)> loop_image;
};

/// The validator. Each diagnostic is one entity-level problem (see DiagnosticKind for which
/// entity each rule names). Rules are ordered structure first, then geometry, and a rule
/// does not re-report what an earlier one found: loops that are not cycles are not checked
/// for gaps, edges off a surface are not checked for p-curve agreement on it, self-crossing
/// loops are not checked for orientation or area. Output order is deterministic (rule, then
/// entity id); step_id is filled from the model's source ids.
std::vector<Diagnostic> check(const Model& model, const Tolerance& tol,
                              const CheckOptions& options = {});

/// The structural rules only: every invariant the Model's operations maintain (links,
/// radial and disk cycles, loop cycles and vertex continuity, face and shell lists).
std::vector<Diagnostic> check_structure(const Model& model);

/// Whether the structural rules certainly find nothing: one walk per cycle and list with a
/// mark per entity, in place of the rules' per-entity lists and sorts (check_structure runs
/// the rules only when this is false). True implies check_structure() is empty. It is
/// stricter than the rules in one harmless way (a vertex loop that holds half-edges is left
/// to the rules), so false means "ask the rules", not "broken".
bool structure_is_sound(const Model& model);

/// Raw B-spline data as a file states it, before building a BSplineCurve (whose
/// constructor throws on exactly these): knot count, decreasing knots, weight count and
/// signs, degree. One invalid_nurbs diagnostic per problem, naming `entity`.
std::vector<Diagnostic> check_bspline_curve_data(int degree, std::span<const double> knots,
                                                 std::size_t pole_count,
                                                 std::span<const double> weights,
                                                 EntityRef entity = {EntityKind::curve, 0});
std::vector<Diagnostic> check_bspline_surface_data(int u_degree, int v_degree,
                                                   std::span<const double> u_knots,
                                                   std::span<const double> v_knots,
                                                   std::size_t u_count, std::size_t v_count,
                                                   std::span<const double> weights,
                                                   EntityRef entity = {EntityKind::surface, 0});

}  // namespace brepscope::topology
