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
    float fur_length;
    float layer_tiling;
    float strand_filter;
    float ambient_occlusion;
    float cutoff_end;
    float edge_fade;
    vec3 force_direction;
    float force_scale;
    float force_map_scale;
    float height_scale;
    vec4 tip_color;
    float primary_shift;
    float secondary_shift;
    float primary_exponent;
    float secondary_exponent;
    vec4 primary_color;
    vec4 secondary_color;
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
layout(std140, binding = 2) uniform DrawUniforms_block_0Fragment { DrawUniforms _group_2_binding_0_fs; };

layout(std140, binding = 1) uniform MaterialParams_block_1Fragment { MaterialParams _group_1_binding_0_fs; };

layout(binding = 11) uniform sampler2D _group_1_binding_21_fs;

layout(std140, binding = 0) uniform FrameUniforms_block_2Fragment { FrameUniforms _group_0_binding_0_fs; };

layout(binding = 1) uniform sampler2D _group_1_binding_1_fs;

layout(binding = 4) uniform sampler2D _group_1_binding_7_fs;

layout(binding = 10) uniform sampler2D _group_1_binding_19_fs;

layout(binding = 0) uniform sampler2D _group_0_binding_1_fs;

layout(location = 0) smooth in vec3 _vs2fs_location0;
layout(location = 1) smooth in vec3 _vs2fs_location1;
layout(location = 2) smooth in vec4 _vs2fs_location2;
layout(location = 3) smooth in vec2 _vs2fs_location3;
layout(location = 4) smooth in vec2 _vs2fs_location4;
layout(location = 5) smooth in float _vs2fs_location5;
layout(location = 0) out vec4 _fs2p_location0;

float shell_layer(uint instance) {
    uint _e2 = _group_2_binding_0_fs.shell_count;
    if ((_e2 == 0u)) {
        return 0.0;
    }
    uint _e12 = _group_2_binding_0_fs.shell_count;
    return (float((instance + 1u)) / float(_e12));
}

float shell_height(float top, float count, float b) {
    float lowest = (top - (float((5 - 1)) / count));
    float peak = (0.5 / max((1.0 - b), 0.001));
    return clamp(peak, lowest, top);
}

void vertex(inout Vertex v) {
    float len = 0.0;
    vec3 force = vec3(0.0);
    float h = 0.0;
    float _e3 = _group_1_binding_0_fs.fur_length;
    len = _e3;
    vec3 _e7 = _group_1_binding_0_fs.force_direction;
    float _e10 = _group_1_binding_0_fs.force_scale;
    force = (_e7 * _e10);
    vec2 _e16 = v.uv0_;
    vec4 _e18 = textureLod(_group_1_binding_21_fs, vec2(_e16), 0.0);
    float _e27 = _group_1_binding_0_fs.force_map_scale;
    vec3 _e29 = force;
    force = (_e29 + (((_e18.xyz * 2.0) - vec3(1.0)) * _e27));
    vec3 n_3 = v.normal;
    vec3 _e34 = force;
    vec3 _e36 = force;
    vec3 target = (_e34 + (n_3 * (1.0 - min(length(_e36), 1.0))));
    float _e46 = v.layer;
    h = _e46;
    uint _e49 = _group_2_binding_0_fs.shell_count;
    if ((_e49 > 0u)) {
        float _e54 = v.layer;
        uint _e57 = _group_2_binding_0_fs.shell_count;
        float _e63 = shell_height(_e54, float((_e57 * uint(5))), dot(target, n_3));
        h = _e63;
    }
    float _e66 = h;
    float _e69 = len;
    float _e71 = h;
    vec3 _e73 = v.position;
    v.position = (_e73 + ((mix(n_3, target, vec3(_e66)) * _e69) * _e71));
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
    mat4x4 _e23 = _group_2_binding_0_fs.model;
    vec3 _e25 = v_1.position;
    vec4 world = (_e23 * vec4(_e25, 1.0));
    vec4 _e32 = _group_2_binding_0_fs.normal_matrix[0];
    vec4 _e37 = _group_2_binding_0_fs.normal_matrix[1];
    vec4 _e42 = _group_2_binding_0_fs.normal_matrix[2];
    mat3x3 nm = mat3x3(_e32.xyz, _e37.xyz, _e42.xyz);
    out_ = Varyings(vec4(0.0), vec3(0.0), vec3(0.0), vec4(0.0), vec2(0.0), vec2(0.0), 0.0);
    mat4x4 _e50 = _group_0_binding_0_fs.view_proj;
    out_.clip_position = (_e50 * world);
    out_.world_position = world.xyz;
    vec3 _e56 = v_1.normal;
    out_.world_normal = normalize((nm * _e56));
    mat4x4 _e62 = _group_2_binding_0_fs.model;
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
    int x_3 = int(cell.x);
    int y_1 = int(cell.y);
    float _e12 = noise_tile_cell(x_3, y_1);
    float _e15 = noise_tile_cell((x_3 + 1), y_1);
    float bottom = mix(_e12, _e15, f.x);
    float _e20 = noise_tile_cell(x_3, (y_1 + 1));
    float _e25 = noise_tile_cell((x_3 + 1), (y_1 + 1));
    float top_2 = mix(_e20, _e25, f.x);
    return mix(bottom, top_2, f.y);
}

float normal_cdf(float x_1) {
    return (1.0 / (1.0 + exp((-(1.702) * x_1))));
}

float strand_cover(float hair, float threshold, float extent, float area) {
    if ((extent <= 0.0)) {
        return ((hair >= threshold) ? 1.0 : 0.0);
    }
    float _e20 = normal_cdf(((hair - threshold) / max((0.115 * min(extent, 1.0)), 0.0001)));
    float _e26 = normal_cdf(((0.5 - threshold) / 0.19));
    return mix(_e20, _e26, (1.0 - inversesqrt(max(area, 1.0))));
}

vec3 shell_coverage(Surface s_1, float top_1, float len_1, vec3 force_1) {
    float area_1 = 0.0;
    float alpha = 0.0;
    float occlusion = 0.0;
    float layer = 0.0;
    int k = 0;
    float hair_1 = 0.0;
    vec3 n_4 = s_1.geometric_normal;
    vec4 _e5 = _group_2_binding_0_fs.model[0];
    float scale = length(_e5.xyz);
    mat4x4 _e10 = _group_2_binding_0_fs.model;
    vec3 world_force = ((_e10 * vec4(force_1, 0.0)).xyz / vec3(max(scale, 1e-6)));
    vec3 bent = (world_force + (n_4 * (1.0 - min(length(force_1), 1.0))));
    float world_len = (len_1 * scale);
    uint _e33 = _group_2_binding_0_fs.shell_count;
    float spacing = (1.0 / float((_e33 * uint(5))));
    float _e43 = shell_height(top_1, (1.0 / spacing), dot(bent, n_4));
    vec3 shell_top = (mix(n_4, bent, vec3(_e43)) * (world_len * _e43));
    vec3 dp1_ = dFdx(s_1.position);
    vec3 dp2_ = dFdy(s_1.position);
    vec2 duv1_ = dFdx(s_1.uv0_);
    vec2 duv2_ = dFdy(s_1.uv0_);
    vec3 dp2perp = cross(dp2_, n_4);
    vec3 dp1perp = cross(n_4, dp1_);
    float det = dot(dp1_, dp2perp);
    float inv_det = ((abs(det) > 1e-12) ? (1.0 / det) : 0.0);
    vec3 grad_u = (((dp2perp * duv1_.x) + (dp1perp * duv2_.x)) * inv_det);
    vec3 grad_v = (((dp2perp * duv1_.y) + (dp1perp * duv2_.y)) * inv_det);
    float facing = dot(s_1.view, n_4);
    vec3 _e85 = dFdx(n_4);
    vec3 _e87 = dFdy(n_4);
    float curvature = ((length(_e85) + length(_e87)) / max((length(dp1_) + length(dp2_)), 1e-6));
    float grazing_1 = sqrt(max((1.0 - (facing * facing)), 0.0));
    float _e104 = _group_1_binding_0_fs.strand_filter;
    float _e107 = _group_1_binding_0_fs.layer_tiling;
    float cell_scale = ((_e104 * _e107) * 128.0);
    float extent_1 = (cell_scale * max(length(duv1_), length(duv2_)));
    area_1 = ((cell_scale * cell_scale) * abs(((duv1_.x * duv2_.y) - (duv1_.y * duv2_.x))));
    alpha = 0.0;
    occlusion = 0.0;
    layer = 0.0;
    k = 0;
    bool loop_init = true;
    while(true) {
        if (!loop_init) {
            int _e222 = k;
            k = (_e222 + 1);
        }
        loop_init = false;
        int _e134 = k;
        if ((_e134 < 5)) {
        } else {
            break;
        }
        int _e141 = k;
        float h_1 = (top_1 - (float(((5 - 1) - _e141)) * spacing));
        vec3 rise = (shell_top - (mix(n_4, bent, vec3(h_1)) * (world_len * h_1)));
        float depth = dot(rise, n_4);
        vec3 offset = (rise - (s_1.view * (depth / max(facing, 0.1))));
        vec2 uv_1 = (s_1.uv0_ + vec2(dot(grad_u, offset), dot(grad_v, offset)));
        hair_1 = 0.0;
        float _e169 = _group_1_binding_0_fs.layer_tiling;
        float _e171 = noise_tile((uv_1 * _e169));
        hair_1 = _e171;
        bool above_base = (dot(mix(n_4, bent, vec3(h_1)), n_4) >= 0.0);
        bool reached = (above_base && (grazing_1 < (1.0 - (depth * curvature))));
        float _e183 = hair_1;
        float _e186 = _group_1_binding_0_fs.cutoff;
        float _e189 = _group_1_binding_0_fs.cutoff_end;
        float _e191 = area_1;
        float _e192 = strand_cover(_e183, mix(_e186, _e189, h_1), extent_1, _e191);
        float mask = (reached ? _e192 : 0.0);
        float _e200 = _group_1_binding_0_fs.edge_fade;
        float a = (mask * clamp((((1.0 - (h_1 * h_1)) + facing) - _e200), 0.0, 1.0));
        float _e204 = alpha;
        alpha = (a + (_e204 * (1.0 - a)));
        float _e212 = _group_1_binding_0_fs.ambient_occlusion;
        float _e217 = occlusion;
        occlusion = ((mix((1.0 - _e212), 1.0, h_1) * a) + (_e217 * (1.0 - a)));
    }
    float _e226 = alpha;
    float weight = (1.0 / max(_e226, 1e-6));
    float _e230 = alpha;
    float _e231 = occlusion;
    float _e233 = layer;
    return vec3(_e230, (_e231 * weight), (_e233 * weight));
}

void surface(inout Surface s_2) {
    float len_2 = 0.0;
    vec3 force_2 = vec3(0.0);
    vec3 coverage = vec3(0.0);
    float top_3 = s_2.layer;
    float _e6 = _group_1_binding_0_fs.fur_length;
    len_2 = _e6;
    vec3 _e10 = _group_1_binding_0_fs.force_direction;
    float _e13 = _group_1_binding_0_fs.force_scale;
    force_2 = (_e10 * _e13);
    vec2 _e19 = s_2.uv0_;
    vec4 _e21 = textureLod(_group_1_binding_21_fs, vec2(_e19), 0.0);
    float _e30 = _group_1_binding_0_fs.force_map_scale;
    vec3 _e32 = force_2;
    force_2 = (_e32 + (((_e21.xyz * 2.0) - vec3(1.0)) * _e30));
    float _e39 = _group_1_binding_0_fs.ambient_occlusion;
    coverage = vec3(1.0, (1.0 - _e39), 0.0);
    uint _e45 = _group_2_binding_0_fs.shell_count;
    if ((_e45 > 0u)) {
        Surface _e49 = s_2;
        float _e50 = len_2;
        vec3 _e51 = force_2;
        vec3 _e52 = shell_coverage(_e49, top_3, _e50, _e51);
        coverage = _e52;
    }
    vec3 _e57 = s_2.albedo;
    vec4 _e60 = _group_1_binding_0_fs.tip_color;
    vec2 _e66 = s_2.uv;
    vec4 _e67 = texture(_group_1_binding_19_fs, vec2(_e66));
    s_2.albedo = mix(_e57, _e60.xyz, vec3(_e67.x));
    float _e74 = coverage.y;
    vec3 _e75 = s_2.albedo;
    s_2.albedo = (_e75 * _e74);
    float _e80 = coverage.y;
    float _e81 = s_2.occlusion;
    s_2.occlusion = (_e81 * _e80);
    float _e86 = coverage.x;
    s_2.alpha = _e86;
    float _e89 = s_2.alpha;
    if ((_e89 <= 0.004)) {
        discard;
    } else {
        return;
    }
}

float widened_smoothness(float smoothness, float kernel) {
    float perceptual = (1.0 - smoothness);
    float alpha_2 = (perceptual * perceptual);
    return (1.0 - sqrt(sqrt(clamp(((alpha_2 * alpha_2) + kernel), 0.0, 1.0))));
}

Brdf brdf_terms(Surface s_3) {
    Brdf b_1 = Brdf(vec3(0.0), vec3(0.0), 0.0, 0.0, 0.0, 0.0);
    b_1 = Brdf(vec3(0.0), vec3(0.0), 0.0, 0.0, 0.0, 0.0);
    b_1.specular_color = mix(vec3(0.04), s_3.albedo, vec3(s_3.metallic));
    b_1.one_minus_reflectivity = ((1.0 - 0.04) * (1.0 - s_3.metallic));
    float _e24 = b_1.one_minus_reflectivity;
    b_1.diffuse_color = (s_3.albedo * _e24);
    b_1.perceptual_roughness = (1.0 - s_3.smoothness);
    float _e33 = b_1.perceptual_roughness;
    float _e35 = b_1.perceptual_roughness;
    b_1.roughness = max((_e33 * _e35), 0.002);
    b_1.nv = abs(dot(s_3.normal, s_3.view));
    Brdf _e46 = b_1;
    return _e46;
}

vec3 safe_normalize(vec3 v_3) {
    return (v_3 * inversesqrt(max(0.001, dot(v_3, v_3))));
}

float pow5_(float x_2) {
    float x2_ = (x_2 * x_2);
    return ((x2_ * x2_) * x_2);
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

vec3 fresnel(Surface s_4, Brdf b_2, float lh_1) {
    vec3 _e3 = fresnel_schlick(b_2.specular_color, lh_1);
    return _e3;
}

vec3 specular(Surface s_5, Brdf b_3, Light l) {
    float specular_term = 0.0;
    vec3 _e5 = safe_normalize((l.direction + s_5.view));
    float nl_2 = clamp(dot(s_5.normal, l.direction), 0.0, 1.0);
    float nh_1 = clamp(dot(s_5.normal, _e5), 0.0, 1.0);
    float lh_2 = clamp(dot(l.direction, _e5), 0.0, 1.0);
    float _e24 = smith_joint_ggx_visibility(nl_2, b_3.nv, b_3.roughness);
    float _e27 = ggx_term(nh_1, b_3.roughness);
    specular_term = max(0.0, (((_e24 * _e27) * 3.1415927) * nl_2));
    if (!(any(notEqual(b_3.specular_color, vec3(0.0))))) {
        specular_term = 0.0;
    }
    float _e43 = specular_term;
    vec3 _e49 = fresnel(s_5, b_3, lh_2);
    return ((_e43 * l.color) * _e49);
}

vec3 lighting(Surface s_6, Brdf b_4, Light l_1) {
    vec3 highlight = vec3(0.0);
    highlight = vec3(0.0);
    vec3 _e3 = highlight;
    return _e3;
}

vec3 direct(Surface s_7, Brdf b_5, Light l_2) {
    vec3 _e5 = safe_normalize((l_2.direction + s_7.view));
    float nl_3 = clamp(dot(s_7.normal, l_2.direction), 0.0, 1.0);
    float lh_3 = clamp(dot(l_2.direction, _e5), 0.0, 1.0);
    float _e20 = disney_diffuse(b_5.nv, nl_3, lh_3, b_5.perceptual_roughness);
    float diffuse_term = (_e20 * nl_3);
    vec3 _e31 = specular(s_7, b_5, l_2);
    vec3 _e36 = lighting(s_7, b_5, l_2);
    return ((((b_5.diffuse_color * l_2.color) * diffuse_term) + _e31) + _e36);
}

float point_attenuation(float dist, float range) {
    float x_4 = (dist / max(range, 0.0001));
    float w = clamp((1.0 - (((x_4 * x_4) * x_4) * x_4)), 0.0, 1.0);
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

vec3 environment_radiance(vec3 dir, float perceptual_roughness_1) {
    float r = (perceptual_roughness_1 * (1.7 - (0.7 * perceptual_roughness_1)));
    float _e11 = _group_0_binding_0_fs.environment_mips;
    float mip = min((r * 6.0), max((_e11 - 1.0), 0.0));
    vec2 _e20 = equirect_uv(dir);
    vec4 _e21 = textureLod(_group_0_binding_1_fs, vec2(_e20), mip);
    float _e25 = _group_0_binding_0_fs.environment_intensity;
    return (_e21.xyz * _e25);
}

vec3 fresnel_lerp(vec3 f0_1, vec3 f90_, float cos_theta_1) {
    float _e5 = pow5_((1.0 - cos_theta_1));
    return mix(f0_1, f90_, vec3(_e5));
}

vec3 ambient_fresnel(Surface s_8, Brdf b_6, float grazing) {
    vec3 _e6 = fresnel_lerp(b_6.specular_color, vec3(grazing), b_6.nv);
    return _e6;
}

vec3 indirect(Surface s_9, Brdf b_7) {
    vec3 _e2 = _group_0_binding_0_fs.ambient;
    vec3 _e5 = shade_sh9_(s_9.normal);
    vec3 gi_diffuse = ((_e2 + _e5) * s_9.occlusion);
    vec3 r_1 = reflect(-(s_9.view), s_9.normal);
    vec3 _e18 = environment_radiance(r_1, b_7.perceptual_roughness);
    vec3 gi_specular = (_e18 * s_9.occlusion);
    float surface_reduction = (1.0 / ((b_7.roughness * b_7.roughness) + 1.0));
    float grazing_2 = clamp((s_9.smoothness + (1.0 - b_7.one_minus_reflectivity)), 0.0, 1.0);
    vec3 _e45 = ambient_fresnel(s_9, b_7, grazing_2);
    return ((b_7.diffuse_color * gi_diffuse) + ((surface_reduction * gi_specular) * _e45));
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
    bool loop_init_1 = true;
    while(true) {
        if (!loop_init_1) {
            int _e56 = i;
            i = (_e56 + 1);
        }
        loop_init_1 = false;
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
    alpha_1 = s_10.alpha;
    vec3 _e71 = color;
    float _e72 = alpha_1;
    return vec4(_e71, _e72);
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

