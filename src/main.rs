#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    shadelab::cli::main()
}

// In a browser the page runs `main` once it has loaded the wasm: it starts the explorer.
#[cfg(target_arch = "wasm32")]
fn main() {
    shadelab::web::start();
}
