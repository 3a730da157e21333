//! Triangle rasterisation: viewport mapping, back-face culling, coverage by edge functions with the top-left
//! tie rule, the less-than depth test and perspective-correct barycentric weights.

use glam::{DVec2, DVec4};

use crate::ReferenceImage;

/// A clip-space vertex after the perspective divide and the viewport transform.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ScreenVertex {
    /// Pixel coordinates: x right, y down, (0, 0) the top-left corner of the image; pixel (i, j) has its centre
    /// at (i + 0.5, j + 0.5).
    pub position: DVec2,
    /// NDC depth z/w, 0 at the near plane, 1 at the far plane.
    pub depth: f64,
    /// 1/w, for perspective-correct interpolation.
    pub inv_w: f64,
}

impl ScreenVertex {
    /// `clip` (w > 0) in a `width`×`height` image: NDC = xyz/w, x = (ndc.x + 1)/2 · W, y = (1 − ndc.y)/2 · H.
    pub fn from_clip(clip: DVec4, width: u32, height: u32) -> Self {
        let inv_w = 1.0 / clip.w;
        let ndc = clip.truncate() * inv_w;
        Self {
            position: DVec2::new(
                (ndc.x + 1.0) * 0.5 * f64::from(width),
                (1.0 - ndc.y) * 0.5 * f64::from(height),
            ),
            depth: ndc.z,
            inv_w,
        }
    }
}

/// The winding, in NDC (y up), of a front-facing triangle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum FrontFace {
    /// Counter-clockwise in NDC, the mesh convention. The picture is the same on screen, so the signed area in
    /// pixel coordinates (y down) is negative: "clockwise" by that coordinate system's cross product.
    CounterClockwise,
    /// Clockwise in NDC: objects whose model-view mirrors.
    Clockwise,
}

/// Which triangle of which object a fragment belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct TriangleId {
    /// Index of the object in the camera's `ModelViews`.
    pub object: u32,
    /// Index of the triangle within its mesh.
    pub triangle: u32,
}

/// Twice the signed area of the triangle (a, b, p) in pixel coordinates: positive when the three points turn
/// clockwise as seen on screen (y down), negative when counter-clockwise, zero when p is on the line a b.
fn edge(a: DVec2, b: DVec2, p: DVec2) -> f64 {
    (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)
}

/// Whether edge a → b of a triangle oriented clockwise on screen is a top edge (horizontal, interior below it) or
/// a left edge (interior to its right as seen on screen): pixel centres exactly on such edges are covered, on the
/// others not, so a centre on an edge shared by two triangles is covered exactly once.
fn is_top_left(a: DVec2, b: DVec2) -> bool {
    let d = b - a;
    (d.y == 0.0 && d.x > 0.0) || d.y < 0.0
}

/// The range of pixel indices whose centres (i + 0.5) lie in [lo, hi], clamped to `0..size`; empty when none.
fn pixel_span(lo: f64, hi: f64, size: u32) -> std::ops::Range<u32> {
    let first = (lo - 0.5).ceil().max(0.0);
    let last = (hi - 0.5).floor().min(f64::from(size) - 1.0);
    if first.is_finite() && last.is_finite() && first <= last {
        first as u32..last as u32 + 1
    } else {
        0..0
    }
}

/// Clamps a shaded colour for storage: RGB and alpha to [0, 1], NaN to 0.
pub(crate) fn clamp_colour(c: DVec4) -> DVec4 {
    let c = DVec4::select(c.is_nan_mask(), DVec4::ZERO, c);
    c.clamp(DVec4::ZERO, DVec4::ONE)
}

/// Rasterises one screen triangle into `image` unless it is a back face (with respect to `front`) or has zero
/// area. For every covered pixel centre whose interpolated depth is less than the stored one, calls `shade` with
/// the perspective-correct barycentric weights of `vertices` (in their order, summing to 1) and stores the
/// clamped colour, the depth and `id`. Returns the number of fragments written.
#[cfg(test)]
pub(crate) fn fill_triangle(
    image: &mut ReferenceImage,
    vertices: &[ScreenVertex; 3],
    front: FrontFace,
    id: TriangleId,
    mut shade: impl FnMut([f64; 3]) -> DVec4,
) -> usize {
    fill_triangle_faces(image, vertices, front, (Sides::Front, false), false, id, |fragment| {
        Some((shade(fragment.weights), None))
    })
}

/// What perspective-correct weights need of a screen triangle, to evaluate them anywhere (inside or not).
struct WeightSetup {
    /// The edges of the triangle oriented clockwise on screen; edge k is opposite oriented vertex k.
    edges: [(DVec2, DVec2); 3],
    /// Twice the triangle's area.
    area: f64,
    /// 1/w of the oriented vertices.
    inv_w: [f64; 3],
    /// Oriented vertex k is vertex `order[k]` of the caller's triangle.
    order: [usize; 3],
}

impl WeightSetup {
    /// The perspective-correct barycentric weights at screen point `p`, in the caller's vertex order.
    fn weights_at(&self, p: DVec2) -> [f64; 3] {
        self.weights(self.edges.map(|(from, to)| edge(from, to, p) / self.area))
    }

    /// The perspective-correct weights from the screen-space ones `l` (edge functions over twice the area, in
    /// oriented order).
    fn weights(&self, l: [f64; 3]) -> [f64; 3] {
        let q = [0, 1, 2].map(|k| l[k] * self.inv_w[k]);
        let sum = q[0] + q[1] + q[2];
        let mut weights = [0.0; 3];
        for k in 0..3 {
            weights[self.order[k]] = q[k] / sum;
        }
        weights
    }
}

/// One fragment handed to a shading function: its weights, the side it shows, and (on demand) how its weights
/// change across its 2×2 pixel quad, as a GPU's implicit derivatives see them.
pub(crate) struct Fragment<'a> {
    /// Perspective-correct barycentric weights of the pixel centre, in the triangle's vertex order, summing to 1.
    pub weights: [f64; 3],
    /// The triangle is front-facing (WGSL's `front_facing`).
    pub front_facing: bool,
    x: u32,
    y: u32,
    setup: &'a WeightSetup,
}

impl Fragment<'_> {
    /// The change of the weights one pixel right and one pixel down within the fragment's 2×2 quad, both taken
    /// from the quad's top-left pixel (coarse derivatives: one level of detail per quad, as GPUs compute it),
    /// whether or not those pixels are covered.
    pub fn quad_differences(&self) -> ([f64; 3], [f64; 3]) {
        let (x0, y0) = (f64::from(self.x & !1) + 0.5, f64::from(self.y & !1) + 0.5);
        let origin = self.setup.weights_at(DVec2::new(x0, y0));
        let right = self.setup.weights_at(DVec2::new(x0 + 1.0, y0));
        let down = self.setup.weights_at(DVec2::new(x0, y0 + 1.0));
        (
            [0, 1, 2].map(|k| right[k] - origin[k]),
            [0, 1, 2].map(|k| down[k] - origin[k]),
        )
    }
}

/// Which faces a draw keeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Sides {
    /// Front faces only (back faces culled).
    Front,
    /// Back faces only (front faces culled): the far side of a translucent object.
    Back,
    /// Both.
    Both,
}

/// [`fill_triangle`] keeping the faces `sides` says; `shade` gets the [`Fragment`] (weights, side, quad
/// differences) and may return `None` to discard it (an alpha mask), or a depth of its own with its colour (the
/// exact sphere's, `glint_motion::detail::exact_surface`), clamped to [0, 1] and tested after shading as a
/// fragment shader's depth is; else the interpolated depth is tested, before shading unless `late_depth` (a draw
/// whose fragments write their depth). With `blend`, the fragment is composited over the stored colour (colour = src·α +
/// dst·(1 − α), alpha = α + dst·(1 − α)) and the depth is tested but not written, as in the translucent passes.
pub(crate) fn fill_triangle_faces(
    image: &mut ReferenceImage,
    vertices: &[ScreenVertex; 3],
    front: FrontFace,
    (sides, late_depth): (Sides, bool),
    blend: bool,
    id: TriangleId,
    mut shade: impl FnMut(&Fragment) -> Option<(DVec4, Option<f64>)>,
) -> usize {
    let [p0, p1, p2] = vertices.map(|v| v.position);
    let signed_area = edge(p0, p1, p2);
    // Flipping y keeps the picture: counter-clockwise in NDC is counter-clockwise on screen, negative area here.
    let front_facing = match front {
        FrontFace::CounterClockwise => signed_area < 0.0,
        FrontFace::Clockwise => signed_area > 0.0,
    };
    let kept = match sides {
        Sides::Front => front_facing,
        Sides::Back => !front_facing,
        Sides::Both => true,
    };
    if !kept
        || signed_area == 0.0
        || !signed_area.is_finite()
        || vertices.iter().any(|v| v.inv_w.is_nan() || v.inv_w <= 0.0)
    {
        return 0;
    }
    // Orient clockwise on screen so that every edge function is ≥ 0 inside; `order` maps back to `vertices`.
    let order = if signed_area > 0.0 { [0, 1, 2] } else { [0, 2, 1] };
    let [a, b, c] = order.map(|i| vertices[i].position);
    let area = signed_area.abs();
    // Edge k is opposite vertex k: its function, divided by the area, is that vertex's barycentric weight.
    let edges = [(b, c), (c, a), (a, b)];
    let top_left = edges.map(|(from, to)| is_top_left(from, to));
    let oriented = order.map(|i| vertices[i]);
    let setup = WeightSetup {
        edges,
        area,
        inv_w: oriented.map(|v| v.inv_w),
        order,
    };

    let xs = pixel_span(a.x.min(b.x).min(c.x), a.x.max(b.x).max(c.x), image.width);
    let ys = pixel_span(a.y.min(b.y).min(c.y), a.y.max(b.y).max(c.y), image.height);
    let mut written = 0;
    for y in ys {
        let row = y as usize * image.width as usize;
        for x in xs.clone() {
            let p = DVec2::new(f64::from(x) + 0.5, f64::from(y) + 0.5);
            let e = edges.map(|(from, to)| edge(from, to, p));
            let inside = (0..3).all(|k| e[k] > 0.0 || (e[k] == 0.0 && top_left[k]));
            if !inside {
                continue;
            }
            let l = e.map(|e| e / area);
            let depth = l[0] * oriented[0].depth + l[1] * oriented[1].depth + l[2] * oriented[2].depth;
            let i = row + x as usize;
            if !late_depth && (depth.is_nan() || depth >= image.depth[i]) {
                continue;
            }
            let weights = setup.weights(l);
            let fragment = Fragment {
                weights,
                front_facing,
                x,
                y,
                setup: &setup,
            };
            let Some((src, own_depth)) = shade(&fragment) else {
                continue;
            };
            let depth = own_depth.map_or(depth, |d| d.clamp(0.0, 1.0));
            if (late_depth || own_depth.is_some()) && (depth.is_nan() || depth >= image.depth[i]) {
                continue;
            }
            let src = clamp_colour(src);
            if blend {
                let dst = image.colour[i];
                let a = src.w;
                image.colour[i] = (src * a + dst * (1.0 - a)).truncate().extend(a + dst.w * (1.0 - a));
            } else {
                image.colour[i] = src;
                image.depth[i] = depth;
            }
            image.object[i] = Some(id.object);
            image.triangle[i] = id.triangle;
            written += 1;
        }
    }
    written
}

#[cfg(test)]
mod tests {
    use super::*;
    use glint_scene::OutputEncoding;

    const ID: TriangleId = TriangleId { object: 0, triangle: 0 };

    fn blank(width: u32, height: u32) -> ReferenceImage {
        ReferenceImage::cleared(width, height, OutputEncoding::Classic, DVec4::ZERO)
    }

    fn at(x: f64, y: f64, depth: f64) -> ScreenVertex {
        ScreenVertex {
            position: DVec2::new(x, y),
            depth,
            inv_w: 1.0,
        }
    }

    #[test]
    fn viewport_maps_ndc_corners_to_image_corners_with_y_down() {
        let top_left = ScreenVertex::from_clip(DVec4::new(-2.0, 2.0, 1.0, 2.0), 64, 32);
        assert_eq!(top_left.position, DVec2::new(0.0, 0.0));
        assert_eq!(top_left.depth, 0.5);
        assert_eq!(top_left.inv_w, 0.5);
        let bottom_right = ScreenVertex::from_clip(DVec4::new(1.0, -1.0, 0.0, 1.0), 64, 32);
        assert_eq!(bottom_right.position, DVec2::new(64.0, 32.0));
    }

    #[test]
    fn pixel_centres_on_shared_and_outer_edges_are_covered_exactly_once_by_the_top_left_rule() {
        // A square from centre (0.5, 0.5) to centre (7.5, 7.5), split along its diagonal: every edge runs through
        // pixel centres. Top and left edges are in, right and bottom out, the diagonal belongs to one triangle.
        let mut image = blank(8, 8);
        let (tl, tr, br, bl) = (
            at(0.5, 0.5, 0.5),
            at(7.5, 0.5, 0.5),
            at(7.5, 7.5, 0.5),
            at(0.5, 7.5, 0.5),
        );
        let mut calls = 0;
        calls += fill_triangle(&mut image, &[tl, br, tr], FrontFace::CounterClockwise, ID, |_| {
            DVec4::ONE
        });
        // The second triangle is nearer, so it would win (and be counted) on any pixel the first also covered.
        let near = |v: ScreenVertex| ScreenVertex { depth: 0.25, ..v };
        calls += fill_triangle(
            &mut image,
            &[near(tl), near(bl), near(br)],
            FrontFace::CounterClockwise,
            ID,
            |_| DVec4::ONE,
        );
        assert_eq!(calls, 49);
        assert_eq!(image.covered_count(), 49);
        for y in 0..8 {
            for x in 0..8 {
                assert_eq!(image.covered(x, y), x < 7 && y < 7, "pixel ({x}, {y})");
            }
        }
    }

    #[test]
    fn back_faces_and_zero_area_triangles_draw_nothing() {
        // (1, 1) → (7, 1) → (1, 7) with y down turns clockwise on screen: a back face for the mesh convention.
        let clockwise_on_screen = [at(1.0, 1.0, 0.5), at(7.0, 1.0, 0.5), at(1.0, 7.0, 0.5)];
        let reversed = [clockwise_on_screen[0], clockwise_on_screen[2], clockwise_on_screen[1]];
        let mut image = blank(8, 8);
        assert_eq!(
            fill_triangle(
                &mut image,
                &clockwise_on_screen,
                FrontFace::CounterClockwise,
                ID,
                |_| DVec4::ONE
            ),
            0
        );
        assert_eq!(
            fill_triangle(&mut image, &reversed, FrontFace::Clockwise, ID, |_| DVec4::ONE),
            0
        );
        let line = [at(1.0, 1.0, 0.5), at(4.0, 4.0, 0.5), at(7.0, 7.0, 0.5)];
        assert_eq!(
            fill_triangle(&mut image, &line, FrontFace::CounterClockwise, ID, |_| DVec4::ONE),
            0
        );
        assert_eq!(
            fill_triangle(&mut image, &line, FrontFace::Clockwise, ID, |_| DVec4::ONE),
            0
        );
        assert!(
            fill_triangle(&mut image, &clockwise_on_screen, FrontFace::Clockwise, ID, |_| {
                DVec4::ONE
            }) > 0
        );
        let mut other = blank(8, 8);
        assert!(fill_triangle(&mut other, &reversed, FrontFace::CounterClockwise, ID, |_| DVec4::ONE) > 0);
        assert_eq!(image.object, other.object, "the same pixels either way round");
    }

    #[test]
    fn nearer_fragment_wins_and_equal_depth_keeps_the_first() {
        let t = [at(0.0, 0.0, 0.5), at(0.0, 4.0, 0.5), at(4.0, 0.0, 0.5)];
        let mut image = blank(4, 4);
        let first = TriangleId { object: 1, triangle: 3 };
        let second = TriangleId { object: 2, triangle: 5 };
        fill_triangle(&mut image, &t, FrontFace::CounterClockwise, first, |_| DVec4::ONE);
        assert_eq!(
            fill_triangle(&mut image, &t, FrontFace::CounterClockwise, second, |_| DVec4::ZERO),
            0
        );
        let i = image.index(0, 0).unwrap();
        assert_eq!((image.object[i], image.triangle[i]), (Some(1), 3));
        let nearer = t.map(|v| ScreenVertex { depth: 0.4, ..v });
        fill_triangle(&mut image, &nearer, FrontFace::CounterClockwise, second, |_| {
            DVec4::new(2.0, -1.0, 0.5, 3.0)
        });
        assert_eq!((image.object[i], image.triangle[i]), (Some(2), 5));
        assert_eq!(image.colour[i], DVec4::new(1.0, 0.0, 0.5, 1.0), "stored clamped");
        assert_eq!(image.depth[i], 0.4);
    }

    #[test]
    fn weights_interpolate_clip_positions_to_the_point_under_the_pixel_centre() {
        // Perspective-correct weights applied to clip positions give a point whose projection is the pixel centre.
        let (w, h) = (16, 12);
        let clip = [
            DVec4::new(-0.9, -0.8, 0.1, 1.0),
            DVec4::new(3.5, -3.0, 2.0, 4.0),
            DVec4::new(-1.0, 1.8, 1.0, 2.0),
        ];
        let screen = clip.map(|c| ScreenVertex::from_clip(c, w, h));
        let mut image = blank(w, h);
        let mut worst: f64 = 0.0;
        let mut count = 0;
        fill_triangle(&mut image, &screen, FrontFace::CounterClockwise, ID, |l| {
            let c = clip[0] * l[0] + clip[1] * l[1] + clip[2] * l[2];
            let p = ScreenVertex::from_clip(c, w, h).position;
            let centre = (p - DVec2::splat(0.5)).round() + DVec2::splat(0.5);
            worst = worst.max((p - centre).length());
            count += 1;
            DVec4::ONE
        });
        assert!(count > 20, "{count} fragments");
        assert!(worst < 1e-9, "projected point is {worst} px from its pixel centre");
    }
}
