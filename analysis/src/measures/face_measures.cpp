#include "brepscope/analysis/measures/face_measures.hpp"

#include <algorithm>
#include <mutex>
#include <thread>

#include "brepscope/analysis/measures/tessellation.hpp"
#include "brepscope/kernel/topology/loop_geometry.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "measure_face.hpp"

namespace brepscope::analysis::measures {

using namespace topology;

struct FaceMeasures::Store {
    const Model* model;
    Tolerance tol;
    MassOptions options;
    ModelSampling sampling;
    Point3 ref = Point3::Zero();
    std::vector<FaceId> faces;  ///< every face of the model, ascending
    /// By face index, filled on first use.
    std::vector<std::optional<FaceTriangulation>> triangulations;
    std::vector<std::optional<FaceIntegrals>> integrals;
    /// By face index: its box as it lies, found on first use (the solid's box and a moved
    /// frame's both start from it). Guarded: readers may be many threads.
    std::vector<std::optional<Box3>> boxes;
    std::mutex box_mutex;

    Store(const Model& m, const Tolerance& t, const MassOptions& o)
        : model(&m), tol(t), options(o) {
        if (!(options.model_size > 0.0)) {
            options.model_size = measures::model_size(m);
        }
        for (const FaceId f : m.faces()) {
            faces.push_back(f);
        }
        sampling = detail::mass_sampling(m, faces, tol, options);
        ref = detail::reference_point(sampling, faces, m);
        triangulations.resize(m.face_capacity());
        integrals.resize(m.face_capacity());
        boxes.resize(m.face_capacity());
    }

    bool known(FaceId f) const { return f.index() < integrals.size() && model->contains(f); }

    void measure(FaceId f) {
        if (integrals[f.index()]) {
            return;
        }
        FaceTriangulation tri = detail::quadrature_triangulation(*model, f, sampling, tol);
        integrals[f.index()] =
            detail::measure_face(*model, f, tri, sampling, ref, tol, options, options.model_size);
        triangulations[f.index()] = std::move(tri);
    }

    const FaceIntegrals& at(FaceId f) {
        measure(f);
        return *integrals[f.index()];
    }

    Box3 box(FaceId f) {
        {
            const std::lock_guard<std::mutex> lock(box_mutex);
            if (boxes[f.index()]) {
                return *boxes[f.index()];
            }
        }
        measure(f);
        const Box3 b = detail::face_box_from(*model, f, *triangulations[f.index()], tol, nullptr);
        const std::lock_guard<std::mutex> lock(box_mutex);
        boxes[f.index()] = b;
        return b;
    }
};

FaceMeasures::FaceMeasures(const Model& model, const Tolerance& tol, const MassOptions& options)
    : model_(&model), store_(std::make_shared<Store>(model, tol, options)) {}

FaceMeasures::FaceMeasures(const Model& view, const FaceMeasures& file, Origins origins)
    : model_(&view), store_(file.store_), origins_(std::move(origins)) {
    if (file.origins_) {
        // A view of a view: compose, so every face still names file faces.
        const Origins inner = file.origins_;
        Origins outer = std::move(origins_);
        origins_ = [inner, outer](FaceId f) {
            std::vector<FaceId> out;
            for (const FaceId g : outer(f)) {
                const std::vector<FaceId> h = inner(g);
                out.insert(out.end(), h.begin(), h.end());
            }
            std::sort(out.begin(), out.end());
            out.erase(std::unique(out.begin(), out.end()), out.end());
            return out;
        };
    }
}

std::vector<FaceId> FaceMeasures::file_faces(FaceId f) const {
    return origins_ ? origins_(f) : std::vector<FaceId>{f};
}

const Tolerance& FaceMeasures::tolerance() const {
    return store_->tol;
}

const Point3& FaceMeasures::reference_point() const {
    return store_->ref;
}

double FaceMeasures::model_size() const {
    return store_->options.model_size;
}

FaceIntegrals FaceMeasures::integrals(FaceId f) const {
    if (!origins_) {
        if (!store_->known(f)) {
            FaceIntegrals none;
            none.face = f;
            none.problem = "no such face";
            return none;
        }
        return store_->at(f);
    }
    FaceIntegrals out;
    out.face = f;
    const std::vector<FaceId> from = file_faces(f);
    if (from.empty()) {
        out.problem = "the face stands for no face of the file";
        return out;
    }
    for (const FaceId g : from) {
        if (!store_->known(g)) {
            out.problem = "the face stands for no face of the file";
            continue;
        }
        const FaceIntegrals& fi = store_->at(g);
        if (!fi.ok()) {
            if (out.problem.empty()) {
                out.problem = fi.problem;
            }
            continue;
        }
        out.area += fi.area;
        out.first_moment += fi.first_moment;
        out.flux += fi.flux;
        out.second_flux += fi.second_flux;
        out.vector_area += fi.vector_area;
        out.first_flux += fi.first_flux;
        out.area_error += fi.area_error;
        out.flux_error += fi.flux_error;
        out.area_uncertainty += fi.area_uncertainty;
        out.flux_uncertainty += fi.flux_uncertainty;
        if (!fi.remark.empty()) {
            out.remark += (out.remark.empty() ? "" : "; ") + fi.remark;
        }
        out.triangles += fi.triangles;
        out.normal_along_uv = fi.normal_along_uv;
    }
    return out;
}

std::optional<UvLoop> FaceMeasures::loop_image(LoopId loop) const {
    const Model& m = *model_;
    if (origins_ || !m.contains(loop) || !m.loop(loop).first.valid()) {
        return std::nullopt;
    }
    const FaceId f = m.loop(loop).face;
    if (!store_->known(f)) {
        return std::nullopt;
    }
    store_->measure(f);
    const std::optional<FaceTriangulation>& tri = store_->triangulations[f.index()];
    if (!tri || !tri->domain.ok() || tri->domain.band_cut || !tri->domain.remark.empty()) {
        return std::nullopt;
    }
    const Surface& s = m.face_surface(f);
    const Tolerance& tol = store_->tol;
    if (closes_in_u(s, tol) && !is_u_periodic(s)) {
        return std::nullopt;
    }
    if (closes_in_v(s, tol) && !is_v_periodic(s)) {
        return std::nullopt;
    }
    const auto it = std::find_if(tri->domain.loops.begin(), tri->domain.loops.end(),
                                 [&](const DomainLoop& dl) { return dl.loop == loop; });
    if (it == tri->domain.loops.end()) {
        return std::nullopt;
    }
    const DomainLoop& dl = *it;
    const Singularities sing = singularities(s, tol);
    const std::vector<HalfEdgeId> hs = loop_half_edges(m, loop);
    for (const HalfEdgeId h : hs) {
        const Edge& e = m.edge(m.half_edge(h).edge);
        if (e.degenerate || !m.contains(e.curve)) {
            return std::nullopt;
        }
        const VertexId v = m.end_vertex(h);
        for (const Singularity& sg : sing) {
            if (m.contains(v) && tol.same_point(m.vertex(v).point, sg.point)) {
                return std::nullopt;
            }
        }
    }
    UvLoop out;
    out.closed = dl.closed;
    for (std::size_t i = 0; i < dl.points.size(); ++i) {
        if (dl.source[i] == UvSource::pole || dl.source[i] == UvSource::gap) {
            return std::nullopt;
        }
        out.from_pcurves = out.from_pcurves && dl.source[i] == UvSource::pcurve;
        const HalfEdgeId h = dl.points[i].half_edge;
        if (out.pieces.empty() || out.pieces.back() != h) {
            out.pieces.push_back(h);
            out.piece_start.push_back(out.points.size());
        }
        out.points.push_back(dl.points[i].uv);
    }
    // Every half-edge of the loop, in its order, each once: else the domain read the loop
    // some other way.
    if (out.pieces.size() != hs.size()) {
        return std::nullopt;
    }
    const auto first = std::find(hs.begin(), hs.end(), out.pieces.front());
    if (first == hs.end()) {
        return std::nullopt;
    }
    const auto offset = static_cast<std::size_t>(first - hs.begin());
    for (std::size_t k = 0; k < hs.size(); ++k) {
        if (out.pieces[k] != hs[(offset + k) % hs.size()]) {
            return std::nullopt;
        }
    }
    return out;
}

std::optional<double> FaceMeasures::area(FaceId f) const {
    const FaceIntegrals fi = integrals(f);
    if (!fi.ok()) {
        return std::nullopt;
    }
    return fi.area;
}

// The point face_mass_table takes the moments of these faces about (the centre of their
// sampled edges' box), so that a shell's volume is the same from both: a shell that does not
// quite close would otherwise take in its gaps times the lever arm to a far point.
Point3 FaceMeasures::centre_of(std::span<const FaceId> faces) const {
    std::vector<FaceId> known;
    for (const FaceId f : faces) {
        for (const FaceId g : file_faces(f)) {
            if (store_->known(g)) {
                known.push_back(g);
            }
        }
    }
    return detail::reference_point(store_->sampling, known, *store_->model);
}

MassTable FaceMeasures::table(std::span<const FaceId> faces) const {
    MassTable t;
    t.faces.reserve(faces.size());
    for (const FaceId f : faces) {
        t.faces.push_back(integrals(f));
    }
    const Point3 centre = centre_of(faces);
    for (FaceIntegrals& fi : t.faces) {
        fi = detail::about(fi, store_->ref, centre);
    }
    t.total = detail::total_of(t.faces, centre);
    return t;
}

MassTable FaceMeasures::solid_table(SolidId solid) const {
    std::vector<FaceId> faces;
    for (const ShellId sh : solid_shells(*model_, solid)) {
        for (const FaceId f : shell_faces(*model_, sh)) {
            faces.push_back(f);
        }
    }
    return table(faces);
}

std::optional<double> FaceMeasures::shell_volume_as_written(ShellId shell) const {
    const std::vector<FaceId> faces = shell_faces(*model_, shell);
    if (faces.empty()) {
        return std::nullopt;
    }
    std::vector<FaceIntegrals> parts;
    std::vector<FaceId> of;
    for (const FaceId f : faces) {
        const std::vector<FaceId> from = file_faces(f);
        for (const FaceId g : from) {
            if (!store_->known(g)) {
                return std::nullopt;
            }
            parts.push_back(store_->at(g));
            of.push_back(g);
            if (!parts.back().ok()) {
                return std::nullopt;
            }
        }
    }
    const Point3 centre = centre_of(faces);
    double flux = 0.0;
    for (std::size_t k = 0; k < parts.size(); ++k) {
        // The flux was taken with each face's normal as its loops say; as written it is
        // the same_sense flag's, the opposite where the two disagree.
        const FaceIntegrals& fi = parts[k];
        const bool same_sense = store_->model->face(of[k]).same_sense;
        const bool used = store_->options.orient_by_loops ? fi.normal_along_uv : same_sense;
        const double about_centre = detail::about(fi, store_->ref, centre).flux;
        flux += used == same_sense ? about_centre : -about_centre;
    }
    return flux / 3.0;
}

Box3 FaceMeasures::face_box(FaceId f, const Transform* moved) const {
    Box3 box;
    const std::vector<FaceId> from = file_faces(f);
    // A motion that maps axes onto axes (a part already aligned with its own frame) moves
    // the box itself.
    const bool axis_motion = moved != nullptr && moved_box(Box3(), *moved, store_->tol);
    for (const FaceId g : from) {
        if (!store_->known(g)) {
            continue;
        }
        if (moved == nullptr) {
            box.extend(store_->box(g));
            continue;
        }
        if (axis_motion) {
            box.extend(*moved_box(store_->box(g), *moved, store_->tol));
            continue;
        }
        store_->measure(g);
        box.extend(detail::face_box_from(*store_->model, g, *store_->triangulations[g.index()],
                                         store_->tol, moved));
    }
    return box;
}

Box3 FaceMeasures::solid_box(SolidId solid) const {
    Box3 box;
    for (const ShellId sh : solid_shells(*model_, solid)) {
        for (const FaceId f : shell_faces(*model_, sh)) {
            box.extend(face_box(f));
        }
    }
    return box;
}

void FaceMeasures::measure_all(unsigned threads) const {
    Store& s = *store_;
    std::vector<FaceId> todo;
    for (const FaceId f : s.faces) {
        if (!s.integrals[f.index()]) {
            todo.push_back(f);
        }
    }
    if (threads == 0) {
        threads = std::max(1U, std::thread::hardware_concurrency());
    }
    threads = static_cast<unsigned>(std::min<std::size_t>(threads, todo.size()));
    if (threads <= 1) {
        for (const FaceId f : todo) {
            s.measure(f);
        }
        return;
    }
    // Faces dealt round the threads; each writes only its own faces' slots.
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t) {
        pool.emplace_back([&s, &todo, t, threads] {
            for (std::size_t i = t; i < todo.size(); i += threads) {
                s.measure(todo[i]);
            }
        });
    }
    for (std::thread& th : pool) {
        th.join();
    }
}

}  // namespace brepscope::analysis::measures
