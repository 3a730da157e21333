//! A plain-text account of a loaded file: scenes, nodes, meshes (and which primitives have TEXCOORD_0 and
//! COLOR_0, joint influences and morph targets), skins, materials (and their base-colour textures), textures, images (size and source), cameras, lights,
//! animations, bounds, and what glint does not draw or has repaired (the warnings). `glint inspect` prints it.

use std::collections::BTreeMap;
use std::fmt::Write;

use crate::camera::CameraProjection;
use crate::document::GltfScene;
use crate::error::WarningKind;
use crate::material::AlphaUse;

fn name(n: &Option<String>) -> String {
    n.as_ref().map(|n| format!(" {n:?}")).unwrap_or_default()
}

fn v3(v: glam::DVec3) -> String {
    format!("({:.4}, {:.4}, {:.4})", v.x, v.y, v.z)
}

impl GltfScene {
    /// The account, one item per line.
    pub fn inspect(&self) -> String {
        let mut out = String::new();
        let _ = self.write_inspection(&mut out);
        out
    }

    fn write_inspection(&self, o: &mut String) -> std::fmt::Result {
        writeln!(o, "file: {}", self.path.display())?;
        writeln!(
            o,
            "scenes: {} (default: {})",
            self.scenes.len(),
            self.default_scene().map_or("none".into(), |s| s.to_string())
        )?;
        for (i, s) in self.scenes.iter().enumerate() {
            writeln!(o, "  [{i}]{}: roots {:?}", name(&s.name), s.roots)?;
            match self.bounds(i) {
                Some(b) => writeln!(
                    o,
                    "      bounds {} .. {}, centre {}, radius {:.4}",
                    v3(b.min),
                    v3(b.max),
                    v3(b.centre()),
                    b.radius()
                )?,
                None => writeln!(o, "      bounds: nothing drawn")?,
            }
        }
        writeln!(o, "nodes: {}", self.nodes.len())?;
        for (i, n) in self.nodes.iter().enumerate() {
            let t = &n.transform;
            let (axis, angle) = t.rotation.to_axis_angle();
            let mut line = format!(
                "  [{i}]{}: translation {}, rotation {:.2}° about {}, scale {}",
                name(&n.name),
                v3(t.translation),
                angle.to_degrees(),
                v3(axis),
                v3(t.scale)
            );
            for (what, v) in [("mesh", n.mesh), ("camera", n.camera), ("light", n.light)] {
                if let Some(v) = v {
                    let _ = write!(line, ", {what} {v}");
                }
            }
            if !n.children.is_empty() {
                let _ = write!(line, ", children {:?}", n.children);
            }
            if let Some(s) = n.skin {
                let _ = write!(line, ", skin {s}");
            }
            if let Some(w) = &n.weights {
                let _ = write!(line, ", weights {w:?}");
            }
            writeln!(o, "{line}")?;
        }
        writeln!(o, "meshes: {}", self.meshes.len())?;
        for (i, m) in self.meshes.iter().enumerate() {
            let weights = if m.weights.is_empty() {
                String::new()
            } else {
                format!(", morph weights {:?}", m.weights)
            };
            writeln!(
                o,
                "  [{i}]{}: {} of {} primitives drawn{weights}",
                name(&m.name),
                m.primitives.len(),
                m.declared
            )?;
            for p in &m.primitives {
                let material = p
                    .material
                    .map_or("default material".into(), |m| format!("material {m}"));
                let mut attributes = String::new();
                if p.mesh.texture_coordinates().is_some() {
                    attributes.push_str(", TEXCOORD_0");
                }
                if p.mesh.colours().is_some() {
                    attributes.push_str(", COLOR_0");
                }
                if let Some(i) = &p.deform.influences {
                    let _ = write!(attributes, ", skinned: {} influences per vertex", i.per_vertex);
                }
                let targets = &p.deform.targets;
                if !targets.is_empty() {
                    let names: Vec<&str> = [
                        ("POSITION", targets.iter().any(|t| t.positions.is_some())),
                        ("NORMAL", targets.iter().any(|t| t.normals.is_some())),
                        ("TANGENT", targets.iter().any(|t| t.tangents.is_some())),
                    ]
                    .into_iter()
                    .filter_map(|(name, present)| present.then_some(name))
                    .collect();
                    let _ = write!(attributes, ", {} morph targets ({})", targets.len(), names.join(", "));
                }
                writeln!(
                    o,
                    "      primitive {}: {} vertices, {} triangles{attributes}, {material}",
                    p.index,
                    p.mesh.positions().len(),
                    p.mesh.triangle_count()
                )?;
            }
        }
        writeln!(o, "skins: {}", self.skins.len())?;
        for (i, s) in self.skins.iter().enumerate() {
            writeln!(
                o,
                "  [{i}]{}: {} joints {:?}, {}",
                name(&s.name),
                s.joints.len(),
                s.joints,
                if s.has_inverse_bind_matrices {
                    "inverse bind matrices given"
                } else {
                    "identity inverse bind matrices"
                }
            )?;
        }
        writeln!(o, "materials: {}", self.materials.len())?;
        for (i, m) in self.materials.iter().enumerate() {
            let c = m.material;
            let d = c.diffuse();
            let s = c.specular();
            let alpha = match m.alpha {
                AlphaUse::Opaque => "OPAQUE".to_string(),
                AlphaUse::Blend => format!("BLEND (alpha {:.3})", c.alpha()),
                AlphaUse::Mask { cutoff } => format!(
                    "MASK at {cutoff} (alpha {:.3}){}",
                    c.alpha(),
                    if m.visible { "" } else { ": cut away" }
                ),
            };
            let texture = m
                .base_colour_texture
                .map(|t| format!(", base-colour texture {t}"))
                .unwrap_or_default();
            writeln!(
                o,
                "  [{i}]{}: diffuse ({:.3}, {:.3}, {:.3}), specular ({:.3}, {:.3}, {:.3}), shininess {:.1}, \
                 {alpha}{}{}{texture}",
                name(&m.name),
                d.x,
                d.y,
                d.z,
                s.x,
                s.y,
                s.z,
                c.shininess(),
                if c.two_sided() { ", double-sided" } else { "" },
                if m.unlit { ", unlit" } else { "" }
            )?;
        }
        writeln!(o, "textures: {}", self.textures.len())?;
        for (i, t) in self.textures.iter().enumerate() {
            let s = t.sampler;
            let image = t.image.map_or("no image".into(), |i| format!("image {i}"));
            writeln!(
                o,
                "  [{i}]: {image}, wrap {:?}/{:?}, filters {:?}/{:?}, {}",
                s.wrap_u,
                s.wrap_v,
                s.mag_filter,
                s.min_filter,
                s.mipmap_filter
                    .map_or("no mipmaps".to_string(), |f| format!("mipmaps {f:?}"))
            )?;
        }
        writeln!(o, "images: {}", self.images.len())?;
        for (i, im) in self.images.iter().enumerate() {
            let state = match &im.texture {
                Some(t) => format!("{}×{} texels", t.width(), t.height()),
                None if im.used => "not usable (see the warnings)".into(),
                None => "not decoded (no base-colour texture uses it)".into(),
            };
            writeln!(o, "  [{i}]{}: {}, {state}", name(&im.name), im.source)?;
        }
        writeln!(o, "cameras: {}", self.cameras.len())?;
        for (i, c) in self.cameras.iter().enumerate() {
            match c {
                Some(c) => match c.projection {
                    CameraProjection::Perspective { fov_y, aspect } => writeln!(
                        o,
                        "  [{i}]: perspective, vertical field of view {:.2}°, aspect {}, near {}, far {}",
                        fov_y.to_degrees(),
                        aspect.map_or("from the image".into(), |a| format!("{a:.3}")),
                        c.near,
                        c.far
                    )?,
                    CameraProjection::Orthographic { xmag, ymag } => writeln!(
                        o,
                        "  [{i}]: orthographic, xmag {xmag}, ymag {ymag}, near {}, far {}",
                        c.near, c.far
                    )?,
                },
                None => writeln!(o, "  [{i}]: not used (see the warnings)")?,
            }
        }
        writeln!(o, "lights: {}", self.lights.len())?;
        for (i, l) in self.lights.iter().enumerate() {
            match l {
                Some(l) => {
                    let d = l.light.diffuse();
                    let a = l.light.attenuation();
                    let mut line = format!("  [{i}]: {:?}, colour ({:.3}, {:.3}, {:.3})", l.kind, d.x, d.y, d.z);
                    if !l.light.is_directional() {
                        let _ = write!(line, ", attenuation ({}, {}, {:.4})", a.constant, a.linear, a.quadratic);
                    }
                    if let Some(s) = l.light.spot() {
                        let _ = write!(
                            line,
                            ", cut-off {:.2}°, exponent {:.2}",
                            s.cutoff.to_degrees(),
                            s.exponent
                        );
                    }
                    if let Some(r) = l.range {
                        let _ = write!(line, ", range {r}");
                    }
                    writeln!(o, "{line}")?;
                }
                None => writeln!(o, "  [{i}]: not used (see the warnings)")?,
            }
        }
        writeln!(o, "animations: {}", self.animations.len())?;
        for (i, a) in self.animations.iter().enumerate() {
            let nodes: Vec<usize> = a.clips.iter().map(|(n, _)| *n).collect();
            writeln!(
                o,
                "  [{i}]{}: {} channels on nodes {nodes:?}, {:.3} s{}",
                name(&a.name),
                a.channels,
                a.duration,
                if a.skipped > 0 {
                    format!(", {} channels skipped", a.skipped)
                } else {
                    String::new()
                }
            )?;
        }
        let mut kinds: BTreeMap<WarningKind, Vec<String>> = BTreeMap::new();
        for w in &self.warnings {
            kinds.entry(w.kind).or_default().push(w.to_string());
        }
        if kinds.is_empty() {
            writeln!(o, "not supported or repaired: nothing")?;
        }
        for (kind, list) in kinds {
            let title = match kind {
                WarningKind::Unsupported => "not supported by glint (left out)",
                WarningKind::Repaired => "invalid, repaired or left out",
                WarningKind::Hierarchy => "node hierarchy problems (edges dropped)",
                WarningKind::Data => "inconsistent data glint reads as it is",
            };
            writeln!(o, "{title}: {}", list.len())?;
            for w in list {
                writeln!(o, "  - {w}")?;
            }
        }
        Ok(())
    }
}
