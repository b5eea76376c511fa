#pragma once

#include <optional>
#include <string_view>

namespace brepscope::analysis {

/// Which topology the metrics run on (docs/complexity.md#topology-view):
/// the file's own faces and edges, or the exporter-independent maximal faces and edges.
enum class TopologyView { file, maximal };

std::string_view to_string(TopologyView v);
std::optional<TopologyView> parse_topology_view(std::string_view s);

}  // namespace brepscope::analysis
