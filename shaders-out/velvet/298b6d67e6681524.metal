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
    char _pad14[8];
    metal::float4 sheen_color;
    float sheen_roughness;
    float crush_scale;
    float crush_amount;
    char _pad18[4];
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

Surface standard_surface(
    Varyings input_3,
    constant FrameUniforms& frame,
    constant MaterialParams& material,
    metal::texture2d<float, metal::access::sample> albedo_map,
    metal::sampler albedo_map_sampler,
    metal::texture2d<float, metal::access::sample> occlusion_map,
    metal::sampler occlusion_map_sampler
) {
    Surface s = {};
    metal::float3 n = {};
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
    n = metal::float3(0.0, 0.0, 1.0);
    metal::float3 _e108 = s.tangent;
    float _e110 = n.x;
    metal::float3 _e113 = s.bitangent;
    float _e115 = n.y;
    metal::float3 _e119 = s.geometric_normal;
    float _e121 = n.z;
    s.normal = metal::normalize(((_e108 * _e110) + (_e113 * _e115)) + (_e119 * _e121));
    metal::float2 _e130 = s.uv;
    metal::float4 _e131 = occlusion_map.sample(occlusion_map_sampler, _e130);
    float _e135 = material.occlusion_strength;
    s.occlusion = metal::mix(1.0, _e131.y, _e135);
    s.emission = metal::float3(0.0);
    Surface _e140 = s;
    return _e140;
}

float specular_aa_kernel(
    metal::float3 n_1,
    constant MaterialParams& material
) {
    metal::float3 du = metal::dfdx(n_1);
    metal::float3 dv = metal::dfdy(n_1);
    float _e7 = material.specular_aa;
    float _e15 = material.specular_aa_threshold;
    return metal::min((2.0 * _e7) * (metal::dot(du, du) + metal::dot(dv, dv)), _e15);
}

metal::uint2 pcg2d(
    metal::uint2 seed
) {
    metal::uint2 v_2 = {};
    v_2 = (seed * 1664525u) + metal::uint2(1013904223u);
    uint _e9 = v_2.y;
    uint _e12 = v_2.x;
    v_2.x = _e12 + (_e9 * 1664525u);
    uint _e16 = v_2.x;
    uint _e19 = v_2.y;
    v_2.y = _e19 + (_e16 * 1664525u);
    metal::uint2 _e21 = v_2;
    metal::uint2 _e22 = v_2;
    v_2 = _e21 ^ (_e22 >> metal::uint2(16u));
    uint _e29 = v_2.y;
    uint _e32 = v_2.x;
    v_2.x = _e32 + (_e29 * 1664525u);
    uint _e36 = v_2.x;
    uint _e39 = v_2.y;
    v_2.y = _e39 + (_e36 * 1664525u);
    metal::uint2 _e41 = v_2;
    metal::uint2 _e42 = v_2;
    v_2 = _e41 ^ (_e42 >> metal::uint2(16u));
    metal::uint2 _e47 = v_2;
    return _e47;
}

float noise_tile_cell(
    int x,
    int y
) {
    metal::uint2 _e9 = pcg2d(metal::uint2(as_type<uint>(x & 127), as_type<uint>(y & 127)));
    return static_cast<float>(_e9.x >> 8u) * (1.0 / 16777215.0);
}

int naga_f2i32(float value) {
    return static_cast<int>(metal::clamp(value, -2147483600.0, 2147483500.0));
}

float noise_tile(
    metal::float2 uv
) {
    metal::float2 p = (uv * 128.0) - metal::float2(0.5);
    metal::float2 cell = metal::floor(p);
    metal::float2 f = p - cell;
    int x_2 = naga_f2i32(cell.x);
    int y_1 = naga_f2i32(cell.y);
    float _e12 = noise_tile_cell(x_2, y_1);
    float _e15 = noise_tile_cell(as_type<int>(as_type<uint>(x_2) + as_type<uint>(1)), y_1);
    float bottom = metal::mix(_e12, _e15, f.x);
    float _e20 = noise_tile_cell(x_2, as_type<int>(as_type<uint>(y_1) + as_type<uint>(1)));
    float _e25 = noise_tile_cell(as_type<int>(as_type<uint>(x_2) + as_type<uint>(1)), as_type<int>(as_type<uint>(y_1) + as_type<uint>(1)));
    float top = metal::mix(_e20, _e25, f.x);
    return metal::mix(bottom, top, f.y);
}

void surface(
    thread Surface& s_1,
    constant MaterialParams& material
) {
    s_1.custom = metal::float4(0.0, 0.0, 1.0, 0.0);
    metal::float2 _e9 = s_1.uv;
    float _e12 = material.crush_scale;
    metal::float2 at = _e9 * (_e12 / 128.0);
    float _e16 = noise_tile(at);
    float _e22 = noise_tile(at + metal::float2(0.37, 0.61));
    float turn = 6.2832 * _e22;
    float _e28 = material.crush_amount;
    s_1.custom = metal::float4(_e28 * metal::smoothstep(0.35, 0.65, _e16), 0.0, metal::cos(turn), metal::sin(turn));
    return;
}

float widened_smoothness(
    float smoothness,
    float kernel_
) {
    float perceptual = 1.0 - smoothness;
    float alpha_2 = perceptual * perceptual;
    return 1.0 - metal::sqrt(metal::sqrt(metal::saturate((alpha_2 * alpha_2) + kernel_)));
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
    float d_1 = (((nh * a2_) - nh) * nh) + 1.0;
    return ((1.0 / 3.1415927) * a2_) / ((d_1 * d_1) + 0.0000001);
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
    float nl_4 = metal::saturate(metal::dot(s_4.normal, l.direction));
    float nh_3 = metal::saturate(metal::dot(s_4.normal, _e5));
    float lh_2 = metal::saturate(metal::dot(l.direction, _e5));
    float _e24 = smith_joint_ggx_visibility(nl_4, b_2.nv, b_2.roughness);
    float _e27 = ggx_term(nh_3, b_2.roughness);
    specular_term = metal::max(0.0, ((_e24 * _e27) * 3.1415927) * nl_4);
    if (!(metal::any(b_2.specular_color != metal::float3(0.0)))) {
        specular_term = 0.0;
    }
    float _e43 = specular_term;
    metal::float3 _e49 = fresnel(s_4, b_2, lh_2);
    return (_e43 * l.color) * _e49;
}

metal::float3 surface_tangent(
    Surface s_5,
    metal::float2 dir
) {
    metal::float3 t = (s_5.tangent * dir.x) + (s_5.bitangent * dir.y);
    metal::float3 _e18 = safe_normalize(t - (s_5.normal * metal::dot(s_5.normal, t)));
    return _e18;
}

float charlie_d(
    float nh_1,
    float alpha
) {
    float sin2h = metal::max(1.0 - (nh_1 * nh_1), 0.0078125);
    return ((2.0 + (1.0 / alpha)) * metal::pow(sin2h, 0.5 / alpha)) / (2.0 * 3.1415927);
}

float neubelt_visibility(
    float nl_2,
    float nv_2
) {
    return 1.0 / ((4.0 * ((nl_2 + nv_2) - (nl_2 * nv_2))) + 0.00001);
}

float charlie_sheen(
    float nl_3,
    float nh_2,
    float nv_3,
    float roughness_2
) {
    float alpha_3 = metal::max(roughness_2 * roughness_2, 0.01);
    float _e6 = charlie_d(nh_2, alpha_3);
    float _e9 = neubelt_visibility(nl_3, nv_3);
    return _e6 * _e9;
}

metal::float3 lighting(
    Surface s_6,
    Brdf b_3,
    Light l_1,
    constant MaterialParams& material
) {
    metal::float3 _e11 = surface_tangent(s_6, s_6.custom.zw);
    metal::float3 _e14 = safe_normalize(s_6.normal + ((1.5 * s_6.custom.x) * _e11));
    float nl_5 = metal::saturate(metal::dot(s_6.normal, l_1.direction));
    float pl = metal::saturate(metal::dot(_e14, l_1.direction));
    metal::float3 _e30 = safe_normalize(l_1.direction + s_6.view);
    float ph = metal::saturate(metal::dot(_e14, _e30));
    float pv = metal::abs(metal::dot(_e14, s_6.view));
    metal::float4 _e39 = material.sheen_color;
    float _e43 = material.sheen_roughness;
    float _e44 = charlie_sheen(pl, ph, pv, _e43);
    return (((_e39.xyz * _e44) * 3.1415927) * nl_5) * l_1.color;
}

metal::float3 direct(
    Surface s_7,
    Brdf b_4,
    Light l_2,
    constant MaterialParams& material
) {
    metal::float3 _e5 = safe_normalize(l_2.direction + s_7.view);
    float nl_6 = metal::saturate(metal::dot(s_7.normal, l_2.direction));
    float lh_3 = metal::saturate(metal::dot(l_2.direction, _e5));
    float _e20 = disney_diffuse(b_4.nv, nl_6, lh_3, b_4.perceptual_roughness);
    float diffuse_term = _e20 * nl_6;
    metal::float3 _e31 = specular(s_7, b_4, l_2);
    metal::float3 _e36 = lighting(s_7, b_4, l_2, material);
    return (((b_4.diffuse_color * l_2.color) * diffuse_term) + _e31) + _e36;
}

float point_attenuation(
    float dist,
    float range
) {
    float x_3 = dist / metal::max(range, 0.0001);
    float w = metal::saturate(1.0 - (((x_3 * x_3) * x_3) * x_3));
    return (w * w) / ((dist * dist) + 1.0);
}

metal::float3 shade_sh9_(
    metal::float3 n_2,
    constant FrameUniforms& frame
) {
    metal::float4 n1_ = metal::float4(n_2, 1.0);
    metal::float4 _e6 = frame.ambient_sh.inner[0];
    metal::float4 _e11 = frame.ambient_sh.inner[1];
    metal::float4 _e16 = frame.ambient_sh.inner[2];
    metal::float3 linear = metal::float3(metal::dot(_e6, n1_), metal::dot(_e11, n1_), metal::dot(_e16, n1_));
    metal::float4 vb = n_2.xyzz * n_2.yzzx;
    metal::float4 _e27 = frame.ambient_sh.inner[3];
    metal::float4 _e32 = frame.ambient_sh.inner[4];
    metal::float4 _e37 = frame.ambient_sh.inner[5];
    metal::float3 quadratic = metal::float3(metal::dot(_e27, vb), metal::dot(_e32, vb), metal::dot(_e37, vb));
    float vc = (n_2.x * n_2.x) - (n_2.y * n_2.y);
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
    metal::float3 dir_1,
    float perceptual_roughness_1,
    constant FrameUniforms& frame,
    metal::texture2d<float, metal::access::sample> environment,
    metal::sampler environment_sampler
) {
    float r = perceptual_roughness_1 * (1.7 - (0.7 * perceptual_roughness_1));
    float _e11 = frame.environment_mips;
    float mip = metal::min(r * 6.0, metal::max(_e11 - 1.0, 0.0));
    metal::float2 _e20 = equirect_uv(dir_1);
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
    Surface s_8,
    Brdf b_5,
    float grazing
) {
    metal::float3 _e6 = fresnel_lerp(b_5.specular_color, metal::float3(grazing), b_5.nv);
    return _e6;
}

metal::float3 indirect(
    Surface s_9,
    Brdf b_6,
    constant FrameUniforms& frame,
    metal::texture2d<float, metal::access::sample> environment,
    metal::sampler environment_sampler
) {
    metal::float3 _e2 = frame.ambient;
    metal::float3 _e5 = shade_sh9_(s_9.normal, frame);
    metal::float3 gi_diffuse = (_e2 + _e5) * s_9.occlusion;
    metal::float3 r_1 = metal::reflect(-(s_9.view), s_9.normal);
    metal::float3 _e18 = environment_radiance(r_1, b_6.perceptual_roughness, frame, environment, environment_sampler);
    metal::float3 gi_specular = _e18 * s_9.occlusion;
    float surface_reduction = 1.0 / ((b_6.roughness * b_6.roughness) + 1.0);
    float grazing_1 = metal::saturate(s_9.smoothness + (1.0 - b_6.one_minus_reflectivity));
    metal::float3 _e45 = ambient_fresnel(s_9, b_6, grazing_1);
    return (b_6.diffuse_color * gi_diffuse) + ((surface_reduction * gi_specular) * _e45);
}

metal::float4 shade(
    Surface s_10,
    constant FrameUniforms& frame,
    constant MaterialParams& material,
    metal::texture2d<float, metal::access::sample> environment,
    metal::sampler environment_sampler
) {
    metal::float3 color = {};
    int i = {};
    float alpha_1 = {};
    Brdf _e1 = brdf_terms(s_10);
    metal::float3 _e6 = frame.main_light_direction;
    metal::float3 _e9 = frame.main_light_color;
    metal::float3 _e11 = direct(s_10, _e1, Light {_e6, _e9}, material);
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
            metal::float3 to_light = _e28 - s_10.position;
            float dist_1 = metal::length(to_light);
            int _e35 = i;
            float _e38 = frame.point_lights.inner[_e35].range;
            float _e39 = point_attenuation(dist_1, _e38);
            int _e47 = i;
            metal::float3 _e50 = frame.point_lights.inner[_e47].color;
            metal::float3 _e53 = direct(s_10, _e1, Light {to_light / metal::float3(metal::max(dist_1, 0.0001)), _e50 * _e39}, material);
            metal::float3 _e54 = color;
            color = _e54 + _e53;
        }
    }
    metal::float3 _e60 = indirect(s_10, _e1, frame, environment, environment_sampler);
    metal::float3 _e61 = color;
    color = _e61 + _e60;
    metal::float3 _e65 = color;
    color = _e65 + s_10.emission;
    alpha_1 = 1.0;
    metal::float3 _e69 = color;
    float _e70 = alpha_1;
    return metal::float4(_e69, _e70);
}

metal::float4 fragment_main(
    Varyings input_4,
    constant FrameUniforms& frame,
    constant MaterialParams& material,
    metal::texture2d<float, metal::access::sample> albedo_map,
    metal::sampler albedo_map_sampler,
    metal::texture2d<float, metal::access::sample> occlusion_map,
    metal::sampler occlusion_map_sampler,
    metal::texture2d<float, metal::access::sample> environment,
    metal::sampler environment_sampler
) {
    Surface s_11 = {};
    float kernel_1 = {};
    Surface _e2 = standard_surface(input_4, frame, material, albedo_map, albedo_map_sampler, occlusion_map, occlusion_map_sampler);
    s_11 = _e2;
    kernel_1 = 0.0;
    float _e7 = material.specular_aa;
    if (_e7 > 0.0) {
        metal::float3 _e11 = s_11.normal;
        float _e12 = specular_aa_kernel(_e11, material);
        kernel_1 = _e12;
    }
    surface(s_11, material);
    float _e13 = kernel_1;
    if (_e13 > 0.0) {
        float _e18 = s_11.smoothness;
        float _e19 = kernel_1;
        float _e20 = widened_smoothness(_e18, _e19);
        s_11.smoothness = _e20;
    }
    Surface _e21 = s_11;
    metal::float4 _e22 = shade(_e21, frame, material, environment, environment_sampler);
    uint _e25 = frame.debug_output;
    if (_e25 == 1u) {
        return metal::float4(metal::float3(_e22.w), 1.0);
    }
    uint _e34 = frame.debug_output;
    if (_e34 == 2u) {
        metal::float3 _e38 = s_11.albedo;
        return metal::float4(_e38, 1.0);
    }
    uint _e43 = frame.debug_output;
    if (_e43 == 3u) {
        metal::float3 _e47 = s_11.normal;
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
, metal::texture2d<float, metal::access::sample> occlusion_map [[texture(4)]]
, metal::sampler occlusion_map_sampler [[sampler(4)]]
, metal::texture2d<float, metal::access::sample> environment [[texture(0)]]
, metal::sampler environment_sampler [[sampler(0)]]
) {
    const Varyings input_1 = { clip_position, varyings_1.world_position, varyings_1.world_normal, varyings_1.world_tangent, varyings_1.uv0_, varyings_1.uv1_, varyings_1.layer };
    metal::float4 _e1 = fragment_main(input_1, frame, material, albedo_map, albedo_map_sampler, occlusion_map, occlusion_map_sampler, environment, environment_sampler);
    return fs_mainOutput { _e1 };
}
