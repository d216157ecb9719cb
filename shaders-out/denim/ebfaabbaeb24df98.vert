#version 450 core
uniform uint naga_vs_first_instance;

struct DrawUniforms {
    mat4x4 model;
    mat4x4 normal_matrix;
    uint shell_count;
    uint _pad0_;
    uint _pad1_;
    uint _pad2_;
};
struct Vertex {
    vec3 position;
    vec3 normal;
    vec4 tangent;
    vec2 uv0_;
    vec2 uv1_;
    float layer;
};
struct VertexInput {
    vec3 position;
    vec3 normal;
    vec4 tangent;
    vec2 uv0_;
    vec2 uv1_;
    uint instance;
};
struct Varyings {
    vec4 clip_position;
    vec3 world_position;
    vec3 world_normal;
    vec4 world_tangent;
    vec2 uv0_;
    vec2 uv1_;
    float layer;
};
struct PointLight {
    vec3 position;
    float range;
    vec3 color;
    float _pad;
};
struct FrameUniforms {
    mat4x4 view_proj;
    vec3 camera_position;
    float time;
    vec3 camera_direction;
    uint orthographic;
    vec3 main_light_direction;
    uint point_light_count;
    vec3 main_light_color;
    float environment_intensity;
    vec3 ambient;
    float environment_mips;
    uint debug_output;
    uint _pad0_;
    uint _pad1_;
    uint _pad2_;
    PointLight point_lights[4];
    vec4 ambient_sh[7];
};
struct Surface {
    vec3 albedo;
    float alpha;
    float metallic;
    float smoothness;
    float occlusion;
    vec3 emission;
    vec3 normal;
    vec3 geometric_normal;
    vec3 tangent;
    vec3 bitangent;
    vec3 view;
    vec3 position;
    vec2 uv;
    vec2 uv0_;
    vec2 uv1_;
    vec2 detail_uv;
    float layer;
    vec4 custom;
};
struct MaterialParams {
    vec4 color;
    vec4 main_tiling;
    float metallic;
    float smoothness;
    float gloss_map_scale;
    float normal_scale;
    float occlusion_strength;
    vec4 emission_color;
    float cutoff;
    float specular_aa;
    float specular_aa_threshold;
    vec4 detail_tiling;
    float detail_normal_scale;
    uint detail_uv;
    float threads;
    vec4 warp_color;
    vec4 weft_color;
    float slub;
    float thread_shading;
    float weave_filter;
};
struct Brdf {
    vec3 diffuse_color;
    vec3 specular_color;
    float one_minus_reflectivity;
    float perceptual_roughness;
    float roughness;
    float nv;
};
struct Light {
    vec3 direction;
    vec3 color;
};
layout(std140, binding = 2) uniform DrawUniforms_block_0Vertex { DrawUniforms _group_2_binding_0_vs; };

layout(std140, binding = 0) uniform FrameUniforms_block_1Vertex { FrameUniforms _group_0_binding_0_vs; };

layout(location = 0) in vec3 _p2vs_location0;
layout(location = 1) in vec3 _p2vs_location1;
layout(location = 2) in vec4 _p2vs_location2;
layout(location = 3) in vec2 _p2vs_location3;
layout(location = 4) in vec2 _p2vs_location4;
layout(location = 0) smooth out vec3 _vs2fs_location0;
layout(location = 1) smooth out vec3 _vs2fs_location1;
layout(location = 2) smooth out vec4 _vs2fs_location2;
layout(location = 3) smooth out vec2 _vs2fs_location3;
layout(location = 4) smooth out vec2 _vs2fs_location4;
layout(location = 5) smooth out float _vs2fs_location5;

float shell_layer(uint instance) {
    uint _e2 = _group_2_binding_0_vs.shell_count;
    if ((_e2 == 0u)) {
        return 0.0;
    }
    uint _e12 = _group_2_binding_0_vs.shell_count;
    return (float((instance + 1u)) / float(_e12));
}

void vertex(inout Vertex v) {
    return;
}

Varyings vertex_main(VertexInput input_2) {
    Vertex v_1 = Vertex(vec3(0.0), vec3(0.0), vec4(0.0), vec2(0.0), vec2(0.0), 0.0);
    Varyings out_ = Varyings(vec4(0.0), vec3(0.0), vec3(0.0), vec4(0.0), vec2(0.0), vec2(0.0), 0.0);
    v_1 = Vertex(vec3(0.0), vec3(0.0), vec4(0.0), vec2(0.0), vec2(0.0), 0.0);
    v_1.position = input_2.position;
    v_1.normal = input_2.normal;
    v_1.tangent = input_2.tangent;
    v_1.uv0_ = input_2.uv0_;
    v_1.uv1_ = input_2.uv1_;
    float _e20 = shell_layer(input_2.instance);
    v_1.layer = _e20;
    vertex(v_1);
    mat4x4 _e23 = _group_2_binding_0_vs.model;
    vec3 _e25 = v_1.position;
    vec4 world = (_e23 * vec4(_e25, 1.0));
    vec4 _e32 = _group_2_binding_0_vs.normal_matrix[0];
    vec4 _e37 = _group_2_binding_0_vs.normal_matrix[1];
    vec4 _e42 = _group_2_binding_0_vs.normal_matrix[2];
    mat3x3 nm = mat3x3(_e32.xyz, _e37.xyz, _e42.xyz);
    out_ = Varyings(vec4(0.0), vec3(0.0), vec3(0.0), vec4(0.0), vec2(0.0), vec2(0.0), 0.0);
    mat4x4 _e50 = _group_0_binding_0_vs.view_proj;
    out_.clip_position = (_e50 * world);
    out_.world_position = world.xyz;
    vec3 _e56 = v_1.normal;
    out_.world_normal = normalize((nm * _e56));
    mat4x4 _e62 = _group_2_binding_0_vs.model;
    vec4 _e64 = v_1.tangent;
    float _e73 = v_1.tangent.w;
    out_.world_tangent = vec4(normalize((_e62 * vec4(_e64.xyz, 0.0)).xyz), _e73);
    vec2 _e77 = v_1.uv0_;
    out_.uv0_ = _e77;
    vec2 _e80 = v_1.uv1_;
    out_.uv1_ = _e80;
    float _e83 = v_1.layer;
    out_.layer = _e83;
    Varyings _e84 = out_;
    return _e84;
}

vec3 view_vector(vec3 position) {
    uint _e2 = _group_0_binding_0_vs.orthographic;
    if ((_e2 == 1u)) {
        vec3 _e7 = _group_0_binding_0_vs.camera_direction;
        return -(_e7);
    }
    vec3 _e11 = _group_0_binding_0_vs.camera_position;
    return normalize((_e11 - position));
}

vec3 unpack_normal(vec4 packed_, float scale) {
    vec3 n = vec3(0.0);
    n = ((packed_.xyz * 2.0) - vec3(1.0));
    vec3 _e8 = n;
    float _e13 = n.z;
    n = vec3((_e8.xy * scale), _e13);
    vec3 _e15 = n;
    return _e15;
}

bool twill_warp_on_top(ivec2 cell, int over, int under) {
    float repeat = float(max((over + under), 1));
    float d_1 = float((cell.y - cell.x));
    float k = (d_1 - (repeat * floor((d_1 / repeat))));
    return (k < float(over));
}

uvec3 pcg3d(uvec3 seed) {
    uvec3 v_2 = uvec3(0u);
    v_2 = ((seed * 1664525u) + uvec3(1013904223u));
    uint _e9 = v_2.y;
    uint _e11 = v_2.z;
    uint _e13 = v_2.x;
    v_2.x = (_e13 + (_e9 * _e11));
    uint _e17 = v_2.z;
    uint _e19 = v_2.x;
    uint _e21 = v_2.y;
    v_2.y = (_e21 + (_e17 * _e19));
    uint _e25 = v_2.x;
    uint _e27 = v_2.y;
    uint _e29 = v_2.z;
    v_2.z = (_e29 + (_e25 * _e27));
    uvec3 _e31 = v_2;
    uvec3 _e32 = v_2;
    v_2 = (_e31 ^ (_e32 >> uvec3(16u)));
    uint _e39 = v_2.y;
    uint _e41 = v_2.z;
    uint _e43 = v_2.x;
    v_2.x = (_e43 + (_e39 * _e41));
    uint _e47 = v_2.z;
    uint _e49 = v_2.x;
    uint _e51 = v_2.y;
    v_2.y = (_e51 + (_e47 * _e49));
    uint _e55 = v_2.x;
    uint _e57 = v_2.y;
    uint _e59 = v_2.z;
    v_2.z = (_e59 + (_e55 * _e57));
    uvec3 _e61 = v_2;
    return _e61;
}

vec3 cell_random(vec2 cell_1, uint stream) {
    ivec2 c = ivec2(int(cell_1.x), int(cell_1.y));
    uvec3 _e13 = pcg3d(uvec3(uint(c.x), uint(c.y), stream));
    return (vec3((_e13 >> uvec3(8u))) * (1.0 / 16777216.0));
}

float thread_profile(float x) {
    float c_1 = ((2.0 * fract(x)) - 1.0);
    return sqrt(max((1.0 - (c_1 * c_1)), 0.0));
}

float widened_smoothness(float smoothness, float kernel) {
    float perceptual = (1.0 - smoothness);
    float alpha_1 = (perceptual * perceptual);
    return (1.0 - sqrt(sqrt(clamp(((alpha_1 * alpha_1) + kernel), 0.0, 1.0))));
}

Brdf brdf_terms(Surface s_2) {
    Brdf b = Brdf(vec3(0.0), vec3(0.0), 0.0, 0.0, 0.0, 0.0);
    b = Brdf(vec3(0.0), vec3(0.0), 0.0, 0.0, 0.0, 0.0);
    b.specular_color = mix(vec3(0.04), s_2.albedo, vec3(s_2.metallic));
    b.one_minus_reflectivity = ((1.0 - 0.04) * (1.0 - s_2.metallic));
    float _e24 = b.one_minus_reflectivity;
    b.diffuse_color = (s_2.albedo * _e24);
    b.perceptual_roughness = (1.0 - s_2.smoothness);
    float _e33 = b.perceptual_roughness;
    float _e35 = b.perceptual_roughness;
    b.roughness = max((_e33 * _e35), 0.002);
    b.nv = abs(dot(s_2.normal, s_2.view));
    Brdf _e46 = b;
    return _e46;
}

vec3 safe_normalize(vec3 v_3) {
    return (v_3 * inversesqrt(max(0.001, dot(v_3, v_3))));
}

float pow5_(float x_1) {
    float x2_ = (x_1 * x_1);
    return ((x2_ * x2_) * x_1);
}

float disney_diffuse(float nv, float nl, float lh, float perceptual_roughness) {
    float fd90_ = (0.5 + (((2.0 * lh) * lh) * perceptual_roughness));
    float _e15 = pow5_((1.0 - nl));
    float light_scatter = (1.0 + ((fd90_ - 1.0) * _e15));
    float _e24 = pow5_((1.0 - nv));
    float view_scatter = (1.0 + ((fd90_ - 1.0) * _e24));
    return (light_scatter * view_scatter);
}

float smith_joint_ggx_visibility(float nl_1, float nv_1, float roughness) {
    float lambda_v = (nl_1 * ((nv_1 * (1.0 - roughness)) + roughness));
    float lambda_l = (nv_1 * ((nl_1 * (1.0 - roughness)) + roughness));
    return (0.5 / ((lambda_v + lambda_l) + 1e-5));
}

float ggx_term(float nh, float roughness_1) {
    float a2_ = (roughness_1 * roughness_1);
    float d_2 = ((((nh * a2_) - nh) * nh) + 1.0);
    return (((1.0 / 3.1415927) * a2_) / ((d_2 * d_2) + 1e-7));
}

vec3 fresnel_schlick(vec3 f0_, float cos_theta) {
    float _e8 = pow5_((1.0 - cos_theta));
    return (f0_ + ((vec3(1.0) - f0_) * _e8));
}

vec3 fresnel(Surface s_3, Brdf b_1, float lh_1) {
    vec3 _e3 = fresnel_schlick(b_1.specular_color, lh_1);
    return _e3;
}

vec3 specular(Surface s_4, Brdf b_2, Light l) {
    float specular_term = 0.0;
    vec3 _e5 = safe_normalize((l.direction + s_4.view));
    float nl_2 = clamp(dot(s_4.normal, l.direction), 0.0, 1.0);
    float nh_1 = clamp(dot(s_4.normal, _e5), 0.0, 1.0);
    float lh_2 = clamp(dot(l.direction, _e5), 0.0, 1.0);
    float _e24 = smith_joint_ggx_visibility(nl_2, b_2.nv, b_2.roughness);
    float _e27 = ggx_term(nh_1, b_2.roughness);
    specular_term = max(0.0, (((_e24 * _e27) * 3.1415927) * nl_2));
    if (!(any(notEqual(b_2.specular_color, vec3(0.0))))) {
        specular_term = 0.0;
    }
    float _e43 = specular_term;
    vec3 _e49 = fresnel(s_4, b_2, lh_2);
    return ((_e43 * l.color) * _e49);
}

vec3 lighting(Surface s_5, Brdf b_3, Light l_1) {
    return vec3(0.0);
}

vec3 direct(Surface s_6, Brdf b_4, Light l_2) {
    vec3 _e5 = safe_normalize((l_2.direction + s_6.view));
    float nl_3 = clamp(dot(s_6.normal, l_2.direction), 0.0, 1.0);
    float lh_3 = clamp(dot(l_2.direction, _e5), 0.0, 1.0);
    float _e20 = disney_diffuse(b_4.nv, nl_3, lh_3, b_4.perceptual_roughness);
    float diffuse_term = (_e20 * nl_3);
    vec3 _e31 = specular(s_6, b_4, l_2);
    vec3 _e36 = lighting(s_6, b_4, l_2);
    return ((((b_4.diffuse_color * l_2.color) * diffuse_term) + _e31) + _e36);
}

float point_attenuation(float dist, float range) {
    float x_2 = (dist / max(range, 0.0001));
    float w = clamp((1.0 - (((x_2 * x_2) * x_2) * x_2)), 0.0, 1.0);
    return ((w * w) / ((dist * dist) + 1.0));
}

vec3 shade_sh9_(vec3 n_3) {
    vec4 n1_ = vec4(n_3, 1.0);
    vec4 _e6 = _group_0_binding_0_vs.ambient_sh[0];
    vec4 _e11 = _group_0_binding_0_vs.ambient_sh[1];
    vec4 _e16 = _group_0_binding_0_vs.ambient_sh[2];
    vec3 linear = vec3(dot(_e6, n1_), dot(_e11, n1_), dot(_e16, n1_));
    vec4 vb = (n_3.xyzz * n_3.yzzx);
    vec4 _e27 = _group_0_binding_0_vs.ambient_sh[3];
    vec4 _e32 = _group_0_binding_0_vs.ambient_sh[4];
    vec4 _e37 = _group_0_binding_0_vs.ambient_sh[5];
    vec3 quadratic = vec3(dot(_e27, vb), dot(_e32, vb), dot(_e37, vb));
    float vc = ((n_3.x * n_3.x) - (n_3.y * n_3.y));
    vec4 _e55 = _group_0_binding_0_vs.ambient_sh[6];
    return max(((linear + quadratic) + (_e55.xyz * vc)), vec3(0.0));
}

vec2 equirect_uv(vec3 d) {
    float u = ((atan(d.x, -(d.z)) / (2.0 * 3.1415927)) + 0.5);
    float v_4 = (acos(clamp(d.y, -(1.0), 1.0)) / 3.1415927);
    return vec2(u, v_4);
}

vec3 fresnel_lerp(vec3 f0_1, vec3 f90_, float cos_theta_1) {
    float _e5 = pow5_((1.0 - cos_theta_1));
    return mix(f0_1, f90_, vec3(_e5));
}

vec3 ambient_fresnel(Surface s_7, Brdf b_5, float grazing) {
    vec3 _e6 = fresnel_lerp(b_5.specular_color, vec3(grazing), b_5.nv);
    return _e6;
}

void main() {
    VertexInput input_ = VertexInput(_p2vs_location0, _p2vs_location1, _p2vs_location2, _p2vs_location3, _p2vs_location4, (uint(gl_InstanceID) + naga_vs_first_instance));
    Varyings _e1 = vertex_main(input_);
    gl_Position = _e1.clip_position;
    _vs2fs_location0 = _e1.world_position;
    _vs2fs_location1 = _e1.world_normal;
    _vs2fs_location2 = _e1.world_tangent;
    _vs2fs_location3 = _e1.uv0_;
    _vs2fs_location4 = _e1.uv1_;
    _vs2fs_location5 = _e1.layer;
    gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);
    return;
}

