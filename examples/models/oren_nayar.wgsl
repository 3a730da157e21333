// Oren–Nayar diffuse with a Blinn-Phong specular term (examples/models/oren_nayar.rs, OrenNayar::reflect in f64);
// params.x is the roughness σ in radians.
fn oren_nayar_factor(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, sigma: f32) -> f32 {
    let s2 = sigma * sigma;
    let a = 1.0 - 0.5 * s2 / (s2 + 0.33);
    let b = 0.45 * s2 / (s2 + 0.09);
    let cos_i = clamp(dot(n, l), 0.0, 1.0);
    let cos_r = clamp(dot(n, v), 0.0, 1.0);
    let cos_phi = dot(safe_normalize(l - n * dot(n, l)), safe_normalize(v - n * dot(n, v)));
    let cos_alpha = min(cos_i, cos_r);
    let cos_beta = max(cos_i, cos_r);
    let sin_alpha = sqrt(max(1.0 - cos_alpha * cos_alpha, 0.0));
    var tan_beta = 0.0;
    if cos_beta > 0.0 {
        tan_beta = sqrt(max(1.0 - cos_beta * cos_beta, 0.0)) / cos_beta;
    }
    return a + b * max(cos_phi, 0.0) * sin_alpha * tan_beta;
}

fn reflect_oren_nayar(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, light: ReflectionLight, material: ReflectionMaterial) -> Reflected {
    let n_dot_l = dot(n, l);
    let diffuse = max(n_dot_l, 0.0) * oren_nayar_factor(n, l, v, material.params.x);
    var specular = 0.0;
    if n_dot_l > 0.0 {
        let h = halfway(l, v);
        specular = safe_pow(max(dot(n, h), 0.0), material.shininess);
    }
    return Reflected(
        light.ambient * material.ambient + diffuse * light.diffuse * material.diffuse,
        specular * light.specular * material.specular,
    );
}
