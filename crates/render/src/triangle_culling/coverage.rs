//! Whether a triangle can colour a pixel: the rule triangle culling leaves triangles out by, and its margins.
//!
//! A triangle is left out when no pixel centre lies within the margin of it (the module docs of
//! `triangle_culling` give the whole rule); each vertex's screen position and the pixel centres a box through it may
//! hold are worked out once ([`Corner`]) for every triangle that uses it.

use glam::{Mat4, Vec2, Vec4, Vec4Swizzles};

/// How far (pixels) a triangle's bounding box is widened, and its area allowed past zero, before it is left out,
/// where the rasteriser's sub-pixel grid is not known: twice the largest vertex snapping a conformant rasteriser may
/// do (Vulkan's least `subPixelPrecisionBits` is 4: a vertex moves up to 1/32 pixel).
pub const MARGIN: f32 = 1.0 / 16.0;

/// The margin on llvmpipe, whose setup rounds each vertex to the nearest 1/256 pixel (`FIXED_ORDER` 8 in Mesa's
/// `lp_rast.h`): four times the farthest a vertex moves (1/512 pixel in x and y), with room for the f32 rounding
/// between this module's transform and the shader's (about 10⁻⁴ pixel at 1280 pixels).
pub const LLVMPIPE_MARGIN: f32 = 1.0 / 128.0;

/// The margin for the adapter `info` names: [`LLVMPIPE_MARGIN`] on llvmpipe (a CPU adapter of that name, through
/// Vulkan or OpenGL), [`MARGIN`] on any other.
pub fn margin_for(info: &wgpu::AdapterInfo) -> f32 {
    if info.device_type == wgpu::DeviceType::Cpu && info.name.starts_with("llvmpipe") {
        LLVMPIPE_MARGIN
    } else {
        MARGIN
    }
}

/// A vertex as the culling rule reads it, worked out once for every triangle that uses it: where it lies against
/// the eye, near and far planes, its position on the viewport in pixels (y up; the pixel centres at k + 0.5 either
/// way up), and the pixel centres a box reaching it may hold, widened by the margin.
#[derive(Debug, Clone, Copy)]
pub(super) struct Corner {
    screen: Vec2,
    /// The first pixel centre index (x, y) a box whose least corner this is may hold: `ceil(max(p − margin, 0) −
    /// 0.5)`. Each step is monotonic in p, so the least of a box's corners' is the box's own.
    first: Vec2,
    /// The last: `floor(min(p + margin, size) − 0.5)`, the greatest of a box's corners' being the box's.
    last: Vec2,
    /// Finite and in front of the eye plane (w > 0): only then do the others mean anything.
    placed: bool,
    /// Beyond the far plane (z > w).
    beyond_far: bool,
    /// Before the near plane (z < 0).
    before_near: bool,
}

impl Corner {
    /// The corner at clip-space `clip` on a `size` viewport, boxes through it widened by `margin` pixels.
    ///
    /// The centre bounds are clamped to −2 ..= size + 1 before rounding: a box whose least first centre passes the
    /// viewport, or whose greatest last one falls before it, holds no centre either way, and one that holds a
    /// centre takes its bounds from corners inside the clamp. So [`ceil_small`] and [`floor_small`] serve.
    #[inline]
    pub(super) fn new(clip: Vec4, size: Vec2, margin: f32) -> Self {
        let screen = (clip.xy() / clip.w * 0.5 + 0.5) * size;
        let first = ((screen - margin).max(Vec2::ZERO) - 0.5).min(size + 1.0);
        let last = ((screen + margin).min(size) - 0.5).max(Vec2::splat(-2.0));
        Self {
            screen,
            first: ceil_small(first),
            last: floor_small(last),
            placed: clip.is_finite() && clip.w > 0.0,
            beyond_far: clip.z > clip.w,
            before_near: clip.z < 0.0,
        }
    }
}

/// 1.5 · 2²³: a float within ±2²² plus this, then minus it, comes out rounded to a whole number (to nearest, ties
/// to even), without the `floorf` and `ceilf` calls that x86-64 without SSE 4.1 makes.
const ROUNDER: f32 = 12_582_912.0;

/// `v.ceil()` for coordinates within ±2²² (a zero may come out +0 where `ceil` gives −0, which no test here tells
/// apart).
fn ceil_small(v: Vec2) -> Vec2 {
    let r = (v + ROUNDER) - ROUNDER;
    r + Vec2::select(r.cmplt(v), Vec2::ONE, Vec2::ZERO)
}

/// `v.floor()` for coordinates within ±2²².
fn floor_small(v: Vec2) -> Vec2 {
    let r = (v + ROUNDER) - ROUNDER;
    r - Vec2::select(r.cmpgt(v), Vec2::ONE, Vec2::ZERO)
}

/// The first and last pixel centre indices (x, y) the screen box of `corners` may hold (see [`Corner`]): none where
/// a coordinate of the first passes the last's.
fn centres(corners: &[Corner]) -> (Vec2, Vec2) {
    corners.iter().fold(
        (Vec2::splat(f32::INFINITY), Vec2::splat(f32::NEG_INFINITY)),
        |(first, last), c| (first.min(c.first), last.max(c.last)),
    )
}

/// Whether `corners` may span a pixel centre of the viewport, their screen box widened by the margin they were made
/// with: true where a corner is at or behind the eye plane or not finite, false where all lie beyond the far plane
/// or all before the near one.
fn corners_may_cover_a_sample(corners: &[Corner]) -> bool {
    if !corners.iter().all(|c| c.placed) {
        return true;
    }
    if corners.iter().all(|c| c.beyond_far) || corners.iter().all(|c| c.before_near) {
        return false;
    }
    let (first, last) = centres(corners);
    first.x <= last.x && first.y <= last.y
}

/// Whether an object whose object-space bounding box is `bounds` may cover a pixel centre: its eight corners, as
/// the vertex shader would place them, widened by twice the triangles' `margin` so that the f32 rounding of the
/// corners against the vertices' cannot leave out a triangle the per-triangle rule keeps. With every corner in
/// front of the eye, the projected box holds every projected point inside it.
pub(super) fn box_may_cover_a_sample(
    bounds: [glam::Vec3; 2],
    projection: Mat4,
    model_view: Mat4,
    size: Vec2,
    margin: f32,
) -> bool {
    let [lo, hi] = bounds;
    let corners: [Corner; 8] = std::array::from_fn(|i| {
        let p = glam::Vec3::new(
            if i & 1 == 0 { lo.x } else { hi.x },
            if i & 2 == 0 { lo.y } else { hi.y },
            if i & 4 == 0 { lo.z } else { hi.z },
        );
        Corner::new(
            projection * (model_view * p.extend(1.0)).xyz().extend(1.0),
            size,
            2.0 * margin,
        )
    });
    corners_may_cover_a_sample(&corners)
}

/// Whether a triangle with `corners` (made with `margin`) may colour a pixel centre of the viewport (see the
/// module's rule). `back`: `Some(mirrored)` where back faces are culled. Inlined into the loop over a mesh's
/// triangles, which would otherwise copy the three corners for each call.
#[inline(always)]
pub(super) fn triangle_may_cover_a_sample(corners: [Corner; 3], back: Option<bool>, margin: f32) -> bool {
    if !corners_may_cover_a_sample(&corners) {
        return false;
    }
    if !corners.iter().all(|c| c.placed) {
        return true;
    }
    let [a, b, c] = corners.map(|c| c.screen);
    let area = (b - a).perp_dot(c - a);
    if let Some(mirrored) = back {
        let front = if mirrored { area < 0.0 } else { area > 0.0 };
        if !front && area.abs() > 2.0 * margin * ((b - a).length() + (c - b).length() + (a - c).length()) {
            return false;
        }
    }
    covers_a_listed_centre([a, b, c], area, centres(&corners), margin)
}

/// How many pixel centres a triangle's box may hold for [`covers_a_listed_centre`] to test each of them.
const CENTRES_TESTED: f32 = 4.0;

/// For a small triangle (screen corners `corners`, twice its signed area `area`) whose widened box holds at most
/// [`CENTRES_TESTED`] pixel centres (`first..=last`, from [`centres`]), whether one of them lies inside the triangle
/// widened by `margin` along each edge's normal (which holds every point within the margin of it, so a snapped
/// vertex cannot bring in a centre this leaves out); true for larger or degenerate triangles, which the box test
/// alone decides. A sub-pixel triangle's box often holds a centre the triangle misses.
fn covers_a_listed_centre(corners: [Vec2; 3], area: f32, (first, last): (Vec2, Vec2), margin: f32) -> bool {
    let [a, b, c] = corners;
    let count = last - first + 1.0;
    if count.x * count.y > CENTRES_TESTED || area == 0.0 || !area.is_finite() {
        return true;
    }
    let edges = [(a, b), (b, c), (c, a)];
    let lengths = edges.map(|(p, q)| (q - p).length());
    let sign = area.signum();
    let inside = |centre: Vec2| {
        edges
            .iter()
            .zip(lengths)
            .all(|(&(p, q), length)| sign * (q - p).perp_dot(centre - p) >= -margin * length)
    };
    let mut y = first.y;
    while y <= last.y {
        let mut x = first.x;
        while x <= last.x {
            if inside(Vec2::new(x + 0.5, y + 0.5)) {
                return true;
            }
            x += 1.0;
        }
        y += 1.0;
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rule for a triangle of clip-space corners.
    fn may_cover_a_sample(corners: [Vec4; 3], size: Vec2, back: Option<bool>) -> bool {
        triangle_may_cover_a_sample(corners.map(|c| Corner::new(c, size, MARGIN)), back, MARGIN)
    }

    #[test]
    fn the_corners_centre_bounds_are_their_boxes() {
        // Each corner's first and last centre, reduced by min and max, hold a centre where the box itself does, and
        // then are its rounded bounds.
        let size = Vec2::new(64.0, 48.0);
        let mut seed = 7u32;
        let mut next = || {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (seed >> 8) as f32 / 16_777_216.0
        };
        for n in 0..20_000 {
            let screens: [Vec2; 3] = std::array::from_fn(|_| {
                let p = Vec2::new(next() * 80.0 - 8.0, next() * 64.0 - 8.0);
                // A third of the triangles have their corners a margin from a pixel centre, where rounding ties, and a
                // third reach far past the viewport, where the bounds are clamped.
                match n % 3 {
                    0 => p,
                    1 => p.floor() + 0.5 + MARGIN * (next() - 0.5).signum(),
                    _ => (p - 32.0) * 1e4,
                }
            });
            let corners = screens.map(|s| {
                let ndc = s / size * 2.0 - 1.0;
                Corner::new(Vec4::new(ndc.x, ndc.y, 0.5, 1.0), size, MARGIN)
            });
            let [a, b, c] = corners.map(|c| c.screen);
            let (lo, hi) = (a.min(b).min(c), a.max(b).max(c));
            let first = ((lo - MARGIN).max(Vec2::ZERO) - 0.5).ceil();
            let last = ((hi + MARGIN).min(size) - 0.5).floor();
            let (f, l) = centres(&corners);
            let empty = |first: Vec2, last: Vec2| first.x > last.x || first.y > last.y;
            assert_eq!(empty(f, l), empty(first, last), "{screens:?}");
            if !empty(first, last) {
                assert_eq!((f, l), (first, last), "{screens:?}");
            }
        }
    }

    #[test]
    fn ceil_and_floor_are_the_standard_ones_within_their_range() {
        let mut values = vec![0.0, -0.0, 0.5, -0.5, 1.5, 2.5, -1.5, -2.5, 4_194_303.5, -4_194_303.5];
        values.extend((-40_000..40_000).map(|i| i as f32 * 0.0137));
        values.extend([
            f32::MIN_POSITIVE,
            -f32::MIN_POSITIVE,
            1.0 - f32::EPSILON,
            f32::EPSILON - 1.0,
        ]);
        for x in values {
            let v = Vec2::new(x, -x);
            assert_eq!(ceil_small(v), v.ceil(), "ceil {x}");
            assert_eq!(floor_small(v), v.floor(), "floor {x}");
        }
    }

    fn px(x: f32, y: f32) -> Vec4 {
        // A corner at pixel (x, y) of a 64×64 viewport, at w = 2.
        Vec4::new((x / 64.0 * 2.0 - 1.0) * 2.0, (y / 64.0 * 2.0 - 1.0) * 2.0, 1.0, 2.0)
    }

    const SIZE: Vec2 = Vec2::splat(64.0);

    #[test]
    fn a_triangle_between_pixel_centres_is_left_out_and_one_over_a_centre_kept() {
        let between = [px(10.6, 10.6), px(11.4, 10.6), px(10.6, 11.4)];
        assert!(!may_cover_a_sample(between, SIZE, None));
        let over = [px(10.4, 10.4), px(11.0, 10.4), px(10.4, 11.0)];
        assert!(may_cover_a_sample(over, SIZE, None));
        // Within the margin of a centre: kept.
        let near = [px(10.53, 10.53), px(11.4, 10.53), px(10.53, 11.4)];
        assert!(may_cover_a_sample(near, SIZE, None));
    }

    #[test]
    fn a_small_triangle_whose_box_holds_a_centre_it_misses_is_left_out() {
        // Over the centre (10.5, 10.5): kept.
        assert!(may_cover_a_sample(
            [px(10.2, 10.2), px(11.4, 10.3), px(10.3, 11.4)],
            SIZE,
            None
        ));
        // In the box's lower-left corner, its long edge 0.14 px short of the centre its box holds: left out.
        let corner = [px(10.0, 10.0), px(10.8, 10.0), px(10.0, 10.8)];
        assert!(!may_cover_a_sample(corner, SIZE, None));
        // 0.035 px short of it, within the margin: kept.
        let close = [px(10.0, 10.0), px(10.95, 10.0), px(10.0, 10.95)];
        assert!(may_cover_a_sample(close, SIZE, None));
        // Either winding, when both sides are drawn.
        assert!(!may_cover_a_sample([corner[0], corner[2], corner[1]], SIZE, None));
        assert!(may_cover_a_sample([close[0], close[2], close[1]], SIZE, None));
    }

    #[test]
    fn back_faces_are_left_out_only_where_the_draw_culls_them() {
        let ccw = [px(10.0, 10.0), px(20.0, 10.0), px(10.0, 20.0)];
        let cw = [ccw[0], ccw[2], ccw[1]];
        assert!(may_cover_a_sample(ccw, SIZE, Some(false)));
        assert!(!may_cover_a_sample(cw, SIZE, Some(false)));
        assert!(may_cover_a_sample(cw, SIZE, None));
        assert!(
            may_cover_a_sample(cw, SIZE, Some(true)),
            "mirrored: clockwise is the front"
        );
        assert!(!may_cover_a_sample(ccw, SIZE, Some(true)));
    }

    #[test]
    fn llvmpipe_takes_its_own_margin_and_every_other_adapter_the_conformant_one() {
        let adapter = |name: &str, device_type, backend| wgpu::AdapterInfo {
            name: name.to_string(),
            device_type,
            backend,
            ..wgpu::AdapterInfo::new(wgpu::DeviceType::Other, wgpu::Backend::Noop)
        };
        let llvmpipe = "llvmpipe (LLVM 15.0.6, 256 bits)";
        for backend in [wgpu::Backend::Vulkan, wgpu::Backend::Gl] {
            let info = adapter(llvmpipe, wgpu::DeviceType::Cpu, backend);
            assert_eq!(margin_for(&info), LLVMPIPE_MARGIN, "{backend:?}");
        }
        let swiftshader = adapter(
            "SwiftShader Device (Subzero)",
            wgpu::DeviceType::Cpu,
            wgpu::Backend::Vulkan,
        );
        let gpu = adapter("NVIDIA H100", wgpu::DeviceType::DiscreteGpu, wgpu::Backend::Vulkan);
        assert_eq!(margin_for(&swiftshader), MARGIN);
        assert_eq!(margin_for(&gpu), MARGIN);
    }

    #[test]
    fn off_screen_beyond_far_and_behind_the_eye() {
        let off = [px(-20.0, 10.0), px(-10.0, 10.0), px(-10.0, 20.0)];
        assert!(!may_cover_a_sample(off, SIZE, None));
        let mut far = [px(10.0, 10.0), px(20.0, 10.0), px(10.0, 20.0)];
        for c in &mut far {
            c.z = 2.5;
        }
        assert!(!may_cover_a_sample(far, SIZE, None));
        let mut behind = [px(-20.0, 10.0), px(-10.0, 10.0), px(-10.0, 20.0)];
        behind[0].w = -1.0;
        assert!(may_cover_a_sample(behind, SIZE, None), "a corner behind the eye: kept");
        let nan = [Vec4::NAN, px(20.0, 10.0), px(10.0, 20.0)];
        assert!(may_cover_a_sample(nan, SIZE, None));
    }
}
