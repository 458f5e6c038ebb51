//! Handing bytes to the user as a download: a browser page cannot write files, so Save,
//! Save image and the measurements' export offer the file through the browser's downloads
//! (an object URL on a Blob, clicked through an anchor with a `download` name).

use wasm_bindgen::JsCast as _;

/// How long the object URL stays valid after the click: the browser has started reading it
/// by then; revoking frees the Blob's memory (one per save, so none are kept).
const REVOKE_AFTER_MS: i32 = 60_000;

/// Offers `bytes` as a file named `file_name` of type `mime` (e.g. "image/png").
pub fn offer(file_name: &str, mime: &str, bytes: &[u8]) -> Result<(), String> {
    let window = web_sys::window().ok_or("the page has no window")?;
    let document = window.document().ok_or("the page has no document")?;
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)
        .map_err(|e| format!("the browser refused the file's data: {e:?}"))?;
    let url = web_sys::Url::create_object_url_with_blob(&blob)
        .map_err(|e| format!("the browser gave no URL for the file: {e:?}"))?;
    let anchor: web_sys::HtmlAnchorElement = document
        .create_element("a")
        .map_err(|e| format!("cannot make a download link: {e:?}"))?
        .dyn_into()
        .map_err(|_| "the page made no link element".to_owned())?;
    anchor.set_href(&url);
    anchor.set_download(file_name);
    anchor.click();
    let revoke = wasm_bindgen::closure::Closure::once_into_js(move || {
        let _ = web_sys::Url::revoke_object_url(&url);
    });
    window
        .set_timeout_with_callback_and_timeout_and_arguments_0(
            revoke.unchecked_ref(),
            REVOKE_AFTER_MS,
        )
        .map_err(|e| format!("cannot schedule the download's clean-up: {e:?}"))?;
    Ok(())
}
