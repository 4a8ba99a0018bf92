// The noise primitives (value_noise, perlin_noise, cellular_noise, fbm) for the CPU reference and
// the constant folder. The lattice hashes are computed in uint32_t exactly as the generated GLSL and
// HLSL compute them in uint (backend/noise_helpers.cpp), so every path picks the same lattice values
// and gradients; only the smooth interpolation between them is computed in double here and in float
// on the GPU. docs/formats.md ("Noise") states the formulas, ranges and tolerance.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "ir/ir.h"
#include "ir/ir_eval.h"

namespace fenyx::ir {

// Which noise an fbm sums (Inst::field of an Fbm).
enum class NoiseKind : uint32_t { Value, Perlin, Cellular };
inline constexpr int kMaxFbmOctaves = 8;
// "value", "perlin", "cellular": an fbm node's "noise" field, and its IR text.
const char* noiseKindName(NoiseKind kind);
std::optional<NoiseKind> findNoiseKind(std::string_view name);

// lowbias32 (Chris Wellons' integer finalizer) and its chains over 2 and 3 lattice coordinates.
uint32_t noiseHash(uint32_t x);
uint32_t noiseHash(uint32_t x, uint32_t y);
uint32_t noiseHash(uint32_t x, uint32_t y, uint32_t z);
// The top 24 bits of a hash as a float in [0, 1), exact in float.
double noiseUnit(uint32_t h);
// The lattice cell of a coordinate: floor(x) clamped to the int32 range, as uint32 bits.
uint32_t noiseCell(double x);

double valueNoise(const double* p, int dimensions);
double perlinNoise(const double* p, int dimensions);
double cellularNoise(const double* p, int dimensions);
double fbm(NoiseKind kind, const double* p, int dimensions, double lacunarity, double gain, int octaves);

// What the CPU interpreter spends on an instruction, in ordinary instructions (1 for every op but
// the noise ops; measured: a 3D cellular noise costs about as much as 75 adds), for the CPU
// render budget (driver/budgets.h).
uint64_t interpretationCost(const Inst& inst, const Module& m);

// The op table's evaluators (args[0] is p; an Fbm also reads lacunarity and gain).
void evaluateValueNoise(const Inst& inst, const Value* args, const Module& m, Value& out);
void evaluatePerlinNoise(const Inst& inst, const Value* args, const Module& m, Value& out);
void evaluateCellularNoise(const Inst& inst, const Value* args, const Module& m, Value& out);
void evaluateFbm(const Inst& inst, const Value* args, const Module& m, Value& out);

}  // namespace fenyx::ir
