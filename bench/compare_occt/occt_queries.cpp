// `compare_occt --queries`: brepscope's QueryIndex against Open CASCADE's point classifier,
// distance and ray intersector on every placed solid of each file (see occt_queries.hpp).
#include "occt_queries.hpp"

#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepClass3d_SolidClassifier.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRep_Builder.hxx>
#include <Bnd_Box.hxx>
#include <IntCurvesFace_ShapeIntersector.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Solid.hxx>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <gp_Lin.hxx>
#include <random>
#include <vector>

#include "brepscope/kernel/topology/query_index.hpp"
#include "brepscope/step/import.hpp"

namespace brepscope::bench {

namespace {

using Clock = std::chrono::steady_clock;

double micros(Clock::time_point a, Clock::time_point b, std::size_t n) {
    return std::chrono::duration<double, std::micro>(b - a).count() / static_cast<double>(n);
}

struct Row {
    std::string file;
    std::size_t agree = 0, disagree = 0, undecided = 0;
    std::size_t distances = 0, distance_off = 0;
    double worst_distance = 0.0;
    std::size_t rays = 0, ray_count_off = 0;
    double build_ms = 0.0, ours_classify = 0.0, occt_classify = 0.0;
    double ours_distance = 0.0, occt_distance = 0.0, ours_ray = 0.0, occt_ray = 0.0;
};

}  // namespace

int compare_queries(const std::vector<InputFile>& files, int points, int distances) {
    std::printf("%-32s %6s %6s %5s %5s %8s %8s %7s %9s %7s %7s %8s %7s\n", "file", "agree",
                "differ", "undec", "dist", "dist>1e-7", "worst", "rays", "hits diff", "build",
                "class", "distance", "ray");
    std::vector<double> classify_speed, distance_speed, ray_speed;
    std::size_t total_disagree = 0;
    for (const InputFile& f : files) {
        STEPControl_Reader reader;
        if (reader.ReadFile(f.path.string().c_str()) != IFSelect_RetDone)
            continue;
        reader.TransferRoots();
        const TopoDS_Shape shape = reader.OneShape();
        step::ImportOptions options;
        options.target_length_unit_m = 1e-3;  // OCCT's unit
        const step::ImportResult r = step::import_file(f.path, options);
        std::vector<TopoDS_Solid> solids;
        for (TopExp_Explorer ex(shape, TopAbs_SOLID); ex.More(); ex.Next())
            solids.push_back(TopoDS::Solid(ex.Current()));
        if (solids.empty() || r.solids.empty()) {
            std::printf("%-32s skipped (no solid)\n", f.name.c_str());
            continue;
        }
        TopoDS_Compound parts;
        BRep_Builder builder;
        builder.MakeCompound(parts);
        for (const TopoDS_Solid& so : solids)
            builder.Add(parts, so);
        // A point is inside the part when it is inside one of its placed solids (both sides
        // take the union; the solids of an assembly do not overlap).
        Bnd_Box box;
        for (const TopoDS_Solid& so : solids)
            BRepBndLib::Add(so, box);
        double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
        box.Get(x0, y0, z0, x1, y1, z1);
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        std::vector<Point3> pts;
        for (int i = 0; i < points; ++i)
            pts.emplace_back(x0 + (x1 - x0) * unit(rng), y0 + (y1 - y0) * unit(rng),
                             z0 + (z1 - z0) * unit(rng));
        Row row;
        row.file = f.name;
        const auto t0 = Clock::now();
        const topology::QueryIndex index(r.model, r.tolerance);
        const auto t1 = Clock::now();
        using topology::Containment;
        std::vector<Containment> ours;
        for (const Point3& p : pts) {
            Containment c = Containment::outside;
            for (const step::ImportedSolid& s : r.solids) {
                const Containment k =
                    index.classify(s.solid, s.placement.inverse() * p).containment;
                if (k == Containment::inside || k == Containment::on) {
                    c = k;
                    break;
                }
                if (k == Containment::unknown)
                    c = k;
            }
            ours.push_back(c);
        }
        const auto t2 = Clock::now();
        std::vector<TopAbs_State> occt;
        std::deque<BRepClass3d_SolidClassifier> classifiers;  // not movable: built in place
        for (const TopoDS_Solid& so : solids)
            classifiers.emplace_back(so);
        for (const Point3& p : pts) {
            TopAbs_State state = TopAbs_OUT;
            for (BRepClass3d_SolidClassifier& classifier : classifiers) {
                classifier.Perform(gp_Pnt(p.x(), p.y(), p.z()), r.tolerance.linear());
                const TopAbs_State k = classifier.State();
                if (k == TopAbs_IN || k == TopAbs_ON) {
                    state = k;
                    break;
                }
                if (k == TopAbs_UNKNOWN)
                    state = k;
            }
            occt.push_back(state);
        }
        const auto t3 = Clock::now();
        row.build_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
        row.ours_classify = micros(t1, t2, pts.size());
        row.occt_classify = micros(t2, t3, pts.size());
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const auto c = ours[i];
            if (occt[i] == TopAbs_ON || occt[i] == TopAbs_UNKNOWN || c == Containment::on ||
                c == Containment::unknown) {
                ++row.undecided;
            } else if ((occt[i] == TopAbs_IN) == (c == Containment::inside)) {
                ++row.agree;
            } else {
                ++row.disagree;
            }
        }
        // Distances from the points outside (OCCT's distance to a solid is 0 inside it).
        const std::size_t nd =
            std::min<std::size_t>(pts.size(), static_cast<std::size_t>(distances));
        std::vector<double> ours_d(nd), occt_d(nd);
        const auto t4 = Clock::now();
        for (std::size_t i = 0; i < nd; ++i) {
            ours_d[i] = -1.0;
            for (const step::ImportedSolid& so : r.solids) {
                const auto cp = index.closest(so.solid, so.placement.inverse() * pts[i]);
                if (cp && (ours_d[i] < 0.0 || cp->distance < ours_d[i]))
                    ours_d[i] = cp->distance;
            }
        }
        const auto t5 = Clock::now();
        for (std::size_t i = 0; i < nd; ++i) {
            BRepExtrema_DistShapeShape d(
                parts, BRepBuilderAPI_MakeVertex(gp_Pnt(pts[i].x(), pts[i].y(), pts[i].z())));
            d.Perform();
            occt_d[i] = d.IsDone() ? d.Value() : -1.0;
        }
        const auto t6 = Clock::now();
        row.ours_distance = micros(t4, t5, std::max<std::size_t>(nd, 1));
        row.occt_distance = micros(t5, t6, std::max<std::size_t>(nd, 1));
        for (std::size_t i = 0; i < nd; ++i) {
            if (ours[i] != Containment::outside || occt[i] != TopAbs_OUT)
                continue;
            ++row.distances;
            const double rel = std::abs(ours_d[i] - occt_d[i]) / std::max(1.0, occt_d[i]);
            row.worst_distance = std::max(row.worst_distance, rel);
            if (rel > 1e-7)
                ++row.distance_off;
        }
        // Rays from the points in a fixed direction: the number of hits (OCCT counts a hit
        // on an edge once per face, so a difference there is OCCT's).
        const Vector3 dir = Vector3(0.31, 0.52, 0.79).normalized();
        const auto t7 = Clock::now();
        std::vector<std::size_t> ours_hits(nd), occt_hits(nd);
        for (std::size_t i = 0; i < nd; ++i)
            for (const step::ImportedSolid& so : r.solids) {
                const Transform inv = so.placement.inverse();
                ours_hits[i] +=
                    index.ray_cast(so.solid, inv * pts[i], inv.linear() * dir, true).size();
            }
        const auto t8 = Clock::now();
        IntCurvesFace_ShapeIntersector intersector;
        intersector.Load(parts, r.tolerance.linear());
        for (std::size_t i = 0; i < nd; ++i) {
            intersector.Perform(gp_Lin(gp_Pnt(pts[i].x(), pts[i].y(), pts[i].z()),
                                       gp_Dir(dir.x(), dir.y(), dir.z())),
                                0.0, 1e300);
            occt_hits[i] = intersector.IsDone() ? static_cast<std::size_t>(intersector.NbPnt()) : 0;
        }
        const auto t9 = Clock::now();
        row.rays = nd;
        for (std::size_t i = 0; i < nd; ++i)
            row.ray_count_off += ours_hits[i] != occt_hits[i] ? 1 : 0;
        row.ours_ray = micros(t7, t8, std::max<std::size_t>(nd, 1));
        row.occt_ray = micros(t8, t9, std::max<std::size_t>(nd, 1));

        total_disagree += row.disagree;
        classify_speed.push_back(row.occt_classify / row.ours_classify);
        distance_speed.push_back(row.occt_distance / row.ours_distance);
        ray_speed.push_back(row.occt_ray / row.ours_ray);
        std::printf("%-32s %6zu %6zu %5zu %5zu %8zu %8.1e %7zu %9zu %6.1fms %6.0fx %7.0fx %6.1fx\n",
                    row.file.c_str(), row.agree, row.disagree, row.undecided, row.distances,
                    row.distance_off, row.worst_distance, row.rays, row.ray_count_off, row.build_ms,
                    classify_speed.back(), distance_speed.back(), ray_speed.back());
        std::fflush(stdout);
    }
    std::printf(
        "\n%d random points in each file's box (all its solids); classification differences in "
        "all: %zu "
        "(undecided: either says on or unknown); distances from the points both call outside; "
        "speed = OCCT's time per query / brepscope's, the index build not counted (its own "
        "column)\nmedian speed: classify %.1fx, distance %.0fx, ray %.1fx\n",
        points, total_disagree, median(classify_speed), median(distance_speed), median(ray_speed));
    return total_disagree == 0 ? 0 : 1;
}

}  // namespace brepscope::bench
