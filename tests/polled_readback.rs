//! The polled read-back (`PendingImage`, `PendingTexel`): what the window uses, because a
//! browser's GPU answers a mapping only between frames. Started without waiting, as in a page,
//! and polled until it arrives, it gives the blocking read's pixels; started as the window
//! starts it natively, it is there at the first poll.

mod common;

use shadelab::render::{Msaa, PendingImage, PendingTexel, RenderTarget, read_texel};
use shadelab::scene::Scene;
use shadelab::shading::ShadingModel;

const W: u32 = 96;
const H: u32 = 64;
/// Non-blocking polls before a test gives up on an answer (1 ms apart).
const MAX_POLLS: u32 = 20_000;

/// The thesis scene drawn into a target of its own, and its pixels read the blocking way.
fn drawn() -> (RenderTarget, image::RgbaImage) {
    let gpu = common::gpu();
    let mut renderer = common::renderer();
    let scene = Scene::default();
    // Drawn and read as the other GPU tests do (specialised pipelines waited for).
    let image = common::render(&mut renderer, &scene, ShadingModel::Phong, W, H);
    let target = RenderTarget::new(&gpu.device, W, H, Msaa::Off).expect("render target");
    renderer
        .render(&scene, ShadingModel::Phong, &target)
        .expect("render");
    (target, image)
}

/// Polls `poll` without waiting until it answers; how many polls found it on its way.
fn until_answered<T>(mut poll: impl FnMut() -> Option<T>) -> (T, u32) {
    for waited in 0..MAX_POLLS {
        if let Some(answer) = poll() {
            return (answer, waited);
        }
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
    panic!("the read-back did not arrive in {MAX_POLLS} polls");
}

#[test]
fn a_polled_image_has_the_blocking_reads_pixels() {
    let gpu = common::gpu();
    let (target, _) = drawn();
    let blocking = target
        .read_rgba(&gpu.device, &gpu.queue)
        .expect("blocking read");
    // The page's way: nothing waits; later polls find it.
    let mut read = PendingImage::start_unsettled(&gpu.device, &gpu.queue, &target.color, W, H);
    let (polled, waited) = until_answered(|| read.poll(&gpu.device));
    let polled = polled.expect("polled read");
    eprintln!("the unsettled read arrived after {waited} empty polls");
    assert_eq!(polled.dimensions(), (W, H));
    assert!(
        polled == blocking,
        "the polled image differs from the blocking read's"
    );
    // Taken once: a second poll says so instead of reading an unmapped buffer.
    assert!(matches!(read.poll(&gpu.device), Some(Err(_))));

    // The window's way natively: the platform waited, so it is there at the first poll.
    let mut read = PendingImage::of_target(&gpu.device, &gpu.queue, &target);
    let settled = read
        .poll(&gpu.device)
        .expect("natively the read arrives within the call")
        .expect("settled read");
    assert!(
        settled == blocking,
        "the settled image differs from the blocking read's"
    );
}

#[test]
fn a_polled_texel_is_the_blocking_texel_and_the_cpu_references() {
    let gpu = common::gpu();
    let (target, image) = drawn();
    let scene = Scene::default();
    // The cube's middle: the brightest pixel of the view's middle row, lit.
    let y = H / 2;
    let x = (0..W)
        .max_by_key(|&x| {
            image.get_pixel(x, y).0[..3]
                .iter()
                .map(|&c| u32::from(c))
                .sum::<u32>()
        })
        .expect("a row");
    let mut read = PendingTexel::start_unsettled(&gpu.device, &gpu.queue, &target.color, x, y);
    let (polled, _) = until_answered(|| read.poll(&gpu.device));
    let polled = polled.expect("polled texel");
    let blocking = read_texel(&gpu.device, &gpu.queue, &target.color, x, y).expect("texel");
    assert_eq!(polled, blocking, "pixel ({x}, {y})");
    assert_eq!(
        polled,
        image.get_pixel(x, y).0,
        "pixel ({x}, {y}) of the image"
    );
    // The inspector's CPU reference at that pixel (its test allows the same 2 levels).
    let inspection =
        shadelab::shading::inspect::inspect(&scene, ShadingModel::Phong, W, H, x, y, 0)
            .expect("the cube at the brightest pixel");
    let cpu = inspection.expected * 255.0;
    for c in 0..3 {
        let d = (f32::from(polled[c]) - cpu[c].round()).abs();
        assert!(d <= 2.0, "channel {c}: GPU {} vs CPU {}", polled[c], cpu[c]);
    }
    // The window's way natively: there at the first poll.
    let mut read = PendingTexel::start(&gpu.device, &gpu.queue, &target.color, x, y);
    let settled = read.poll(&gpu.device).expect("arrived within the call");
    assert_eq!(settled.expect("settled texel"), blocking);
}
