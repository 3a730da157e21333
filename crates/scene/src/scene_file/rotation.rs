//! Angles in a scene file: a transform's `rotation`, written `(axis: (x, y, z), degrees: d)` or
//! `Quaternion(x, y, z, w)`, and the degree values of angles the engine keeps in radians. The reader turns each
//! into the engine's value; the writer finds, for each value, a form the reader turns back into exactly it.

use std::fmt;

use glam::{DQuat, DVec3, DVec4};
use serde::de::value::{MapAccessDeserializer, SeqAccessDeserializer};
use serde::de::{MapAccess, SeqAccess, Visitor};
use serde::ser::{SerializeStruct, SerializeTupleVariant};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::desc::{Xyz, same_bits};

/// How far |q|² of a written quaternion may be from 1 for it to be used as it is; one further off is normalised.
/// Far above rounding (an axis and angle read in give |q|² within a few ulps of 1), far below what could be seen.
pub(super) const QUATERNION_UNIT_TOLERANCE: f64 = 1e-12;

/// Degrees to radians, as the reader converts every angle of a scene file.
pub(super) fn radians(degrees: f64) -> f64 {
    degrees.to_radians()
}

/// The shortest degree value that [`radians`] turns into exactly `angle`, or `None` where no degree value does.
/// Every angle read from a scene file has one (the value it was read from, if nothing shorter).
pub(super) fn exact_degrees(angle: f64) -> Option<f64> {
    let exact = |degrees: f64| radians(degrees).to_bits() == angle.to_bits();
    let near = angle.to_degrees();
    if let Some(shortest) = (1..=17).map(|digits| rounded(near, digits)).find(|&d| exact(d)) {
        return Some(shortest);
    }
    // `to_degrees` is within a few ulps of a value that maps back, where there is one.
    let (mut up, mut down) = (near, near);
    for _ in 0..16 {
        (up, down) = (up.next_up(), down.next_down());
        if let Some(found) = [up, down].into_iter().find(|&d| exact(d)) {
            return Some(found);
        }
    }
    None
}

/// `value` rounded to `digits` significant decimal digits.
fn rounded(value: f64, digits: usize) -> f64 {
    format!("{value:.*e}", digits.saturating_sub(1))
        .parse()
        .unwrap_or(value)
}

/// `v` (finite, not zero) scaled to length 1: by glam's `normalize` where its squared length is a normal number,
/// and where it is not (a component past about 1e154, or all below about 1e-154) after dividing it by its
/// largest component, so that the result is unit there too instead of zero or not finite.
fn unit(v: DVec4) -> DVec4 {
    if v.length_squared().is_normal() {
        v.normalize()
    } else {
        (v / v.abs().max_element()).normalize()
    }
}

/// A transform's `rotation` as written.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum RawRotation {
    /// `(axis: (x, y, z), degrees: d)`: a turn of `d` degrees about the axis (normalised when read).
    AxisAngle {
        /// The axis, any length but zero.
        axis: Xyz,
        /// The angle, degrees, right-handed about the axis.
        degrees: f64,
    },
    /// `Quaternion(x, y, z, w)`: the rotation's quaternion, used as it is when it is unit to within
    /// [`QUATERNION_UNIT_TOLERANCE`], normalised when it is not.
    Quaternion(f64, f64, f64, f64),
}

impl RawRotation {
    /// The unit quaternion this rotation reads as.
    pub(super) fn to_quat(self) -> Result<DQuat, String> {
        match self {
            Self::AxisAngle { axis, degrees } => {
                let axis = DVec3::from(axis);
                if !(axis.is_finite() && axis != DVec3::ZERO && degrees.is_finite()) {
                    return Err("transform.rotation: axis must be finite and non-zero, degrees finite".into());
                }
                let axis = if axis.length_squared().is_normal() {
                    axis.normalize()
                } else {
                    unit(axis.extend(0.0)).truncate()
                };
                Ok(DQuat::from_axis_angle(axis, radians(degrees)))
            }
            Self::Quaternion(x, y, z, w) => {
                let is_unit = |q: DVec4| (q.length_squared() - 1.0).abs() <= QUATERNION_UNIT_TOLERANCE;
                let q = DVec4::new(x, y, z, w);
                if !(q.is_finite() && q != DVec4::ZERO) {
                    return Err("transform.rotation: the quaternion must be finite and non-zero".into());
                }
                Ok(DQuat::from_vec4(if is_unit(q) { q } else { unit(q) }))
            }
        }
    }

    /// The form to write for rotation `q`: `None` for exactly the identity (the default), else the shortest axis
    /// and degrees that read back to exactly `q` where there are some, else `q` itself as a `Quaternion`. Fails
    /// for a quaternion that would not read back as it is (not finite, or not unit).
    pub(super) fn exact(q: DQuat) -> Result<Option<Self>, String> {
        if same_bits(q.to_array(), DQuat::IDENTITY.to_array()) {
            return Ok(None);
        }
        let reads_as_q = |r: Self| r.to_quat().is_ok_and(|read| same_bits(read.to_array(), q.to_array()));
        let (axis, angle) = q.to_axis_angle();
        let degrees = angle.to_degrees();
        // The unit axis, and the axis scaled to a largest component of ±1 (as axes are usually written).
        let axes = [axis, axis / axis.abs().max_element()];
        for digits in 1..=17 {
            for axis in axes {
                let candidate = Self::AxisAngle {
                    axis: axis.map(|c| rounded(c, digits)).into(),
                    degrees: rounded(degrees, digits),
                };
                if reads_as_q(candidate) {
                    return Ok(Some(candidate));
                }
            }
        }
        let quaternion = Self::Quaternion(q.x, q.y, q.z, q.w);
        if !reads_as_q(quaternion) {
            return Err(format!(
                "transform.rotation: {q} is not a unit quaternion (|q|² within {QUATERNION_UNIT_TOLERANCE:e} of 1)"
            ));
        }
        Ok(Some(quaternion))
    }
}

impl Serialize for RawRotation {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        match *self {
            Self::AxisAngle { axis, degrees } => {
                let mut s = serializer.serialize_struct("AxisAngle", 2)?;
                s.serialize_field("axis", &axis)?;
                s.serialize_field("degrees", &degrees)?;
                s.end()
            }
            Self::Quaternion(x, y, z, w) => {
                let mut s = serializer.serialize_tuple_variant("Rotation", 1, "Quaternion", 4)?;
                for c in [x, y, z, w] {
                    s.serialize_field(&c)?;
                }
                s.end()
            }
        }
    }
}

/// The axis-and-angle form, read with serde's checks (unknown and missing fields are errors naming them).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct AxisAngle {
    axis: Xyz,
    degrees: f64,
}

impl<'de> Deserialize<'de> for RawRotation {
    /// A struct (`(axis: …, degrees: …)`) is an axis and angle, a tuple of four numbers (`Quaternion(x, y, z, w)`;
    /// RON does not hand the tuple's name on, so it is not checked) a quaternion.
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_any(RotationVisitor)
    }
}

struct RotationVisitor;

impl<'de> Visitor<'de> for RotationVisitor {
    type Value = RawRotation;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a rotation: (axis: (x, y, z), degrees: d) or Quaternion(x, y, z, w)")
    }

    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<RawRotation, A::Error> {
        let AxisAngle { axis, degrees } = AxisAngle::deserialize(MapAccessDeserializer::new(map))?;
        Ok(RawRotation::AxisAngle { axis, degrees })
    }

    fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<RawRotation, A::Error> {
        let (x, y, z, w) = <(f64, f64, f64, f64)>::deserialize(SeqAccessDeserializer::new(seq))?;
        Ok(RawRotation::Quaternion(x, y, z, w))
    }
}
