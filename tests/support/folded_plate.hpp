#pragma once

// A plate outline as KiCad's SO package models write their top face: a 2w x 2h rectangle
// whose four corners are chamfers of length e folded back across the corner, so each side
// overruns its neighbour by e and the loop crosses itself there (four ears of e^2 / 2).

#include "brepscope/kernel/topology/builders.hpp"

namespace brepscope::test_support {

inline topology::ProfileLoop folded_corners(double w, double h, double e) {
    using topology::line_from;
    return {line_from({-w - e, -h}), line_from({w + e, -h}), line_from({w, -h - e}),
            line_from({w, h + e}),   line_from({w + e, h}),  line_from({-w - e, h}),
            line_from({-w, h + e}),  line_from({-w, -h - e})};
}

}  // namespace brepscope::test_support
