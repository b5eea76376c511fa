#include "solid_measures.hpp"

#include <algorithm>
#include <map>

#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/step/import.hpp"
#include "import_report.hpp"

namespace brepscope::cli {

bool measures_complete(const ImportMeasures& m) {
    return std::all_of(m.solids.begin(), m.solids.end(),
                       [](const SolidMeasures& s) { return s.complete(); });
}

ImportMeasures measure_import(const step::ImportResult& r,
                              const analysis::measures::FaceMeasures& faces) {
    ImportMeasures out;
    std::map<std::uint32_t, SolidMeasures> done;  // by definition: placements share it
    for (const auto& s : r.solids) {
        if (const auto hit = done.find(s.solid.value()); hit != done.end()) {
            out.solids.push_back(hit->second);
            continue;
        }
        const analysis::measures::MassTable t = faces.solid_table(s.solid);
        SolidMeasures sm;
        sm.area = t.total.area;
        sm.volume = t.total.volume;
        sm.box = faces.solid_box(s.solid);
        // What the quadrature does not resolve (its relative accuracy of the area) is no
        // opening: a torus written two ways integrates to 4e-11 and 1e-9 of 3948.
        const double closure = t.total.vector_area.norm();
        sm.closure =
            closure > analysis::measures::kDefaultRelativeAccuracy * t.total.area ? closure : 0.0;
        if (!sm.box.isEmpty()) {
            sm.volume_uncertainty = sm.closure * sm.box.diagonal().norm() / 3.0;
        }
        sm.area_uncertainty = t.total.area_uncertainty;
        sm.doubt_volume_uncertainty = t.total.volume_uncertainty;
        sm.volume_uncertainty += sm.doubt_volume_uncertainty;
        for (const auto& [face, why] : t.total.failed_faces) {
            sm.unmeasured.push_back({face.index(), r.model.source_id(topology::ref(face)), why});
        }
        for (const analysis::measures::FaceIntegrals& fi : t.faces) {
            if (fi.ok() && !fi.remark.empty()) {
                sm.remarks.push_back({fi.face.index(), r.model.source_id(topology::ref(fi.face)),
                                      fi.remark, fi.area_uncertainty});
            }
        }
        sm.volume_unknown = enclosure_problem(r.model, s.solid);
        done.emplace(s.solid.value(), sm);
        out.solids.push_back(sm);
    }
    return out;
}

}  // namespace brepscope::cli
