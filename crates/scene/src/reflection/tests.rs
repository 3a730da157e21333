use glam::{DAffine3, DVec3, DVec4};

use super::*;
use crate::light_model::{EyeLight, SurfacePoint, shade};
use crate::{Light, Material};

/// Lambert only: no specular, diffuse without the ambient term.
struct Lambert;

impl ReflectionModel for Lambert {
    fn name(&self) -> &'static str {
        "TestLambert"
    }
    fn wgsl_function(&self) -> &'static str {
        "reflect_test_lambert"
    }
    fn wgsl(&self) -> &'static str {
        "fn reflect_test_lambert(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, light: ReflectionLight, material: ReflectionMaterial) -> Reflected {
    return Reflected(max(dot(n, l), 0.0) * light.diffuse * material.diffuse, vec3<f32>(0.0));
}"
    }
    fn reflect(&self, input: &ReflectionInput) -> Reflected {
        Reflected {
            primary: input.normal.dot(input.to_light).max(0.0) * input.light.diffuse * input.material.diffuse,
            secondary: DVec3::ZERO,
        }
    }
}

/// A model whose WGSL does not compile.
struct Broken;

impl ReflectionModel for Broken {
    fn name(&self) -> &'static str {
        "TestBroken"
    }
    fn wgsl_function(&self) -> &'static str {
        "reflect_test_broken"
    }
    fn wgsl(&self) -> &'static str {
        "fn reflect_test_broken(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, light: ReflectionLight, material: ReflectionMaterial) -> Reflected {
    return Reflected(n * undefined_thing, vec3<f32>(0.0));
}"
    }
    fn reflect(&self, _: &ReflectionInput) -> Reflected {
        Reflected::default()
    }
}

/// A model whose function has the wrong signature (two vectors only).
struct WrongSignature;

impl ReflectionModel for WrongSignature {
    fn name(&self) -> &'static str {
        "TestWrongSignature"
    }
    fn wgsl_function(&self) -> &'static str {
        "reflect_test_wrong"
    }
    fn wgsl(&self) -> &'static str {
        "fn reflect_test_wrong(n: vec3<f32>, l: vec3<f32>) -> vec3<f32> { return n; }"
    }
    fn reflect(&self, _: &ReflectionInput) -> Reflected {
        Reflected::default()
    }
}

/// Another type with Lambert's name.
struct Impostor;

impl ReflectionModel for Impostor {
    fn name(&self) -> &'static str {
        "TestLambert"
    }
    fn wgsl_function(&self) -> &'static str {
        "reflect_test_impostor"
    }
    fn wgsl(&self) -> &'static str {
        Lambert.wgsl()
    }
    fn reflect(&self, input: &ReflectionInput) -> Reflected {
        Lambert.reflect(input)
    }
}

#[test]
fn the_built_in_models_are_registered_at_their_ids_and_their_wgsl_checks() {
    let names: Vec<_> = registered().take(3).map(|(id, m)| (id, m.name())).collect();
    assert_eq!(
        names,
        [
            (SpecularModel::Phong, "Phong"),
            (SpecularModel::BlinnPhong, "BlinnPhong"),
            (SpecularModel::BlinnPhongMatched, "BlinnPhongMatched")
        ]
    );
    for id in SpecularModel::BUILT_IN {
        check_wgsl(id.model()).unwrap_or_else(|e| panic!("{id}: {e}"));
        assert_eq!(SpecularModel::named(id.name()), Ok(id));
    }
    assert_eq!(SpecularModel::default(), SpecularModel::Phong);
}

#[test]
fn a_registered_model_is_found_by_name_again_and_used_by_the_light_model() {
    let id = register(Lambert).unwrap();
    assert!(id.index() >= 3);
    assert_eq!(register(Lambert), Ok(id), "the same model again keeps its id");
    assert_eq!(SpecularModel::named("TestLambert"), Ok(id));
    assert_eq!(format!("{id:?}"), "TestLambert");

    let material = Material::new(DVec4::splat(0.5), DVec4::new(0.8, 0.4, 0.2, 1.0), DVec4::ONE, 10.0, id).unwrap();
    let light = Light::directional(DVec3::new(0.0, 0.6, 0.8)).unwrap();
    let lights = [EyeLight::new(&light, &DAffine3::IDENTITY)];
    let point = SurfacePoint::local_viewer(DVec3::new(0.0, 0.0, -3.0), DVec3::Z);
    let colour = shade(&point, &material, &lights, DVec4::ZERO);
    // No ambient term and no specular: just 0.8 · diffuse.
    assert!(
        (colour.truncate() - 0.8 * DVec3::new(0.8, 0.4, 0.2)).length() < 1e-15,
        "{colour}"
    );
}

#[test]
fn a_model_with_wgsl_that_does_not_compile_is_refused_with_nagas_message() {
    match register(Broken) {
        Err(ReflectionModelError::Wgsl { model, message }) => {
            assert_eq!(model, "TestBroken");
            assert!(message.contains("undefined_thing"), "{message}");
            assert!(message.contains("line 2 of the model's WGSL"), "{message}");
        }
        other => panic!("{other:?}"),
    }
    assert!(SpecularModel::named("TestBroken").is_err());
    match register(WrongSignature) {
        Err(ReflectionModelError::Wgsl { message, .. }) => assert!(message.contains("reflect_test_wrong"), "{message}"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn names_are_identifiers_and_unique() {
    struct Named(&'static str, &'static str);
    impl ReflectionModel for Named {
        fn name(&self) -> &'static str {
            self.0
        }
        fn wgsl_function(&self) -> &'static str {
            self.1
        }
        fn wgsl(&self) -> &'static str {
            ""
        }
        fn reflect(&self, _: &ReflectionInput) -> Reflected {
            Reflected::default()
        }
    }
    assert!(matches!(
        register(Named("two words", "f")),
        Err(ReflectionModelError::BadName(_))
    ));
    assert!(matches!(
        register(Named("", "f")),
        Err(ReflectionModelError::BadName(_))
    ));
    assert!(matches!(
        register(Named("Fine", "1f")),
        Err(ReflectionModelError::BadFunctionName { .. })
    ));
    assert!(matches!(
        register(Named("Phong", "reflect_other")),
        Err(ReflectionModelError::NameTaken(_))
    ));
    assert!(matches!(
        register(Named("NewName", "reflect_phong")),
        Err(ReflectionModelError::FunctionTaken { .. })
    ));
    register(Lambert).unwrap();
    assert_eq!(
        register(Impostor),
        Err(ReflectionModelError::NameTaken("TestLambert".into()))
    );
}

#[test]
fn an_unknown_name_is_an_error_naming_the_registered_models() {
    let e = SpecularModel::named("Nope").unwrap_err();
    let text = e.to_string();
    assert!(
        text.contains("\"Nope\"") && text.contains("Phong, BlinnPhong, BlinnPhongMatched"),
        "{text}"
    );
}

#[test]
fn scene_files_name_models_bare_and_an_unknown_one_is_refused_where_it_is_written() {
    let id: SpecularModel = ron::from_str("BlinnPhongMatched").unwrap();
    assert_eq!(id, SpecularModel::BlinnPhongMatched);
    assert_eq!(ron::to_string(&SpecularModel::BlinnPhong).unwrap(), "BlinnPhong");
    let e = ron::from_str::<SpecularModel>("\n  Nope").unwrap_err();
    let text = e.to_string();
    assert!(text.contains("Nope") && text.contains("registered: Phong"), "{text}");
    assert!(text.starts_with("2:"), "the position of the name: {text}");
}
