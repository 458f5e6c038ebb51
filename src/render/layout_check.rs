//! Test support for the uniform structs: a WGSL struct, as naga lays it out, must have its Rust
//! twin's size and field offsets, and every WGSL member that is not padding a Rust field. The
//! frame, shadow and AO uniforms are all checked with this.

/// `((field, offset) of each named field, size)` of a Rust struct.
macro_rules! rust_layout {
    ($ty:ty; $($field:ident),*) => {
        (
            vec![$((stringify!($field), std::mem::offset_of!($ty, $field) as u32)),*],
            std::mem::size_of::<$ty>() as u32,
        )
    };
}
pub(crate) use rust_layout;

/// The WGSL struct `name` as naga lays it out: `(member, offset)` and its size.
pub fn wgsl_layout(module: &naga::Module, name: &str) -> (Vec<(String, u32)>, u32) {
    module
        .types
        .iter()
        .find_map(|(_, ty)| match (&ty.name, &ty.inner) {
            (Some(n), naga::TypeInner::Struct { members, span }) if n == name => Some((
                members
                    .iter()
                    .map(|m| (m.name.clone().unwrap_or_default(), m.offset))
                    .collect(),
                *span,
            )),
            _ => None,
        })
        .unwrap_or_else(|| panic!("no struct {name} in the shaders"))
}

/// Asserts that WGSL struct `name` in `source` has the layout `rust` (from [`rust_layout!`]).
pub fn assert_same_layout(source: &str, name: &str, rust: (Vec<(&str, u32)>, u32)) {
    let module = naga::front::wgsl::parse_str(source).expect("the shaders parse");
    let (fields, size) = rust;
    let (members, span) = wgsl_layout(&module, name);
    assert_eq!(span, size, "{name}: WGSL size {span}, Rust {size}");
    for &(field, offset) in &fields {
        let wgsl = members.iter().find(|(m, _)| m == field);
        assert_eq!(
            wgsl.map(|(_, o)| *o),
            Some(offset),
            "{name}.{field}: Rust offset {offset}, WGSL {wgsl:?}"
        );
    }
    for (member, _) in members.iter().filter(|(m, _)| !m.starts_with('_')) {
        assert!(
            fields.iter().any(|(f, _)| f == member),
            "{name}.{member} has no Rust field"
        );
    }
}
