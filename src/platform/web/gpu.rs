//! GPU answers in a browser. WebGPU answers through a promise, which is never ready within the
//! call (blocking on it would panic: the page's one thread cannot wait): an error scope's
//! answer not ready at once is logged when it comes instead of returned (WebGL2's, wgpu's own
//! validation, is ready at once and returned as natively), and a read-back's mapping is polled
//! from later frames (`settle` does not wait).

use std::future::Future;
use std::task::{Context, Poll, Waker};

/// What a GPU callback sent on `receiver`, if it has: WebGL2's mapping is done by the poll,
/// WebGPU's comes later, and the page's thread cannot wait for it (blocking panics here).
pub fn answer<T>(receiver: &std::sync::mpsc::Receiver<T>) -> Result<T, String> {
    receiver.try_recv().map_err(|_| {
        "the browser's WebGPU answers a read-back later, and this one does not wait for it yet \
         (WebGL2 answers at once)"
            .to_owned()
    })
}

/// The validation error that `scope` caught, if its answer is ready now; a later one goes to
/// the log (the browser's console).
pub fn scope_error(scope: wgpu::ErrorScopeGuard) -> Option<wgpu::Error> {
    let mut answer = Box::pin(scope.pop());
    match answer
        .as_mut()
        .poll(&mut Context::from_waker(Waker::noop()))
    {
        Poll::Ready(error) => error,
        Poll::Pending => {
            wasm_bindgen_futures::spawn_local(async move {
                if let Some(error) = answer.await {
                    log::error!("GPU validation error (reported after the call): {error}");
                }
            });
            None
        }
    }
}

/// Gives a GPU answer just asked for (a read-back's mapping) its chance without waiting: the
/// page's one thread cannot wait, so WebGPU's comes between frames by itself and WebGL2's with
/// a later poll; the caller polls from later frames. `arrived` is not needed here.
pub fn settle(device: &wgpu::Device, _arrived: &dyn Fn() -> bool) -> Result<(), wgpu::PollError> {
    // A failed non-blocking poll only means nothing new has arrived.
    let _ = device.poll(wgpu::PollType::Poll);
    Ok(())
}

/// Does not wait for submission `index` (the page's thread cannot; WebGL2's wait has a zero
/// timeout in Chromium and would report a timeout): the work goes on between frames.
pub fn wait_for_submission(
    device: &wgpu::Device,
    _index: wgpu::SubmissionIndex,
) -> Result<(), wgpu::PollError> {
    // A failed non-blocking poll only means nothing new has finished.
    let _ = device.poll(wgpu::PollType::Poll);
    Ok(())
}
