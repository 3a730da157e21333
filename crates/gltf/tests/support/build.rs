//! Small glTF files made in code: one triangle (or what a test breaks in it), as .gltf text or .glb bytes.

use base64::Engine;

/// Little-endian bytes of f32s.
pub fn f32_bytes(values: &[f32]) -> Vec<u8> {
    values.iter().flat_map(|f| f.to_le_bytes()).collect()
}

/// The positions of one counter-clockwise triangle facing +Z.
pub fn triangle() -> Vec<f32> {
    vec![0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]
}

/// A file's JSON with one buffer holding `data`, one view over all of it and the given accessors and meshes.
pub struct Json {
    /// The buffer's `uri` (a data URI of `data` unless changed).
    pub uri: Option<String>,
    /// The buffer's bytes.
    pub data: Vec<u8>,
    /// The accessors' JSON objects.
    pub accessors: Vec<String>,
    /// The views' JSON objects (default: one over the whole buffer).
    pub views: Vec<String>,
    /// The primitive's JSON object.
    pub primitive: String,
    /// Anything more at the top level, e.g. `"extensionsRequired":["X"]`.
    pub extra: String,
}

impl Json {
    /// One triangle: positions only, no indices.
    pub fn triangle() -> Self {
        let data = f32_bytes(&triangle());
        Self {
            uri: None,
            views: vec![format!(r#"{{"buffer":0,"byteLength":{}}}"#, data.len())],
            data,
            accessors: vec![
                r#"{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}"#.into(),
            ],
            primitive: r#"{"attributes":{"POSITION":0}}"#.into(),
            extra: String::new(),
        }
    }

    /// Appends `bytes` to the buffer (4-byte aligned) as a new view; returns the view's index.
    pub fn add_view(&mut self, bytes: &[u8]) -> usize {
        while !self.data.len().is_multiple_of(4) {
            self.data.push(0);
        }
        self.views.push(format!(
            r#"{{"buffer":0,"byteOffset":{},"byteLength":{}}}"#,
            self.data.len(),
            bytes.len()
        ));
        self.data.extend_from_slice(bytes);
        self.views.len() - 1
    }

    /// The JSON text.
    pub fn text(&self) -> String {
        let uri = self.uri.clone().unwrap_or_else(|| {
            format!(
                "data:application/octet-stream;base64,{}",
                base64::engine::general_purpose::STANDARD.encode(&self.data)
            )
        });
        let extra = if self.extra.is_empty() {
            String::new()
        } else {
            format!(",{}", self.extra)
        };
        format!(
            r#"{{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[0]}}],"nodes":[{{"mesh":0}}],
            "buffers":[{{"byteLength":{},"uri":"{uri}"}}],"bufferViews":[{}],"accessors":[{}],
            "meshes":[{{"primitives":[{}]}}]{extra}}}"#,
            self.data.len(),
            self.views.join(","),
            self.accessors.join(","),
            self.primitive
        )
    }

    /// The same file as a GLB: the buffer in the BIN chunk.
    pub fn glb(&self) -> Vec<u8> {
        let text = self.text();
        let start = text.find(r#","uri":""#).expect("a uri");
        let end = text[start + 8..].find('"').expect("its end") + start + 9;
        let mut json = format!("{}{}", &text[..start], &text[end..]).into_bytes();
        while !json.len().is_multiple_of(4) {
            json.push(b' ');
        }
        let mut bin = self.data.clone();
        while !bin.len().is_multiple_of(4) {
            bin.push(0);
        }
        let total = 12 + 8 + json.len() + 8 + bin.len();
        let mut out = b"glTF".to_vec();
        out.extend(2u32.to_le_bytes());
        out.extend((total as u32).to_le_bytes());
        out.extend((json.len() as u32).to_le_bytes());
        out.extend(0x4E4F_534Au32.to_le_bytes());
        out.extend(json);
        out.extend((bin.len() as u32).to_le_bytes());
        out.extend(0x004E_4942u32.to_le_bytes());
        out.extend(bin);
        out
    }
}
