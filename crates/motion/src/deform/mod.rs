//! Skinning and morph targets, evaluated on the CPU in f64 into the mesh that is drawn.
//!
//! An entity with a [`Deformable`] carries its rest pose ([`RestPose`]: the mesh, per-vertex joint influences,
//! morph targets), the joints that drive it ([`Skin`]) and where its [`MorphWeights`] live. Each frame,
//! [`deform_meshes`] (set [`crate::MotionSystems::Deform`], after `Propagate` and before `EyeSpace`) looks only at
//! the deformables whose pose may have changed — their own `GlobalTransform`, a joint's `GlobalTransform` or the
//! weights changed (change detection) — composes the skin matrices, and where the pose really differs from the
//! last one evaluates, per vertex,
//!
//! - morph targets first: `p = p₀ + Σ w_k Δp_k`, `n = n₀ + Σ w_k Δn_k`;
//! - then the skin: `J_i = G_mesh⁻¹ · G_joint_i · IBM_i` (composed in f64, so a character 10⁷ units from the
//!   origin does not shake: the large translations cancel before anything is rounded), `M = Σ w_i J_i`,
//!   `p' = M p`, `n' = cof(M₃ₓ₃) n` (the cofactor, det · inverse-transpose: exactly perpendicular to the skinned
//!   tangents `M t` under any blend, non-uniform scale and mirrors included — so to the skinned surface wherever
//!   one joint, or a constant blend, rules; where the weights vary, linear blend skinning's surface also bends
//!   with them, a term this normal, like every linear-blend-skinning normal, leaves out), renormalised;
//!
//! in the mesh entity's own frame (a mirroring blend, det < 0, turns the triangles' winding and, through the
//! cofactor, the normals with it, so they stay consistent), and replaces the entity's `MeshHandle` with the new mesh (the old one is
//! released by the store's use-counting hooks). A mesh whose `NORMAL`s were generated as face normals keeps face
//! normals: they are recomputed from the deformed corners.
//!
//! Why the CPU and f64, not a vertex shader: the result is exact against the f64 reference renderer (both draw
//! the same deformed mesh), there is one path for every renderer, backend and shading mode (flat takes its face
//! normals from the deformed corners without a special case), and no shader changes. What it costs: per changed
//! pose, O(vertices × (influences + active targets)) f64 arithmetic and one mesh upload; an entity without a
//! `Deformable` costs nothing, and a pose that did not change costs a comparison of its skin matrices and
//! uploads nothing. `cargo bench --bench skinning` measures it: ≈ 34 ns per vertex with two influences, on one
//! core of the machine in `report/skinning_benchmark.md` (an 8,256-vertex character: 0.29 ms a frame).

mod evaluate;
mod morph;
mod rest_pose;
mod skin;
mod system;

pub use evaluate::{cofactor, deform_vertices, deform_vertices_f64};
pub use morph::{MAX_MORPH_TARGETS, MorphTarget, MorphWeights};
pub use rest_pose::{DeformError, RestPose};
pub use skin::{Influences, Skin};
pub use system::{Deformable, deform_meshes};
