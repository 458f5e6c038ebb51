//! Environment files: the five shipped HDRIs load to the values OpenEXR reads from them
//! (assets/environments/README.md), and every bad input — truncated, damaged, of the wrong
//! shape or size, with NaN or infinite texels, DWA-compressed, not an image at all — is an
//! error naming the file and what is wrong, never a panic. At the end, SH9's error per
//! shipped environment (ignored: it prints docs/environments.md's table).

use std::io::Cursor;
use std::path::{Path, PathBuf};

use exr::prelude::{Image, SpecificChannels, WritableImage as _};
use glam::Vec3;
use proptest::prelude::*;
use shadelab::scene::environment::{
    EnvironmentError, ShippedEnvironment, environment_from_bytes, load_environment,
};

/// (name, mean of every channel value with the negative ones set to 0, how many were
/// negative): read with OpenEXR 3.5.5 and numpy (assets/environments/README.md).
const OPENEXR_VALUES: [(&str, f64, usize); 5] = [
    ("studio", 1.893854, 2028),
    ("sunset", 0.440491, 912),
    ("park", 0.295701, 234),
    ("sky", 0.783896, 33),
    ("lobby", 0.695162, 1566),
];

fn assets(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/environments")
        .join(name)
}

#[test]
fn every_shipped_environment_loads_to_the_values_openexr_reads() {
    for (shipped, (name, mean, negatives)) in
        ShippedEnvironment::ALL.into_iter().zip(OPENEXR_VALUES)
    {
        assert_eq!(shipped.name(), name);
        let loaded = shipped.load().unwrap_or_else(|e| panic!("{name}: {e}"));
        let image = &loaded.image;
        assert_eq!((image.width, image.height), (512, 256), "{name}");
        assert_eq!(loaded.negatives_clamped, negatives, "{name}");
        let sum: f64 = image
            .texels
            .iter()
            .map(|t| f64::from(t.x) + f64::from(t.y) + f64::from(t.z))
            .sum();
        let got = sum / (3.0 * image.texels.len() as f64);
        assert!(
            (got - mean).abs() < 2e-6 * mean,
            "{name}: mean {got}, OpenEXR {mean}"
        );
        // The file on disk is the one built in.
        let from_disk = load_environment(&assets(&format!("{name}.exr"))).expect("from disk");
        assert_eq!(from_disk, loaded, "{name}");
    }
    // Studio's brightest value, as the README records it (3730, exactly a half float).
    let studio = ShippedEnvironment::Studio.load().expect("studio").image;
    let max = studio
        .texels
        .iter()
        .map(|t| t.max_element())
        .fold(0.0, f32::max);
    assert_eq!(max, 3730.0);
}

fn exr_bytes(width: usize, height: usize, texel: impl Fn(usize, usize) -> Vec3 + Sync) -> Vec<u8> {
    let channels = SpecificChannels::rgb(|exr::math::Vec2(x, y)| {
        let t = texel(x, y);
        (t.x, t.y, t.z)
    });
    let mut bytes = Vec::new();
    Image::from_channels((width, height), channels)
        .write()
        .to_buffered(Cursor::new(&mut bytes))
        .expect("writes");
    bytes
}

fn hdr_bytes(width: usize, height: usize, texel: impl Fn(usize, usize) -> Vec3) -> Vec<u8> {
    let pixels: Vec<image::Rgb<f32>> = (0..height)
        .flat_map(|y| (0..width).map(move |x| (x, y)))
        .map(|(x, y)| image::Rgb(texel(x, y).to_array()))
        .collect();
    let mut bytes = Vec::new();
    image::codecs::hdr::HdrEncoder::new(&mut bytes)
        .encode(&pixels, width, height)
        .expect("writes");
    bytes
}

/// Values RGBE (one exponent per texel) and f32 hold exactly: powers of two, the channels
/// within a factor of 4 of each other.
fn pattern(x: usize, y: usize) -> Vec3 {
    let s = 2f32.powi(x as i32 - 4 - y as i32);
    Vec3::new(s, s / 2.0, s / 4.0)
}

#[test]
fn small_hdr_and_exr_files_load_to_their_texels() {
    for (kind, bytes) in [
        ("hdr", hdr_bytes(16, 8, pattern)),
        ("exr", exr_bytes(16, 8, pattern)),
    ] {
        let path = PathBuf::from(format!("small.{kind}"));
        let loaded = environment_from_bytes(&bytes, &path).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!((loaded.image.width, loaded.image.height), (16, 8));
        for y in 0..8 {
            for x in 0..16 {
                assert_eq!(
                    loaded.image.texel(x, y),
                    pattern(x as usize, y as usize),
                    "{kind} {x} {y}"
                );
            }
        }
    }
}

/// The error for `bytes` named `name`: it names the file and contains `says`.
fn refused(bytes: &[u8], name: &str, says: &str) -> String {
    let error = environment_from_bytes(bytes, Path::new(name))
        .err()
        .unwrap_or_else(|| panic!("{name} was accepted"));
    let message = error.to_string();
    assert!(message.contains(name), "does not name the file: {message}");
    assert!(
        message.contains(says),
        "{name}: expected `{says}` in: {message}"
    );
    message
}

/// Overwrites the bytes after the header attribute `name` (its type and size skipped).
fn patch_attribute(bytes: &mut [u8], name: &str, kind: &str, value: &[u8]) {
    let key: Vec<u8> = [name.as_bytes(), b"\0", kind.as_bytes(), b"\0"].concat();
    let at = bytes
        .windows(key.len())
        .position(|w| w == key.as_slice())
        .expect("attribute")
        + key.len()
        + 4;
    bytes[at..at + value.len()].copy_from_slice(value);
}

#[test]
fn bad_files_are_refused_with_a_sentence_naming_them() {
    // Not 2:1.
    refused(
        &exr_bytes(8, 8, pattern),
        "square.exr",
        "width must be twice its height",
    );
    refused(
        &hdr_bytes(8, 8, pattern),
        "square.hdr",
        "width must be twice its height",
    );
    // NaN and infinite texels.
    let nan = exr_bytes(16, 8, |x, y| {
        if (x, y) == (3, 2) {
            Vec3::NAN
        } else {
            Vec3::ONE
        }
    });
    refused(&nan, "nan.exr", "texel (3, 2)");
    let inf = exr_bytes(
        16,
        8,
        |x, _| if x == 5 { Vec3::INFINITY } else { Vec3::ONE },
    );
    refused(&inf, "inf.exr", "finite");
    // DWA: the header is refused before any decoding, with how to convert.
    let mut dwab = exr_bytes(16, 8, pattern);
    patch_attribute(&mut dwab, "compression", "compression", &[9]);
    let message = refused(&dwab, "dwab.exr", "DWAB-compressed");
    assert!(
        message.contains("ZIP") && message.contains("OpenEXR"),
        "{message}"
    );
    let mut dwaa = exr_bytes(16, 8, pattern);
    patch_attribute(&mut dwaa, "compression", "compression", &[8]);
    refused(&dwaa, "dwaa.exr", "DWAA-compressed");
    // Too large, from the header alone: the data window says 8192×4096.
    let mut huge = exr_bytes(16, 8, pattern);
    let window: Vec<u8> = [0i32, 0, 8191, 4095]
        .iter()
        .flat_map(|v| v.to_le_bytes())
        .collect();
    patch_attribute(&mut huge, "dataWindow", "box2i", &window);
    refused(&huge, "huge.exr", "over the limit");
    let huge_hdr = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 4096 +X 8192\n".to_vec();
    refused(&huge_hdr, "huge.hdr", "over the limit");
    // Truncated.
    let hdr = hdr_bytes(16, 8, pattern);
    refused(&hdr[..hdr.len() - 20], "short.hdr", "cannot be decoded");
    let studio = ShippedEnvironment::Studio.bytes();
    for cut in [4, 40, 400, 4000, studio.len() / 2, studio.len() - 1] {
        refused(&studio[..cut], "cut.exr", "cut.exr");
    }
    // Not an environment file at all.
    refused(
        b"\x89PNG\r\n\x1a\n....",
        "picture.png",
        "neither a Radiance .hdr",
    );
    refused(b"", "empty.exr", "neither");
    // A missing file.
    let missing = load_environment(Path::new("/nonexistent/sky.exr")).expect_err("missing");
    assert!(matches!(missing, EnvironmentError::Read { .. }));
    assert!(
        missing.to_string().contains("/nonexistent/sky.exr"),
        "{missing}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    /// A small EXR and HDR with bytes flipped, inserted or cut: a value or an error, never a
    /// panic; what is accepted is a valid environment (2:1, finite, non-negative).
    #[test]
    fn damaged_files_never_panic(
        exr in any::<bool>(),
        edits in proptest::collection::vec((any::<prop::sample::Index>(), any::<u8>(), 0u8..3), 1..8),
    ) {
        let mut bytes = if exr { exr_bytes(16, 8, pattern) } else { hdr_bytes(16, 8, pattern) };
        for (at, byte, op) in edits {
            if bytes.is_empty() { break; }
            let i = at.index(bytes.len());
            match op {
                0 => bytes[i] = byte,
                1 => bytes.insert(i, byte),
                _ => bytes.truncate(i),
            }
        }
        if let Ok(loaded) = environment_from_bytes(&bytes, Path::new("fuzz")) {
            let image = loaded.image;
            prop_assert_eq!(image.width, 2 * image.height);
            prop_assert!(image.texels.iter().all(|t| t.is_finite() && t.min_element() >= 0.0));
        }
    }
}

/// A shipped file's texels as OpenEXR wrote them, negative values kept.
fn raw_texels(name: &str) -> shadelab::scene::EnvironmentImage {
    let image = exr::prelude::read_first_rgba_layer_from_file(
        assets(&format!("{name}.exr")),
        |size, _| (size.width(), vec![Vec3::ZERO; size.width() * size.height()]),
        |(w, t): &mut (usize, Vec<Vec3>), at, (r, g, b, _): (f32, f32, f32, f32)| {
            t[at.y() * *w + at.x()] = Vec3::new(r, g, b)
        },
    )
    .expect("reads");
    let (w, texels) = image.layer_data.channel_data.pixels;
    shadelab::scene::EnvironmentImage {
        width: w as u32,
        height: (texels.len() / w) as u32,
        texels,
    }
}

/// SH9's irradiance against the brute-force sum over every texel at the 26 normals, per
/// shipped environment: the table in docs/environments.md. Run with
/// `cargo test --release --test environment_files -- --ignored --nocapture sh9`.
#[test]
#[ignore]
fn sh9_error_per_shipped_environment() {
    use shadelab::shading::ibl::{Sh9, irradiance_brute_force, test_normals};
    let luminance = |e: Vec3| 0.2126 * e.x + 0.7152 * e.y + 0.0722 * e.z;
    println!("| environment | texels | worst | at normal | E exact there | mean | worst channel |");
    println!("|---|---|---|---|---|---|---|");
    for shipped in ShippedEnvironment::ALL {
        let clamped = shipped.load().expect("loads").image;
        for (which, image) in [
            ("negatives set to 0", clamped),
            ("as stored", raw_texels(shipped.name())),
        ] {
            let sh = Sh9::project(&image, 0.0);
            let (mut worst, mut at, mut exact_at, mut sum, mut channel) =
                (0f32, Vec3::ZERO, 0f32, 0f32, 0f32);
            for n in test_normals() {
                let (approx, exact) = (sh.irradiance(n), irradiance_brute_force(&image, 0.0, n));
                let error = (luminance(approx) - luminance(exact)).abs() / luminance(exact);
                sum += error;
                if error > worst {
                    (worst, at, exact_at) = (error, n, luminance(exact));
                }
                let per = ((approx - exact).abs() / exact.abs()).max_element();
                channel = channel.max(per);
            }
            println!(
                "| {} | {which} | {:.1} % | ({:.2}, {:.2}, {:.2}) | {:.3} | {:.1} % | {:.1} % |",
                shipped.name(),
                worst * 100.0,
                at.x,
                at.y,
                at.z,
                exact_at,
                sum / 26.0 * 100.0,
                channel * 100.0
            );
        }
    }
}

/// How the worst SH9 error depends on the metric and on where the 26 normals fall (the
/// environment turned by 22.5° and 45°; quarter turns map the 26 normals onto themselves): to compare with figures from other conventions.
#[test]
#[ignore]
fn sh9_error_by_metric_and_turn() {
    use shadelab::shading::ibl::{Sh9, irradiance_brute_force, test_normals};
    for shipped in ShippedEnvironment::ALL {
        let image = shipped.load().expect("loads").image;
        let mut line = format!("{:7}", shipped.name());
        for turn in [0.0, 22.5, 45.0] {
            let sh = Sh9::project(&image, turn);
            let (mut lum, mut mean, mut chan) = (0f32, 0f32, 0f32);
            for n in test_normals() {
                let (a, e) = (sh.irradiance(n), irradiance_brute_force(&image, turn, n));
                let l = |v: Vec3| 0.2126 * v.x + 0.7152 * v.y + 0.0722 * v.z;
                lum = lum.max((l(a) - l(e)).abs() / l(e));
                mean = mean.max((a.element_sum() - e.element_sum()).abs() / e.element_sum());
                chan = chan.max(((a - e).abs() / e).max_element());
            }
            line += &format!(
                " | {turn:3}°: lum {:5.1} % rgb-mean {:5.1} % channel {:5.1} %",
                lum * 100.0,
                mean * 100.0,
                chan * 100.0
            );
        }
        println!("{line}");
    }
}
