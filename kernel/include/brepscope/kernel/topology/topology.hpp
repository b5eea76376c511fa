#pragma once

// The half-edge B-Rep: model and entities, navigation, validator, builders, maximal view.
#include "brepscope/kernel/topology/builders.hpp"
#include "brepscope/kernel/topology/diagnostic.hpp"
#include "brepscope/kernel/topology/geometry_match.hpp"
#include "brepscope/kernel/topology/ids.hpp"
#include "brepscope/kernel/topology/loop_geometry.hpp"
#include "brepscope/kernel/topology/maximal_view.hpp"
#include "brepscope/kernel/topology/model.hpp"
#include "brepscope/kernel/topology/pcurve.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/kernel/topology/validator.hpp"
