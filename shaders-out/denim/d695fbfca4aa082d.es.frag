#version 300 es

precision highp float;
precision highp int;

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
layout(std140) uniform FrameUniforms_block_0Fragment { FrameUniforms _group_0_binding_0_fs; };

layout(std140) uniform MaterialParams_block_1Fragment { MaterialParams _group_1_binding_0_fs; };

uniform highp sampler2D _group_1_binding_1_fs;

uniform highp sampler2D _group_1_binding_5_fs;

uniform highp sampler2D _group_1_binding_7_fs;

uniform highp sampler2D _group_0_binding_1_fs;

smooth in vec3 _vs2fs_location0;
smooth in vec3 _vs2fs_location1;
smooth in vec4 _vs2fs_location2;
smooth in vec2 _vs2fs_location3;
smooth in vec2 _vs2fs_location4;
smooth in float _vs2fs_location5;
layout(location = 0) out vec4 _fs2p_location0;

void vertex(inout Vertex v) {
    return;
}

vec3 view_vector(vec3 position) {
    uint _e2 = _group_0_binding_0_fs.orthographic;
    if ((_e2 == 1u)) {
        vec3 _e7 = _group_0_binding_0_fs.camera_direction;
        return -(_e7);
    }
    vec3 _e11 = _group_0_binding_0_fs.camera_position;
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

Surface standard_surface(Varyings input_3) {
    Surface s = Surface(vec3(0.0), 0.0, 0.0, 0.0, 0.0, vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec2(0.0), vec2(0.0), vec2(0.0), vec2(0.0), 0.0, vec4(0.0));
    vec3 n_1 = vec3(0.0);
    s = Surface(vec3(0.0), 0.0, 0.0, 0.0, 0.0, vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec2(0.0), vec2(0.0), vec2(0.0), vec2(0.0), 0.0, vec4(0.0));
    s.geometric_normal = normalize(input_3.world_normal);
    s.tangent = normalize(input_3.world_tangent.xyz);
    vec3 _e13 = s.geometric_normal;
    vec3 _e15 = s.tangent;
    s.bitangent = (cross(_e13, _e15) * input_3.world_tangent.w);
    s.position = input_3.world_position;
    vec3 _e27 = view_vector(input_3.world_position);
    s.view = _e27;
    s.uv0_ = input_3.uv0_;
    s.uv1_ = input_3.uv1_;
    s.layer = input_3.layer;
    s.custom = vec4(0.0);
    vec4 _e45 = _group_1_binding_0_fs.main_tiling;
    vec4 _e50 = _group_1_binding_0_fs.main_tiling;
    s.uv = ((input_3.uv0_ * _e45.xy) + _e50.zw);
    uint _e59 = _group_1_binding_0_fs.detail_uv;
    vec2 detail_src = ((_e59 == 1u) ? input_3.uv1_ : input_3.uv0_);
    vec4 _e66 = _group_1_binding_0_fs.detail_tiling;
    vec4 _e71 = _group_1_binding_0_fs.detail_tiling;
    s.detail_uv = ((detail_src * _e66.xy) + _e71.zw);
    vec2 _e77 = s.uv;
    vec4 base = texture(_group_1_binding_1_fs, vec2(_e77));
    vec4 _e82 = _group_1_binding_0_fs.color;
    s.albedo = (_e82.xyz * base.xyz);
    float _e90 = _group_1_binding_0_fs.color.w;
    s.alpha = (_e90 * base.w);
    float _e96 = _group_1_binding_0_fs.metallic;
    s.metallic = _e96;
    float _e100 = _group_1_binding_0_fs.smoothness;
    s.smoothness = _e100;
    n_1 = vec3(0.0, 0.0, 1.0);
    vec2 _e109 = s.uv;
    vec4 _e110 = texture(_group_1_binding_5_fs, vec2(_e109));
    float _e113 = _group_1_binding_0_fs.normal_scale;
    vec3 _e114 = unpack_normal(_e110, _e113);
    n_1 = _e114;
    vec3 _e117 = s.tangent;
    float _e119 = n_1.x;
    vec3 _e122 = s.bitangent;
    float _e124 = n_1.y;
    vec3 _e128 = s.geometric_normal;
    float _e130 = n_1.z;
    s.normal = normalize((((_e117 * _e119) + (_e122 * _e124)) + (_e128 * _e130)));
    vec2 _e139 = s.uv;
    vec4 _e140 = texture(_group_1_binding_7_fs, vec2(_e139));
    float _e144 = _group_1_binding_0_fs.occlusion_strength;
    s.occlusion = mix(1.0, _e140.y, _e144);
    s.emission = vec3(0.0);
    Surface _e149 = s;
    return _e149;
}

float specular_aa_kernel(vec3 n_2) {
    vec3 du = dFdx(n_2);
    vec3 dv = dFdy(n_2);
    float _e7 = _group_1_binding_0_fs.specular_aa;
    float _e15 = _group_1_binding_0_fs.specular_aa_threshold;
    return min(((2.0 * _e7) * (dot(du, du) + dot(dv, dv))), _e15);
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

vec3 twill_at(vec2 t) {
    float on_top = 0.0;
    float across = 0.0;
    ivec2 cell_2 = ivec2(floor(t));
    bool _e5 = twill_warp_on_top(cell_2, 3, 1);
    on_top = 0.0;
    across = fract(t.y);
    if (_e5) {
        on_top = 1.0;
        across = fract(t.x);
    }
    vec3 _e26 = cell_random(vec2(floor(t.x), floor((t.y / 7.0))), 0u);
    float r = _e26.x;
    float _e28 = on_top;
    float _e29 = across;
    float _e30 = thread_profile(_e29);
    float _e34 = _group_1_binding_0_fs.slub;
    return vec3(_e28, _e30, (1.0 + (_e34 * ((2.0 * r) - 1.0))));
}

void surface(inout Surface s_1) {
    vec3 p = vec3(0.0);
    vec2 _e2 = s_1.uv;
    float _e5 = _group_1_binding_0_fs.threads;
    vec2 t_1 = (_e2 * _e5);
    vec2 _e7 = dFdx(t_1);
    float _e10 = _group_1_binding_0_fs.weave_filter;
    vec2 dx = (_e7 * _e10);
    vec2 _e12 = dFdy(t_1);
    float _e15 = _group_1_binding_0_fs.weave_filter;
    vec2 dy = (_e12 * _e15);
    vec3 _e24 = twill_at(((t_1 + (0.375 * dx)) + (0.125 * dy)));
    p = _e24;
    vec3 _e31 = twill_at(((t_1 - (0.125 * dx)) + (0.375 * dy)));
    vec3 _e32 = p;
    p = (_e32 + _e31);
    vec3 _e40 = twill_at(((t_1 - (0.375 * dx)) - (0.125 * dy)));
    vec3 _e41 = p;
    p = (_e41 + _e40);
    vec3 _e49 = twill_at(((t_1 + (0.125 * dx)) - (0.375 * dy)));
    vec3 _e50 = p;
    p = (_e50 + _e49);
    vec3 _e53 = p;
    p = (_e53 * 0.25);
    float footprint = sqrt((length(dx) * length(dy)));
    vec3 _e59 = p;
    p = mix(_e59, vec3(0.75, 0.7854, 1.0), vec3(smoothstep(0.5, 1.5, footprint)));
    vec4 _e71 = _group_1_binding_0_fs.weft_color;
    vec4 _e75 = _group_1_binding_0_fs.warp_color;
    float _e78 = p.z;
    float _e81 = p.x;
    vec3 yarn = mix(_e71.xyz, (_e75.xyz * _e78), vec3(_e81));
    float _e89 = _group_1_binding_0_fs.thread_shading;
    float _e93 = p.y;
    vec3 _e96 = s_1.albedo;
    s_1.albedo = (_e96 * (yarn * mix((1.0 - _e89), 1.0, _e93)));
    return;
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
    vec3 _e29 = b.diffuse_color;
    b.diffuse_color = (_e29 * s_2.alpha);
    b.perceptual_roughness = (1.0 - s_2.smoothness);
    float _e38 = b.perceptual_roughness;
    float _e40 = b.perceptual_roughness;
    b.roughness = max((_e38 * _e40), 0.002);
    b.nv = abs(dot(s_2.normal, s_2.view));
    Brdf _e51 = b;
    return _e51;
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
    vec4 _e6 = _group_0_binding_0_fs.ambient_sh[0];
    vec4 _e11 = _group_0_binding_0_fs.ambient_sh[1];
    vec4 _e16 = _group_0_binding_0_fs.ambient_sh[2];
    vec3 linear = vec3(dot(_e6, n1_), dot(_e11, n1_), dot(_e16, n1_));
    vec4 vb = (n_3.xyzz * n_3.yzzx);
    vec4 _e27 = _group_0_binding_0_fs.ambient_sh[3];
    vec4 _e32 = _group_0_binding_0_fs.ambient_sh[4];
    vec4 _e37 = _group_0_binding_0_fs.ambient_sh[5];
    vec3 quadratic = vec3(dot(_e27, vb), dot(_e32, vb), dot(_e37, vb));
    float vc = ((n_3.x * n_3.x) - (n_3.y * n_3.y));
    vec4 _e55 = _group_0_binding_0_fs.ambient_sh[6];
    return max(((linear + quadratic) + (_e55.xyz * vc)), vec3(0.0));
}

vec2 equirect_uv(vec3 d) {
    float u = ((atan(d.x, -(d.z)) / (2.0 * 3.1415927)) + 0.5);
    float v_4 = (acos(clamp(d.y, -(1.0), 1.0)) / 3.1415927);
    return vec2(u, v_4);
}

vec3 environment_radiance(vec3 dir, float perceptual_roughness_1) {
    float r_1 = (perceptual_roughness_1 * (1.7 - (0.7 * perceptual_roughness_1)));
    float _e11 = _group_0_binding_0_fs.environment_mips;
    float mip = min((r_1 * 6.0), max((_e11 - 1.0), 0.0));
    vec2 _e20 = equirect_uv(dir);
    vec4 _e21 = textureLod(_group_0_binding_1_fs, vec2(_e20), mip);
    float _e25 = _group_0_binding_0_fs.environment_intensity;
    return (_e21.xyz * _e25);
}

vec3 fresnel_lerp(vec3 f0_1, vec3 f90_, float cos_theta_1) {
    float _e5 = pow5_((1.0 - cos_theta_1));
    return mix(f0_1, f90_, vec3(_e5));
}

vec3 ambient_fresnel(Surface s_7, Brdf b_5, float grazing) {
    vec3 _e6 = fresnel_lerp(b_5.specular_color, vec3(grazing), b_5.nv);
    return _e6;
}

vec3 indirect(Surface s_8, Brdf b_6) {
    vec3 _e2 = _group_0_binding_0_fs.ambient;
    vec3 _e5 = shade_sh9_(s_8.normal);
    vec3 gi_diffuse = ((_e2 + _e5) * s_8.occlusion);
    vec3 r_2 = reflect(-(s_8.view), s_8.normal);
    vec3 _e18 = environment_radiance(r_2, b_6.perceptual_roughness);
    vec3 gi_specular = (_e18 * s_8.occlusion);
    float surface_reduction = (1.0 / ((b_6.roughness * b_6.roughness) + 1.0));
    float grazing_1 = clamp((s_8.smoothness + (1.0 - b_6.one_minus_reflectivity)), 0.0, 1.0);
    vec3 _e45 = ambient_fresnel(s_8, b_6, grazing_1);
    return ((b_6.diffuse_color * gi_diffuse) + ((surface_reduction * gi_specular) * _e45));
}

vec4 shade(Surface s_9) {
    vec3 color = vec3(0.0);
    int i = 0;
    float alpha = 0.0;
    Brdf _e1 = brdf_terms(s_9);
    vec3 _e6 = _group_0_binding_0_fs.main_light_direction;
    vec3 _e9 = _group_0_binding_0_fs.main_light_color;
    vec3 _e11 = direct(s_9, _e1, Light(_e6, _e9));
    color = _e11;
    i = 0;
    bool loop_init = true;
    while(true) {
        if (!loop_init) {
            int _e56 = i;
            i = (_e56 + 1);
        }
        loop_init = false;
        int _e14 = i;
        if ((_e14 < 4)) {
        } else {
            break;
        }
        int _e17 = i;
        uint _e21 = _group_0_binding_0_fs.point_light_count;
        if ((uint(_e17) < _e21)) {
            int _e25 = i;
            vec3 _e28 = _group_0_binding_0_fs.point_lights[_e25].position;
            vec3 to_light = (_e28 - s_9.position);
            float dist_1 = length(to_light);
            int _e35 = i;
            float _e38 = _group_0_binding_0_fs.point_lights[_e35].range;
            float _e39 = point_attenuation(dist_1, _e38);
            int _e47 = i;
            vec3 _e50 = _group_0_binding_0_fs.point_lights[_e47].color;
            vec3 _e53 = direct(s_9, _e1, Light((to_light / vec3(max(dist_1, 0.0001))), (_e50 * _e39)));
            vec3 _e54 = color;
            color = (_e54 + _e53);
        }
    }
    vec3 _e60 = indirect(s_9, _e1);
    vec3 _e61 = color;
    color = (_e61 + _e60);
    vec3 _e65 = color;
    color = (_e65 + s_9.emission);
    alpha = 1.0;
    alpha = ((1.0 - _e1.one_minus_reflectivity) + (s_9.alpha * _e1.one_minus_reflectivity));
    vec3 _e77 = color;
    float _e78 = alpha;
    return vec4(_e77, _e78);
}

vec4 fragment_main(Varyings input_4) {
    Surface s_10 = Surface(vec3(0.0), 0.0, 0.0, 0.0, 0.0, vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec2(0.0), vec2(0.0), vec2(0.0), vec2(0.0), 0.0, vec4(0.0));
    float kernel_1 = 0.0;
    Surface _e2 = standard_surface(input_4);
    s_10 = _e2;
    kernel_1 = 0.0;
    float _e7 = _group_1_binding_0_fs.specular_aa;
    if ((_e7 > 0.0)) {
        vec3 _e11 = s_10.normal;
        float _e12 = specular_aa_kernel(_e11);
        kernel_1 = _e12;
    }
    surface(s_10);
    float _e13 = kernel_1;
    if ((_e13 > 0.0)) {
        float _e18 = s_10.smoothness;
        float _e19 = kernel_1;
        float _e20 = widened_smoothness(_e18, _e19);
        s_10.smoothness = _e20;
    }
    Surface _e21 = s_10;
    vec4 _e22 = shade(_e21);
    uint _e25 = _group_0_binding_0_fs.debug_output;
    if ((_e25 == 1u)) {
        return vec4(vec3(_e22.w), 1.0);
    }
    uint _e34 = _group_0_binding_0_fs.debug_output;
    if ((_e34 == 2u)) {
        vec3 _e38 = s_10.albedo;
        return vec4(_e38, 1.0);
    }
    uint _e43 = _group_0_binding_0_fs.debug_output;
    if ((_e43 == 3u)) {
        vec3 _e47 = s_10.normal;
        return vec4(((_e47 * 0.5) + vec3(0.5)), 1.0);
    }
    return _e22;
}

void main() {
    Varyings input_1 = Varyings(gl_FragCoord, _vs2fs_location0, _vs2fs_location1, _vs2fs_location2, _vs2fs_location3, _vs2fs_location4, _vs2fs_location5);
    vec4 _e1 = fragment_main(input_1);
    _fs2p_location0 = _e1;
    return;
}

