#pragma once

#include <string>
#include <string_view>

#include "brepscope/kernel/native/native_file.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::native {

/// Adds a model's sections to a file: every arena as held, removed entities included, in
/// arena order (VERT, EDGE, HALF, LOOP, FACE, SHEL, SOLD, INST, CURV, SURF, PCRV), and the
/// STEP #ids (SRCI). Deterministic: the same model gives the same bytes. Throws
/// std::invalid_argument for a model with a non-finite coordinate (which the reader would
/// refuse).
void write_model(FileWriter& file, const topology::Model& model);

/// The model the sections hold, arena for arena and bit for bit as written. Everything is
/// checked before use: each count against the bytes left, each id against its arena, each
/// flag byte, each real finite, each curve and surface as its constructor checks it (frames
/// orthonormal, radii positive, B-spline knots and weights consistent); then the validator's
/// structural rules (topology::check_structure) run, and any finding but a loop's vertex gap
/// (which the importer keeps, as the file says) refuses the file: a model whose cycles do
/// not close is not handed to code that walks them. Throws FormatError naming the section
/// and the offset.
topology::Model read_model(const FileReader& file);

/// A kernel model and the tolerance it was built with, as a file of its own (sections of
/// write_model and TOLR). For users of the kernel alone; brepscope's commands use the
/// STEP document file (brepscope/step/native_document.hpp), which adds the import's
/// findings, units and placements.
std::string write_model_file(const topology::Model& model, const Tolerance& tolerance);
struct ModelFile {
    topology::Model model;
    Tolerance tolerance;
};
ModelFile read_model_file(std::string_view bytes);

/// A rigid placement as 12 reals (the rotation column-major, then the translation); reading
/// checks that it is one (orthonormal within the default angular tolerance, not a
/// reflection).
void write_placement(SectionWriter& w, const Transform& t);
Transform read_placement(SectionReader& r);

/// Tolerance as three reals (linear, angular, parametric), in its own section payload.
void write_tolerance(SectionWriter& w, const Tolerance& tol);
Tolerance read_tolerance(SectionReader& r);

}  // namespace brepscope::native
