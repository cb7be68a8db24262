// gltf_tiny.cpp: tinygltf behind the C interface of gltf_tiny.h. Image support is compiled
// out (the previews have no textures), so stb is not needed here.
#include "gltf_tiny.h"

#include <cfloat>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <map>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <tiny_gltf.h>
#pragma GCC diagnostic pop

namespace
{

// Append raw bytes to the buffer, 4-byte aligned, and return a new buffer view.
int add_view(tinygltf::Model &m, const void *data, size_t bytes, int target)
{
    std::vector<unsigned char> &b = m.buffers[0].data;
    while (b.size() % 4)
        b.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = b.size();
    v.byteLength = bytes;
    v.target = target;
    const unsigned char *p = static_cast<const unsigned char *>(data);
    b.insert(b.end(), p, p + bytes);
    m.bufferViews.push_back(v);
    return static_cast<int>(m.bufferViews.size() - 1);
}

int add_vec3_accessor(tinygltf::Model &m, const float *v, int n, bool minmax)
{
    tinygltf::Accessor a;
    a.bufferView =
        add_view(m, v, sizeof(float) * 3 * static_cast<size_t>(n), TINYGLTF_TARGET_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.count = static_cast<size_t>(n);
    a.type = TINYGLTF_TYPE_VEC3;
    if (minmax) {
        std::vector<double> lo(3, DBL_MAX), hi(3, -DBL_MAX);
        for (int i = 0; i < n; i++)
            for (int k = 0; k < 3; k++) {
                lo[k] = std::min(lo[k], static_cast<double>(v[3 * i + k]));
                hi[k] = std::max(hi[k], static_cast<double>(v[3 * i + k]));
            }
        a.minValues = lo;
        a.maxValues = hi;
    }
    m.accessors.push_back(a);
    return static_cast<int>(m.accessors.size() - 1);
}

void build(const tg_gltf_scene *s, tinygltf::Model &m)
{
    m.asset.version = "2.0";
    m.asset.generator = s->generator ? s->generator : "tensegrity";
    m.buffers.resize(1);
    for (int k = 0; k < s->n_materials; k++) {
        const tg_gltf_material &src = s->materials[k];
        tinygltf::Material mat;
        mat.name = src.name ? src.name : "";
        mat.pbrMetallicRoughness.baseColorFactor = {src.rgba[0], src.rgba[1], src.rgba[2],
                                                    src.rgba[3]};
        mat.pbrMetallicRoughness.metallicFactor = src.metallic;
        mat.pbrMetallicRoughness.roughnessFactor = src.roughness;
        m.materials.push_back(mat);
    }
    // geometry shared between meshes is stored once
    std::map<const float *, int> pos_acc, nrm_acc;
    std::map<const uint32_t *, int> idx_acc;
    for (int k = 0; k < s->n_meshes; k++) {
        const tg_gltf_mesh &src = s->meshes[k];
        if (!pos_acc.count(src.positions))
            pos_acc[src.positions] = add_vec3_accessor(m, src.positions, src.n_vertices, true);
        if (!nrm_acc.count(src.normals))
            nrm_acc[src.normals] = add_vec3_accessor(m, src.normals, src.n_vertices, false);
        if (!idx_acc.count(src.indices)) {
            tinygltf::Accessor a;
            a.bufferView =
                add_view(m, src.indices, sizeof(uint32_t) * static_cast<size_t>(src.n_indices),
                         TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
            a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
            a.count = static_cast<size_t>(src.n_indices);
            a.type = TINYGLTF_TYPE_SCALAR;
            m.accessors.push_back(a);
            idx_acc[src.indices] = static_cast<int>(m.accessors.size() - 1);
        }
        tinygltf::Primitive pr;
        pr.attributes["POSITION"] = pos_acc[src.positions];
        pr.attributes["NORMAL"] = nrm_acc[src.normals];
        pr.indices = idx_acc[src.indices];
        pr.material = src.material;
        pr.mode = TINYGLTF_MODE_TRIANGLES;
        tinygltf::Mesh mesh;
        mesh.name = src.name ? src.name : "";
        mesh.primitives.push_back(pr);
        m.meshes.push_back(mesh);
    }
    tinygltf::Scene scene;
    scene.name = "tensegrity";
    for (int k = 0; k < s->n_nodes; k++) {
        const tg_gltf_node &src = s->nodes[k];
        tinygltf::Node n;
        n.name = src.name ? src.name : "";
        n.mesh = src.mesh;
        n.translation = {src.translation[0], src.translation[1], src.translation[2]};
        n.rotation = {src.rotation[0], src.rotation[1], src.rotation[2], src.rotation[3]};
        n.scale = {src.scale[0], src.scale[1], src.scale[2]};
        tinygltf::Value::Object ex;
        for (int e = 0; e < src.n_extras; e++) {
            const tg_gltf_extra &x = src.extras[e];
            ex[x.key] = x.str ? tinygltf::Value(std::string(x.str)) : tinygltf::Value(x.num);
        }
        if (!ex.empty()) n.extras = tinygltf::Value(ex);
        m.nodes.push_back(n);
        scene.nodes.push_back(k);
    }
    m.scenes.push_back(scene);
    m.defaultScene = 0;
}

} // namespace

extern "C" tg_status tg_gltf_write_glb(const tg_gltf_scene *scene, unsigned char **out, size_t *len,
                                       tg_error *err)
{
    try {
        tinygltf::Model m;
        build(scene, m);
        std::ostringstream os;
        tinygltf::TinyGLTF io;
        if (!io.WriteGltfSceneToStream(&m, os, false, true))
            return tg_error_set(err, TG_ERR_INTERNAL, "tinygltf: cannot write the glTF binary");
        std::string bytes = os.str();
        unsigned char *b =
            static_cast<unsigned char *>(std::malloc(bytes.size() ? bytes.size() : 1));
        if (!b) return tg_error_set(err, TG_ERR_NOMEM, "out of memory (preview.glb)");
        std::memcpy(b, bytes.data(), bytes.size());
        *out = b;
        *len = bytes.size();
        return TG_OK;
    } catch (const std::bad_alloc &) {
        return tg_error_set(err, TG_ERR_NOMEM, "out of memory (preview.glb)");
    } catch (const std::exception &e) {
        return tg_error_set(err, TG_ERR_INTERNAL, "tinygltf: %s", e.what());
    } catch (...) {
        return tg_error_set(err, TG_ERR_INTERNAL, "tinygltf: unknown exception");
    }
}
