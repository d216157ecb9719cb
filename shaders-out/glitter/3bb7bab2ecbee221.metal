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
    float flake_density;
    float flake_coverage;
    float flake_size;
    float glint_density;
    float flake_spread;
    float flake_roughness;
    float filter_size;
    float flake_filter;
    char _pad22[8];
    metal::float4 flake_color;
    float hue_jitter;
    float flake_intensity;
    float flake_f0_;
    char _pad26[4];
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

void surface(
    thread Surface& s_1,
    metal::texture2d<float, metal::access::sample> glitter_mask,
    metal::sampler glitter_mask_sampler
) {
    float mask = {};
    mask = 1.0;
    metal::float2 _e6 = s_1.uv;
    metal::float4 _e7 = glitter_mask.sample(glitter_mask_sampler, _e6);
    mask = _e7.x;
    float _e14 = mask;
    s_1.custom = metal::float4(0.0, 0.0, 0.0, _e14);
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
    metal::float3 v_2
) {
    return v_2 * metal::rsqrt(metal::max(0.001, metal::dot(v_2, v_2)));
}

float pow5_(
    float x
) {
    float x2_ = x * x;
    return (x2_ * x2_) * x;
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
    float d_3 = (((nh * a2_) - nh) * nh) + 1.0;
    return ((1.0 / 3.1415927) * a2_) / ((d_3 * d_3) + 0.0000001);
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

metal::float3 surface_tangent(
    Surface s_5,
    metal::float2 dir
) {
    metal::float3 t = (s_5.tangent * dir.x) + (s_5.bitangent * dir.y);
    metal::float3 _e18 = safe_normalize(t - (s_5.normal * metal::dot(s_5.normal, t)));
    return _e18;
}

float erf_approx(
    float x_1
) {
    float t_1 = 1.0 / (1.0 + (0.3275911 * metal::abs(x_1)));
    float y = 1.0 - ((((((((((1.0614054 * t_1) - 1.4531521) * t_1) + 1.4214138) * t_1) - 0.28449672) * t_1) + 0.2548296) * t_1) * metal::exp(-(x_1) * x_1));
    return (x_1 >= 0.0) ? y : -(y);
}

float gauss_mass(
    float m,
    float s_6,
    float a,
    float b_3
) {
    float k = 1.0 / (metal::sqrt(2.0) * s_6);
    float _e11 = erf_approx((b_3 - m) * k);
    float _e16 = erf_approx((a - m) * k);
    return 0.5 * (_e11 - _e16);
}

metal::uint3 pcg3d(
    metal::uint3 seed
) {
    metal::uint3 v_3 = {};
    v_3 = (seed * 1664525u) + metal::uint3(1013904223u);
    uint _e9 = v_3.y;
    uint _e11 = v_3.z;
    uint _e13 = v_3.x;
    v_3.x = _e13 + (_e9 * _e11);
    uint _e17 = v_3.z;
    uint _e19 = v_3.x;
    uint _e21 = v_3.y;
    v_3.y = _e21 + (_e17 * _e19);
    uint _e25 = v_3.x;
    uint _e27 = v_3.y;
    uint _e29 = v_3.z;
    v_3.z = _e29 + (_e25 * _e27);
    metal::uint3 _e31 = v_3;
    metal::uint3 _e32 = v_3;
    v_3 = _e31 ^ (_e32 >> metal::uint3(16u));
    uint _e39 = v_3.y;
    uint _e41 = v_3.z;
    uint _e43 = v_3.x;
    v_3.x = _e43 + (_e39 * _e41);
    uint _e47 = v_3.z;
    uint _e49 = v_3.x;
    uint _e51 = v_3.y;
    v_3.y = _e51 + (_e47 * _e49);
    uint _e55 = v_3.x;
    uint _e57 = v_3.y;
    uint _e59 = v_3.z;
    v_3.z = _e59 + (_e55 * _e57);
    metal::uint3 _e61 = v_3;
    return _e61;
}

uint glint_scramble(
    metal::int2 cell,
    int level
) {
    metal::uint3 _e11 = pcg3d(metal::uint3(as_type<uint>(cell.x), as_type<uint>(cell.y), as_type<uint>(level) + 101u));
    return _e11.x >> 30u;
}

metal::float2 glint_offset(
    metal::int2 s_7,
    int level_1
) {
    metal::float2 offset = {};
    float scale = {};
    int i = {};
    offset = metal::float2(0.0);
    scale = 0.5;
    i = 0;
    uint2 loop_bound = uint2(4294967295u);
    bool loop_init = true;
    while(true) {
        if (metal::all(loop_bound == uint2(0u))) { break; }
        loop_bound -= uint2(loop_bound.y == 0u, 1u);
        if (!loop_init) {
            int _e62 = i;
            i = as_type<int>(as_type<uint>(_e62) + as_type<uint>(1));
        }
        loop_init = false;
        int _e7 = i;
        if (_e7 < 12) {
        } else {
            break;
        }
        int _e13 = i;
        int j = as_type<int>(as_type<uint>(as_type<int>(as_type<uint>(level_1) + as_type<uint>(1))) + as_type<uint>(_e13));
        if (j > 12) {
            break;
        }
        int _e19 = i;
        int _e24 = i;
        metal::int2 below = metal::int2(s_7.x >> static_cast<uint>(_e19), s_7.y >> static_cast<uint>(_e24));
        metal::int2 ancestor = metal::int2(below.x >> 1u, below.y >> 1u);
        uint q = static_cast<uint>(below.x & 1) | (static_cast<uint>(below.y & 1) << 1u);
        uint _e46 = glint_scramble(ancestor, j);
        uint d_4 = q ^ _e46;
        float _e55 = scale;
        metal::float2 _e57 = offset;
        offset = _e57 + (metal::float2(static_cast<float>(d_4 & 1u), static_cast<float>(d_4 >> 1u)) * _e55);
        float _e60 = scale;
        scale = _e60 * 0.5;
    }
    metal::float2 _e65 = offset;
    float _e66 = scale;
    return _e65 + metal::float2(_e66);
}

metal::int2 glint_facet_cell(
    metal::int2 s_8,
    metal::int2 c,
    int level_2
) {
    metal::int2 cell_1 = {};
    int i_1 = {};
    cell_1 = s_8;
    i_1 = 0;
    uint2 loop_bound_1 = uint2(4294967295u);
    bool loop_init_1 = true;
    while(true) {
        if (metal::all(loop_bound_1 == uint2(0u))) { break; }
        loop_bound_1 -= uint2(loop_bound_1.y == 0u, 1u);
        if (!loop_init_1) {
            int _e43 = i_1;
            i_1 = as_type<int>(as_type<uint>(_e43) + as_type<uint>(1));
        }
        loop_init_1 = false;
        int _e4 = i_1;
        if (_e4 < 12) {
        } else {
            break;
        }
        int _e8 = i_1;
        int j_1 = as_type<int>(as_type<uint>(level_2) - as_type<uint>(_e8));
        if (j_1 <= 0) {
            break;
        }
        int _e12 = i_1;
        uint bit = static_cast<uint>(_e12);
        uint digit = static_cast<uint>((c.x >> bit) & 1) | (static_cast<uint>((c.y >> bit) & 1) << 1u);
        metal::int2 _e29 = cell_1;
        uint _e30 = glint_scramble(_e29, j_1);
        uint q_1 = digit ^ _e30;
        metal::int2 _e32 = cell_1;
        cell_1 = as_type<metal::int2>(as_type<metal::uint2>(as_type<metal::int2>(as_type<metal::uint2>(_e32) * as_type<uint>(2))) + as_type<metal::uint2>(metal::int2(static_cast<int>(q_1 & 1u), static_cast<int>(q_1 >> 1u))));
    }
    metal::int2 _e46 = cell_1;
    return _e46;
}

int naga_f2i32(float value) {
    return static_cast<int>(metal::clamp(value, -2147483600.0, 2147483500.0));
}

metal::float3 cell_random(
    metal::float2 cell_2,
    uint stream
) {
    metal::int2 c_1 = metal::int2(naga_f2i32(cell_2.x), naga_f2i32(cell_2.y));
    metal::uint3 _e13 = pcg3d(metal::uint3(as_type<uint>(c_1.x), as_type<uint>(c_1.y), stream));
    return static_cast<metal::float3>(_e13 >> metal::uint3(8u)) * (1.0 / 16777216.0);
}

float gauss2_(
    metal::float2 d,
    float var
) {
    return metal::exp(-(metal::dot(d, d)) / (2.0 * var)) / ((2.0 * 3.1415927) * var);
}

int naga_div(int lhs, int rhs) {
    return lhs / metal::select(rhs, 1, (lhs == (-2147483647 - 1) & rhs == -1) | (rhs == 0));
}

metal::int2 naga_f2i32(metal::float2 value) {
    return static_cast<metal::int2>(metal::clamp(value, -2147483600.0, 2147483500.0));
}

float glinty_ndf(
    metal::float3 h,
    metal::float2 uv,
    metal::float4 footprint,
    float spread,
    float density,
    float filter_size,
    float roughness_2
) {
    float sum = {};
    int m_1 = {};
    float evaluated = {};
    int is = {};
    int ia = {};
    float a_1 = metal::max(spread, 0.05);
    metal::float3 hemi = metal::float3(h.x / a_1, h.y / a_1, metal::max(h.z, 0.0001));
    metal::float3 hn = metal::normalize(hemi);
    metal::float2 xa = ((0.5 * hn.xy) / metal::float2(metal::sqrt(1.0 + hn.z))) + metal::float2(0.5);
    float hemi2_ = metal::dot(hemi, hemi);
    float jac = 1.0 / (((a_1 * a_1) * hemi2_) * hemi2_);
    float res = metal::sqrt(metal::pow(10.0, density));
    metal::float2 j0_ = footprint.xy * filter_size;
    metal::float2 j1_ = footprint.zw * filter_size;
    float lod = metal::clamp(metal::log2(metal::max(metal::max(metal::length(res * j0_), metal::length(res * j1_)), 0.000001)), 0.0, static_cast<float>(as_type<int>(as_type<uint>(12) - as_type<uint>(1))));
    float var_s_uv = (metal::max(metal::dot(j0_, j0_), metal::dot(j1_, j1_)) * 0.25) + 0.000000000001;
    float var_a = metal::max(((jac * roughness_2) * roughness_2) * 0.25, 0.00000001);
    float sd = metal::sqrt(var_a);
    float _e78 = gauss_mass(xa.x, sd, 0.0, 1.0);
    float _e82 = gauss_mass(xa.y, sd, 0.0, 1.0);
    float inside = _e78 * _e82;
    sum = 0.0;
    m_1 = 0;
    uint2 loop_bound_2 = uint2(4294967295u);
    bool loop_init_2 = true;
    while(true) {
        if (metal::all(loop_bound_2 == uint2(0u))) { break; }
        loop_bound_2 -= uint2(loop_bound_2.y == 0u, 1u);
        if (!loop_init_2) {
            int _e228 = m_1;
            m_1 = as_type<int>(as_type<uint>(_e228) + as_type<uint>(1));
        }
        loop_init_2 = false;
        int _e88 = m_1;
        if (_e88 < 2) {
        } else {
            break;
        }
        int _e92 = m_1;
        float level_3 = metal::floor(lod) + static_cast<float>(_e92);
        float w = 1.0 - metal::abs(lod - level_3);
        int li = naga_f2i32(level_3);
        float res_s = res * metal::exp2(-(level_3));
        float res_a = metal::exp2(level_3);
        metal::float2 ca = metal::floor((xa * res_a) - metal::float2(0.5));
        metal::float2 cs = metal::floor((uv * res_s) - metal::float2(0.5));
        evaluated = 0.0;
        is = 0;
        uint2 loop_bound_3 = uint2(4294967295u);
        bool loop_init_3 = true;
        while(true) {
            if (metal::all(loop_bound_3 == uint2(0u))) { break; }
            loop_bound_3 -= uint2(loop_bound_3.y == 0u, 1u);
            if (!loop_init_3) {
                int _e194 = is;
                is = as_type<int>(as_type<uint>(_e194) + as_type<uint>(1));
            }
            loop_init_3 = false;
            int _e119 = is;
            if (_e119 < 4) {
            } else {
                break;
            }
            int _e122 = is;
            int _e128 = is;
            metal::int2 cell_s = naga_f2i32(cs + metal::float2(static_cast<float>(as_type<int>(as_type<uint>(_e122) - as_type<uint>(as_type<int>(as_type<uint>(naga_div(_e122, 2)) * as_type<uint>(2))))), static_cast<float>(naga_div(_e128, 2))));
            metal::float2 _e135 = glint_offset(cell_s, li);
            ia = 0;
            uint2 loop_bound_4 = uint2(4294967295u);
            bool loop_init_4 = true;
            while(true) {
                if (metal::all(loop_bound_4 == uint2(0u))) { break; }
                loop_bound_4 -= uint2(loop_bound_4.y == 0u, 1u);
                if (!loop_init_4) {
                    int _e191 = ia;
                    ia = as_type<int>(as_type<uint>(_e191) + as_type<uint>(1));
                }
                loop_init_4 = false;
                int _e138 = ia;
                if (_e138 < 4) {
                } else {
                    break;
                }
                int _e141 = ia;
                int _e147 = ia;
                metal::float2 cell_a = ca + metal::float2(static_cast<float>(as_type<int>(as_type<uint>(_e141) - as_type<uint>(as_type<int>(as_type<uint>(naga_div(_e141, 2)) * as_type<uint>(2))))), static_cast<float>(naga_div(_e147, 2)));
                if ((((cell_a.x >= 0.0) && (cell_a.y >= 0.0)) && (cell_a.x < res_a)) && (cell_a.y < res_a)) {
                    metal::int2 _e167 = glint_facet_cell(cell_s, naga_f2i32(cell_a), li);
                    metal::float2 f = static_cast<metal::float2>(_e167);
                    metal::float3 _e170 = cell_random(f, 11u);
                    metal::float2 gs = (f + _e170.xy) / metal::float2(res);
                    metal::float2 ga = (cell_a + _e135) / metal::float2(res_a);
                    float _e179 = gauss2_(xa - ga, var_a);
                    float _e185 = gauss2_((uv - gs) * res_s, (var_s_uv * res_s) * res_s);
                    float _e189 = evaluated;
                    evaluated = _e189 + ((_e179 * _e185) / (res_a * res_a));
                }
            }
        }
        metal::float2 lo = metal::max(ca / metal::float2(res_a), metal::float2(0.0));
        metal::float2 hi = metal::max(metal::min((ca + metal::float2(2.0)) / metal::float2(res_a), metal::float2(1.0)), lo);
        float _e214 = gauss_mass(xa.x, sd, lo.x, hi.x);
        float _e218 = gauss_mass(xa.y, sd, lo.y, hi.y);
        float window = _e214 * _e218;
        float _e220 = evaluated;
        float _e226 = sum;
        sum = _e226 + (w * (_e220 + metal::max(inside - window, 0.0)));
    }
    float _e231 = sum;
    return (_e231 * jac) / 3.1415927;
}

metal::float3 lighting(
    Surface s_9,
    Brdf b_4,
    Light l_1,
    constant MaterialParams& material
) {
    float d_1 = {};
    metal::float3 color = {};
    float nl_3 = metal::saturate(metal::dot(s_9.normal, l_1.direction));
    metal::float3 _e11 = safe_normalize(l_1.direction + s_9.view);
    float lh_3 = metal::saturate(metal::dot(l_1.direction, _e11));
    metal::float3 _e20 = surface_tangent(s_9, metal::float2(1.0, 0.0));
    metal::float3 bt = metal::cross(s_9.normal, _e20);
    float _e26 = material.flake_f0_;
    float _e30 = material.flake_f0_;
    float _e34 = pow5_(1.0 - lh_3);
    float f_1 = _e26 + ((1.0 - _e30) * _e34);
    float _e41 = material.flake_roughness;
    float _e42 = smith_joint_ggx_visibility(nl_3, b_4.nv, _e41);
    metal::float2 duv_dx = metal::dfdx(s_9.uv);
    metal::float2 duv_dy = metal::dfdy(s_9.uv);
    d_1 = 0.0;
    metal::float4 _e54 = material.flake_color;
    color = _e54.xyz;
    metal::float3 ht = metal::float3(metal::dot(_e11, _e20), metal::dot(_e11, bt), metal::dot(_e11, s_9.normal));
    float _e67 = material.flake_spread;
    float _e70 = material.glint_density;
    float _e73 = material.filter_size;
    float _e76 = material.flake_roughness;
    float _e77 = glinty_ndf(ht, s_9.uv, metal::float4(duv_dx, duv_dy), _e67, _e70, _e73, _e76);
    d_1 = _e77;
    float _e83 = material.flake_intensity;
    metal::float3 _e85 = color;
    float _e87 = d_1;
    return (((((((s_9.custom.w * _e83) * _e85) * _e87) * _e42) * f_1) * 3.1415927) * nl_3) * l_1.color;
}

metal::float3 direct(
    Surface s_10,
    Brdf b_5,
    Light l_2,
    constant MaterialParams& material
) {
    metal::float3 _e5 = safe_normalize(l_2.direction + s_10.view);
    float nl_4 = metal::saturate(metal::dot(s_10.normal, l_2.direction));
    float lh_4 = metal::saturate(metal::dot(l_2.direction, _e5));
    float _e20 = disney_diffuse(b_5.nv, nl_4, lh_4, b_5.perceptual_roughness);
    float diffuse_term = _e20 * nl_4;
    metal::float3 _e31 = specular(s_10, b_5, l_2);
    metal::float3 _e36 = lighting(s_10, b_5, l_2, material);
    return (((b_5.diffuse_color * l_2.color) * diffuse_term) + _e31) + _e36;
}

float point_attenuation(
    float dist,
    float range
) {
    float x_2 = dist / metal::max(range, 0.0001);
    float w_1 = metal::saturate(1.0 - (((x_2 * x_2) * x_2) * x_2));
    return (w_1 * w_1) / ((dist * dist) + 1.0);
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
    metal::float3 d_2
) {
    float u = (metal::atan2(d_2.x, -(d_2.z)) / (2.0 * 3.1415927)) + 0.5;
    float v_4 = metal::acos(metal::clamp(d_2.y, -(1.0), 1.0)) / 3.1415927;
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
    Surface s_11,
    Brdf b_6,
    float grazing
) {
    metal::float3 _e6 = fresnel_lerp(b_6.specular_color, metal::float3(grazing), b_6.nv);
    return _e6;
}

metal::float3 indirect(
    Surface s_12,
    Brdf b_7,
    constant FrameUniforms& frame,
    metal::texture2d<float, metal::access::sample> environment,
    metal::sampler environment_sampler
) {
    metal::float3 _e2 = frame.ambient;
    metal::float3 _e5 = shade_sh9_(s_12.normal, frame);
    metal::float3 gi_diffuse = (_e2 + _e5) * s_12.occlusion;
    metal::float3 r_1 = metal::reflect(-(s_12.view), s_12.normal);
    metal::float3 _e18 = environment_radiance(r_1, b_7.perceptual_roughness, frame, environment, environment_sampler);
    metal::float3 gi_specular = _e18 * s_12.occlusion;
    float surface_reduction = 1.0 / ((b_7.roughness * b_7.roughness) + 1.0);
    float grazing_1 = metal::saturate(s_12.smoothness + (1.0 - b_7.one_minus_reflectivity));
    metal::float3 _e45 = ambient_fresnel(s_12, b_7, grazing_1);
    return (b_7.diffuse_color * gi_diffuse) + ((surface_reduction * gi_specular) * _e45);
}

metal::float4 shade(
    Surface s_13,
    constant FrameUniforms& frame,
    constant MaterialParams& material,
    metal::texture2d<float, metal::access::sample> environment,
    metal::sampler environment_sampler
) {
    metal::float3 color_1 = {};
    int i_2 = {};
    float alpha = {};
    Brdf _e1 = brdf_terms(s_13);
    metal::float3 _e6 = frame.main_light_direction;
    metal::float3 _e9 = frame.main_light_color;
    metal::float3 _e11 = direct(s_13, _e1, Light {_e6, _e9}, material);
    color_1 = _e11;
    i_2 = 0;
    uint2 loop_bound_5 = uint2(4294967295u);
    bool loop_init_5 = true;
    while(true) {
        if (metal::all(loop_bound_5 == uint2(0u))) { break; }
        loop_bound_5 -= uint2(loop_bound_5.y == 0u, 1u);
        if (!loop_init_5) {
            int _e56 = i_2;
            i_2 = as_type<int>(as_type<uint>(_e56) + as_type<uint>(1));
        }
        loop_init_5 = false;
        int _e14 = i_2;
        if (_e14 < 4) {
        } else {
            break;
        }
        int _e17 = i_2;
        uint _e21 = frame.point_light_count;
        if (static_cast<uint>(_e17) < _e21) {
            int _e25 = i_2;
            metal::float3 _e28 = frame.point_lights.inner[_e25].position;
            metal::float3 to_light = _e28 - s_13.position;
            float dist_1 = metal::length(to_light);
            int _e35 = i_2;
            float _e38 = frame.point_lights.inner[_e35].range;
            float _e39 = point_attenuation(dist_1, _e38);
            int _e47 = i_2;
            metal::float3 _e50 = frame.point_lights.inner[_e47].color;
            metal::float3 _e53 = direct(s_13, _e1, Light {to_light / metal::float3(metal::max(dist_1, 0.0001)), _e50 * _e39}, material);
            metal::float3 _e54 = color_1;
            color_1 = _e54 + _e53;
        }
    }
    metal::float3 _e60 = indirect(s_13, _e1, frame, environment, environment_sampler);
    metal::float3 _e61 = color_1;
    color_1 = _e61 + _e60;
    metal::float3 _e65 = color_1;
    color_1 = _e65 + s_13.emission;
    alpha = 1.0;
    metal::float3 _e69 = color_1;
    float _e70 = alpha;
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
    metal::texture2d<float, metal::access::sample> glitter_mask,
    metal::sampler glitter_mask_sampler,
    metal::texture2d<float, metal::access::sample> environment,
    metal::sampler environment_sampler
) {
    Surface s_14 = {};
    float kernel_1 = {};
    Surface _e2 = standard_surface(input_4, frame, material, albedo_map, albedo_map_sampler, occlusion_map, occlusion_map_sampler);
    s_14 = _e2;
    kernel_1 = 0.0;
    float _e7 = material.specular_aa;
    if (_e7 > 0.0) {
        metal::float3 _e11 = s_14.normal;
        float _e12 = specular_aa_kernel(_e11, material);
        kernel_1 = _e12;
    }
    surface(s_14, glitter_mask, glitter_mask_sampler);
    float _e13 = kernel_1;
    if (_e13 > 0.0) {
        float _e18 = s_14.smoothness;
        float _e19 = kernel_1;
        float _e20 = widened_smoothness(_e18, _e19);
        s_14.smoothness = _e20;
    }
    Surface _e21 = s_14;
    metal::float4 _e22 = shade(_e21, frame, material, environment, environment_sampler);
    uint _e25 = frame.debug_output;
    if (_e25 == 1u) {
        return metal::float4(metal::float3(_e22.w), 1.0);
    }
    uint _e34 = frame.debug_output;
    if (_e34 == 2u) {
        metal::float3 _e38 = s_14.albedo;
        return metal::float4(_e38, 1.0);
    }
    uint _e43 = frame.debug_output;
    if (_e43 == 3u) {
        metal::float3 _e47 = s_14.normal;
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
, metal::texture2d<float, metal::access::sample> glitter_mask [[texture(9)]]
, metal::sampler glitter_mask_sampler [[sampler(9)]]
, metal::texture2d<float, metal::access::sample> environment [[texture(0)]]
, metal::sampler environment_sampler [[sampler(0)]]
) {
    const Varyings input_1 = { clip_position, varyings_1.world_position, varyings_1.world_normal, varyings_1.world_tangent, varyings_1.uv0_, varyings_1.uv1_, varyings_1.layer };
    metal::float4 _e1 = fragment_main(input_1, frame, material, albedo_map, albedo_map_sampler, occlusion_map, occlusion_map_sampler, glitter_mask, glitter_mask_sampler, environment, environment_sampler);
    return fs_mainOutput { _e1 };
}
