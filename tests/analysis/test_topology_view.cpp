#include <catch2/catch.hpp>

#include "brepscope/analysis/topology_view.hpp"

using brepscope::analysis::parse_topology_view;
using brepscope::analysis::TopologyView;

TEST_CASE("topology view names round-trip and reject unknown names", "[analysis]") {
    CHECK(parse_topology_view("file") == TopologyView::file);
    CHECK(parse_topology_view("maximal") == TopologyView::maximal);
    CHECK_FALSE(parse_topology_view("Maximal").has_value());
    CHECK(to_string(TopologyView::maximal) == "maximal");
}
