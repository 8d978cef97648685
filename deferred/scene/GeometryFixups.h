// What glTF asks a client to compute when a file leaves it out: flat normals when NORMAL is absent, and
// tangents for normal mapping when TANGENT is absent.
#pragma once

#include "scene/MeshInstance.h"

namespace ppfx::deferred {

// Gives every triangle its own three vertices with the face normal (glTF: "client implementations MUST
// calculate flat normals"). Other attributes are copied per corner.
void makeFlatNormals(MeshGeometry& g);

// Per-vertex tangents from the UV gradients of adjacent triangles, orthogonalised against the normal, with
// the bitangent sign in w such that cross(normal, tangent) * w points up the texture image (decreasing v,
// glTF's convention for normal maps). Needs normals and uv0; leaves tangents empty otherwise.
void computeTangents(MeshGeometry& g);

} // namespace ppfx::deferred
