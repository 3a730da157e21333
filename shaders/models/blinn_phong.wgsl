// Blinn-Phong: specular max(n·h, 0)^shininess, h the halfway vector (glint_scene::reflection::BlinnPhong).
fn reflect_blinn_phong(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, light: ReflectionLight, material: ReflectionMaterial) -> Reflected {
    var specular = 0.0;
    if dot(n, l) > 0.0 {
        let h = halfway(l, v);
        specular = safe_pow(max(dot(n, h), 0.0), material.shininess);
    }
    return Reflected(classic_primary(n, l, light, material), specular * light.specular * material.specular);
}
