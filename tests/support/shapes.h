// Meshes built from closed forms, for tests, benchmarks and the sample files in data/.
#pragma once

#include "mesh/mesh.h"

namespace texmap::shapes {

// Latitude-longitude sphere centred at c: `segments` around the axis (+z), `rings` from pole to pole.
// One vertex at each pole (exactly on the axis); triangles at the poles, quads (or 2 triangles each when
// `triangles`) elsewhere. No UVs.
Mesh uv_sphere(int segments, int rings, double radius = 1.0, Vec3d c = Vec3d(0, 0, 0), bool triangles = false);

// Unit-ish axis-aligned cube [-h, h]^3 of 6 quads sharing 8 vertices, with per-face (flat) corner normals and
// a cross-layout UV atlas on corners, so every cube edge is a UV seam.
Mesh cube(double half = 0.5);

// Open cylinder around +z: radius r, z in [0, height], `segments` around and `stacks` along; vertex colours
// by height. No UVs.
Mesh cylinder(int segments, int stacks, double r = 1.0, double height = 2.0);

// Torus around +z (genus 1) with major radius R and minor radius r; quads.
Mesh torus(int segments, int sides, double R = 1.0, double r = 0.35);

// Flat grid in the z = 0 plane over [0,sx] x [0,sy], nx x ny quads, with UV = (x/sx, y/sy) on corners.
Mesh grid(int nx, int ny, double sx = 1.0, double sy = 1.0);

}  // namespace texmap::shapes
