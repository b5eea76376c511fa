#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "brepscope/analysis/measures/bounding_box.hpp"
#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::topology {
struct UvLoop;
}

namespace brepscope::analysis::measures {

/// Every face of one model measured once, when first asked for, and shared by all the
/// analyses of the model: one sampling of the model's edges, then per face one quadrature
/// triangulation, from which come both its integrals (at `options`, moments about one
/// reference point for the whole model) and its tight box (also of the face rigidly moved:
/// the same triangulation, its points moved).
///
/// A view of the model (its maximal faces, topology::maximal_view) measures nothing itself:
/// each of its faces gives the sums over the file faces it stands for.
///
/// Lazy reads fill a cache and are not thread-safe; measure_all() fills it first, on
/// several threads if asked (each face's values do not depend on the others' or on the
/// number of threads), after which any number of threads may read.
class FaceMeasures {
  public:
    /// `model` must outlive this object. options.model_size is resolved here when 0.
    FaceMeasures(const topology::Model& model, const Tolerance& tol,
                 const MassOptions& options = {});
    /// The faces of `view`, each standing for the faces origins(view_face) of file's model.
    /// `view` and `file` must outlive this object.
    using Origins = std::function<std::vector<topology::FaceId>(topology::FaceId)>;
    FaceMeasures(const topology::Model& view, const FaceMeasures& file, Origins origins);

    const topology::Model& model() const { return *model_; }
    const Tolerance& tolerance() const;
    /// The model size (bounding-box diagonal) the relative settings refer to.
    double model_size() const;
    /// The point the integrals' moments are taken about.
    const Point3& reference_point() const;

    /// Face f's integrals (problem set when it, or one of the file faces it stands for,
    /// could not be measured; then the values are those of the measured ones).
    FaceIntegrals integrals(topology::FaceId f) const;
    std::optional<double> area(topology::FaceId f) const;
    /// Totals over `faces` with each face's integrals kept, as face_mass_table gives them
    /// (but about this object's one reference point).
    MassTable table(std::span<const topology::FaceId> faces) const;
    MassTable solid_table(topology::SolidId solid) const;
    /// The volume a closed shell encloses with each face's normal as its same_sense flag
    /// says (not as its loops say): the validator's inverted-shell hook. Nullopt when a face
    /// could not be measured.
    std::optional<double> shell_volume_as_written(topology::ShellId shell) const;

    /// The (u, v) image of edge loop `loop` of the file model as the face's domain has it
    /// (the polygon the integrals are taken over), in the validator's form: the
    /// CheckOptions::loop_image hook. Nullopt where the domain reads the loop otherwise than
    /// the file writes it (a pole jump chosen, a band cut, a gap closed, a degenerate edge,
    /// a vertex at a singular point, a surface that closes without being periodic) or has
    /// none: there the validator images the loop itself. Only for the file model.
    std::optional<topology::UvLoop> loop_image(topology::LoopId loop) const;

    /// Tight box of face f (bounding_box.hpp), or of f moved by `moved`.
    Box3 face_box(topology::FaceId f, const Transform* moved = nullptr) const;
    Box3 solid_box(topology::SolidId solid) const;

    /// Measures every face not measured yet, on `threads` threads (0: one per core).
    void measure_all(unsigned threads = 1) const;

  private:
    struct Store;
    Point3 centre_of(std::span<const topology::FaceId> faces) const;
    /// The file faces face f stands for (itself for the file model).
    std::vector<topology::FaceId> file_faces(topology::FaceId f) const;
    const topology::Model* model_;
    std::shared_ptr<Store> store_;  ///< the file model's faces (shared with its views)
    Origins origins_;               ///< empty for the file model itself
};

}  // namespace brepscope::analysis::measures
