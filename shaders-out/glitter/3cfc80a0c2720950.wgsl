struct DrawUniforms {
    model: mat4x4<f32>,
    normal_matrix: mat4x4<f32>,
    shell_count: u32,
    _pad0_: u32,
    _pad1_: u32,
    _pad2_: u32,
}

struct Vertex {
    position: vec3<f32>,
    normal: vec3<f32>,
    tangent: vec4<f32>,
    uv0_: vec2<f32>,
    uv1_: vec2<f32>,
    layer: f32,
}

struct VertexInput {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) tangent: vec4<f32>,
    @location(3) uv0_: vec2<f32>,
    @location(4) uv1_: vec2<f32>,
    @builtin(instance_index) instance: u32,
}

struct Varyings {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) world_position: vec3<f32>,
    @location(1) world_normal: vec3<f32>,
    @location(2) world_tangent: vec4<f32>,
    @location(3) uv0_: vec2<f32>,
    @location(4) uv1_: vec2<f32>,
    @location(5) layer: f32,
}

struct PointLight {
    position: vec3<f32>,
    range: f32,
    color: vec3<f32>,
    _pad: f32,
}

struct FrameUniforms {
    view_proj: mat4x4<f32>,
    camera_position: vec3<f32>,
    time: f32,
    camera_direction: vec3<f32>,
    orthographic: u32,
    main_light_direction: vec3<f32>,
    point_light_count: u32,
    main_light_color: vec3<f32>,
    environment_intensity: f32,
    ambient: vec3<f32>,
    environment_mips: f32,
    debug_output: u32,
    _pad0_: u32,
    _pad1_: u32,
    _pad2_: u32,
    point_lights: array<PointLight, 4>,
    ambient_sh: array<vec4<f32>, 7>,
}

struct Surface {
    albedo: vec3<f32>,
    alpha: f32,
    metallic: f32,
    smoothness: f32,
    occlusion: f32,
    emission: vec3<f32>,
    normal: vec3<f32>,
    geometric_normal: vec3<f32>,
    tangent: vec3<f32>,
    bitangent: vec3<f32>,
    view: vec3<f32>,
    position: vec3<f32>,
    uv: vec2<f32>,
    uv0_: vec2<f32>,
    uv1_: vec2<f32>,
    detail_uv: vec2<f32>,
    layer: f32,
    custom: vec4<f32>,
}

struct MaterialParams {
    color: vec4<f32>,
    main_tiling: vec4<f32>,
    metallic: f32,
    smoothness: f32,
    gloss_map_scale: f32,
    normal_scale: f32,
    occlusion_strength: f32,
    emission_color: vec4<f32>,
    cutoff: f32,
    specular_aa: f32,
    specular_aa_threshold: f32,
    detail_tiling: vec4<f32>,
    detail_normal_scale: f32,
    detail_uv: u32,
    flake_density: f32,
    flake_coverage: f32,
    flake_size: f32,
    glint_density: f32,
    flake_spread: f32,
    flake_roughness: f32,
    filter_size: f32,
    flake_filter: f32,
    flake_color: vec4<f32>,
    hue_jitter: f32,
    flake_intensity: f32,
    flake_f0_: f32,
}

struct Brdf {
    diffuse_color: vec3<f32>,
    specular_color: vec3<f32>,
    one_minus_reflectivity: f32,
    perceptual_roughness: f32,
    roughness: f32,
    nv: f32,
}

struct Light {
    direction: vec3<f32>,
    color: vec3<f32>,
}

@group(2) @binding(0) 
var<uniform> draw: DrawUniforms;
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
@group(1) @binding(0) 
var<uniform> material: MaterialParams;
@group(1) @binding(1) 
var albedo_map: texture_2d<f32>;
@group(1) @binding(2) 
var albedo_map_sampler: sampler;
@group(1) @binding(7) 
var occlusion_map: texture_2d<f32>;
@group(1) @binding(8) 
var occlusion_map_sampler: sampler;
@group(0) @binding(1) 
var environment: texture_2d<f32>;
@group(0) @binding(2) 
var environment_sampler: sampler;

fn shell_layer(instance: u32) -> f32 {
    let _e2 = draw.shell_count;
    if (_e2 == 0u) {
        return 0f;
    }
    let _e12 = draw.shell_count;
    return (f32((instance + 1u)) / f32(_e12));
}

fn vertex(v: ptr<function, Vertex>) {
    return;
}

fn vertex_main(input_2: VertexInput) -> Varyings {
    var v_1: Vertex;
    var out: Varyings;

    v_1 = Vertex();
    v_1.position = input_2.position;
    v_1.normal = input_2.normal;
    v_1.tangent = input_2.tangent;
    v_1.uv0_ = input_2.uv0_;
    v_1.uv1_ = input_2.uv1_;
    let _e20 = shell_layer(input_2.instance);
    v_1.layer = _e20;
    vertex((&v_1));
    let _e23 = draw.model;
    let _e25 = v_1.position;
    let world = (_e23 * vec4<f32>(_e25, 1f));
    let _e32 = draw.normal_matrix[0];
    let _e37 = draw.normal_matrix[1];
    let _e42 = draw.normal_matrix[2];
    let nm = mat3x3<f32>(_e32.xyz, _e37.xyz, _e42.xyz);
    out = Varyings();
    let _e50 = frame.view_proj;
    out.clip_position = (_e50 * world);
    out.world_position = world.xyz;
    let _e56 = v_1.normal;
    out.world_normal = normalize((nm * _e56));
    let _e62 = draw.model;
    let _e64 = v_1.tangent;
    let _e73 = v_1.tangent.w;
    out.world_tangent = vec4<f32>(normalize((_e62 * vec4<f32>(_e64.xyz, 0f)).xyz), _e73);
    let _e77 = v_1.uv0_;
    out.uv0_ = _e77;
    let _e80 = v_1.uv1_;
    out.uv1_ = _e80;
    let _e83 = v_1.layer;
    out.layer = _e83;
    let _e84 = out;
    return _e84;
}

fn view_vector(position: vec3<f32>) -> vec3<f32> {
    let _e2 = frame.orthographic;
    if (_e2 == 1u) {
        let _e7 = frame.camera_direction;
        return -(_e7);
    }
    let _e11 = frame.camera_position;
    return normalize((_e11 - position));
}

fn standard_surface(input_3: Varyings) -> Surface {
    var s: Surface;
    var n: vec3<f32>;

    s = Surface();
    s.geometric_normal = normalize(input_3.world_normal);
    s.tangent = normalize(input_3.world_tangent.xyz);
    let _e13 = s.geometric_normal;
    let _e15 = s.tangent;
    s.bitangent = (cross(_e13, _e15) * input_3.world_tangent.w);
    s.position = input_3.world_position;
    let _e27 = view_vector(input_3.world_position);
    s.view = _e27;
    s.uv0_ = input_3.uv0_;
    s.uv1_ = input_3.uv1_;
    s.layer = input_3.layer;
    s.custom = vec4(0f);
    let _e45 = material.main_tiling;
    let _e50 = material.main_tiling;
    s.uv = ((input_3.uv0_ * _e45.xy) + _e50.zw);
    let _e59 = material.detail_uv;
    let detail_src = select(input_3.uv0_, input_3.uv1_, (_e59 == 1u));
    let _e66 = material.detail_tiling;
    let _e71 = material.detail_tiling;
    s.detail_uv = ((detail_src * _e66.xy) + _e71.zw);
    let _e77 = s.uv;
    let base = textureSample(albedo_map, albedo_map_sampler, _e77);
    let _e82 = material.color;
    s.albedo = (_e82.xyz * base.xyz);
    let _e90 = material.color.w;
    s.alpha = (_e90 * base.w);
    let _e96 = material.metallic;
    s.metallic = _e96;
    let _e100 = material.smoothness;
    s.smoothness = _e100;
    n = vec3<f32>(0f, 0f, 1f);
    let _e108 = s.tangent;
    let _e110 = n.x;
    let _e113 = s.bitangent;
    let _e115 = n.y;
    let _e119 = s.geometric_normal;
    let _e121 = n.z;
    s.normal = normalize((((_e108 * _e110) + (_e113 * _e115)) + (_e119 * _e121)));
    let _e130 = s.uv;
    let _e131 = textureSample(occlusion_map, occlusion_map_sampler, _e130);
    let _e135 = material.occlusion_strength;
    s.occlusion = mix(1f, _e131.y, _e135);
    s.emission = vec3(0f);
    let _e140 = s;
    return _e140;
}

fn specular_aa_kernel(n_1: vec3<f32>) -> f32 {
    let du = dpdx(n_1);
    let dv = dpdy(n_1);
    let _e7 = material.specular_aa;
    let _e15 = material.specular_aa_threshold;
    return min(((2f * _e7) * (dot(du, du) + dot(dv, dv))), _e15);
}

fn pcg3d(seed: vec3<u32>) -> vec3<u32> {
    var v_2: vec3<u32>;

    v_2 = ((seed * 1664525u) + vec3(1013904223u));
    let _e9 = v_2.y;
    let _e11 = v_2.z;
    let _e13 = v_2.x;
    v_2.x = (_e13 + (_e9 * _e11));
    let _e17 = v_2.z;
    let _e19 = v_2.x;
    let _e21 = v_2.y;
    v_2.y = (_e21 + (_e17 * _e19));
    let _e25 = v_2.x;
    let _e27 = v_2.y;
    let _e29 = v_2.z;
    v_2.z = (_e29 + (_e25 * _e27));
    let _e31 = v_2;
    let _e32 = v_2;
    v_2 = (_e31 ^ (_e32 >> vec3(16u)));
    let _e39 = v_2.y;
    let _e41 = v_2.z;
    let _e43 = v_2.x;
    v_2.x = (_e43 + (_e39 * _e41));
    let _e47 = v_2.z;
    let _e49 = v_2.x;
    let _e51 = v_2.y;
    v_2.y = (_e51 + (_e47 * _e49));
    let _e55 = v_2.x;
    let _e57 = v_2.y;
    let _e59 = v_2.z;
    v_2.z = (_e59 + (_e55 * _e57));
    let _e61 = v_2;
    return _e61;
}

fn cell_random(cell: vec2<f32>, stream: u32) -> vec3<f32> {
    let c_2 = vec2<i32>(i32(cell.x), i32(cell.y));
    let _e13 = pcg3d(vec3<u32>(bitcast<u32>(c_2.x), bitcast<u32>(c_2.y), stream));
    return (vec3<f32>((_e13 >> vec3(8u))) * (1f / 16777216f));
}

fn surface(s_1: ptr<function, Surface>) {
    var mask: f32;

    mask = 1f;
    let _e7 = mask;
    (*s_1).custom = vec4<f32>(0f, 0f, 0f, _e7);
    let _e11 = (*s_1).uv;
    let _e14 = material.flake_density;
    let p = (_e11 * _e14);
    let cell_2 = floor(p);
    let _e18 = cell_random(cell_2, 3u);
    let _e28 = material.flake_size;
    let center = (vec2(0.5f) + ((_e18.yz - vec2(0.5f)) * (1f - _e28)));
    let _e38 = material.flake_size;
    let inside = (length((fract(p) - center)) < (0.5f * _e38));
    let _e46 = material.flake_coverage;
    let present = select(0f, 1f, ((_e18.x < _e46) && inside));
    let _e51 = cell_random(cell_2, 5u);
    let _e60 = material.flake_spread;
    let tilt = (((_e51.xy * 2f) - vec2(1f)) * _e60);
    let _e64 = mask;
    (*s_1).custom = vec4<f32>(tilt, present, _e64);
    return;
}

fn widened_smoothness(smoothness: f32, kernel: f32) -> f32 {
    let perceptual = (1f - smoothness);
    let alpha_1 = (perceptual * perceptual);
    return (1f - sqrt(sqrt(saturate(((alpha_1 * alpha_1) + kernel)))));
}

fn brdf_terms(s_2: Surface) -> Brdf {
    var b: Brdf;

    b = Brdf();
    b.specular_color = mix(vec3(0.04f), s_2.albedo, vec3(s_2.metallic));
    b.one_minus_reflectivity = ((1f - 0.04f) * (1f - s_2.metallic));
    let _e24 = b.one_minus_reflectivity;
    b.diffuse_color = (s_2.albedo * _e24);
    b.perceptual_roughness = (1f - s_2.smoothness);
    let _e33 = b.perceptual_roughness;
    let _e35 = b.perceptual_roughness;
    b.roughness = max((_e33 * _e35), 0.002f);
    b.nv = abs(dot(s_2.normal, s_2.view));
    let _e46 = b;
    return _e46;
}

fn safe_normalize(v_3: vec3<f32>) -> vec3<f32> {
    return (v_3 * inverseSqrt(max(0.001f, dot(v_3, v_3))));
}

fn pow5_(x: f32) -> f32 {
    let x2_ = (x * x);
    return ((x2_ * x2_) * x);
}

fn disney_diffuse(nv: f32, nl: f32, lh: f32, perceptual_roughness: f32) -> f32 {
    let fd90_ = (0.5f + (((2f * lh) * lh) * perceptual_roughness));
    let _e15 = pow5_((1f - nl));
    let light_scatter = (1f + ((fd90_ - 1f) * _e15));
    let _e24 = pow5_((1f - nv));
    let view_scatter = (1f + ((fd90_ - 1f) * _e24));
    return (light_scatter * view_scatter);
}

fn smith_joint_ggx_visibility(nl_1: f32, nv_1: f32, roughness: f32) -> f32 {
    let lambda_v = (nl_1 * ((nv_1 * (1f - roughness)) + roughness));
    let lambda_l = (nv_1 * ((nl_1 * (1f - roughness)) + roughness));
    return (0.5f / ((lambda_v + lambda_l) + 0.00001f));
}

fn ggx_term(nh: f32, roughness_1: f32) -> f32 {
    let a2_ = (roughness_1 * roughness_1);
    let d_2 = ((((nh * a2_) - nh) * nh) + 1f);
    return (((1f / 3.1415927f) * a2_) / ((d_2 * d_2) + 0.0000001f));
}

fn fresnel_schlick(f0_: vec3<f32>, cos_theta: f32) -> vec3<f32> {
    let _e8 = pow5_((1f - cos_theta));
    return (f0_ + ((vec3(1f) - f0_) * _e8));
}

fn fresnel(s_3: Surface, b_1: Brdf, lh_1: f32) -> vec3<f32> {
    let _e3 = fresnel_schlick(b_1.specular_color, lh_1);
    return _e3;
}

fn specular(s_4: Surface, b_2: Brdf, l: Light) -> vec3<f32> {
    var specular_term: f32;

    let _e5 = safe_normalize((l.direction + s_4.view));
    let nl_2 = saturate(dot(s_4.normal, l.direction));
    let nh_1 = saturate(dot(s_4.normal, _e5));
    let lh_2 = saturate(dot(l.direction, _e5));
    let _e24 = smith_joint_ggx_visibility(nl_2, b_2.nv, b_2.roughness);
    let _e27 = ggx_term(nh_1, b_2.roughness);
    specular_term = max(0f, (((_e24 * _e27) * 3.1415927f) * nl_2));
    if !(any((b_2.specular_color != vec3(0f)))) {
        specular_term = 0f;
    }
    let _e43 = specular_term;
    let _e49 = fresnel(s_4, b_2, lh_2);
    return ((_e43 * l.color) * _e49);
}

fn surface_tangent(s_5: Surface, dir: vec2<f32>) -> vec3<f32> {
    let t_1 = ((s_5.tangent * dir.x) + (s_5.bitangent * dir.y));
    let _e18 = safe_normalize((t_1 - (s_5.normal * dot(s_5.normal, t_1))));
    return _e18;
}

fn rgb_to_hsv(c: vec3<f32>) -> vec3<f32> {
    let k_1 = vec4<f32>(0f, (-(1f) / 3f), (2f / 3f), -(1f));
    let p_1 = mix(vec4<f32>(c.zy, k_1.wz), vec4<f32>(c.yz, k_1.xy), vec4(step(c.z, c.y)));
    let q = mix(vec4<f32>(p_1.xyw, c.x), vec4<f32>(c.x, p_1.yzx), vec4(step(p_1.x, c.x)));
    let d_3 = (q.x - min(q.w, q.y));
    return vec3<f32>(abs((q.z + ((q.w - q.y) / ((6f * d_3) + 0.0000000001f)))), (d_3 / (q.x + 0.0000000001f)), q.x);
}

fn hsv_to_rgb(c_1: vec3<f32>) -> vec3<f32> {
    let p_2 = abs(((fract((vec3(c_1.x) + vec3<f32>(1f, (2f / 3f), (1f / 3f)))) * 6f) - vec3(3f)));
    return (c_1.z * mix(vec3(1f), saturate((p_2 - vec3(1f))), vec3(c_1.y)));
}

fn jittered_color(cell_1: vec2<f32>) -> vec3<f32> {
    let _e2 = cell_random(cell_1, 7u);
    let _e5 = material.flake_color;
    let _e7 = rgb_to_hsv(_e5.xyz);
    let _e14 = material.hue_jitter;
    let _e21 = hsv_to_rgb(vec3<f32>(fract((_e7.x + ((_e2.x - 0.5f) * _e14))), _e7.y, _e7.z));
    return _e21;
}

fn filtered_flakes(s_6: Surface, h: vec3<f32>, t: vec3<f32>, bt: vec3<f32>, footprint: vec4<f32>) -> vec3<f32> {
    var sum: vec3<f32>;
    var k: i32;

    let _e4 = material.flake_density;
    let p_3 = (s_6.uv * _e4);
    let base_1 = floor(p_3);
    let px = max(vec2<f32>((abs(footprint.x) + abs(footprint.z)), (abs(footprint.y) + abs(footprint.w))), vec2(0.000001f));
    let half_px = (0.5f * px);
    let width = max(px.x, px.y);
    let pixel_area = (px.x * px.y);
    let _e36 = material.flake_size;
    let radius = (0.5f * _e36);
    let half_side = vec2(((0.5f * sqrt(3.1415927f)) * radius));
    sum = vec3(0f);
    k = 0i;
    loop {
        let _e49 = k;
        if (_e49 < 9i) {
        } else {
            break;
        }
        let _e52 = k;
        let _e60 = k;
        let cell_3 = (base_1 + vec2<f32>(f32(((_e52 - ((_e52 / 3i) * 3i)) - 1i)), f32(((_e60 / 3i) - 1i))));
        let _e69 = cell_random(cell_3, 3u);
        let _e80 = material.flake_size;
        let centre = ((cell_3 + vec2(0.5f)) + ((_e69.yz - vec2(0.5f)) * (1f - _e80)));
        let o = max((min((centre + half_side), (p_3 + half_px)) - max((centre - half_side), (p_3 - half_px))), vec2(0f));
        let boxed = ((o.x * o.y) / pixel_area);
        let disc = saturate((((radius - length((p_3 - centre))) / width) + 0.5f));
        let share = mix(disc, boxed, saturate(((width / radius) - 0.5f)));
        let _e114 = material.flake_coverage;
        let present_1 = select(0f, share, (_e69.x < _e114));
        let _e118 = cell_random(cell_3, 5u);
        let _e127 = material.flake_spread;
        let tilt_1 = (((_e118.xy * 2f) - vec2(1f)) * _e127);
        let flake_normal = normalize(((s_6.normal + (t * tilt_1.x)) + (bt * tilt_1.y)));
        let _e145 = material.flake_roughness;
        let _e146 = ggx_term(saturate(dot(flake_normal, h)), _e145);
        let _e148 = jittered_color(cell_3);
        let _e150 = sum;
        sum = (_e150 + ((present_1 * _e146) * _e148));
        continuing {
            let _e152 = k;
            k = (_e152 + 1i);
        }
    }
    let _e155 = sum;
    return _e155;
}

fn lighting(s_7: Surface, b_3: Brdf, l_1: Light) -> vec3<f32> {
    var d: f32;
    var color: vec3<f32>;

    let nl_3 = saturate(dot(s_7.normal, l_1.direction));
    let _e11 = safe_normalize((l_1.direction + s_7.view));
    let lh_3 = saturate(dot(l_1.direction, _e11));
    let _e20 = surface_tangent(s_7, vec2<f32>(1f, 0f));
    let bt_1 = cross(s_7.normal, _e20);
    let _e26 = material.flake_f0_;
    let _e30 = material.flake_f0_;
    let _e34 = pow5_((1f - lh_3));
    let f = (_e26 + ((1f - _e30) * _e34));
    let _e41 = material.flake_roughness;
    let _e42 = smith_joint_ggx_visibility(nl_3, b_3.nv, _e41);
    let duv_dx = dpdx(s_7.uv);
    let duv_dy = dpdy(s_7.uv);
    d = 0f;
    let _e54 = material.flake_color;
    color = _e54.xyz;
    let _e61 = material.flake_density;
    let cells_per_pixel = (max(length(duv_dx), length(duv_dy)) * _e61);
    let _e65 = material.flake_coverage;
    let _e72 = material.flake_size;
    let _e76 = material.flake_size;
    let area = ((((_e65 * 3.1415927f) * 0.25f) * _e72) * _e76);
    let _e84 = material.flake_spread;
    let _e87 = material.flake_spread;
    let _e91 = material.flake_roughness;
    let _e93 = ggx_term(saturate(dot(s_7.normal, _e11)), max((_e84 * _e87), _e91));
    let mean = (area * _e93);
    let _e97 = material.flake_filter;
    if (_e97 > 0f) {
        let _e104 = material.flake_density;
        let _e106 = filtered_flakes(s_7, _e11, _e20, bt_1, (vec4<f32>(duv_dx, duv_dy) * _e104));
        let resolved = saturate((3f - cells_per_pixel));
        let _e115 = material.flake_intensity;
        let _e117 = color;
        return (((((((s_7.custom.w * _e115) * mix((_e117 * mean), _e106, vec3(resolved))) * _e42) * f) * 3.1415927f) * nl_3) * l_1.color);
    }
    let flake_normal_1 = normalize(((s_7.normal + (_e20 * s_7.custom.x)) + (bt_1 * s_7.custom.y)));
    let _e147 = material.flake_roughness;
    let _e148 = ggx_term(saturate(dot(flake_normal_1, _e11)), _e147);
    let sharp = (_e148 * s_7.custom.z);
    let resolved_1 = saturate((1.5f - (2f * cells_per_pixel)));
    d = mix(mean, sharp, resolved_1);
    let _e163 = material.flake_density;
    let _e166 = jittered_color(floor((s_7.uv * _e163)));
    color = _e166;
    let _e172 = material.flake_intensity;
    let _e174 = color;
    let _e176 = d;
    return ((((((((s_7.custom.w * _e172) * _e174) * _e176) * _e42) * f) * 3.1415927f) * nl_3) * l_1.color);
}

fn direct(s_8: Surface, b_4: Brdf, l_2: Light) -> vec3<f32> {
    let _e5 = safe_normalize((l_2.direction + s_8.view));
    let nl_4 = saturate(dot(s_8.normal, l_2.direction));
    let lh_4 = saturate(dot(l_2.direction, _e5));
    let _e20 = disney_diffuse(b_4.nv, nl_4, lh_4, b_4.perceptual_roughness);
    let diffuse_term = (_e20 * nl_4);
    let _e31 = specular(s_8, b_4, l_2);
    let _e36 = lighting(s_8, b_4, l_2);
    return ((((b_4.diffuse_color * l_2.color) * diffuse_term) + _e31) + _e36);
}

fn point_attenuation(dist: f32, range: f32) -> f32 {
    let x_1 = (dist / max(range, 0.0001f));
    let w = saturate((1f - (((x_1 * x_1) * x_1) * x_1)));
    return ((w * w) / ((dist * dist) + 1f));
}

fn shade_sh9_(n_2: vec3<f32>) -> vec3<f32> {
    let n1_ = vec4<f32>(n_2, 1f);
    let _e6 = frame.ambient_sh[0];
    let _e11 = frame.ambient_sh[1];
    let _e16 = frame.ambient_sh[2];
    let linear = vec3<f32>(dot(_e6, n1_), dot(_e11, n1_), dot(_e16, n1_));
    let vb = (n_2.xyzz * n_2.yzzx);
    let _e27 = frame.ambient_sh[3];
    let _e32 = frame.ambient_sh[4];
    let _e37 = frame.ambient_sh[5];
    let quadratic = vec3<f32>(dot(_e27, vb), dot(_e32, vb), dot(_e37, vb));
    let vc = ((n_2.x * n_2.x) - (n_2.y * n_2.y));
    let _e55 = frame.ambient_sh[6];
    return max(((linear + quadratic) + (_e55.xyz * vc)), vec3(0f));
}

fn equirect_uv(d_1: vec3<f32>) -> vec2<f32> {
    let u = ((atan2(d_1.x, -(d_1.z)) / (2f * 3.1415927f)) + 0.5f);
    let v_4 = (acos(clamp(d_1.y, -(1f), 1f)) / 3.1415927f);
    return vec2<f32>(u, v_4);
}

fn environment_radiance(dir_1: vec3<f32>, perceptual_roughness_1: f32) -> vec3<f32> {
    let r = (perceptual_roughness_1 * (1.7f - (0.7f * perceptual_roughness_1)));
    let _e11 = frame.environment_mips;
    let mip = min((r * 6f), max((_e11 - 1f), 0f));
    let _e20 = equirect_uv(dir_1);
    let _e21 = textureSampleLevel(environment, environment_sampler, _e20, mip);
    let _e25 = frame.environment_intensity;
    return (_e21.xyz * _e25);
}

fn fresnel_lerp(f0_1: vec3<f32>, f90_: vec3<f32>, cos_theta_1: f32) -> vec3<f32> {
    let _e5 = pow5_((1f - cos_theta_1));
    return mix(f0_1, f90_, vec3(_e5));
}

fn ambient_fresnel(s_9: Surface, b_5: Brdf, grazing: f32) -> vec3<f32> {
    let _e6 = fresnel_lerp(b_5.specular_color, vec3(grazing), b_5.nv);
    return _e6;
}

fn indirect(s_10: Surface, b_6: Brdf) -> vec3<f32> {
    let _e2 = frame.ambient;
    let _e5 = shade_sh9_(s_10.normal);
    let gi_diffuse = ((_e2 + _e5) * s_10.occlusion);
    let r_1 = reflect(-(s_10.view), s_10.normal);
    let _e18 = environment_radiance(r_1, b_6.perceptual_roughness);
    let gi_specular = (_e18 * s_10.occlusion);
    let surface_reduction = (1f / ((b_6.roughness * b_6.roughness) + 1f));
    let grazing_1 = saturate((s_10.smoothness + (1f - b_6.one_minus_reflectivity)));
    let _e45 = ambient_fresnel(s_10, b_6, grazing_1);
    return ((b_6.diffuse_color * gi_diffuse) + ((surface_reduction * gi_specular) * _e45));
}

fn shade(s_11: Surface) -> vec4<f32> {
    var color_1: vec3<f32>;
    var i: i32;
    var alpha: f32;

    let _e1 = brdf_terms(s_11);
    let _e6 = frame.main_light_direction;
    let _e9 = frame.main_light_color;
    let _e11 = direct(s_11, _e1, Light(_e6, _e9));
    color_1 = _e11;
    i = 0i;
    loop {
        let _e14 = i;
        if (_e14 < 4i) {
        } else {
            break;
        }
        let _e17 = i;
        let _e21 = frame.point_light_count;
        if (u32(_e17) < _e21) {
            let _e25 = i;
            let _e28 = frame.point_lights[_e25].position;
            let to_light = (_e28 - s_11.position);
            let dist_1 = length(to_light);
            let _e35 = i;
            let _e38 = frame.point_lights[_e35].range;
            let _e39 = point_attenuation(dist_1, _e38);
            let _e47 = i;
            let _e50 = frame.point_lights[_e47].color;
            let _e53 = direct(s_11, _e1, Light((to_light / vec3(max(dist_1, 0.0001f))), (_e50 * _e39)));
            let _e54 = color_1;
            color_1 = (_e54 + _e53);
        }
        continuing {
            let _e56 = i;
            i = (_e56 + 1i);
        }
    }
    let _e60 = indirect(s_11, _e1);
    let _e61 = color_1;
    color_1 = (_e61 + _e60);
    let _e65 = color_1;
    color_1 = (_e65 + s_11.emission);
    alpha = 1f;
    let _e69 = color_1;
    let _e70 = alpha;
    return vec4<f32>(_e69, _e70);
}

fn fragment_main(input_4: Varyings) -> vec4<f32> {
    var s_12: Surface;
    var kernel_1: f32;

    let _e2 = standard_surface(input_4);
    s_12 = _e2;
    kernel_1 = 0f;
    let _e7 = material.specular_aa;
    if (_e7 > 0f) {
        let _e11 = s_12.normal;
        let _e12 = specular_aa_kernel(_e11);
        kernel_1 = _e12;
    }
    surface((&s_12));
    let _e13 = kernel_1;
    if (_e13 > 0f) {
        let _e18 = s_12.smoothness;
        let _e19 = kernel_1;
        let _e20 = widened_smoothness(_e18, _e19);
        s_12.smoothness = _e20;
    }
    let _e21 = s_12;
    let _e22 = shade(_e21);
    let _e25 = frame.debug_output;
    if (_e25 == 1u) {
        return vec4<f32>(vec3(_e22.w), 1f);
    }
    let _e34 = frame.debug_output;
    if (_e34 == 2u) {
        let _e38 = s_12.albedo;
        return vec4<f32>(_e38, 1f);
    }
    let _e43 = frame.debug_output;
    if (_e43 == 3u) {
        let _e47 = s_12.normal;
        return vec4<f32>(((_e47 * 0.5f) + vec3(0.5f)), 1f);
    }
    return _e22;
}

@vertex 
fn vs_main(input: VertexInput) -> Varyings {
    let _e1 = vertex_main(input);
    return _e1;
}

@fragment 
fn fs_main(input_1: Varyings) -> @location(0) vec4<f32> {
    let _e1 = fragment_main(input_1);
    return _e1;
}
