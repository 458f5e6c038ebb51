//! A GPU error scope's answer in a browser. WebGPU answers through a promise, which is never
//! ready within the call (blocking on it would panic: the page's one thread cannot wait), so
//! an answer not ready at once is logged when it comes instead of returned. WebGL2's (wgpu's
//! own validation) is ready at once and returned as natively.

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
