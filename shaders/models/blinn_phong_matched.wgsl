// Blinn-Phong with its exponent matched to a Phong shininess α: β = 2α·|l + v|
// (glint_scene::reflection::BlinnPhongMatched).
fn reflect_blinn_phong_matched(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, light: ReflectionLight, material: ReflectionMaterial) -> Reflected {
    var specular = 0.0;
    if dot(n, l) > 0.0 {
        let h = halfway(l, v);
        specular = safe_pow(max(dot(n, h), 0.0), 2.0 * material.shininess * length(l + v));
    }
    return Reflected(classic_primary(n, l, light, material), specular * light.specular * material.specular);
}
