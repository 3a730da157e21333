//! Shader variants: each draw's pipeline is composed for what its objects use, so that a vertex carries only the
//! outputs its fragments read and a shader runs no branch its objects do not take.
//!
//! Measured on lavapipe (the sphere grid of `../shared/bench-scenes.md` at 64×64, static, one light, where the frame
//! is all vertices and triangle set-up; before and after alternating in one run): the one shader with every output
//! (texture coordinates, vertex colour, the back side's colours) and a per-object branch between cached and in-draw
//! lighting cost 2.4–2.8× the variant with only what the scene uses in Gouraud (10,000 spheres: 1,328–1,396 ms
//! against 501–549), 1.6–2.3× in flat and 1.2–1.5× in Phong, together with reading positions and normals as vertex
//! buffers instead of from storage buffers. gallivm executes both sides of a branch it cannot prove uniform, so a
//! cached draw paid for the lighting code it skipped. `report/sphere_grid.md` has the whole table.

use crate::light_kinds::LightKinds;

/// Where a draw's vertices come from this frame: a vertex-lit draw's colours and eye-space positions, a Phong draw's
/// eye-space positions and normals (its fragments are lit either way).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Lighting {
    /// Worked out in the draw: none of the draw's objects is cached this frame.
    Lit,
    /// Read from the lighting cache (`light_cache`): every object of the draw is cached.
    Cached,
    /// Some objects cached and some not: the shader picks per object.
    Either,
}

/// What a draw's objects need from its shader. Every object of a draw has the same variant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Variant {
    /// A base-colour texture: texture coordinates per vertex, a sample per fragment, the secondary colour kept
    /// apart to be added after it.
    pub textured: bool,
    /// Vertex colours tint the lighting.
    pub tinted: bool,
    /// The material lights back faces with the flipped normal: vertex-lit modes carry both sides' colours.
    pub two_sided: bool,
    /// An alpha mask: fragments under the cut-off are discarded.
    pub masked: bool,
    /// Where the colours come from.
    pub lighting: Lighting,
    /// Drawn from the draw's culled index list (`triangle_culling`): one instance, each index naming an object
    /// record and a vertex, the vertex pulled from the storage bindings.
    pub culled: bool,
    /// Phong shading on the object's exact sphere, drawn with a hull (`glint_motion::detail::exact_surface`):
    /// each fragment lit where its pixel's ray meets the sphere and given that point's depth, or discarded where
    /// the ray misses it.
    pub exact_sphere: bool,
    /// A Phong or lit flat draw whose fragments write their surface (eye-space point, normal, object record) to the
    /// G-buffer instead of being lit; the resolve lights each covered pixel once (`crate::deferred`). Set by the
    /// renderer per frame.
    pub deferred: bool,
    /// The kinds of light the frame has: the lighting code keeps only their branches. A drawable's variant has
    /// [`LightKinds::ALL`]; the renderer narrows it per frame.
    pub lights: LightKinds,
    /// The frame's light count, where the draw lights all its objects in its shader ([`Lighting::Lit`], or Phong;
    /// not deferred) and every one of them lists every light (at most `unrolled_lights::UNROLLED_LIGHTS_MAX`): the
    /// shader reads them at constant indices (`crate::unrolled_lights`). `None` (a drawable's variant, and every
    /// other draw): each object's light list is read. Set by the renderer per frame.
    pub unrolled: Option<u32>,
}

impl Variant {
    /// The shader defines (`shader::compose_variant`) of this variant.
    pub fn defines(&self) -> Vec<&'static str> {
        let mut defines = Vec::with_capacity(12);
        for (on, name) in [
            (self.textured, "TEXTURED"),
            (self.tinted, "TINTED"),
            (self.two_sided, "TWO_SIDED"),
            (self.masked, "MASKED"),
            (self.lighting != Lighting::Lit, "CACHED"),
            (self.lighting != Lighting::Cached, "LIT"),
            (self.culled, "CULLED"),
            (self.exact_sphere, "EXACT_SPHERE"),
            (self.deferred, "DEFERRED"),
            (self.unrolled.is_some(), "UNROLLED_LIGHTS"),
        ] {
            if on {
                defines.push(name);
            }
        }
        defines.extend(self.lights.defines());
        defines
    }

    /// The lighting of a vertex-lit draw whose objects' cache flags are `cached`: all, none or some.
    pub fn lighting_of(cached: impl Iterator<Item = bool>) -> Lighting {
        let (mut any, mut all) = (false, true);
        for c in cached {
            any |= c;
            all &= c;
        }
        match (any, all) {
            (true, true) => Lighting::Cached,
            (false, _) => Lighting::Lit,
            (true, false) => Lighting::Either,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lighting_follows_the_objects_cache_flags() {
        assert_eq!(Variant::lighting_of([true, true].into_iter()), Lighting::Cached);
        assert_eq!(Variant::lighting_of([false, false].into_iter()), Lighting::Lit);
        assert_eq!(Variant::lighting_of([true, false].into_iter()), Lighting::Either);
    }

    #[test]
    fn defines_name_each_feature() {
        let v = Variant {
            textured: true,
            tinted: false,
            two_sided: true,
            masked: false,
            lighting: Lighting::Either,
            culled: false,
            exact_sphere: false,
            deferred: false,
            lights: LightKinds::default(),
            unrolled: None,
        };
        assert_eq!(v.defines(), ["TEXTURED", "TWO_SIDED", "CACHED", "LIT"]);
        let v = Variant {
            lighting: Lighting::Cached,
            culled: true,
            ..v
        };
        assert_eq!(v.defines(), ["TEXTURED", "TWO_SIDED", "CACHED", "CULLED"]);
        let v = Variant {
            lighting: Lighting::Lit,
            exact_sphere: true,
            ..v
        };
        assert_eq!(v.defines(), ["TEXTURED", "TWO_SIDED", "LIT", "CULLED", "EXACT_SPHERE"]);
        let v = Variant {
            deferred: true,
            lights: LightKinds {
                point: true,
                spot: true,
                ..LightKinds::default()
            },
            ..v
        };
        assert_eq!(
            v.defines(),
            [
                "TEXTURED",
                "TWO_SIDED",
                "LIT",
                "CULLED",
                "EXACT_SPHERE",
                "DEFERRED",
                "POINT_LIGHTS",
                "SPOT_LIGHTS"
            ]
        );
        let v = Variant {
            deferred: false,
            unrolled: Some(3),
            ..v
        };
        assert!(v.defines().contains(&"UNROLLED_LIGHTS"));
    }
}
