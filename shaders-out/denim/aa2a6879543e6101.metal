// language: metal2.1
#include <metal_stdlib>
#include <simd/simd.h>

using metal::uint;

struct DrawUniforms {
    metal::float4x4 model;
    metal::float4x4 normal_matrix;
    uint shell_count;
    uint _pad0_;
    uint _pad1_;
    uint _pad2_;
};
struct Vertex {
    metal::float3 position;
    metal::float3 normal;
    metal::float4 tangent;
    metal::float2 uv0_;
    metal::float2 uv1_;
    float layer;
    char _pad6[12];
};
struct VertexInput {
    metal::float3 position;
    metal::float3 normal;
    metal::float4 tangent;
    metal::float2 uv0_;
    metal::float2 uv1_;
    uint instance;
    char _pad6[12];
};
struct Varyings {
    metal::float4 clip_position;
    metal::float3 world_position;
    metal::float3 world_normal;
    metal::float4 world_tangent;
    metal::float2 uv0_;
    metal::float2 uv1_;
    float layer;
    char _pad7[12];
};
struct PointLight {
    metal::packed_float3 position;
    float range;
    metal::packed_float3 color;
    float _pad;
};
struct type_10 {
    PointLight inner[4];
};
struct type_11 {
    metal::float4 inner[7];
};
struct FrameUniforms {
    metal::float4x4 view_proj;
    metal::packed_float3 camera_position;
    float time;
    metal::packed_float3 camera_direction;
    uint orthographic;
    metal::packed_float3 main_light_direction;
    uint point_light_count;
    metal::packed_float3 main_light_color;
    float environment_intensity;
    metal::packed_float3 ambient;
    float environment_mips;
    uint debug_output;
    uint _pad0_;
    uint _pad1_;
    uint _pad2_;
    type_10 point_lights;
    type_11 ambient_sh;
};
struct Surface {
    metal::packed_float3 albedo;
    float alpha;
    float metallic;
    float smoothness;
    float occlusion;
    char _pad5[4];
    metal::float3 emission;
    metal::float3 normal;
    metal::float3 geometric_normal;
    metal::float3 tangent;
    metal::float3 bitangent;
    metal::float3 view;
    metal::float3 position;
    metal::float2 uv;
    metal::float2 uv0_;
    metal::float2 uv1_;
    metal::float2 detail_uv;
    float layer;
    char _pad17[12];
    metal::float4 custom;
};
struct MaterialParams {
    metal::float4 color;
    metal::float4 main_tiling;
    float metallic;
    float smoothness;
    float gloss_map_scale;
    float normal_scale;
    float occlusion_strength;
    char _pad7[12];
    metal::float4 emission_color;
    float cutoff;
    float specular_aa;
    float specular_aa_threshold;
    char _pad11[4];
    metal::float4 detail_tiling;
    float detail_normal_scale;
    uint detail_uv;
    float threads;
    char _pad15[4];
    metal::float4 warp_color;
    metal::float4 weft_color;
    float slub;
    float thread_shading;
    float weave_filter;
    char _pad20[4];
};
struct Brdf {
    metal::float3 diffuse_color;
    metal::packed_float3 specular_color;
    float one_minus_reflectivity;
    float perceptual_roughness;
    float roughness;
    float nv;
    char _pad6[4];
};
struct Light {
    metal::float3 direction;
    metal::float3 color;
};

float shell_layer(
    uint instance,
    constant DrawUniforms& draw
) {
    uint _e2 = draw.shell_count;
    if (_e2 == 0u) {
        return 0.0;
    }
    uint _e12 = draw.shell_count;
    return static_cast<float>(instance + 1u) / static_cast<float>(_e12);
}

void vertex_(
    thread Vertex& v
) {
    return;
}

Varyings vertex_main(
    VertexInput input_2,
    constant DrawUniforms& draw,
    constant FrameUniforms& frame
) {
    Vertex v_1 = {};
    Varyings out = {};
    v_1 = Vertex {};
    v_1.position = input_2.position;
    v_1.normal = input_2.normal;
    v_1.tangent = input_2.tangent;
    v_1.uv0_ = input_2.uv0_;
    v_1.uv1_ = input_2.uv1_;
    float _e20 = shell_layer(input_2.instance, draw);
    v_1.layer = _e20;
    vertex_(v_1);
    metal::float4x4 _e23 = draw.model;
    metal::float3 _e25 = v_1.position;
    metal::float4 world = _e23 * metal::float4(_e25, 1.0);
    metal::float4 _e32 = draw.normal_matrix[0];
    metal::float4 _e37 = draw.normal_matrix[1];
    metal::float4 _e42 = draw.normal_matrix[2];
    metal::float3x3 nm = metal::float3x3(_e32.xyz, _e37.xyz, _e42.xyz);
    out = Varyings {};
    metal::float4x4 _e50 = frame.view_proj;
    out.clip_position = _e50 * world;
    out.world_position = world.xyz;
    metal::float3 _e56 = v_1.normal;
    out.world_normal = metal::normalize(nm * _e56);
    metal::float4x4 _e62 = draw.model;
    metal::float4 _e64 = v_1.tangent;
    float _e73 = v_1.tangent.w;
    out.world_tangent = metal::float4(metal::normalize((_e62 * metal::float4(_e64.xyz, 0.0)).xyz), _e73);
    metal::float2 _e77 = v_1.uv0_;
    out.uv0_ = _e77;
    metal::float2 _e80 = v_1.uv1_;
    out.uv1_ = _e80;
    float _e83 = v_1.layer;
    out.layer = _e83;
    Varyings _e84 = out;
    return _e84;
}

metal::float3 view_vector(
    metal::float3 position,
    constant FrameUniforms& frame
) {
    uint _e2 = frame.orthographic;
    if (_e2 == 1u) {
        metal::float3 _e7 = frame.camera_direction;
        return -(_e7);
    }
    metal::float3 _e11 = frame.camera_position;
    return metal::normalize(_e11 - position);
}

metal::float3 unpack_normal(
    metal::float4 packed,
    float scale
) {
    metal::float3 n = {};
    n = (packed.xyz * 2.0) - metal::float3(1.0);
    metal::float3 _e8 = n;
    float _e13 = n.z;
    n = metal::float3(_e8.xy * scale, _e13);
    metal::float3 _e15 = n;
    return _e15;
}

Surface standard_surface(
    Varyings input_3,
    constant FrameUniforms& frame,
    constant MaterialParams& material,
    metal::texture2d<float, metal::access::sample> albedo_map,
    metal::sampler albedo_map_sampler,
    metal::texture2d<float, metal::access::sample> normal_map,
    metal::sampler normal_map_sampler,
    metal::texture2d<float, metal::access::sample> occlusion_map,
    metal::sampler occlusion_map_sampler
) {
    Surface s = {};
    metal::float3 n_1 = {};
    s = Surface {};
    s.geometric_normal = metal::normalize(input_3.world_normal);
    s.tangent = metal::normalize(input_3.world_tangent.xyz);
    metal::float3 _e13 = s.geometric_normal;
    metal::float3 _e15 = s.tangent;
    s.bitangent = metal::cross(_e13, _e15) * input_3.world_tangent.w;
    s.position = input_3.world_position;
    metal::float3 _e27 = view_vector(input_3.world_position, frame);
    s.view = _e27;
    s.uv0_ = input_3.uv0_;
    s.uv1_ = input_3.uv1_;
    s.layer = input_3.layer;
    s.custom = metal::float4(0.0);
    metal::float4 _e45 = material.main_tiling;
    metal::float4 _e50 = material.main_tiling;
    s.uv = (input_3.uv0_ * _e45.xy) + _e50.zw;
    uint _e59 = material.detail_uv;
    metal::float2 detail_src = (_e59 == 1u) ? input_3.uv1_ : input_3.uv0_;
    metal::float4 _e66 = material.detail_tiling;
    metal::float4 _e71 = material.detail_tiling;
    s.detail_uv = (detail_src * _e66.xy) + _e71.zw;
    metal::float2 _e77 = s.uv;
    metal::float4 base = albedo_map.sample(albedo_map_sampler, _e77);
    metal::float4 _e82 = material.color;
    s.albedo = _e82.xyz * base.xyz;
    float _e90 = material.color.w;
    s.alpha = _e90 * base.w;
    float _e96 = material.metallic;
    s.metallic = _e96;
    float _e100 = material.smoothness;
    s.smoothness = _e100;
    n_1 = metal::float3(0.0, 0.0, 1.0);
    metal::float2 _e109 = s.uv;
    metal::float4 _e110 = normal_map.sample(normal_map_sampler, _e109);
    float _e113 = material.normal_scale;
    metal::float3 _e114 = unpack_normal(_e110, _e113);
    n_1 = _e114;
    metal::float3 _e117 = s.tangent;
    float _e119 = n_1.x;
    metal::float3 _e122 = s.bitangent;
    float _e124 = n_1.y;
    metal::float3 _e128 = s.geometric_normal;
    float _e130 = n_1.z;
    s.normal = metal::normalize(((_e117 * _e119) + (_e122 * _e124)) + (_e128 * _e130));
    metal::float2 _e139 = s.uv;
    metal::float4 _e140 = occlusion_map.sample(occlusion_map_sampler, _e139);
    float _e144 = material.occlusion_strength;
    s.occlusion = metal::mix(1.0, _e140.y, _e144);
    s.emission = metal::float3(0.0);
    Surface _e149 = s;
    return _e149;
}

float specular_aa_kernel(
    metal::float3 n_2,
    constant MaterialParams& material
) {
    metal::float3 du = metal::dfdx(n_2);
    metal::float3 dv = metal::dfdy(n_2);
    float _e7 = material.specular_aa;
    float _e15 = material.specular_aa_threshold;
    return metal::min((2.0 * _e7) * (metal::dot(du, du) + metal::dot(dv, dv)), _e15);
}

bool twill_warp_on_top(
    metal::int2 cell,
    int over,
    int under
) {
    float repeat = static_cast<float>(metal::max(as_type<int>(as_type<uint>(over) + as_type<uint>(under)), 1));
    float d_1 = static_cast<float>(as_type<int>(as_type<uint>(cell.y) - as_type<uint>(cell.x)));
    float k = d_1 - (repeat * metal::floor(d_1 / repeat));
    return k < static_cast<float>(over);
}

metal::uint3 pcg3d(
    metal::uint3 seed
) {
    metal::uint3 v_2 = {};
    v_2 = (seed * 1664525u) + metal::uint3(1013904223u);
    uint _e9 = v_2.y;
    uint _e11 = v_2.z;
    uint _e13 = v_2.x;
    v_2.x = _e13 + (_e9 * _e11);
    uint _e17 = v_2.z;
    uint _e19 = v_2.x;
    uint _e21 = v_2.y;
    v_2.y = _e21 + (_e17 * _e19);
    uint _e25 = v_2.x;
    uint _e27 = v_2.y;
    uint _e29 = v_2.z;
    v_2.z = _e29 + (_e25 * _e27);
    metal::uint3 _e31 = v_2;
    metal::uint3 _e32 = v_2;
    v_2 = _e31 ^ (_e32 >> metal::uint3(16u));
    uint _e39 = v_2.y;
    uint _e41 = v_2.z;
    uint _e43 = v_2.x;
    v_2.x = _e43 + (_e39 * _e41);
    uint _e47 = v_2.z;
    uint _e49 = v_2.x;
    uint _e51 = v_2.y;
    v_2.y = _e51 + (_e47 * _e49);
    uint _e55 = v_2.x;
    uint _e57 = v_2.y;
    uint _e59 = v_2.z;
    v_2.z = _e59 + (_e55 * _e57);
    metal::uint3 _e61 = v_2;
    return _e61;
}

int naga_f2i32(float value) {
    return static_cast<int>(metal::clamp(value, -2147483600.0, 2147483500.0));
}

metal::float3 cell_random(
    metal::float2 cell_1,
    uint stream
) {
    metal::int2 c = metal::int2(naga_f2i32(cell_1.x), naga_f2i32(cell_1.y));
    metal::uint3 _e13 = pcg3d(metal::uint3(as_type<uint>(c.x), as_type<uint>(c.y), stream));
    return static_cast<metal::float3>(_e13 >> metal::uint3(8u)) * (1.0 / 16777216.0);
}

float thread_profile(
    float x
) {
    float c_1 = (2.0 * metal::fract(x)) - 1.0;
    return metal::sqrt(metal::max(1.0 - (c_1 * c_1), 0.0));
}

metal::int2 naga_f2i32(metal::float2 value) {
    return static_cast<metal::int2>(metal::clamp(value, -2147483600.0, 2147483500.0));
}

metal::float3 twill_at(
    metal::float2 t,
    constant MaterialParams& material
) {
    float on_top = {};
    float across = {};
    metal::int2 cell_2 = naga_f2i32(metal::floor(t));
    bool _e5 = twill_warp_on_top(cell_2, 3, 1);
    on_top = 0.0;
    across = metal::fract(t.y);
    if (_e5) {
        on_top = 1.0;
        across = metal::fract(t.x);
    }
    metal::float3 _e26 = cell_random(metal::float2(metal::floor(t.x), metal::floor(t.y / 7.0)), 0u);
    float r = _e26.x;
    float _e28 = on_top;
    float _e29 = across;
    float _e30 = thread_profile(_e29);
    float _e34 = material.slub;
    return metal::float3(_e28, _e30, 1.0 + (_e34 * ((2.0 * r) - 1.0)));
}

void surface(
    thread Surface& s_1,
    constant MaterialParams& material
) {
    metal::float3 p = {};
    metal::float2 _e2 = s_1.uv;
    float _e5 = material.threads;
    metal::float2 t_1 = _e2 * _e5;
    metal::float2 _e7 = metal::dfdx(t_1);
    float _e10 = material.weave_filter;
    metal::float2 dx = _e7 * _e10;
    metal::float2 _e12 = metal::dfdy(t_1);
    float _e15 = material.weave_filter;
    metal::float2 dy = _e12 * _e15;
    metal::float3 _e24 = twill_at((t_1 + (0.375 * dx)) + (0.125 * dy), material);
    p = _e24;
    metal::float3 _e31 = twill_at((t_1 - (0.125 * dx)) + (0.375 * dy), material);
    metal::float3 _e32 = p;
    p = _e32 + _e31;
    metal::float3 _e40 = twill_at((t_1 - (0.375 * dx)) - (0.125 * dy), material);
    metal::float3 _e41 = p;
    p = _e41 + _e40;
    metal::float3 _e49 = twill_at((t_1 + (0.125 * dx)) - (0.375 * dy), material);
    metal::float3 _e50 = p;
    p = _e50 + _e49;
    metal::float3 _e53 = p;
    p = _e53 * 0.25;
    float footprint = metal::sqrt(metal::length(dx) * metal::length(dy));
    metal::float3 _e59 = p;
    p = metal::mix(_e59, metal::float3(0.75, 0.7854, 1.0), metal::float3(metal::smoothstep(0.5, 1.5, footprint)));
    metal::float4 _e71 = material.weft_color;
    metal::float4 _e75 = material.warp_color;
    float _e78 = p.z;
    float _e81 = p.x;
    metal::float3 yarn = metal::mix(_e71.xyz, _e75.xyz * _e78, metal::float3(_e81));
    float _e89 = material.thread_shading;
    float _e93 = p.y;
    metal::float3 _e96 = s_1.albedo;
    s_1.albedo = _e96 * (yarn * metal::mix(1.0 - _e89, 1.0, _e93));
    return;
}

float widened_smoothness(
    float smoothness,
    float kernel_
) {
    float perceptual = 1.0 - smoothness;
    float alpha_1 = perceptual * perceptual;
    return 1.0 - metal::sqrt(metal::sqrt(metal::saturate((alpha_1 * alpha_1) + kernel_)));
}

Brdf brdf_terms(
    Surface s_2
) {
    Brdf b = {};
    b = Brdf {};
    b.specular_color = metal::mix(metal::float3(0.04), s_2.albedo, metal::float3(s_2.metallic));
    b.one_minus_reflectivity = (1.0 - 0.04) * (1.0 - s_2.metallic);
    float _e24 = b.one_minus_reflectivity;
    b.diffuse_color = s_2.albedo * _e24;
    b.perceptual_roughness = 1.0 - s_2.smoothness;
    float _e33 = b.perceptual_roughness;
    float _e35 = b.perceptual_roughness;
    b.roughness = metal::max(_e33 * _e35, 0.002);
    b.nv = metal::abs(metal::dot(s_2.normal, s_2.view));
    Brdf _e46 = b;
    return _e46;
}

metal::float3 safe_normalize(
    metal::float3 v_3
) {
    return v_3 * metal::rsqrt(metal::max(0.001, metal::dot(v_3, v_3)));
}

float pow5_(
    float x_1
) {
    float x2_ = x_1 * x_1;
    return (x2_ * x2_) * x_1;
}

float disney_diffuse(
    float nv,
    float nl,
    float lh,
    float perceptual_roughness
) {
    float fd90_ = 0.5 + (((2.0 * lh) * lh) * perceptual_roughness);
    float _e15 = pow5_(1.0 - nl);
    float light_scatter = 1.0 + ((fd90_ - 1.0) * _e15);
    float _e24 = pow5_(1.0 - nv);
    float view_scatter = 1.0 + ((fd90_ - 1.0) * _e24);
    return light_scatter * view_scatter;
}

float smith_joint_ggx_visibility(
    float nl_1,
    float nv_1,
    float roughness
) {
    float lambda_v = nl_1 * ((nv_1 * (1.0 - roughness)) + roughness);
    float lambda_l = nv_1 * ((nl_1 * (1.0 - roughness)) + roughness);
    return 0.5 / ((lambda_v + lambda_l) + 0.00001);
}

float ggx_term(
    float nh,
    float roughness_1
) {
    float a2_ = roughness_1 * roughness_1;
    float d_2 = (((nh * a2_) - nh) * nh) + 1.0;
    return ((1.0 / 3.1415927) * a2_) / ((d_2 * d_2) + 0.0000001);
}

metal::float3 fresnel_schlick(
    metal::float3 f0_,
    float cos_theta
) {
    float _e8 = pow5_(1.0 - cos_theta);
    return f0_ + ((metal::float3(1.0) - f0_) * _e8);
}

metal::float3 fresnel(
    Surface s_3,
    Brdf b_1,
    float lh_1
) {
    metal::float3 _e3 = fresnel_schlick(b_1.specular_color, lh_1);
    return _e3;
}

metal::float3 specular(
    Surface s_4,
    Brdf b_2,
    Light l
) {
    float specular_term = {};
    metal::float3 _e5 = safe_normalize(l.direction + s_4.view);
    float nl_2 = metal::saturate(metal::dot(s_4.normal, l.direction));
    float nh_1 = metal::saturate(metal::dot(s_4.normal, _e5));
    float lh_2 = metal::saturate(metal::dot(l.direction, _e5));
    float _e24 = smith_joint_ggx_visibility(nl_2, b_2.nv, b_2.roughness);
    float _e27 = ggx_term(nh_1, b_2.roughness);
    specular_term = metal::max(0.0, ((_e24 * _e27) * 3.1415927) * nl_2);
    if (!(metal::any(b_2.specular_color != metal::float3(0.0)))) {
        specular_term = 0.0;
    }
    float _e43 = specular_term;
    metal::float3 _e49 = fresnel(s_4, b_2, lh_2);
    return (_e43 * l.color) * _e49;
}

metal::float3 lighting(
    Surface s_5,
    Brdf b_3,
    Light l_1
) {
    return metal::float3(0.0);
}

metal::float3 direct(
    Surface s_6,
    Brdf b_4,
    Light l_2
) {
    metal::float3 _e5 = safe_normalize(l_2.direction + s_6.view);
    float nl_3 = metal::saturate(metal::dot(s_6.normal, l_2.direction));
    float lh_3 = metal::saturate(metal::dot(l_2.direction, _e5));
    float _e20 = disney_diffuse(b_4.nv, nl_3, lh_3, b_4.perceptual_roughness);
    float diffuse_term = _e20 * nl_3;
    metal::float3 _e31 = specular(s_6, b_4, l_2);
    metal::float3 _e36 = lighting(s_6, b_4, l_2);
    return (((b_4.diffuse_color * l_2.color) * diffuse_term) + _e31) + _e36;
}

float point_attenuation(
    float dist,
    float range
) {
    float x_2 = dist / metal::max(range, 0.0001);
    float w = metal::saturate(1.0 - (((x_2 * x_2) * x_2) * x_2));
    return (w * w) / ((dist * dist) + 1.0);
}

metal::float3 shade_sh9_(
    metal::float3 n_3,
    constant FrameUniforms& frame
) {
    metal::float4 n1_ = metal::float4(n_3, 1.0);
    metal::float4 _e6 = frame.ambient_sh.inner[0];
    metal::float4 _e11 = frame.ambient_sh.inner[1];
    metal::float4 _e16 = frame.ambient_sh.inner[2];
    metal::float3 linear = metal::float3(metal::dot(_e6, n1_), metal::dot(_e11, n1_), metal::dot(_e16, n1_));
    metal::float4 vb = n_3.xyzz * n_3.yzzx;
    metal::float4 _e27 = frame.ambient_sh.inner[3];
    metal::float4 _e32 = frame.ambient_sh.inner[4];
    metal::float4 _e37 = frame.ambient_sh.inner[5];
    metal::float3 quadratic = metal::float3(metal::dot(_e27, vb), metal::dot(_e32, vb), metal::dot(_e37, vb));
    float vc = (n_3.x * n_3.x) - (n_3.y * n_3.y);
    metal::float4 _e55 = frame.ambient_sh.inner[6];
    return metal::max((linear + quadratic) + (_e55.xyz * vc), metal::float3(0.0));
}

metal::float2 equirect_uv(
    metal::float3 d
) {
    float u = (metal::atan2(d.x, -(d.z)) / (2.0 * 3.1415927)) + 0.5;
    float v_4 = metal::acos(metal::clamp(d.y, -(1.0), 1.0)) / 3.1415927;
    return metal::float2(u, v_4);
}

metal::float3 environment_radiance(
    metal::float3 dir,
    float perceptual_roughness_1,
    constant FrameUniforms& frame,
    metal::texture2d<float, metal::access::sample> environment,
    metal::sampler environment_sampler
) {
    float r_1 = perceptual_roughness_1 * (1.7 - (0.7 * perceptual_roughness_1));
    float _e11 = frame.environment_mips;
    float mip = metal::min(r_1 * 6.0, metal::max(_e11 - 1.0, 0.0));
    metal::float2 _e20 = equirect_uv(dir);
    metal::float4 _e21 = environment.sample(environment_sampler, _e20, metal::level(mip));
    float _e25 = frame.environment_intensity;
    return _e21.xyz * _e25;
}

metal::float3 fresnel_lerp(
    metal::float3 f0_1,
    metal::float3 f90_,
    float cos_theta_1
) {
    float _e5 = pow5_(1.0 - cos_theta_1);
    return metal::mix(f0_1, f90_, metal::float3(_e5));
}

metal::float3 ambient_fresnel(
    Surface s_7,
    Brdf b_5,
    float grazing
) {
    metal::float3 _e6 = fresnel_lerp(b_5.specular_color, metal::float3(grazing), b_5.nv);
    return _e6;
}

metal::float3 indirect(
    Surface s_8,
    Brdf b_6,
    constant FrameUniforms& frame,
    metal::texture2d<float, metal::access::sample> environment,
    metal::sampler environment_sampler
) {
    metal::float3 _e2 = frame.ambient;
    metal::float3 _e5 = shade_sh9_(s_8.normal, frame);
    metal::float3 gi_diffuse = (_e2 + _e5) * s_8.occlusion;
    metal::float3 r_2 = metal::reflect(-(s_8.view), s_8.normal);
    metal::float3 _e18 = environment_radiance(r_2, b_6.perceptual_roughness, frame, environment, environment_sampler);
    metal::float3 gi_specular = _e18 * s_8.occlusion;
    float surface_reduction = 1.0 / ((b_6.roughness * b_6.roughness) + 1.0);
    float grazing_1 = metal::saturate(s_8.smoothness + (1.0 - b_6.one_minus_reflectivity));
    metal::float3 _e45 = ambient_fresnel(s_8, b_6, grazing_1);
    return (b_6.diffuse_color * gi_diffuse) + ((surface_reduction * gi_specular) * _e45);
}

metal::float4 shade(
    Surface s_9,
    constant FrameUniforms& frame,
    metal::texture2d<float, metal::access::sample> environment,
    metal::sampler environment_sampler
) {
    metal::float3 color = {};
    int i = {};
    float alpha = {};
    Brdf _e1 = brdf_terms(s_9);
    metal::float3 _e6 = frame.main_light_direction;
    metal::float3 _e9 = frame.main_light_color;
    metal::float3 _e11 = direct(s_9, _e1, Light {_e6, _e9});
    color = _e11;
    i = 0;
    uint2 loop_bound = uint2(4294967295u);
    bool loop_init = true;
    while(true) {
        if (metal::all(loop_bound == uint2(0u))) { break; }
        loop_bound -= uint2(loop_bound.y == 0u, 1u);
        if (!loop_init) {
            int _e56 = i;
            i = as_type<int>(as_type<uint>(_e56) + as_type<uint>(1));
        }
        loop_init = false;
        int _e14 = i;
        if (_e14 < 4) {
        } else {
            break;
        }
        int _e17 = i;
        uint _e21 = frame.point_light_count;
        if (static_cast<uint>(_e17) < _e21) {
            int _e25 = i;
            metal::float3 _e28 = frame.point_lights.inner[_e25].position;
            metal::float3 to_light = _e28 - s_9.position;
            float dist_1 = metal::length(to_light);
            int _e35 = i;
            float _e38 = frame.point_lights.inner[_e35].range;
            float _e39 = point_attenuation(dist_1, _e38);
            int _e47 = i;
            metal::float3 _e50 = frame.point_lights.inner[_e47].color;
            metal::float3 _e53 = direct(s_9, _e1, Light {to_light / metal::float3(metal::max(dist_1, 0.0001)), _e50 * _e39});
            metal::float3 _e54 = color;
            color = _e54 + _e53;
        }
    }
    metal::float3 _e60 = indirect(s_9, _e1, frame, environment, environment_sampler);
    metal::float3 _e61 = color;
    color = _e61 + _e60;
    metal::float3 _e65 = color;
    color = _e65 + s_9.emission;
    alpha = 1.0;
    metal::float3 _e69 = color;
    float _e70 = alpha;
    return metal::float4(_e69, _e70);
}

metal::float4 fragment_main(
    Varyings input_4,
    constant FrameUniforms& frame,
    constant MaterialParams& material,
    metal::texture2d<float, metal::access::sample> albedo_map,
    metal::sampler albedo_map_sampler,
    metal::texture2d<float, metal::access::sample> normal_map,
    metal::sampler normal_map_sampler,
    metal::texture2d<float, metal::access::sample> occlusion_map,
    metal::sampler occlusion_map_sampler,
    metal::texture2d<float, metal::access::sample> environment,
    metal::sampler environment_sampler
) {
    Surface s_10 = {};
    float kernel_1 = {};
    Surface _e2 = standard_surface(input_4, frame, material, albedo_map, albedo_map_sampler, normal_map, normal_map_sampler, occlusion_map, occlusion_map_sampler);
    s_10 = _e2;
    kernel_1 = 0.0;
    float _e7 = material.specular_aa;
    if (_e7 > 0.0) {
        metal::float3 _e11 = s_10.normal;
        float _e12 = specular_aa_kernel(_e11, material);
        kernel_1 = _e12;
    }
    surface(s_10, material);
    float _e13 = kernel_1;
    if (_e13 > 0.0) {
        float _e18 = s_10.smoothness;
        float _e19 = kernel_1;
        float _e20 = widened_smoothness(_e18, _e19);
        s_10.smoothness = _e20;
    }
    Surface _e21 = s_10;
    metal::float4 _e22 = shade(_e21, frame, environment, environment_sampler);
    uint _e25 = frame.debug_output;
    if (_e25 == 1u) {
        return metal::float4(metal::float3(_e22.w), 1.0);
    }
    uint _e34 = frame.debug_output;
    if (_e34 == 2u) {
        metal::float3 _e38 = s_10.albedo;
        return metal::float4(_e38, 1.0);
    }
    uint _e43 = frame.debug_output;
    if (_e43 == 3u) {
        metal::float3 _e47 = s_10.normal;
        return metal::float4((_e47 * 0.5) + metal::float3(0.5), 1.0);
    }
    return _e22;
}

struct vs_mainInput {
    metal::float3 position_1 [[attribute(0)]];
    metal::float3 normal [[attribute(1)]];
    metal::float4 tangent [[attribute(2)]];
    metal::float2 uv0_ [[attribute(3)]];
    metal::float2 uv1_ [[attribute(4)]];
};
struct vs_mainOutput {
    metal::float4 clip_position [[position]];
    metal::float3 world_position [[user(loc0), center_perspective]];
    metal::float3 world_normal [[user(loc1), center_perspective]];
    metal::float4 world_tangent [[user(loc2), center_perspective]];
    metal::float2 uv0_ [[user(loc3), center_perspective]];
    metal::float2 uv1_ [[user(loc4), center_perspective]];
    float layer [[user(loc5), center_perspective]];
};
vertex vs_mainOutput vs_main(
  vs_mainInput varyings [[stage_in]]
, uint instance_1 [[instance_id]]
, constant DrawUniforms& draw [[buffer(2)]]
, constant FrameUniforms& frame [[buffer(0)]]
) {
    const VertexInput input = { varyings.position_1, varyings.normal, varyings.tangent, varyings.uv0_, varyings.uv1_, instance_1 };
    Varyings _e1 = vertex_main(input, draw, frame);
    const auto _tmp = _e1;
    return vs_mainOutput { _tmp.clip_position, _tmp.world_position, _tmp.world_normal, _tmp.world_tangent, _tmp.uv0_, _tmp.uv1_, _tmp.layer };
}


struct fs_mainInput {
    metal::float3 world_position [[user(loc0), center_perspective]];
    metal::float3 world_normal [[user(loc1), center_perspective]];
    metal::float4 world_tangent [[user(loc2), center_perspective]];
    metal::float2 uv0_ [[user(loc3), center_perspective]];
    metal::float2 uv1_ [[user(loc4), center_perspective]];
    float layer [[user(loc5), center_perspective]];
};
struct fs_mainOutput {
    metal::float4 member_1 [[color(0)]];
};
fragment fs_mainOutput fs_main(
  fs_mainInput varyings_1 [[stage_in]]
, metal::float4 clip_position [[position]]
, constant FrameUniforms& frame [[buffer(0)]]
, constant MaterialParams& material [[buffer(1)]]
, metal::texture2d<float, metal::access::sample> albedo_map [[texture(1)]]
, metal::sampler albedo_map_sampler [[sampler(1)]]
, metal::texture2d<float, metal::access::sample> normal_map [[texture(3)]]
, metal::sampler normal_map_sampler [[sampler(3)]]
, metal::texture2d<float, metal::access::sample> occlusion_map [[texture(4)]]
, metal::sampler occlusion_map_sampler [[sampler(4)]]
, metal::texture2d<float, metal::access::sample> environment [[texture(0)]]
, metal::sampler environment_sampler [[sampler(0)]]
) {
    const Varyings input_1 = { clip_position, varyings_1.world_position, varyings_1.world_normal, varyings_1.world_tangent, varyings_1.uv0_, varyings_1.uv1_, varyings_1.layer };
    metal::float4 _e1 = fragment_main(input_1, frame, material, albedo_map, albedo_map_sampler, normal_map, normal_map_sampler, occlusion_map, occlusion_map_sampler, environment, environment_sampler);
    return fs_mainOutput { _e1 };
}
