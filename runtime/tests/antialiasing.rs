//! Anti-aliasing in the runtime (issue 24): multisampling as a `Renderer` setting, checked
//! against the device; the supersampled reference; prewarming for the sample count drawn.

mod common;

use std::sync::Arc;
use weft_runtime::*;

/// The Standard's grey sphere from the default camera, at `size`.
fn sphere_scene(lib: &Library) -> Scene {
    let mut m = lib.instance("standard").expect("standard");
    m.set_text("color", "0.5,0.5,0.5").expect("color");
    let mut scene = Scene::new(Camera::perspective_default());
    scene.add(Arc::new(Mesh::uv_sphere(64, 32)), m);
    scene
}

/// Share of pixels whose colour over a mid-grey background differs from `reference`'s by more
/// than 24/255 (the measure), in display (tone-mapped) space.
fn share_off(img: &Image, reference: &Image) -> f64 {
    let (a, b) = (display_beauty(img), display_beauty(reference));
    let over = |p: &[f32; 4], c: usize| p[c] * p[3] + 0.5 * (1.0 - p[3]);
    let off =
        a.rgba.iter().zip(&b.rgba).filter(|(p, q)| (0..3).any(|c| (over(p, c) - over(q, c)).abs() > 24.0 / 255.0));
    off.count() as f64 / a.rgba.len() as f64
}

#[test]
fn four_samples_bring_the_silhouette_near_the_supersampled_reference() {
    let gpu = common::gpu();
    let lib = common::library();
    let scene = sphere_scene(&lib);
    let mut renderer = Renderer::new(&gpu).expect("renderer");
    assert_eq!(renderer.samples(), 1, "no MSAA unless asked");
    let reference = renderer.render_supersampled(&lib, &scene, 96, 96, 8).expect("8x8 supersampled");
    let one = renderer.render(&lib, &scene, 96, 96).expect("1 sample");
    renderer.set_samples(4).expect("4 samples are WebGPU's core");
    let four = renderer.render(&lib, &scene, 96, 96).expect("4 samples");
    let (off1, off4) = (share_off(&one, &reference), share_off(&four, &reference));
    assert!(off1 > 0.004, "one sample aliases the silhouette: {off1}");
    assert!(off4 < off1 / 4.0, "4x MSAA: {off4} of pixels off, against {off1} at one sample");
    // Inside the silhouette MSAA changes nothing: the centre pixel is shaded once either way.
    let (c1, c4) = (one.pixel(48, 48), four.pixel(48, 48));
    assert!((0..4).all(|c| (c1[c] - c4[c]).abs() < 1e-3), "{c1:?} against {c4:?}");
}

#[test]
fn an_unsupported_sample_count_is_an_error_that_lists_the_supported_ones() {
    let gpu = common::gpu();
    let mut renderer = Renderer::new(&gpu).expect("renderer");
    let supported = renderer.supported_samples();
    assert!(supported.contains(&1) && supported.contains(&4), "{supported:?}");
    for bad in [0, 3, 5, 32] {
        let e = renderer.set_samples(bad).expect_err("not a sample count");
        assert!(matches!(e, Error::Limit(_)), "{e:?}");
        assert!(e.to_string().contains(&format!("{bad} samples per pixel")) && e.to_string().contains("1, "), "{e}");
    }
    assert_eq!(renderer.samples(), 1, "a refused count changes nothing");
    let lib = common::library();
    let e = renderer.render_supersampled(&lib, &sphere_scene(&lib), 8000, 8000, 4).expect_err("too large");
    assert!(e.to_string().contains("supersampling 8000x8000 by 4"), "{e}");
}

#[test]
fn the_box_filter_averages_each_block_and_refuses_a_ragged_size() {
    let rgba = (0..16).map(|i| [i as f32, 0.0, 1.0, 0.5]).collect();
    let img = Image { width: 4, height: 4, rgba };
    let half = img.box_downsample(2).expect("4x4 by 2");
    assert_eq!((half.width, half.height), (2, 2));
    // Block (0,0) holds 0, 1, 4, 5.
    assert_eq!(half.pixel(0, 0), [2.5, 0.0, 1.0, 0.5]);
    assert_eq!(half.pixel(1, 1), [12.5, 0.0, 1.0, 0.5]);
    assert!(img.box_downsample(3).is_err());
}

#[test]
fn prewarming_at_four_samples_covers_what_four_samples_draw() {
    let gpu = common::gpu();
    let lib = common::library();
    let mut renderer = Renderer::new(&gpu).expect("renderer");
    renderer.set_samples(4).expect("4 samples");
    let list: Vec<WarmEntry> = lib.warm_list().into_iter().filter(|e| e.material == "standard").collect();
    renderer.prewarm(&lib, &list).expect("prewarm");
    renderer.render(&lib, &sphere_scene(&lib), 16, 16).expect("draw");
    assert_eq!(lib.pipelines_created_on_render_path(), 0, "the 4-sample pipelines were made ahead");
    // One sample is another pipeline: drawing it now is a creation on the render path.
    renderer.set_samples(1).expect("1 sample");
    renderer.render(&lib, &sphere_scene(&lib), 16, 16).expect("draw");
    assert_eq!(lib.pipelines_created_on_render_path(), 1, "a pipeline per sample count");
}

/// The Standard's sphere in cutout mode, its albedo map's alpha in `stripes` soft vertical
/// stripes across u (alpha 0.5 + 0.5 sin), cut at 0.5.
fn striped_cutout_scene(gpu: &Gpu, lib: &Library, stripes: f32) -> Scene {
    let width = 256u32;
    let rgba = (0..width)
        .flat_map(|x| {
            let u = (x as f32 + 0.5) / width as f32;
            let a = 0.5 + 0.5 * (std::f32::consts::TAU * stripes * u).sin();
            [200, 200, 200, (a * 255.0).round() as u8]
        })
        .collect();
    let stripes =
        Texture::from_pixels(gpu, &Pixels { width, height: 1, rgba }, ColorSpace::Srgb, "stripes").expect("stripes");
    let mut m = lib.instance("standard").expect("standard");
    m.set_feature("alpha_mode", "cutout").expect("cutout");
    m.set_texture("albedo_map", stripes).expect("albedo map");
    let mut scene = Scene::new(Camera::perspective_default());
    scene.add(Arc::new(Mesh::uv_sphere(64, 32)), m);
    scene
}

/// Pixels whose alpha is neither 0 nor 1 (a partly covered pixel).
fn fractional(img: &Image) -> usize {
    img.rgba.iter().filter(|p| p[3] > 0.01 && p[3] < 0.99).count()
}

#[test]
fn cutout_writes_its_alpha_test_as_coverage_when_multisampled() {
    let gpu = common::gpu();
    let lib = common::library();
    let scene = striped_cutout_scene(&gpu, &lib, 12.0);
    let mut renderer = Renderer::new(&gpu).expect("renderer");
    let reference = renderer.render_supersampled(&lib, &scene, 96, 96, 8).expect("8x8 supersampled");
    let one = renderer.render(&lib, &scene, 96, 96).expect("1 sample");
    // One sample is Unity's alpha test: every pixel kept whole or dropped.
    assert_eq!(fractional(&one), 0, "one sample keeps or drops each pixel");
    let kept = one.rgba.iter().filter(|p| p[3] > 0.5).count() as f64;
    renderer.set_samples(4).expect("4 samples");
    let four = renderer.render(&lib, &scene, 96, 96).expect("4 samples");
    // The opaque sphere at 4 samples: only its silhouette is partly covered.
    let silhouette = fractional(&renderer.render(&lib, &sphere_scene(&lib), 96, 96).expect("opaque"));
    let edges = fractional(&four);
    assert!(edges > 3 * silhouette, "the stripes' edges are partly covered: {edges} pixels, silhouette {silhouette}");
    // Coverage is conserved: the mean alpha moves little from one sample's share of kept pixels.
    let mean4: f64 = four.rgba.iter().map(|p| p[3] as f64).sum();
    assert!((mean4 / kept - 1.0).abs() < 0.06, "coverage {mean4} against {kept} pixels kept at one sample");
    let (off1, off4) = (share_off(&one, &reference), share_off(&four, &reference));
    assert!(off4 < off1 / 2.0, "alpha to coverage: {off4} of pixels off, against {off1} at one sample");
}
