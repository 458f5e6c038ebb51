use glam::{Vec2, Vec3};

use super::*;

fn close(a: Vec3, b: Vec3, what: &str) {
    assert!(
        (a - b).abs().max_element() < 1e-5,
        "{what}: {a} against {b}"
    );
}

#[test]
fn each_axis_falls_on_its_face_at_the_centre() {
    let axes = [Vec3::X, -Vec3::X, Vec3::Y, -Vec3::Y, Vec3::Z, -Vec3::Z];
    for (face, axis) in axes.into_iter().enumerate() {
        assert_eq!(cube_face_uv(axis * 3.0), (face, Vec2::splat(0.5)), "{axis}");
    }
}

#[test]
fn off_axis_directions_follow_the_cube_map_table() {
    // Worked by hand from the table (s/|m|, t/|m|) → ((s/|m| + 1)/2, (t/|m| + 1)/2).
    let cases = [
        // +X: s = −z = 0.25, t = −y = −0.5.
        (Vec3::new(1.0, 0.5, -0.25), 0, Vec2::new(0.625, 0.25)),
        // −X, m = 2: s = z = 1 → ½, t = −y = −1 → −½.
        (Vec3::new(-2.0, 1.0, 1.0), 1, Vec2::new(0.75, 0.25)),
        // +Y: s = x = 0.5, t = z = −0.5 (towards −Z is the face's top).
        (Vec3::new(0.5, 1.0, -0.5), 2, Vec2::new(0.75, 0.25)),
        // −Y: s = x = 0.5, t = −z = −0.5 (towards +Z is the face's top).
        (Vec3::new(0.5, -1.0, 0.5), 3, Vec2::new(0.75, 0.25)),
        // +Z: s = x = −0.5, t = −y = −0.5.
        (Vec3::new(-0.5, 0.5, 1.0), 4, Vec2::new(0.25, 0.25)),
        // −Z: s = −x = 0.5, t = −y = 0.5.
        (Vec3::new(-0.5, -0.5, -1.0), 5, Vec2::new(0.75, 0.75)),
        // An edge between +X and +Z goes to +Z, at its right edge (u = 1).
        (Vec3::new(1.0, 0.0, 1.0), 4, Vec2::new(1.0, 0.5)),
        // A corner (+X, +Y, +Z) to +Z, its top right.
        (Vec3::new(1.0, 1.0, 1.0), 4, Vec2::new(1.0, 0.0)),
        // An edge between +Y and −X goes to +Y, at its left (u = 0).
        (Vec3::new(-1.0, 1.0, 0.0), 2, Vec2::new(0.0, 0.5)),
    ];
    for (d, face, uv) in cases {
        let (f, got) = cube_face_uv(d);
        assert_eq!(f, face, "{d}");
        assert!(
            (got - uv).abs().max_element() < 1e-6,
            "{d}: {got} against {uv}"
        );
        // And back: the face's direction at that (u, v) is d's.
        let back = cube_face_direction(face, got).normalize();
        close(back, d.normalize(), "the inverse");
    }
}

/// A cube whose texel (x, y) of face f at mip m holds (x, y, 10·f + 100·m): bilinear within a
/// face is exact on it.
fn numbered(side: u32, mips: u32) -> CubeImage {
    CubeImage::from_fn(side, mips, |m, f, x, y| {
        Vec3::new(x as f32, y as f32, (10 * f) as f32 + 100.0 * m as f32)
    })
}

#[test]
fn inside_a_face_bilinear_reproduces_a_linear_function_of_the_texel() {
    let cube = numbered(8, 4);
    for face in 0..6 {
        for uv in [
            Vec2::new(0.3, 0.6),
            Vec2::new(0.5, 0.5),
            Vec2::new(0.8, 0.2),
        ] {
            let d = cube_face_direction(face, uv);
            // At mip m the texel coordinate of u is u·side − ½.
            for (mip, side) in [(0.0, 8.0), (1.0, 4.0)] {
                let want = Vec3::new(
                    uv.x * side - 0.5,
                    uv.y * side - 0.5,
                    (10 * face) as f32 + 100.0 * mip,
                );
                close(cube.sample(d, mip), want, "a level");
            }
            // Between the levels, the two levels' values mixed linearly.
            let quarter = cube.sample(d, 0.25);
            let want = cube.sample(d, 0.0).lerp(cube.sample(d, 1.0), 0.25);
            close(quarter, want, "between levels");
        }
    }
    // Levels past the last are the last; below 0, the first.
    let d = Vec3::new(0.2, 0.3, 1.0);
    close(cube.sample(d, 9.0), cube.sample(d, 3.0), "above the chain");
    close(cube.sample(d, -1.0), cube.sample(d, 0.0), "below it");
}

#[test]
fn across_an_edge_the_neighbouring_face_is_read_and_there_is_no_seam() {
    // Each texel holds its centre's direction on the cube (the unnormalised face point): on
    // the +Z/+X edge, halfway between +Z's last column and +X's first, the sample is their mean.
    let side = 4;
    let cube = CubeImage::from_fn(side, 1, |_, f, x, y| {
        let uv = Vec2::new(x as f32 + 0.5, y as f32 + 0.5) / side as f32;
        cube_face_direction(f, uv)
    });
    // At u = 1 on +Z (row 1's centre, v = 3/8: y = −b = 0.25): +Z's texel (3, 1) is
    // (0.75, 0.25, 1), +X's texel (0, 1) is (1, 0.25, 0.75).
    let d = cube_face_direction(4, Vec2::new(1.0, 0.375));
    close(
        cube.sample(d, 0.0),
        Vec3::new(0.875, 0.25, 0.875),
        "on the edge",
    );
    // Just either side of it the value moves continuously.
    let inside_z = cube.sample(cube_face_direction(4, Vec2::new(0.999, 0.375)), 0.0);
    let inside_x = cube.sample(cube_face_direction(0, Vec2::new(0.001, 0.375)), 0.0);
    assert!(
        (inside_z - inside_x).abs().max_element() < 0.01,
        "{inside_z} {inside_x}"
    );
    // At a corner the missing fourth texel is the mean of the three that meet there.
    let corner = cube.sample(Vec3::ONE, 0.0);
    let three =
        (Vec3::new(0.75, 0.75, 1.0) + Vec3::new(1.0, 0.75, 0.75) + Vec3::new(0.75, 1.0, 0.75))
            / 3.0;
    close(corner, three, "the corner");
}

#[test]
fn the_table_is_bilinear_between_centres_and_clamped_at_its_edges() {
    // Entry (i, j) = (i, 10 j): linear, so bilinear sampling gives it back exactly.
    let size = 4;
    let entries = (0..size * size)
        .map(|k| Vec2::new((k % size) as f32, 10.0 * (k / size) as f32))
        .collect();
    let table = Dfg::new(size, entries).expect("a table");
    let at = |u: f32, v: f32| table.sample(Vec2::new(u, v));
    assert_eq!(at(0.125, 0.125), Vec2::ZERO);
    assert!((at(0.5, 0.625) - Vec2::new(1.5, 20.0)).length() < 1e-5);
    // Outside the outer centres the edge entries hold.
    assert_eq!(at(0.0, 1.0), Vec2::new(0.0, 30.0));
    assert_eq!(at(1.0, 0.0), Vec2::new(3.0, 0.0));
    assert!(matches!(
        Dfg::new(4, vec![Vec2::ZERO; 15]),
        Err(CubeImageError::TableSize { got: 15, .. })
    ));
}

#[test]
fn a_face_of_the_wrong_size_is_refused() {
    let faces = || std::array::from_fn(|_| vec![Vec3::ZERO; 16]);
    let mut short: [Vec<Vec3>; 6] = std::array::from_fn(|_| vec![Vec3::ZERO; 4]);
    short[3].pop();
    let error = CubeImage::new(4, vec![faces(), short]).expect_err("short face");
    assert_eq!(
        error,
        CubeImageError::FaceSize {
            mip: 1,
            face: 3,
            got: 3,
            expected: 4,
            side: 2
        }
    );
    assert!(CubeImage::new(4, vec![faces()]).is_ok());
}
