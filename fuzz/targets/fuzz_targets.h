// The fuzz targets' bodies, shared by the libFuzzer executables (fuzz/entry.cpp) and by the
// regression tests (tests/reliability), which replay every input in fuzz/regressions and
// fuzz/corpus through the same functions without libFuzzer.
//
// Each function runs one input through a loading path and checks what the fuzzer cannot see on
// its own. It returns an empty string when the input was handled correctly (accepted, or rejected
// with well-formed diagnostics) and a description of the bug otherwise. Crashes, sanitizer reports
// and hangs are found by the sanitizers and libFuzzer themselves.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace fenyx::fuzz {

// A graph document: parseGraph, typeCheck, buildIr, then compileMaterial with SPIR-V (glslang and
// spirv-opt). Bugs: glslang rejecting the generated code, a diagnostic that is not one line, a
// generated source with bytes other than printable ASCII and newlines, an accepted graph whose
// output is not deterministic. The CPU interpreter also shades one fragment of an accepted graph.
// The compile options vary with the input, deterministically (its size modulo 3), so that a
// finding replays as it was found: runGraphMode(data, size, size % 3).
std::string runGraph(const uint8_t* data, size_t size);
// Mode 0: dynamic lights (8), optimized; 1: static lights (directional, point, spot, point),
// optimized; 2: one dynamic light, unoptimized (no IR passes, no spirv-opt).
std::string runGraphMode(const uint8_t* data, size_t size, int mode);

// A scene document: parseScene, then for an accepted scene the uniform values and, for a small
// image, the CPU reference render with a fixed material.
std::string runScene(const uint8_t* data, size_t size);

// An OBJ mesh or (when the input starts with the PNG signature) a PNG texture, through loadObj and
// readPng from a file; an accepted mesh is rasterized by the CPU reference at 32x32.
std::string runMeshImage(const uint8_t* data, size_t size);

}  // namespace fenyx::fuzz
