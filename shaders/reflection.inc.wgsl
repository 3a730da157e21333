// The fixed interface of a reflection model (glint_scene::reflection) and the math every model may use.
//
// A model is one WGSL function of this signature, registered under a name with its f64 mirror in Rust:
//
//   fn NAME(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, light: ReflectionLight, material: ReflectionMaterial) -> Reflected
//
// n, l, v: unit eye-space vectors (the normal, towards the light, towards the viewer; zero where undefined). It
// returns one light's primary part (what a vertex colour and texture multiply: ambient and diffuse) and secondary
// part (added after them: specular), before the light's attenuation and spot factor, which the light model applies.

// A light's colour terms (RGB).
struct ReflectionLight {
    ambient: vec3<f32>,
    diffuse: vec3<f32>,
    specular: vec3<f32>,
}

// A material's terms: colours (RGB), the shininess exponent and the model's own parameters
// (glint_scene::Material::model_params).
struct ReflectionMaterial {
    ambient: vec3<f32>,
    diffuse: vec3<f32>,
    specular: vec3<f32>,
    shininess: f32,
    params: vec4<f32>,
}

// One light's reflected colour: the primary (ambient + diffuse) and secondary (specular) parts.
struct Reflected {
    primary: vec3<f32>,
    secondary: vec3<f32>,
}

// |l + v|^2 at or below which the halfway vector is zero (glint_scene::light_model::MIN_HALFWAY_LENGTH_SQUARED).
const MIN_HALFWAY_LENGTH_SQUARED: f32 = 1e-8;

// x^e with the model's conventions: 1 for e = 0, 0 for x <= 0 and e > 0.
fn safe_pow(x: f32, e: f32) -> f32 {
    if e == 0.0 {
        return 1.0;
    }
    if x <= 0.0 {
        return 0.0;
    }
    return pow(x, e);
}

// The unit vector along v, or zero where v is zero.
fn safe_normalize(v: vec3<f32>) -> vec3<f32> {
    let len2 = dot(v, v);
    if len2 > 0.0 {
        return v * inverseSqrt(len2);
    }
    return vec3<f32>(0.0);
}

// The Blinn-Phong halfway vector (l + v)/|l + v| of unit l and v, or zero where |l + v|^2 <= MIN_HALFWAY_LENGTH_SQUARED.
fn halfway(l: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    let s = l + v;
    let length_squared = dot(s, s);
    if length_squared > MIN_HALFWAY_LENGTH_SQUARED {
        return s * inverseSqrt(length_squared);
    }
    return vec3<f32>(0.0);
}

// The classic ambient and diffuse terms: L.ambient·m.ambient + max(n·l, 0)·L.diffuse·m.diffuse.
fn classic_primary(n: vec3<f32>, l: vec3<f32>, light: ReflectionLight, material: ReflectionMaterial) -> vec3<f32> {
    let diffuse = max(dot(n, l), 0.0);
    return light.ambient * material.ambient + diffuse * light.diffuse * material.diffuse;
}
