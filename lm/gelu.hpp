#pragma once
// GELU in its tanh form as ggml's CPU backend computes it, so that a GeGLU feed-forward
// (gemma2) gives llama.cpp's numbers: 0 below -10, x above 10, and in between the tanh GELU
// of x rounded to half precision, itself rounded to half precision (ggml's table over every
// half).
#include <cstddef>

namespace saycan::lm {

float gelu_tanh(float x);

// g[i] = gelu_tanh(g[i]) · u[i] for n elements.
void geglu(float* g, const float* u, std::size_t n);

}  // namespace saycan::lm
