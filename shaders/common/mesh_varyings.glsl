// The interface from mesh.vert to every mesh fragment shader; both stages include this file so
// the blocks match. mesh.vert defines MESH_VERTEX_STAGE.
#ifdef MESH_VERTEX_STAGE
out VertexOut {
#else
in VertexOut {
#endif
  vec3 wsPosition;
  vec3 wsNormal;
  vec3 albedo;
  vec2 texcoord;  // the material's base-colour texture coordinate
} mesh;
