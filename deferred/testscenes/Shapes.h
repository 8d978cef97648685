// Primitive meshes for the test scenes, each with unit normals, uv0 and tangents, and counter-clockwise
// triangles seen from the side the normals point to. Textures map without mirroring as seen from that side
// (u to the right, v downwards, glTF's orientation), so every tangent's w is +1: the bitangent
// cross(normal, tangent) points up the image, the direction a glTF normal map's green channel means.
#pragma once

#include "testscenes/MeshData.h"

#include <glm/glm.hpp>

namespace ppfx::deferred::testscenes {

// A rectangle around centre spanning the full vectors right and up (perpendicular), facing
// cross(right, up); texture u runs along right, v against up. subdivisions: cells per side (>= 1).
MeshData makePatch(const glm::vec3& centre, const glm::vec3& right, const glm::vec3& up, int subdivisions = 1,
                   const glm::vec2& uvRepeat = {1.0f, 1.0f});

// A quad in the XY plane around the origin, facing +Z (width along X, height along Y).
MeshData makeQuad(const glm::vec2& size, int subdivisions = 1, const glm::vec2& uvRepeat = {1.0f, 1.0f});

// A floor in the XZ plane around the origin, facing +Y (size.x along X, size.y along Z).
MeshData makeFloor(const glm::vec2& size, int subdivisions = 1, const glm::vec2& uvRepeat = {1.0f, 1.0f});

enum class Facing { Outward, Inward }; // inward: the inside of a closed room
enum class BoxFace { PosX, NegX, PosY, NegY, PosZ, NegZ };

// One face of a box of this size centred at the origin: the face on the BoxFace side, its normal pointing
// out of the box or into it. Rooms use one per wall so each wall gets its own material.
MeshData makeBoxFace(const glm::vec3& size, BoxFace face, Facing facing, int subdivisions = 1,
                     const glm::vec2& uvRepeat = {1.0f, 1.0f});

// All six faces (24 vertices at subdivision 1, each face with its own normals).
MeshData makeBox(const glm::vec3& size, Facing facing = Facing::Outward, int subdivisions = 1);

// A sphere around the origin: rings from pole to pole (>= 2), segments around (>= 3). u runs once around
// (the seam at +Z duplicated), v from the north pole (+Y, v = 0) to the south.
MeshData makeUvSphere(float radius, int rings, int segments);

} // namespace ppfx::deferred::testscenes
