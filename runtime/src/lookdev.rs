//! The look-development rig: an orbit camera about a target and a key light given by two
//! angles, the one scene description `weft render`, `weft view`, the gallery and
//! `weft bench --stability` share, and the turntables made from it.
//!
//! Angles are in degrees. World space is right-handed with +Y up; yaw turns about +Y from
//! +Z toward +X, so yaw 0 looks along -Z from the +Z side, as [`Camera::perspective_default`].

use crate::error::{Error, Result};
use crate::scene::{Camera, DirectionalLight};
use glam::Vec3;

/// A perspective camera on a sphere about `target`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Orbit {
    /// Degrees about +Y, from +Z toward +X (any value; it wraps).
    pub yaw_degrees: f32,
    /// Degrees above the plane through the target, in `-89..=89`.
    pub pitch_degrees: f32,
    /// World units from the target, in `(0, 1000]`.
    pub distance: f32,
    /// Vertical field of view, in `[1, 150]` degrees.
    pub fov_y_degrees: f32,
    /// The point looked at (world space).
    pub target: Vec3,
}

impl Default for Orbit {
    /// [`Camera::perspective_default`]'s view: from (0, 0.4, 3.2) at the origin, 40 degrees.
    fn default() -> Orbit {
        let eye = Vec3::new(0.0, 0.4, 3.2);
        Orbit {
            yaw_degrees: 0.0,
            pitch_degrees: (eye.y / eye.length()).asin().to_degrees(),
            distance: eye.length(),
            fov_y_degrees: 40.0,
            target: Vec3::ZERO,
        }
    }
}

/// `value` within `range`, or an [`Error::Invalid`] naming `what` and the range.
fn within(what: &str, value: f32, lo: f32, hi: f32, open_below: bool) -> Result<()> {
    let ok = value.is_finite() && value <= hi && if open_below { value > lo } else { value >= lo };
    if ok {
        return Ok(());
    }
    let below = if open_below { "(" } else { "[" };
    Err(Error::Invalid(format!("{what} {value} is outside {below}{lo}, {hi}]")))
}

impl Orbit {
    /// Refuses values outside the documented ranges (a pitch of 90 degrees has no up).
    pub fn check(&self) -> Result<()> {
        within("the camera yaw", self.yaw_degrees, -1.0e6, 1.0e6, false)?;
        within("the camera pitch", self.pitch_degrees, -89.0, 89.0, false)?;
        within("the camera distance", self.distance, 0.0, 1000.0, true)?;
        within("the field of view", self.fov_y_degrees, 1.0, 150.0, false)?;
        if !self.target.is_finite() {
            return Err(Error::Invalid(format!("the camera target {} is not finite", self.target)));
        }
        Ok(())
    }

    /// The eye: `distance` from the target along (yaw, pitch).
    pub fn eye(&self) -> Vec3 {
        let (sy, cy) = self.yaw_degrees.to_radians().sin_cos();
        let (sp, cp) = self.pitch_degrees.to_radians().sin_cos();
        self.target + Vec3::new(cp * sy, sp, cp * cy) * self.distance
    }

    /// The camera: +Y up, near 0.05 (or a quarter of the distance when that is less), far past
    /// anything within 25 units of the target.
    pub fn camera(&self) -> Camera {
        Camera::Perspective {
            eye: self.eye(),
            target: self.target,
            up: Vec3::Y,
            fov_y_degrees: self.fov_y_degrees,
            near: 0.05f32.min(self.distance * 0.25),
            far: (self.distance + 25.0).max(50.0),
        }
    }

    /// This orbit turned by `degrees` of yaw.
    pub fn turned(&self, degrees: f32) -> Orbit {
        Orbit { yaw_degrees: self.yaw_degrees + degrees, ..*self }
    }
}

/// A direction toward a light from its azimuth (degrees about +Y from +Z toward +X) and
/// elevation (degrees above the horizon): unit length.
pub fn light_direction(azimuth_degrees: f32, elevation_degrees: f32) -> Vec3 {
    let (sa, ca) = azimuth_degrees.to_radians().sin_cos();
    let (se, ce) = elevation_degrees.to_radians().sin_cos();
    Vec3::new(ce * sa, se, ce * ca)
}

/// [`light_direction`] of angles within range: a finite azimuth and an elevation in
/// `-90..=90`, or an [`Error::Invalid`] that says so.
pub fn checked_light_direction(azimuth_degrees: f32, elevation_degrees: f32) -> Result<Vec3> {
    if !azimuth_degrees.is_finite() || !(-90.0..=90.0).contains(&elevation_degrees) {
        return Err(Error::Invalid(format!(
            "light azimuth {azimuth_degrees} / elevation {elevation_degrees}: the azimuth must be finite and the \
             elevation within -90..=90"
        )));
    }
    Ok(light_direction(azimuth_degrees, elevation_degrees))
}

/// The (azimuth, elevation) in degrees of a direction toward a light ([`light_direction`]'s
/// inverse for a unit vector).
pub fn light_angles(direction: Vec3) -> (f32, f32) {
    let d = direction.normalize_or(Vec3::Y);
    (d.x.atan2(d.z).to_degrees(), d.y.clamp(-1.0, 1.0).asin().to_degrees())
}

/// What a turntable turns.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Spin {
    /// The camera orbits the subject once (the light stays with the world).
    #[default]
    Camera,
    /// The key light circles the subject once, at its elevation (the camera stays).
    Light,
    /// The subject turns under the light, as on a lookdev turntable: the camera and the key
    /// light orbit together (the environment stays with the world).
    Object,
}

impl Spin {
    /// Its name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Spin::Camera => "camera",
            Spin::Light => "light",
            Spin::Object => "object",
        }
    }

    /// The spin named `s` ([`Spin::name`]).
    pub fn parse(s: &str) -> Option<Spin> {
        [Spin::Camera, Spin::Light, Spin::Object].into_iter().find(|x| x.name() == s)
    }
}

/// Frame `index` of an `frames`-frame turn of `spin` through `sweep_degrees` (360 for a whole
/// turn, whose last frame stops one step short of the first so that it loops): the camera
/// and the key light of that frame.
pub fn turntable_frame(
    orbit: &Orbit,
    light: &DirectionalLight,
    spin: Spin,
    sweep_degrees: f32,
    index: u32,
    frames: u32,
) -> (Orbit, DirectionalLight) {
    let step = sweep_degrees / frames.max(1) as f32;
    let angle = step * index as f32;
    let (az, el) = light_angles(light.direction);
    let turned_light = DirectionalLight { direction: light_direction(az + angle, el), ..*light };
    match spin {
        Spin::Camera => (orbit.turned(angle), *light),
        Spin::Light => (*orbit, turned_light),
        Spin::Object => (orbit.turned(angle), turned_light),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_orbit_is_the_default_camera() {
        let Camera::Perspective { eye, fov_y_degrees, .. } = Camera::perspective_default() else {
            panic!("the default camera is perspective")
        };
        let o = Orbit::default();
        assert!((o.eye() - eye).length() < 1e-5, "{} against {eye}", o.eye());
        assert_eq!(o.fov_y_degrees, fov_y_degrees);
        o.check().unwrap();
    }

    #[test]
    fn yaw_turns_toward_plus_x_and_light_angles_invert() {
        let o = Orbit { yaw_degrees: 90.0, pitch_degrees: 0.0, ..Orbit::default() };
        assert!((o.eye() - Vec3::new(o.distance, 0.0, 0.0)).length() < 1e-4);
        for (az, el) in [(0.0, 0.0), (-33.0, 41.0), (120.0, -20.0), (179.0, 89.0)] {
            let (a, e) = light_angles(light_direction(az, el));
            assert!((a - az).abs() < 1e-3 && (e - el).abs() < 1e-3, "({az}, {el}) came back ({a}, {e})");
        }
    }

    #[test]
    fn out_of_range_orbits_are_refused_with_the_range() {
        let bad = [
            Orbit { pitch_degrees: 90.0, ..Orbit::default() },
            Orbit { distance: 0.0, ..Orbit::default() },
            Orbit { fov_y_degrees: 170.0, ..Orbit::default() },
            Orbit { yaw_degrees: f32::NAN, ..Orbit::default() },
        ];
        for o in bad {
            let e = o.check().unwrap_err().to_string();
            assert!(e.contains("outside"), "{e}");
        }
    }

    #[test]
    fn a_whole_turn_loops() {
        let light = DirectionalLight { direction: light_direction(30.0, 40.0), color: Vec3::ONE };
        let o = Orbit::default();
        let (last, _) = turntable_frame(&o, &light, Spin::Camera, 360.0, 7, 8);
        assert!((last.yaw_degrees - 315.0).abs() < 1e-4);
        let (_, l) = turntable_frame(&o, &light, Spin::Light, 360.0, 2, 8);
        let (az, el) = light_angles(l.direction);
        assert!((az - 120.0).abs() < 1e-3 && (el - 40.0).abs() < 1e-3, "({az}, {el})");
        // An object turntable keeps the light where it was relative to the camera.
        let (c, l) = turntable_frame(&o, &light, Spin::Object, 360.0, 1, 4);
        assert!((c.yaw_degrees - 90.0).abs() < 1e-4);
        let (az, _) = light_angles(l.direction);
        assert!((az - 120.0).abs() < 1e-3, "{az}");
    }
}
