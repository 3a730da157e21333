// The cel model (examples/models/cel.rs, Cel::reflect in f64): diffuse quantised into bands with smooth edges of
// width params.y (0: 0.04) in n·l, params.x bands (0: 4); a specular disc where the Blinn-Phong lobe passes 1/2.
fn reflect_cel(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, light: ReflectionLight, material: ReflectionMaterial) -> Reflected {
    var bands = max(floor(material.params.x + 0.5), 1.0);
    if material.params.x == 0.0 {
        bands = 4.0;
    }
    var edge = abs(material.params.y);
    if material.params.y == 0.0 {
        edge = 0.04;
    }
    edge = min(edge, 0.5 / bands);
    let diffuse = max(dot(n, l), 0.0);
    let t = diffuse * bands;
    let band = floor(t);
    let level = (band + smoothstep(0.5 - edge * bands, 0.5 + edge * bands, t - band)) / bands;
    var specular = 0.0;
    if dot(n, l) > 0.0 {
        let h = halfway(l, v);
        let lobe = safe_pow(max(dot(n, h), 0.0), material.shininess);
        specular = smoothstep(0.5 - edge, 0.5 + edge, lobe);
    }
    return Reflected(
        light.ambient * material.ambient + level * light.diffuse * material.diffuse,
        specular * light.specular * material.specular,
    );
}
