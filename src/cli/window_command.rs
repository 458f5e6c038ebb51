//! No command: the explorer window. The window's flags become the app's own options here, and
//! a bad one is a usage error before any window opens.

use std::path::PathBuf;

use super::{UsageError, WindowArgs};
use crate::app::{self, AppOptions, WindowOptions};

pub fn run(args: &WindowArgs) -> anyhow::Result<()> {
    app::run(window_options(args)?)?;
    // The window has said why on stderr; the exit code says it too, for a script or CI.
    if app::screenshot_failed() {
        anyhow::bail!("the --screenshot-after screenshot was not saved");
    }
    Ok(())
}

fn window_options(args: &WindowArgs) -> Result<WindowOptions, UsageError> {
    let mut app = AppOptions::default();
    if let Some(path) = &args.scene {
        app.open_scene_file(path)
            .map_err(|e| UsageError(e.to_string()))?;
    }
    let screenshot_after = match args.screenshot_after.as_slice() {
        [] => None,
        [n, file] => {
            let frames = n.parse::<u64>().map_err(|_| {
                UsageError(format!(
                    "bad --screenshot-after '{n}': expected a frame count"
                ))
            })?;
            let path = PathBuf::from(file);
            let is_png = path
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("png"));
            if !is_png {
                return Err(UsageError(format!(
                    "bad --screenshot-after FILE '{file}': screenshots are saved as PNG, so the \
                     file name must end in .png"
                )));
            }
            // Before the window opens: a bad path must not cost a whole session.
            super::check_destination(&path, "--screenshot-after FILE")?;
            Some((frames, path))
        }
        // clap asks for exactly two values; this only guards a change there.
        _ => return Err(UsageError("--screenshot-after takes N FILE".into())),
    };
    let shaders = app::shader_set(args.shader_dir.clone())
        .map_err(|e| UsageError(format!("bad --shader-dir: {e}")))?;
    Ok(WindowOptions {
        vsync: !args.no_vsync,
        app: AppOptions {
            reset: args.reset,
            screenshot_after,
            data_dir: app::autosave::default_dir(),
            shaders,
            file_dialogs: app::file_dialog::DialogKind::from_env(),
            gpu_memory: args.gpu.gpu_memory,
            ..app
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_window_flags_become_the_apps_options() {
        let args = WindowArgs {
            no_vsync: true,
            reset: true,
            screenshot_after: vec!["30".into(), "shot.png".into()],
            ..WindowArgs::default()
        };
        let options = window_options(&args).expect("good flags");
        assert!(!options.vsync);
        assert!(options.app.reset);
        assert_eq!(
            options.app.screenshot_after,
            Some((30, PathBuf::from("shot.png")))
        );
        assert!(options.app.scene.is_none());
    }

    #[test]
    fn a_scene_flag_names_its_file_so_the_window_opens_it_as_that_file() {
        let file = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/shadows.ron");
        let args = WindowArgs {
            scene: Some(file.clone()),
            ..WindowArgs::default()
        };
        let options = window_options(&args).expect("a good scene");
        let expected = crate::scene::load_scene_file(&file).expect("the example reads");
        assert_eq!(options.app.scene, Some(expected));
        let (path, _) = options.app.scene_file.expect("the file is named");
        assert_eq!(path, file);
    }

    #[test]
    fn bad_flags_are_usage_errors_naming_the_value() {
        let frames = WindowArgs {
            screenshot_after: vec!["soon".into(), "shot.png".into()],
            ..WindowArgs::default()
        };
        let err = window_options(&frames).expect_err("not a number");
        assert!(err.0.contains("--screenshot-after 'soon'"), "{err}");
        let dir = WindowArgs {
            shader_dir: Some(PathBuf::from("/no/such/shaders")),
            ..WindowArgs::default()
        };
        let err = window_options(&dir).expect_err("no common.wgsl");
        assert!(
            err.0.starts_with("bad --shader-dir: /no/such/shaders"),
            "{err}"
        );
        let scene = WindowArgs {
            scene: Some(PathBuf::from("/no/such/scene.ron")),
            ..WindowArgs::default()
        };
        let err = window_options(&scene).expect_err("no scene file");
        assert!(err.0.contains("scene.ron"), "{err}");
    }

    #[test]
    fn a_screenshot_path_is_checked_before_the_window_opens() {
        let shot = |file: &str| WindowArgs {
            screenshot_after: vec!["3".into(), file.into()],
            ..WindowArgs::default()
        };
        let err = window_options(&shot("/nonexistent/ss.png")).expect_err("no such folder");
        assert!(
            err.0.contains("folder /nonexistent does not exist"),
            "{err}"
        );
        let err = window_options(&shot("out.jpg")).expect_err("not a PNG name");
        assert!(
            err.0.contains("'out.jpg'") && err.0.contains(".png"),
            "{err}"
        );
        let dir = std::env::temp_dir().join(format!("shadelab-shot-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("folder.png")).expect("dir");
        let folder = dir.join("folder.png");
        let err = window_options(&shot(folder.to_str().expect("utf-8"))).expect_err("a folder");
        assert!(err.0.contains("it is a directory"), "{err}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
