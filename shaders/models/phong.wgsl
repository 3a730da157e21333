// Phong: specular max(r·v, 0)^shininess, r = 2(n·l)n − l (glint_scene::reflection::Phong).
fn reflect_phong(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, light: ReflectionLight, material: ReflectionMaterial) -> Reflected {
    let n_dot_l = dot(n, l);
    var specular = 0.0;
    if n_dot_l > 0.0 {
        let r = 2.0 * n_dot_l * n - l;
        specular = safe_pow(max(dot(r, v), 0.0), material.shininess);
    }
    return Reflected(classic_primary(n, l, light, material), specular * light.specular * material.specular);
}
