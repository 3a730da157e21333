//! Making a draw's list: each object's triangles that can colour a pixel, tested on the CPU as the vertex shader
//! would place them, split over the machine's cores for large draws.

use glam::{Mat4, Vec2, Vec4Swizzles};

use super::coverage::{Corner, box_may_cover_a_sample, triangle_may_cover_a_sample};
use super::{CullMesh, Parts};

/// What making one draw's list needs besides its objects' model-views.
pub(super) struct Job<'a> {
    /// The draw's mesh.
    pub(super) mesh: &'a CullMesh,
    /// A flat draw: the flat layout's triangles are tested.
    pub(super) flat: bool,
    /// The camera's projection.
    pub(super) projection: Mat4,
    /// The viewport, pixels.
    pub(super) viewport: [u32; 2],
    /// `Some(mirrored)` where the draw culls back faces.
    pub(super) back: Option<bool>,
    /// Pixels a triangle's box and edges are widened by (`margin_for`).
    pub(super) margin: f32,
}

/// Objects to test: each one's record and model-view.
pub(super) type Objects<'a> = [(u32, &'a [[f32; 4]; 4])];

impl Job<'_> {
    /// The parts of `objects` (their `model_views` left empty), made on every core the machine has in consecutive
    /// runs of objects, joined in the objects' order.
    pub(super) fn run(&self, objects: &Objects) -> Parts {
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
        // Below a few hundred thousand triangles a thread costs more than it saves.
        let triangles = objects.len() * self.mesh.indices.len() / 3;
        self.run_in(threads.min(triangles / 200_000).max(1), objects)
    }

    /// [`Self::run`] in `threads` threads.
    fn run_in(&self, threads: usize, objects: &Objects) -> Parts {
        let per_thread = objects.len().div_ceil(threads).max(1);
        let part = |objects: &Objects| {
            let mut clip = Vec::new();
            let mut parts = Parts::with_capacity(objects.len());
            for &(record, model_view) in objects {
                let start = parts.list.len();
                self.cull_object(
                    Mat4::from_cols_array_2d(model_view),
                    record * self.mesh.binding_vertices as u32,
                    &mut clip,
                    &mut parts.list,
                );
                parts.close_part(start);
            }
            parts
        };
        if threads == 1 {
            return part(objects);
        }
        std::thread::scope(|scope| {
            let handles: Vec<_> = objects
                .chunks(per_thread)
                .map(|objects| scope.spawn(move || part(objects)))
                .collect();
            let mut joined = Parts::with_capacity(objects.len());
            for handle in handles {
                let parts = handle.join().expect("a culling thread does not panic");
                let base = joined.list.len() as u32;
                let first = joined.spans.len() as u32;
                joined
                    .spans
                    .extend(parts.spans.iter().map(|&(s, e)| (base + s, base + e)));
                joined.order.extend(parts.order.iter().map(|k| first + k));
                joined.list.extend_from_slice(&parts.list);
            }
            joined
        })
    }
}

impl Job<'_> {
    /// Appends to `out` the corners (`base + vertex`) of the triangles of the object at `model_view` that can cover
    /// a pixel centre of the viewport; `clip` is room for its vertices' corners.
    fn cull_object(&self, model_view: Mat4, base: u32, clip: &mut Vec<Corner>, out: &mut Vec<u32>) {
        let (mesh, projection, margin) = (self.mesh, self.projection, self.margin);
        let size = Vec2::new(self.viewport[0] as f32, self.viewport[1] as f32);
        // An object whose bounding box can cover no pixel centre has no triangle that can: none is looked at.
        if !box_may_cover_a_sample(mesh.bounds, projection, model_view, size, margin) {
            return;
        }
        // As the vertex shader does: to eye space, then projected.
        clip.clear();
        clip.extend(mesh.positions.iter().map(|p| {
            Corner::new(
                projection * (model_view * p.extend(1.0)).xyz().extend(1.0),
                size,
                margin,
            )
        }));
        let (corners_at, indices) = if self.flat {
            (&mesh.flat_corners, &mesh.flat_indices)
        } else {
            (&mesh.indices, &mesh.indices)
        };
        for (c, t) in corners_at.chunks_exact(3).zip(indices.chunks_exact(3)) {
            let corners = [clip[c[0] as usize], clip[c[1] as usize], clip[c[2] as usize]];
            if triangle_may_cover_a_sample(corners, self.back, margin) {
                out.extend(t.iter().map(|&v| base + v));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::triangle_culling::coverage::{LLVMPIPE_MARGIN, MARGIN};

    /// A 16×8 UV sphere's culling data, without a flat layout.
    fn sphere_mesh() -> CullMesh {
        let sphere = glint_scene::mesh::primitives::uv_sphere(16, 8).unwrap();
        let own: Vec<u32> = (0..sphere.positions().len() as u32).collect();
        CullMesh::new(sphere.positions().to_vec(), sphere.indices().to_vec(), Vec::new(), &own)
    }

    #[test]
    fn leaving_out_whole_objects_by_their_box_keeps_every_triangle_the_rule_keeps() {
        // Small spheres (a pixel or two across in a 24×16 target, as in the sphere grid) all over and around the
        // view, some past the edges, the far plane or behind the eye: the list is the one the per-triangle rule
        // alone gives, and most objects are left out whole.
        let mesh = sphere_mesh();
        let projection = glam::camera::rh::proj::directx::perspective(0.8, 1.5, 0.5, 40.0);
        let size = Vec2::new(24.0, 16.0);
        for margin in [MARGIN, LLVMPIPE_MARGIN] {
            let job = Job {
                mesh: &mesh,
                flat: false,
                projection,
                viewport: [24, 16],
                back: Some(false),
                margin,
            };
            let (mut clip, mut list, mut left_out) = (Vec::new(), Vec::new(), 0);
            for i in 0..600 {
                let at = glam::Vec3::new(
                    ((i * 7919) % 97) as f32 * 0.5 - 24.0,
                    ((i * 104_729) % 61) as f32 * 0.5 - 15.0,
                    -((i * 31) % 50) as f32 + 8.0,
                );
                let model_view = Mat4::from_translation(at) * Mat4::from_scale(glam::Vec3::splat(0.15));
                let before = list.len();
                job.cull_object(model_view, 0, &mut clip, &mut list);
                let mut alone = Vec::new();
                for t in mesh.indices.chunks_exact(3) {
                    let corners = [t[0], t[1], t[2]].map(|v| {
                        let corner =
                            projection * (model_view * mesh.positions[v as usize].extend(1.0)).xyz().extend(1.0);
                        Corner::new(corner, size, margin)
                    });
                    if triangle_may_cover_a_sample(corners, Some(false), margin) {
                        alone.extend_from_slice(t);
                    }
                }
                assert_eq!(list[before..], alone[..], "object {i} at {at}, margin {margin}");
                left_out += usize::from(!box_may_cover_a_sample(
                    mesh.bounds,
                    projection,
                    model_view,
                    size,
                    margin,
                ));
            }
            assert!(left_out > 400, "most are left out whole: {left_out} of 600");
            assert!(!list.is_empty(), "and some are drawn");
        }
    }

    #[test]
    fn sub_pixel_spheres_keep_a_fifth_of_the_triangles_or_fewer_under_llvmpipes_margin() {
        // The benchmark grid's sphere (960 triangles) about 0.6 pixel across, at 200 places on a 64×64 target.
        let sphere = glint_scene::mesh::primitives::uv_sphere(32, 16).unwrap();
        let own: Vec<u32> = (0..sphere.positions().len() as u32).collect();
        let mesh = CullMesh::new(sphere.positions().to_vec(), sphere.indices().to_vec(), Vec::new(), &own);
        let projection = glam::camera::rh::proj::directx::perspective(0.8, 1.0, 0.5, 100.0);
        let kept = |margin: f32| {
            let job = Job {
                mesh: &mesh,
                flat: false,
                projection,
                viewport: [64, 64],
                back: Some(false),
                margin,
            };
            let (mut clip, mut list) = (Vec::new(), Vec::new());
            for i in 0..200 {
                let at = glam::Vec3::new((i % 20) as f32 * 0.613 - 6.0, (i / 20) as f32 * 0.587 - 3.0, -20.0);
                job.cull_object(
                    Mat4::from_translation(at) * Mat4::from_scale(glam::Vec3::splat(0.1)),
                    0,
                    &mut clip,
                    &mut list,
                );
            }
            list.len() as f32 / 3.0 / 200.0
        };
        let (coarse, fine) = (kept(MARGIN), kept(LLVMPIPE_MARGIN));
        eprintln!("{coarse} triangles a sphere under 1/16, {fine} under 1/128");
        assert!((10.0..30.0).contains(&coarse), "{coarse} triangles a sphere under 1/16");
        assert!(
            fine < coarse / 5.0,
            "{fine} triangles a sphere under 1/128, {coarse} under 1/16"
        );
    }

    #[test]
    fn a_list_made_in_several_threads_is_the_one_made_in_one() {
        let mesh = sphere_mesh();
        let projection = glam::camera::rh::proj::directx::perspective(0.8, 1.0, 0.1, 100.0);
        let views: Vec<[[f32; 4]; 4]> = (0..40)
            .map(|i| {
                let at = glam::Vec3::new((i % 8) as f32 - 3.5, (i / 8) as f32 - 2.0, -12.0);
                (Mat4::from_translation(at) * Mat4::from_rotation_y(i as f32 * 0.3)).to_cols_array_2d()
            })
            .collect();
        let job = Job {
            mesh: &mesh,
            flat: false,
            projection,
            viewport: [16, 16],
            back: Some(false),
            margin: MARGIN,
        };
        let objects: Vec<(u32, &[[f32; 4]; 4])> = views.iter().enumerate().map(|(k, m)| (5 + k as u32, m)).collect();
        let one = job.run_in(1, &objects);
        let all = views.len() * mesh.indices.len();
        assert!(
            !one.list.is_empty() && one.list.len() < all / 2,
            "{} of {all}",
            one.list.len()
        );
        assert_eq!(one.spans.len(), views.len());
        assert_eq!(one.order, (0..views.len() as u32).collect::<Vec<_>>());
        assert_eq!(one.spans.last().unwrap().1 as usize, one.list.len());
        for threads in [3, 7] {
            let several = job.run_in(threads, &objects);
            assert_eq!(
                (&one.list, &one.spans, &one.order),
                (&several.list, &several.spans, &several.order),
                "{threads} threads"
            );
        }
        let v = mesh.positions.len() as u32;
        for k in 0..views.len() {
            let record = 5 + k as u32;
            assert!(
                one.part(k).iter().all(|&i| (record * v..(record + 1) * v).contains(&i)),
                "object {k}'s part names record {record}"
            );
        }
    }
}
