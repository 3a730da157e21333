//! A material's choice of reflection model: a small id into the process's registry.

use std::fmt;

use serde::de::{self, EnumAccess, VariantAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::registry::{find, model_at};
use super::{ReflectionModel, ReflectionModelError};

/// Which reflection model a material uses: the built-in [`Phong`](Self::Phong) (the default),
/// [`BlinnPhong`](Self::BlinnPhong) and [`BlinnPhongMatched`](Self::BlinnPhongMatched), or any model a plugin
/// registered ([`super::register`] returns its id; [`Self::named`] finds it by name).
///
/// In scene files it is written as the model's name, bare (`specular_model: OrenNayar`) or quoted; reading a name
/// no model has is an error naming it and the registered ones.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct SpecularModel(u16);

#[allow(non_upper_case_globals)]
impl SpecularModel {
    /// Phong: `max(r·v, 0)^shininess`, r the reflection of l about n ([`super::Phong`]).
    pub const Phong: Self = Self(0);
    /// Blinn-Phong: `max(n·h, 0)^shininess`, h = (l + v)/|l + v| the halfway vector ([`super::BlinnPhong`]).
    pub const BlinnPhong: Self = Self(1);
    /// Blinn-Phong with its exponent matched to a Phong shininess α, so that the highlight has Phong's size:
    /// `max(n·h, 0)^β` with β = 2α·|l + v| = 4α·cos(φ/2), φ the angle between l and v
    /// ([`super::BlinnPhongMatched`]).
    pub const BlinnPhongMatched: Self = Self(2);

    /// The three built-in models.
    pub const BUILT_IN: [Self; 3] = [Self::Phong, Self::BlinnPhong, Self::BlinnPhongMatched];

    pub(super) fn from_index(index: usize) -> Self {
        Self(index as u16)
    }

    /// The model registered under `name`, or an error naming the registered ones.
    pub fn named(name: &str) -> Result<Self, ReflectionModelError> {
        find(name)
    }

    /// The id: the index the GPU's shaders switch on.
    pub fn index(self) -> usize {
        usize::from(self.0)
    }

    /// The model.
    pub fn model(self) -> &'static dyn ReflectionModel {
        // Ids are only made by the registry, for slots it has filled; Phong is always there.
        model_at(self.index()).unwrap_or_else(|| model_at(0).unwrap_or(&super::Phong))
    }

    /// The model's name.
    pub fn name(self) -> &'static str {
        self.model().name()
    }
}

impl fmt::Debug for SpecularModel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl fmt::Display for SpecularModel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl Serialize for SpecularModel {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_unit_variant("SpecularModel", u32::from(self.0), self.name())
    }
}

struct ModelVisitor;

impl<'de> Visitor<'de> for ModelVisitor {
    type Value = SpecularModel;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("the name of a registered reflection model")
    }

    fn visit_str<E: de::Error>(self, name: &str) -> Result<SpecularModel, E> {
        SpecularModel::named(name).map_err(E::custom)
    }

    fn visit_enum<A: EnumAccess<'de>>(self, data: A) -> Result<SpecularModel, A::Error> {
        let (Name(name), variant) = data.variant()?;
        variant.unit_variant()?;
        SpecularModel::named(&name).map_err(de::Error::custom)
    }
}

impl<'de> Deserialize<'de> for SpecularModel {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_enum("SpecularModel", &[], ModelVisitor)
    }
}

/// A variant's name, read as an identifier (any name: the registry decides which exist).
struct Name(String);

impl<'de> Deserialize<'de> for Name {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct NameVisitor;
        impl<'a> Visitor<'a> for NameVisitor {
            type Value = Name;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a reflection model's name")
            }
            fn visit_str<E: de::Error>(self, name: &str) -> Result<Name, E> {
                Ok(Name(name.to_string()))
            }
        }
        deserializer.deserialize_identifier(NameVisitor)
    }
}
