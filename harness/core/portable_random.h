#pragma once
// Random numbers that are the same on every standard library, for whatever
// gooch draws at random and stores or compares (the metal stripe table, the
// ground truth's jitter): the engines' sequences are fixed by the C++
// standard (std::mt19937's 10000th output is 4123659995), the
// distributions' are not (std::uniform_real_distribution differs between
// libstdc++, libc++ and MSVC), so values come from the engine's raw outputs.

#include <random>

namespace gooch {

// [0,1) from one raw 32-bit std::mt19937 output: exact in double.
inline double unit_random(std::mt19937& engine) { return double(engine()) / 4294967296.0; }

}  // namespace gooch
