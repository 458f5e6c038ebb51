//! The pixel inspector as a new user meets it (issue 14, items 4 and 5): turning it on leaves
//! the view where it was, and with several lights it says which light adds what, with every
//! equation's numbers, and how the GPU's 8-bit pixel compares with the exact value. In a
//! shadow (issue 23, item 2): a floor pixel in the cube's shadow on shadows.ron says "in
//! shadow" for the blocking light, and every term of every light is a product with V (and AO
//! where it applies) among its factors, whose shown numbers multiply to the shown result.

mod common;

use std::path::Path;

use common::explorer::{click_at, explorer, explorer_with};
use egui_kittest::kittest::{NodeT, Queryable};
use glam::Vec3;
use shadelab::app::AppOptions;
use shadelab::app::open_windows::WindowId;
use shadelab::scene::{Light, load_scene_file};
use shadelab::shading::inspect::inspect;

/// A point on the thesis cube's lit front face: the default camera sees the cube left of and
/// below the view's centre.
fn on_the_cube(view: egui::Rect) -> egui::Pos2 {
    view.min + egui::vec2(view.width() * 0.35, view.height() * 0.6)
}

#[test]
fn turning_inspect_on_leaves_the_view_where_it_was() {
    let mut harness = explorer();
    let before = harness.state().viewport_rect();
    harness.get_by_label("inspect").click();
    harness.run_steps(3);
    assert!(harness.state().state.windows.is_open(WindowId::Inspector));
    assert_eq!(
        harness.state().viewport_rect(),
        before,
        "the inspector moved the view"
    );
    // The first click lands where the cube was drawn before "inspect" was on.
    harness.render().expect("render the viewport once");
    click_at(&mut harness, on_the_cube(before));
    let status = harness.state().status().unwrap_or_default().to_owned();
    let rect = harness.state().viewport_rect();
    let report = harness
        .state()
        .pixel_report()
        .unwrap_or_else(|| panic!("the click inspected no pixel: {status}, view {rect:?}"));
    assert_eq!(report.inspection.object, 0);
}

#[test]
fn with_two_lights_each_lights_share_is_named_and_filled_in() {
    let mut harness = explorer();
    harness.state_mut().state.scene.lights.push(Light {
        position: Vec3::new(-2.0, 1.5, 2.0),
        ..Light::default()
    });
    harness.get_by_label("inspect").click();
    harness.run_steps(2);
    harness.render().expect("render the viewport once");
    let at = on_the_cube(harness.state().viewport_rect());
    click_at(&mut harness, at);
    harness.run_steps(2);
    let report = harness.state().pixel_report().expect("a report");
    let lit = &report.inspection.evaluated.sites[0].lights;
    assert_eq!(lit.len(), 2);
    // Each light has its own section, named by its number and kind, with its own N·L.
    for c in lit {
        let header = format!("light {} · point: N·L {:+.3}", c.light + 1, c.n_dot_l);
        harness.get_by_label_contains(&header);
        // Its ambient equation has the numbers in, not just the symbols.
        let ambient = format!(
            "f · Ka · La\n= {:.4} · ({:.3}",
            c.factor, report.scene.objects[0].material.ambient.x
        );
        assert!(
            harness.query_all_by_label_contains(&ambient).count() >= 2,
            "no filled-in ambient for light {}",
            c.light + 1
        );
    }
    // The sum over lights shows its parts.
    let a = lit[0].terms.ambient;
    harness.get_by_label_contains(&format!("({:.3}, {:.3}, {:.3})\n+ (", a.x, a.y, a.z));
    // The GPU's value minus the exact one, not minus the exact one rounded.
    let gpu = report.gpu.expect("the GPU pixel was read");
    let cpu = report.inspection.expected * 255.0;
    let d = Vec3::new(f32::from(gpu[0]), f32::from(gpu[1]), f32::from(gpu[2])) - cpu;
    harness.get_by_label(&format!("({:+.3}, {:+.3}, {:+.3})", d.x, d.y, d.z));
    harness.get_by_label_contains("8-bit rounding step");
}

#[test]
fn the_inspector_window_moves_away_from_the_pixel_it_explains() {
    let mut harness = explorer();
    harness.get_by_label("inspect").click();
    harness.run_steps(3);
    harness.render().expect("render the viewport once");
    let view = harness.state().viewport_rect();
    // The cube is left of the view's centre: the window stays on the right.
    let cube = on_the_cube(view);
    click_at(&mut harness, cube);
    harness.run_steps(3);
    assert!(
        harness.state().pixel_report().is_some(),
        "nothing inspected"
    );
    let window = harness.get_by_label("Pixel inspector").rect();
    assert!(
        !window.contains(cube),
        "the window {window:?} covers {cube:?}"
    );
    // The cube moved right of the centre and down, below the window, and clicked there: the
    // window moves to the left half (a click on the background inspects nothing and leaves
    // the window where it is).
    let window_before = window;
    let moved = &mut harness.state_mut().state.scene.objects[0]
        .transform
        .translation;
    moved.x += 1.5;
    moved.y -= 1.4;
    harness.run_steps(2);
    let right = {
        let scene = &harness.state().state.scene;
        let centre = scene.objects[0].transform.translation;
        let ndc = scene
            .camera
            .view_projection(view.width() / view.height())
            .project_point3(centre);
        view.min
            + egui::vec2(
                (ndc.x + 1.0) * 0.5 * view.width(),
                (1.0 - ndc.y) * 0.5 * view.height(),
            )
    };
    assert!(
        right.x > view.center().x,
        "the cube is still left of the centre"
    );
    assert!(
        !window_before.contains(right),
        "the window {window_before:?} covers the cube at {right:?}: it cannot be clicked"
    );
    click_at(&mut harness, right);
    harness.run_steps(3);
    assert_eq!(
        harness.state().pixel_report().map(|r| r.inspection.object),
        Some(0),
        "the click missed the cube"
    );
    let window = harness.get_by_label("Pixel inspector").rect();
    assert!(
        !window.contains(right),
        "the window {window:?} covers {right:?}"
    );
    assert!(
        window.left() < view.center().x,
        "{window:?} did not move left"
    );
}

/// A floor pixel of the view where a light that faces the floor is blocked (V = 0), found by
/// inspecting a grid of pixels over the view's lower half, and that light's index.
fn shadowed_floor_pixel(scene: &shadelab::scene::Scene, [w, h]: [u32; 2]) -> ([u32; 2], usize) {
    for y in (h / 2..h).step_by((h / 24).max(1) as usize) {
        for x in (0..w).step_by((w / 32).max(1) as usize) {
            let Some(i) = inspect(scene, scene.settings.model, w, h, x, y, 0) else {
                continue;
            };
            let site = &i.evaluated.sites[0];
            let blocked = site.lights.iter().find(|c| {
                c.n_dot_l > 0.1 && c.visibility == 0.0 && scene.lights[c.light].casts_shadows
            });
            if i.object == 0
                && let Some(c) = blocked
            {
                return ([x, y], c.light);
            }
        }
    }
    panic!("no floor pixel in shadow in a {w}×{h} view");
}

/// A node's text: a Role::Label node holds it as its value.
fn text(node: &egui_kittest::Node<'_>) -> String {
    let node = node.accesskit_node();
    node.value().or_else(|| node.label()).unwrap_or_default()
}

/// Numbers as shown ("0.3681", "(0.550, 0.550, 0.550)"), each with the half-step its rounding
/// may hide: [low, high] per channel.
fn shown_interval(shown: &str) -> [(f64, f64); 3] {
    let shown = shown.trim();
    let parts: Vec<&str> = shown
        .trim_start_matches('(')
        .trim_end_matches(')')
        .split(", ")
        .collect();
    let channel = |s: &str| {
        let x: f64 = s
            .trim()
            .parse()
            .unwrap_or_else(|_| panic!("not a number: {s:?}"));
        let decimals = s.split('.').nth(1).map_or(0, str::len) as i32;
        let half = 0.5 * 10f64.powi(-decimals);
        (x - half, x + half)
    };
    match parts.as_slice() {
        [one] => [channel(one); 3],
        [r, g, b] => [channel(r), channel(g), channel(b)],
        _ => panic!("neither a number nor a colour: {shown:?}"),
    }
}

/// The interval product of shown factors, per channel.
fn product_interval(factors: &[[(f64, f64); 3]]) -> [(f64, f64); 3] {
    let mut out = [(1.0, 1.0); 3];
    for f in factors {
        for k in 0..3 {
            let (a, b) = out[k];
            let (c, d) = f[k];
            let corners = [a * c, a * d, b * c, b * d];
            out[k] = (
                corners.iter().copied().fold(f64::INFINITY, f64::min),
                corners.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            );
        }
    }
    out
}

/// A shown product "symbols\n= numbers\n= result" (the numbers may go on in lines starting
/// "  · "): its symbols, and whether the numbers, multiplied, can give the result (their
/// rounding intervals overlap).
fn check_product(text: &str) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let [symbols, numbers @ .., result] = lines.as_slice() else {
        panic!("not a product: {text:?}");
    };
    assert!(
        numbers.first().is_some_and(|l| l.starts_with("= "))
            && numbers[1..].iter().all(|l| l.starts_with("  · ")),
        "not a product of one site: {text:?}"
    );
    let numbers = numbers.join("").replace("  · ", " · ");
    let factors: Vec<_> = numbers
        .trim_start_matches("= ")
        .split(" · ")
        .map(shown_interval)
        .collect();
    let product = product_interval(&factors);
    let result = shown_interval(result.trim_start_matches("= "));
    for k in 0..3 {
        let (lo, hi) = product[k];
        let (rlo, rhi) = result[k];
        assert!(
            lo <= rhi + 1e-9 && rlo <= hi + 1e-9,
            "channel {k}: the shown factors multiply to {lo}..{hi}, the shown result is \
             {rlo}..{rhi}:\n{text}"
        );
    }
    (*symbols).to_owned()
}

#[test]
fn in_a_shadow_every_lights_products_include_v_and_multiply_to_their_results() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/shadows.ron");
    let scene = load_scene_file(&path).expect("shadows.ron loads");
    let mut harness = explorer_with(AppOptions {
        reset: true,
        scene: Some(scene),
        ..AppOptions::default()
    });
    harness.get_by_label("inspect").click();
    harness.run_steps(3);
    harness.render().expect("render the viewport once");
    let view = harness.state().viewport_rect();
    let (pixel, blocked) = shadowed_floor_pixel(
        &harness.state().state.scene,
        harness.state().viewport_pixels(),
    );
    let ppp = harness.ctx.pixels_per_point();
    let at = view.min + egui::vec2(pixel[0] as f32 + 0.5, pixel[1] as f32 + 0.5) / ppp;
    click_at(&mut harness, at);
    harness.run_steps(3);
    let report = harness
        .state()
        .pixel_report()
        .expect("the click inspected a pixel");
    assert_eq!(
        report.inspection.pixel, pixel,
        "the click inspected another pixel"
    );
    let lights = report.inspection.evaluated.sites[0].lights.clone();
    let kinds: Vec<&str> = report.scene.lights.iter().map(|l| l.kind.label()).collect();

    // The blocked light's header says so; the others' do not.
    for c in &lights {
        let header = format!(
            "light {} · {}: N·L {:+.3}",
            c.light + 1,
            kinds[c.light],
            c.n_dot_l
        );
        let shown = text(&harness.get_by_label_contains(&header));
        let says = shown.contains(", in shadow") || shown.contains("partly in shadow");
        assert_eq!(says, c.visibility < 1.0 && c.n_dot_l > 0.0, "{shown}");
        if c.light == blocked {
            assert!(shown.contains(", in shadow,"), "{shown}");
        }
    }

    // Every diffuse and specular shown has V as a factor, and its numbers multiply to its
    // result, the blocked light's 0 included.
    let products: Vec<String> = harness
        .query_all_by_label_contains("\n= ")
        .map(|n| text(&n))
        .filter(|l| l.starts_with("f · "))
        .collect();
    let lit = lights.iter().filter(|c| c.n_dot_l > 0.0).count();
    let with_v: Vec<&String> = products
        .iter()
        .filter(|p| p.starts_with("f · V · "))
        .collect();
    assert_eq!(
        with_v.len(),
        2 * lit,
        "diffuse and specular per facing light: {products:#?}"
    );
    for p in &products {
        check_product(p);
    }
    // AO is on in shadows.ron, for the ambient term: each light's ambient has the factor.
    let ambient = products
        .iter()
        .filter(|p| p.starts_with("f · Ka · La · AO\n"))
        .count();
    assert_eq!(ambient, lights.len(), "{products:#?}");
    // The blocked light's diffuse is shown as 0 with V = 0 among its numbers.
    let zero = format!("= {}", "(0.000, 0.000, 0.000)");
    assert!(
        with_v
            .iter()
            .any(|p| p.contains(" · 0.0000 · ") && p.ends_with(&zero)),
        "{with_v:#?}"
    );
    // The structured terms say the same: V is a factor of the blocked light's diffuse.
    let site_products = &report.inspection.products[0];
    let k = lights
        .iter()
        .position(|c| c.light == blocked)
        .expect("the blocked light is lit here");
    let diffuse = &site_products[k].diffuse;
    assert!(diffuse.factors.iter().any(|f| f.symbol == "V"));
    assert_eq!(diffuse.result, Vec3::ZERO);

    // The whole equation's products have V too.
    let equation = &report.inspection.equation;
    assert!(equation.contains("diffuse  = f · V · "), "{equation}");
    assert!(
        equation.contains("specular = f · V · lobe · Ls"),
        "{equation}"
    );
}

/// Where world point `p` is drawn in `view` (the scene's camera).
fn drawn_at(
    harness: &egui_kittest::Harness<'_, shadelab::app::ShadelabApp>,
    view: egui::Rect,
    p: Vec3,
) -> egui::Pos2 {
    let scene = &harness.state().state.scene;
    let ndc = scene
        .camera
        .view_projection(view.width() / view.height())
        .project_point3(p);
    view.min
        + egui::vec2(
            (ndc.x + 1.0) * 0.5 * view.width(),
            (1.0 - ndc.y) * 0.5 * view.height(),
        )
}

#[test]
fn an_environment_examples_pixel_shows_the_environments_numbers() {
    // Issue 24 §6: File › Examples › environment-spheres (studio), a click on the satin
    // sphere: SH9 beside the exact irradiance, the split sum's parts and the Monte Carlo value.
    let mut harness = explorer();
    harness.get_by_label("File").click();
    harness.run_steps(2);
    harness.get_by_label("Examples").click();
    harness.run_steps(2);
    harness.get_by_label("environment-spheres.ron").click();
    harness.run_steps(3);
    harness.get_by_label("inspect").click();
    harness.run_steps(3);
    harness.render().expect("render the viewport once");
    let view = harness.state().viewport_rect();
    let satin = harness.state().state.scene.objects[2].transform.translation;
    let at = drawn_at(&harness, view, satin + Vec3::new(0.2, 0.3, 0.0));
    click_at(&mut harness, at);
    harness.run_steps(3);
    let report = harness
        .state()
        .pixel_report()
        .expect("the click inspected a pixel");
    assert_eq!(
        report.inspection.object, 2,
        "the click missed the satin sphere"
    );
    let numbers = match &report.environment {
        Some(Ok(numbers)) => numbers.clone(),
        other => panic!("no environment numbers: {other:?}"),
    };
    let site = numbers.sites[0];
    let kd = report.scene.objects[2].material.diffuse;
    let rgb = |v: Vec3| format!("({:.3}, {:.3}, {:.3})", v.x, v.y, v.z);
    for (name, value) in [
        ("E(N), SH9", rgb(site.sh9_irradiance)),
        ("E(N), exact", rgb(site.exact_irradiance)),
        ("env diffuse Kd·E/π", rgb(site.diffuse)),
        ("env specular (split sum)", rgb(site.specular)),
    ] {
        harness.get_by_label(name);
        harness.get_by_label(&value);
    }
    for name in [
        "SH9 vs exact",
        "prefiltered mip",
        "dominant direction D",
        "prefiltered(D, α)",
        "DFG A, B at (N·V, α)",
        "F0·A + B",
        "Monte Carlo specular",
        "split sum − Monte Carlo",
    ] {
        harness.get_by_label(name);
    }
    // The section scrolled into sight; SHADELAB_SHOT_DIR=DIR saves the window showing it.
    harness
        .get_by_label("environment light at this pixel")
        .scroll_to_me();
    harness.run_steps(3);
    if let Some(dir) = std::env::var_os("SHADELAB_SHOT_DIR") {
        let image = harness.render().expect("render");
        image
            .save(Path::new(&dir).join("inspector-environment.png"))
            .expect("save the screenshot");
    }
    // Studio's lights ring in SH9: the two irradiances differ, and both are on show.
    assert!(
        (site.sh9_irradiance - site.exact_irradiance)
            .abs()
            .max_element()
            > 1e-3,
        "{site:?}"
    );
    // The Monte Carlo diffuse of a Lambertian-like term agrees with Kd·E/π (exact E) within
    // its noise and the estimate's 1 %: the numbers come from one environment.
    let mc = site.monte_carlo;
    let exact_diffuse = site.exact_irradiance * kd / std::f32::consts::PI;
    assert!(
        ((mc.diffuse - exact_diffuse).abs() - (4.0 * mc.diffuse_sigma + 0.01 * exact_diffuse))
            .max_element()
            <= 0.0,
        "MC diffuse {} ± {}, Kd·E/π {exact_diffuse}",
        mc.diffuse,
        mc.diffuse_sigma
    );
}
