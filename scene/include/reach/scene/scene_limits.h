// The ranges of what scene and behavior files may hold (docs/scene_format.md
// "Ranges and limits"). Each is wide enough for any scene a game or an
// animation tool makes and narrow enough that nothing computed from it
// overflows (times to frame counts, sizes to squared distances), and that
// loading and recording a scene take bounded time and memory. The loader
// names the limit in its message.
#pragma once

#include <cstddef>
#include <cstdint>

namespace reach {

// World coordinates (positions, camera eye and target), m: |x| <= this.
inline constexpr double kMaxCoordinate = 1e5;
// Obstacle sizes (radius, half extents, half length), m: in (0, this].
inline constexpr double kMaxObstacleSize = 1e5;
// Lengths in a character's own frames (body parts, end offsets, posture
// translations, arm length, rest clearance), m: |x| <= this.
inline constexpr double kMaxBodyLength = 1e3;
// Asset and mesh scales (file units to m): in [kMinScale, kMaxScale].
inline constexpr double kMinScale = 1e-6;
inline constexpr double kMaxScale = 1e6;
// Free angles (euler rotations, limb configurations, posture values,
// swivels, search steps), degrees: |a| <= this (2 pi in radians).
inline constexpr double kMaxAngleDegrees = 360;
// Any time of a scene (task start, duration, hold, output duration) and
// the end of its run, s.
inline constexpr double kMaxSceneTime = 86400;
// Frames per second of a run: in (0, this].
inline constexpr double kMaxFps = 1000;
// Steps of one run (frames after frame 0).
inline constexpr int kMaxRunSteps = 1000000;
// A recorded run keeps every character's joints for every frame (the BVH
// and glTF export): frames x joints over all characters <= this (56 bytes
// each: about 1 GiB).
inline constexpr int64_t kMaxRecordedTransforms = int64_t{1} << 24;
// Output image width and height, pixels, and their product (4K UHD x 4).
inline constexpr int kMaxImageSide = 8192;
inline constexpr int64_t kMaxImagePixels = int64_t{3840} * 2160 * 4;
// Characters in a scene.
inline constexpr int kMaxCharacters = 256;
// Triangles over all mesh obstacles of a scene.
inline constexpr int64_t kMaxSceneTriangles = 4000000;
// Attributes of one element (the format's take at most 18): XML parsers
// check each new attribute against the element's others, so that an
// element of 100,000 attributes takes a minute to parse.
inline constexpr int kMaxAttributes = 256;
// A scene or behavior file, bytes.
inline constexpr size_t kMaxSceneFileBytes = size_t{64} << 20;
// A ${variable}'s value, and any path, once expanded, bytes (PATH_MAX).
inline constexpr size_t kMaxExpandedLength = 4096;
// Variables defined through other variables: the longest chain.
inline constexpr int kMaxVariableDepth = 16;

}  // namespace reach
