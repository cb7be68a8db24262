/* gltf_tiny.h: the extern "C" face of gltf_tiny.cpp, the only file that includes tinygltf
 * (Debian libtinygltf-dev). It turns a small scene description into glTF 2.0 binary.
 *
 * In:  tg_gltf_scene: materials (base colour), meshes (float positions and normals,
 *      uint32 triangle indices; meshes may share the same arrays, which are then stored
 *      once), nodes (name, mesh, translation, rotation quaternion x y z w, scale, extras
 *      as key/value pairs), all arrays owned by the caller.
 * Out: *out, a malloc'd GLB buffer of *len bytes (caller frees).
 * Every C++ exception is caught and becomes a tg_status; nothing is thrown into C.
 */
#ifndef TG_GLTF_TINY_H
#define TG_GLTF_TINY_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#include "tg_status.h" /* a C header: its functions have C linkage */

typedef struct tg_gltf_extra {
    const char *key;
    const char *str; /* a string value, or NULL for the number */
    double num;
} tg_gltf_extra;

typedef struct tg_gltf_material {
    const char *name;
    double rgba[4];
    double metallic, roughness;
} tg_gltf_material;

typedef struct tg_gltf_mesh {
    const char *name;
    const float *positions; /* 3 per vertex */
    const float *normals;   /* 3 per vertex */
    int n_vertices;
    const uint32_t *indices;
    int n_indices;
    int material;
} tg_gltf_mesh;

typedef struct tg_gltf_node {
    const char *name;
    int mesh;
    double translation[3], rotation[4], scale[3];
    const tg_gltf_extra *extras;
    int n_extras;
} tg_gltf_node;

typedef struct tg_gltf_scene {
    const char *generator;
    const tg_gltf_material *materials;
    int n_materials;
    const tg_gltf_mesh *meshes;
    int n_meshes;
    const tg_gltf_node *nodes;
    int n_nodes;
} tg_gltf_scene;

tg_status tg_gltf_write_glb(const tg_gltf_scene *scene, unsigned char **out, size_t *len,
                            tg_error *err);

#ifdef __cplusplus
}
#endif

#endif
