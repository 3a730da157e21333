//! `glint render … --frames A..B --out anim.png | anim.gif`: one animated PNG or GIF, with the right frame count,
//! size and frame delays when decoded back, for scene files and glTF models.

use std::io::BufReader;
use std::path::{Path, PathBuf};
use std::process::Command;

use image::AnimationDecoder;

fn render_animation(scene: Option<&Path>, frames: &str, fps: &str, out: &Path) {
    let mut command = Command::new(env!("CARGO_BIN_EXE_glint"));
    command.arg("render");
    if let Some(scene) = scene {
        command.arg(scene);
    }
    let result = command
        .args(["--frames", frames, "--fps", fps, "--size", "64x48", "--out"])
        .arg(out)
        .output()
        .unwrap();
    assert!(result.status.success(), "{}", String::from_utf8_lossy(&result.stderr));
    assert_eq!(
        String::from_utf8_lossy(&result.stdout).trim(),
        out.display().to_string()
    );
    let partial = out.with_extension("partial");
    assert!(!partial.exists(), "no partial file is left behind");
}

/// The frames of an APNG with each one's delay in seconds.
fn apng_frames(path: &Path) -> (png::AnimationControl, Vec<(image::RgbaImage, f64)>) {
    let decoder = png::Decoder::new(BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let control = reader.info().animation_control.expect("an animated PNG");
    let mut frames = Vec::new();
    let mut buffer = vec![0; reader.output_buffer_size().unwrap()];
    for _ in 0..control.num_frames {
        let info = reader.next_frame(&mut buffer).unwrap();
        let fctl = reader.info().frame_control.expect("every frame has its control chunk");
        let delay = f64::from(fctl.delay_num) / f64::from(if fctl.delay_den == 0 { 100 } else { fctl.delay_den });
        let image = image::RgbaImage::from_raw(info.width, info.height, buffer[..info.buffer_size()].to_vec()).unwrap();
        frames.push((image, delay));
    }
    (control, frames)
}

/// The frames of a GIF with each one's delay in seconds.
fn gif_frames(path: &Path) -> Vec<(image::RgbaImage, f64)> {
    let file = BufReader::new(std::fs::File::open(path).unwrap());
    let decoder = image::codecs::gif::GifDecoder::new(file).unwrap();
    decoder
        .into_frames()
        .map(|f| {
            let f = f.unwrap();
            let (num, den) = f.delay().numer_denom_ms();
            (f.into_buffer(), f64::from(num) / f64::from(den) / 1000.0)
        })
        .collect()
}

#[test]
fn a_scene_files_frames_become_an_apng_and_a_gif_with_their_count_size_and_delays() {
    let dir = tempfile::Builder::new().prefix("glint-animation-").tempdir().unwrap();
    let (apng, gif) = (dir.path().join("default.png"), dir.path().join("default.gif"));
    render_animation(None, "0..4", "25", &apng);
    render_animation(None, "0..4", "25", &gif);
    let (control, frames) = apng_frames(&apng);
    assert_eq!(
        (control.num_frames, control.num_plays),
        (4, 0),
        "four frames, looping forever"
    );
    assert_eq!(frames.len(), 4);
    for (image, delay) in &frames {
        assert_eq!(image.dimensions(), (64, 48));
        assert!((delay - 0.04).abs() < 1e-9, "1/25 s a frame, not {delay}");
    }
    let frames = gif_frames(&gif);
    assert_eq!(frames.len(), 4);
    for (image, delay) in &frames {
        assert_eq!(image.dimensions(), (64, 48));
        assert!((delay - 0.04).abs() < 1e-9, "1/25 s a frame, not {delay}");
    }
}

#[test]
fn an_animated_models_frames_differ_in_its_gif_and_apng() {
    let samples = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/gltf-samples");
    let model = samples.join("BoxAnimated/BoxAnimated.gltf");
    if !model.exists() {
        println!("skipped: {} is absent", model.display());
        return;
    }
    let dir = tempfile::Builder::new().prefix("glint-animation-").tempdir().unwrap();
    let (apng, gif) = (dir.path().join("box.png"), dir.path().join("box.gif"));
    render_animation(Some(&model), "0..3", "2", &apng);
    render_animation(Some(&model), "0..3", "2", &gif);
    let (_, frames) = apng_frames(&apng);
    assert_eq!(frames.len(), 3);
    assert!(frames[0].0 != frames[2].0, "the box moves between t = 0 and t = 1 s");
    assert!((frames[0].1 - 0.5).abs() < 1e-9, "{}", frames[0].1);
    let frames = gif_frames(&gif);
    assert_eq!(frames.len(), 3);
    assert!(frames[0].0 != frames[2].0, "the box moves in the GIF too");
    assert!((frames[0].1 - 0.5).abs() < 1e-9, "{}", frames[0].1);
}
