// How far a mesh's hull reaches beyond the mesh: the largest distance from a point of the
// hull's surface to the mesh, sampled on every hull face. A state that the planning loop's
// hull check refuses and the mesh would allow has an obstacle or another link nearer the mesh
// than this. Measured, not bounded: the samples lie at most `spacing` apart, so the true
// largest distance may exceed the figure by up to about `spacing`.
#pragma once

#include "sim/shape.hpp"

namespace saycan::sim {

// 0 for a shape without a hull (a primitive, or flat vertices).
double hull_excess(const Shape& mesh, double spacing = 0.002);

}  // namespace saycan::sim
