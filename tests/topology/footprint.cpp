// Memory per entity of the half-edge structure, and the footprint of a synthetic
// 100k-face model (a grid of boxes, each with its own planes, lines and p-curves, as a STEP
// import would hold them).
//
//   cmake --build build/release --target topology_footprint &&
//   build/release/tests/topology/topology_footprint

#include <malloc.h>

#include <chrono>
#include <cstdio>

#include "brepscope/kernel/topology/topology.hpp"

using namespace brepscope;
using namespace brepscope::topology;

int main(int argc, char** argv) {
    const std::size_t target_faces = argc > 1 ? std::stoul(argv[1]) : 100000;
    std::printf(
        "sizeof: Vertex %zu, Edge %zu, HalfEdge %zu, Loop %zu, Face %zu, Shell %zu, "
        "Solid %zu\n",
        sizeof(Vertex), sizeof(Edge), sizeof(HalfEdge), sizeof(Loop), sizeof(Face), sizeof(Shell),
        sizeof(Solid));
    std::printf("sizeof: Curve %zu, Surface %zu, PCurve %zu, Instance %zu\n", sizeof(Curve),
                sizeof(Surface), sizeof(PCurve), sizeof(Instance));

    const auto heap_before = mallinfo2().uordblks + mallinfo2().hblkhd;
    const auto t0 = std::chrono::steady_clock::now();
    Model m;
    std::size_t boxes = 0;
    for (; boxes * 6 < target_faces; ++boxes) {
        const double x = static_cast<double>(boxes % 100) * 2.0;
        const double y = static_cast<double>(boxes / 100) * 2.0;
        make_box(m, Frame(Point3(x, y, 0), Vector3::UnitZ(), Vector3::UnitX()), 1, 1, 1);
    }
    const auto t1 = std::chrono::steady_clock::now();
    const auto heap_after = mallinfo2().uordblks + mallinfo2().hblkhd;
    const TopologyCounts c = counts(m);
    const double faces = static_cast<double>(c.faces);
    std::printf(
        "model: %zu boxes, %zu faces, %zu edges, %zu half-edges, %zu vertices, "
        "%zu curves, %zu surfaces, %zu p-curves (built in %.2f s)\n",
        boxes, c.faces, c.edges, c.half_edges, c.vertices, m.curve_count(), m.surface_count(),
        m.pcurve_count(), std::chrono::duration<double>(t1 - t0).count());
    const double topo = static_cast<double>(c.vertices * sizeof(Vertex) + c.edges * sizeof(Edge) +
                                            c.half_edges * sizeof(HalfEdge) +
                                            c.loops * sizeof(Loop) + c.faces * sizeof(Face));
    const double geom =
        static_cast<double>(m.curve_count() * sizeof(Curve) + m.surface_count() * sizeof(Surface) +
                            m.pcurve_count() * sizeof(PCurve));
    std::printf(
        "topology records: %.1f MB (%.0f B/face); geometry records: %.1f MB "
        "(%.0f B/face)\n",
        topo / 1e6, topo / faces, geom / 1e6, geom / faces);
    std::printf("Model::memory_bytes (capacities): %.1f MB = %.0f B/face, %.0f B/edge\n",
                static_cast<double>(m.memory_bytes()) / 1e6,
                static_cast<double>(m.memory_bytes()) / faces,
                static_cast<double>(m.memory_bytes()) / static_cast<double>(c.edges));
    std::printf("heap growth (mallinfo2): %.1f MB = %.0f B/face\n",
                static_cast<double>(heap_after - heap_before) / 1e6,
                static_cast<double>(heap_after - heap_before) / faces);
    const auto t2 = std::chrono::steady_clock::now();
    const Model k = m.compacted();
    const auto t3 = std::chrono::steady_clock::now();
    std::printf("compacted copy: %.1f MB in %.3f s\n", static_cast<double>(k.memory_bytes()) / 1e6,
                std::chrono::duration<double>(t3 - t2).count());
    const auto t4 = std::chrono::steady_clock::now();
    const auto diags = check(m, Tolerance());
    const auto t5 = std::chrono::steady_clock::now();
    const MaximalView view = maximal_view(m, Tolerance());
    const auto t6 = std::chrono::steady_clock::now();
    std::printf("check: %zu diagnostics in %.2f s; maximal_view: %zu faces in %.2f s\n",
                diags.size(), std::chrono::duration<double>(t5 - t4).count(),
                counts(view.model).faces, std::chrono::duration<double>(t6 - t5).count());
    return diags.empty() ? 0 : 1;
}
