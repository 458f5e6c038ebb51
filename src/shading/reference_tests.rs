//! `ReferenceRenderer`'s own tests: the browser's slices trace the threads' image.

use super::*;

/// The browser's path (no worker threads) traces the image the threads do, pixel for
/// pixel, and reports it all done.
#[test]
fn tracing_on_the_callers_thread_gives_the_threads_image() {
    let scene = Scene::default();
    let reference = ReferenceRenderer::new(&scene, 40, 30);
    let never = AtomicBool::new(false);
    let options = TraceOptions::default();
    let last = std::sync::Mutex::new(0.0_f32);
    let record = |f: f32| *last.lock().expect("progress") = f;
    let model = ShadingModel::Phong;
    let inline = reference
        .render_image_on(model, options, &record, &never, 0)
        .map(|(i, _)| i);
    assert_eq!(*last.lock().expect("progress"), 1.0);
    let threaded = reference
        .render_image_on(model, options, &|_| {}, &never, 3)
        .map(|(i, _)| i);
    let (inline, threaded) = (inline.expect("inline"), threaded.expect("threaded"));
    assert_eq!(inline.as_raw(), threaded.as_raw());
    // In slices of 7 pixels: the same image, no slice over its budget.
    let mut trace = reference.partial_trace();
    let mut slices = 0;
    loop {
        let mut budget = Budget::new(crate::platform::runner::Limit::Units(7));
        let complete = reference.trace_part(model, options, &mut trace, &mut budget);
        assert!(
            budget.spent() <= 7,
            "{} pixels in one slice",
            budget.spent()
        );
        slices += 1;
        if complete {
            break;
        }
    }
    assert_eq!(slices, (40 * 30_u32).div_ceil(7));
    assert_eq!(trace.progress(), 1.0);
    assert_eq!(trace.into_image().as_raw(), threaded.as_raw());
    // Not an empty picture: the cube covers about 8 % of it.
    let background = *inline.get_pixel(0, 0);
    let cube = inline.pixels().filter(|&&p| p != background).count();
    assert!(cube > 40 * 30 / 20, "{cube} pixels of the cube");
}
