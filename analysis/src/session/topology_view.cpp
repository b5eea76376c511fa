#include "brepscope/analysis/topology_view.hpp"

namespace brepscope::analysis {

std::string_view to_string(TopologyView v) {
    return v == TopologyView::file ? "file" : "maximal";
}

std::optional<TopologyView> parse_topology_view(std::string_view s) {
    if (s == "file")
        return TopologyView::file;
    if (s == "maximal")
        return TopologyView::maximal;
    return std::nullopt;
}

}  // namespace brepscope::analysis
