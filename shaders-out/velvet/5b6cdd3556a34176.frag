#version 450 core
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
    vec4 sheen_color;
    float sheen_roughness;
    float crush_scale;
    float crush_amount;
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
layout(std140, binding = 0) uniform FrameUniforms_block_0Fragment { FrameUniforms _group_0_binding_0_fs; };

layout(std140, binding = 1) uniform MaterialParams_block_1Fragment { MaterialParams _group_1_binding_0_fs; };

layout(binding = 1) uniform sampler2D _group_1_binding_1_fs;

layout(binding = 4) uniform sampler2D _group_1_binding_7_fs;

layout(binding = 0) uniform sampler2D _group_0_binding_1_fs;

layout(location = 0) smooth in vec3 _vs2fs_location0;
layout(location = 1) smooth in vec3 _vs2fs_location1;
layout(location = 2) smooth in vec4 _vs2fs_location2;
layout(location = 3) smooth in vec2 _vs2fs_location3;
layout(location = 4) smooth in vec2 _vs2fs_location4;
layout(location = 5) smooth in float _vs2fs_location5;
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

Surface standard_surface(Varyings input_3) {
    Surface s = Surface(vec3(0.0), 0.0, 0.0, 0.0, 0.0, vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec2(0.0), vec2(0.0), vec2(0.0), vec2(0.0), 0.0, vec4(0.0));
    vec3 n = vec3(0.0);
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
    n = vec3(0.0, 0.0, 1.0);
    vec3 _e108 = s.tangent;
    float _e110 = n.x;
    vec3 _e113 = s.bitangent;
    float _e115 = n.y;
    vec3 _e119 = s.geometric_normal;
    float _e121 = n.z;
    s.normal = normalize((((_e108 * _e110) + (_e113 * _e115)) + (_e119 * _e121)));
    vec2 _e130 = s.uv;
    vec4 _e131 = texture(_group_1_binding_7_fs, vec2(_e130));
    float _e135 = _group_1_binding_0_fs.occlusion_strength;
    s.occlusion = mix(1.0, _e131.y, _e135);
    s.emission = vec3(0.0);
    Surface _e140 = s;
    return _e140;
}

float specular_aa_kernel(vec3 n_1) {
    vec3 du = dFdx(n_1);
    vec3 dv = dFdy(n_1);
    float _e7 = _group_1_binding_0_fs.specular_aa;
    float _e15 = _group_1_binding_0_fs.specular_aa_threshold;
    return min(((2.0 * _e7) * (dot(du, du) + dot(dv, dv))), _e15);
}

uvec2 pcg2d(uvec2 seed) {
    uvec2 v_2 = uvec2(0u);
    v_2 = ((seed * 1664525u) + uvec2(1013904223u));
    uint _e9 = v_2.y;
    uint _e12 = v_2.x;
    v_2.x = (_e12 + (_e9 * 1664525u));
    uint _e16 = v_2.x;
    uint _e19 = v_2.y;
    v_2.y = (_e19 + (_e16 * 1664525u));
    uvec2 _e21 = v_2;
    uvec2 _e22 = v_2;
    v_2 = (_e21 ^ (_e22 >> uvec2(16u)));
    uint _e29 = v_2.y;
    uint _e32 = v_2.x;
    v_2.x = (_e32 + (_e29 * 1664525u));
    uint _e36 = v_2.x;
    uint _e39 = v_2.y;
    v_2.y = (_e39 + (_e36 * 1664525u));
    uvec2 _e41 = v_2;
    uvec2 _e42 = v_2;
    v_2 = (_e41 ^ (_e42 >> uvec2(16u)));
    uvec2 _e47 = v_2;
    return _e47;
}

float noise_tile_cell(int x, int y) {
    uvec2 _e9 = pcg2d(uvec2(uint((x & 127)), uint((y & 127))));
    return (float((_e9.x >> 8u)) * (1.0 / 16777215.0));
}

float noise_tile(vec2 uv) {
    vec2 p = ((uv * 128.0) - vec2(0.5));
    vec2 cell = floor(p);
    vec2 f = (p - cell);
    int x_2 = int(cell.x);
    int y_1 = int(cell.y);
    float _e12 = noise_tile_cell(x_2, y_1);
    float _e15 = noise_tile_cell((x_2 + 1), y_1);
    float bottom = mix(_e12, _e15, f.x);
    float _e20 = noise_tile_cell(x_2, (y_1 + 1));
    float _e25 = noise_tile_cell((x_2 + 1), (y_1 + 1));
    float top = mix(_e20, _e25, f.x);
    return mix(bottom, top, f.y);
}

void surface(inout Surface s_1) {
    s_1.custom = vec4(0.0, 0.0, 1.0, 0.0);
    vec2 _e9 = s_1.uv;
    float _e12 = _group_1_binding_0_fs.crush_scale;
    vec2 at = (_e9 * (_e12 / 128.0));
    float _e16 = noise_tile(at);
    float _e22 = noise_tile((at + vec2(0.37, 0.61)));
    float turn = (6.2832 * _e22);
    float _e28 = _group_1_binding_0_fs.crush_amount;
    s_1.custom = vec4((_e28 * smoothstep(0.35, 0.65, _e16)), 0.0, cos(turn), sin(turn));
    return;
}

float widened_smoothness(float smoothness, float kernel) {
    float perceptual = (1.0 - smoothness);
    float alpha_2 = (perceptual * perceptual);
    return (1.0 - sqrt(sqrt(clamp(((alpha_2 * alpha_2) + kernel), 0.0, 1.0))));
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
    float d_1 = ((((nh * a2_) - nh) * nh) + 1.0);
    return (((1.0 / 3.1415927) * a2_) / ((d_1 * d_1) + 1e-7));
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
    float nl_4 = clamp(dot(s_4.normal, l.direction), 0.0, 1.0);
    float nh_3 = clamp(dot(s_4.normal, _e5), 0.0, 1.0);
    float lh_2 = clamp(dot(l.direction, _e5), 0.0, 1.0);
    float _e24 = smith_joint_ggx_visibility(nl_4, b_2.nv, b_2.roughness);
    float _e27 = ggx_term(nh_3, b_2.roughness);
    specular_term = max(0.0, (((_e24 * _e27) * 3.1415927) * nl_4));
    if (!(any(notEqual(b_2.specular_color, vec3(0.0))))) {
        specular_term = 0.0;
    }
    float _e43 = specular_term;
    vec3 _e49 = fresnel(s_4, b_2, lh_2);
    return ((_e43 * l.color) * _e49);
}

vec3 surface_tangent(Surface s_5, vec2 dir) {
    vec3 t = ((s_5.tangent * dir.x) + (s_5.bitangent * dir.y));
    vec3 _e18 = safe_normalize((t - (s_5.normal * dot(s_5.normal, t))));
    return _e18;
}

float charlie_d(float nh_1, float alpha) {
    float sin2h = max((1.0 - (nh_1 * nh_1)), 0.0078125);
    return (((2.0 + (1.0 / alpha)) * pow(sin2h, (0.5 / alpha))) / (2.0 * 3.1415927));
}

float neubelt_visibility(float nl_2, float nv_2) {
    return (1.0 / ((4.0 * ((nl_2 + nv_2) - (nl_2 * nv_2))) + 1e-5));
}

float charlie_sheen(float nl_3, float nh_2, float nv_3, float roughness_2) {
    float alpha_3 = max((roughness_2 * roughness_2), 0.01);
    float _e6 = charlie_d(nh_2, alpha_3);
    float _e9 = neubelt_visibility(nl_3, nv_3);
    return (_e6 * _e9);
}

vec3 lighting(Surface s_6, Brdf b_3, Light l_1) {
    vec3 _e11 = surface_tangent(s_6, s_6.custom.zw);
    vec3 _e14 = safe_normalize((s_6.normal + ((1.5 * s_6.custom.x) * _e11)));
    float nl_5 = clamp(dot(s_6.normal, l_1.direction), 0.0, 1.0);
    float pl = clamp(dot(_e14, l_1.direction), 0.0, 1.0);
    vec3 _e30 = safe_normalize((l_1.direction + s_6.view));
    float ph = clamp(dot(_e14, _e30), 0.0, 1.0);
    float pv = abs(dot(_e14, s_6.view));
    vec4 _e39 = _group_1_binding_0_fs.sheen_color;
    float _e43 = _group_1_binding_0_fs.sheen_roughness;
    float _e44 = charlie_sheen(pl, ph, pv, _e43);
    return ((((_e39.xyz * _e44) * 3.1415927) * nl_5) * l_1.color);
}

vec3 direct(Surface s_7, Brdf b_4, Light l_2) {
    vec3 _e5 = safe_normalize((l_2.direction + s_7.view));
    float nl_6 = clamp(dot(s_7.normal, l_2.direction), 0.0, 1.0);
    float lh_3 = clamp(dot(l_2.direction, _e5), 0.0, 1.0);
    float _e20 = disney_diffuse(b_4.nv, nl_6, lh_3, b_4.perceptual_roughness);
    float diffuse_term = (_e20 * nl_6);
    vec3 _e31 = specular(s_7, b_4, l_2);
    vec3 _e36 = lighting(s_7, b_4, l_2);
    return ((((b_4.diffuse_color * l_2.color) * diffuse_term) + _e31) + _e36);
}

float point_attenuation(float dist, float range) {
    float x_3 = (dist / max(range, 0.0001));
    float w = clamp((1.0 - (((x_3 * x_3) * x_3) * x_3)), 0.0, 1.0);
    return ((w * w) / ((dist * dist) + 1.0));
}

vec3 shade_sh9_(vec3 n_2) {
    vec4 n1_ = vec4(n_2, 1.0);
    vec4 _e6 = _group_0_binding_0_fs.ambient_sh[0];
    vec4 _e11 = _group_0_binding_0_fs.ambient_sh[1];
    vec4 _e16 = _group_0_binding_0_fs.ambient_sh[2];
    vec3 linear = vec3(dot(_e6, n1_), dot(_e11, n1_), dot(_e16, n1_));
    vec4 vb = (n_2.xyzz * n_2.yzzx);
    vec4 _e27 = _group_0_binding_0_fs.ambient_sh[3];
    vec4 _e32 = _group_0_binding_0_fs.ambient_sh[4];
    vec4 _e37 = _group_0_binding_0_fs.ambient_sh[5];
    vec3 quadratic = vec3(dot(_e27, vb), dot(_e32, vb), dot(_e37, vb));
    float vc = ((n_2.x * n_2.x) - (n_2.y * n_2.y));
    vec4 _e55 = _group_0_binding_0_fs.ambient_sh[6];
    return max(((linear + quadratic) + (_e55.xyz * vc)), vec3(0.0));
}

vec2 equirect_uv(vec3 d) {
    float u = ((atan(d.x, -(d.z)) / (2.0 * 3.1415927)) + 0.5);
    float v_4 = (acos(clamp(d.y, -(1.0), 1.0)) / 3.1415927);
    return vec2(u, v_4);
}

vec3 environment_radiance(vec3 dir_1, float perceptual_roughness_1) {
    float r = (perceptual_roughness_1 * (1.7 - (0.7 * perceptual_roughness_1)));
    float _e11 = _group_0_binding_0_fs.environment_mips;
    float mip = min((r * 6.0), max((_e11 - 1.0), 0.0));
    vec2 _e20 = equirect_uv(dir_1);
    vec4 _e21 = textureLod(_group_0_binding_1_fs, vec2(_e20), mip);
    float _e25 = _group_0_binding_0_fs.environment_intensity;
    return (_e21.xyz * _e25);
}

vec3 fresnel_lerp(vec3 f0_1, vec3 f90_, float cos_theta_1) {
    float _e5 = pow5_((1.0 - cos_theta_1));
    return mix(f0_1, f90_, vec3(_e5));
}

vec3 ambient_fresnel(Surface s_8, Brdf b_5, float grazing) {
    vec3 _e6 = fresnel_lerp(b_5.specular_color, vec3(grazing), b_5.nv);
    return _e6;
}

vec3 indirect(Surface s_9, Brdf b_6) {
    vec3 _e2 = _group_0_binding_0_fs.ambient;
    vec3 _e5 = shade_sh9_(s_9.normal);
    vec3 gi_diffuse = ((_e2 + _e5) * s_9.occlusion);
    vec3 r_1 = reflect(-(s_9.view), s_9.normal);
    vec3 _e18 = environment_radiance(r_1, b_6.perceptual_roughness);
    vec3 gi_specular = (_e18 * s_9.occlusion);
    float surface_reduction = (1.0 / ((b_6.roughness * b_6.roughness) + 1.0));
    float grazing_1 = clamp((s_9.smoothness + (1.0 - b_6.one_minus_reflectivity)), 0.0, 1.0);
    vec3 _e45 = ambient_fresnel(s_9, b_6, grazing_1);
    return ((b_6.diffuse_color * gi_diffuse) + ((surface_reduction * gi_specular) * _e45));
}

vec4 shade(Surface s_10) {
    vec3 color = vec3(0.0);
    int i = 0;
    float alpha_1 = 0.0;
    Brdf _e1 = brdf_terms(s_10);
    vec3 _e6 = _group_0_binding_0_fs.main_light_direction;
    vec3 _e9 = _group_0_binding_0_fs.main_light_color;
    vec3 _e11 = direct(s_10, _e1, Light(_e6, _e9));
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
            vec3 to_light = (_e28 - s_10.position);
            float dist_1 = length(to_light);
            int _e35 = i;
            float _e38 = _group_0_binding_0_fs.point_lights[_e35].range;
            float _e39 = point_attenuation(dist_1, _e38);
            int _e47 = i;
            vec3 _e50 = _group_0_binding_0_fs.point_lights[_e47].color;
            vec3 _e53 = direct(s_10, _e1, Light((to_light / vec3(max(dist_1, 0.0001))), (_e50 * _e39)));
            vec3 _e54 = color;
            color = (_e54 + _e53);
        }
    }
    vec3 _e60 = indirect(s_10, _e1);
    vec3 _e61 = color;
    color = (_e61 + _e60);
    vec3 _e65 = color;
    color = (_e65 + s_10.emission);
    alpha_1 = 1.0;
    vec3 _e69 = color;
    float _e70 = alpha_1;
    return vec4(_e69, _e70);
}

vec4 fragment_main(Varyings input_4) {
    Surface s_11 = Surface(vec3(0.0), 0.0, 0.0, 0.0, 0.0, vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec2(0.0), vec2(0.0), vec2(0.0), vec2(0.0), 0.0, vec4(0.0));
    float kernel_1 = 0.0;
    Surface _e2 = standard_surface(input_4);
    s_11 = _e2;
    kernel_1 = 0.0;
    float _e7 = _group_1_binding_0_fs.specular_aa;
    if ((_e7 > 0.0)) {
        vec3 _e11 = s_11.normal;
        float _e12 = specular_aa_kernel(_e11);
        kernel_1 = _e12;
    }
    surface(s_11);
    float _e13 = kernel_1;
    if ((_e13 > 0.0)) {
        float _e18 = s_11.smoothness;
        float _e19 = kernel_1;
        float _e20 = widened_smoothness(_e18, _e19);
        s_11.smoothness = _e20;
    }
    Surface _e21 = s_11;
    vec4 _e22 = shade(_e21);
    uint _e25 = _group_0_binding_0_fs.debug_output;
    if ((_e25 == 1u)) {
        return vec4(vec3(_e22.w), 1.0);
    }
    uint _e34 = _group_0_binding_0_fs.debug_output;
    if ((_e34 == 2u)) {
        vec3 _e38 = s_11.albedo;
        return vec4(_e38, 1.0);
    }
    uint _e43 = _group_0_binding_0_fs.debug_output;
    if ((_e43 == 3u)) {
        vec3 _e47 = s_11.normal;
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

