//! The check a composed module passes before it reaches wgpu: naga parses and validates it as
//! wgpu would, and an error names the file, line and column it is in.

use super::composition::ComposedModule;

/// Parses and validates a composed module with naga, as wgpu would; an error names the part,
/// line and column (`shaders/lobes/phong.wgsl:5:5: expected ';', found 'let'`). Each of
/// `entry_points` must be there; `entry_file` is the part that should hold them, for the
/// message when one is missing.
pub fn validate(
    composed: &ComposedModule,
    entry_points: &[&str],
    entry_file: &str,
) -> Result<(), String> {
    let at = |offset: usize, message: &str| {
        let (file, line, column) = composed.locate(offset);
        format!("{file}:{line}:{column}: {message}")
    };
    let module = naga::front::wgsl::parse_str(&composed.source).map_err(|e| {
        let offset = e.labels().next().map_or(0, |(span, _)| span_start(span));
        at(offset, e.message())
    })?;
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::all(),
    )
    .validate(&module)
    .map_err(|e| {
        let mut message = e.as_inner().to_string();
        let mut source = std::error::Error::source(e.as_inner());
        while let Some(inner) = source {
            message.push_str(&format!(": {inner}"));
            source = inner.source();
        }
        let offset = e.spans().next().map_or(0, |(span, _)| span_start(*span));
        at(offset, &message)
    })?;
    for entry in entry_points {
        if !module.entry_points.iter().any(|e| e.name == *entry) {
            return Err(format!("{entry_file}: no entry point `{entry}`"));
        }
    }
    Ok(())
}

fn span_start(span: naga::Span) -> usize {
    span.to_range().map_or(0, |r| r.start)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two parts named like files, as a composed module names them.
    fn composed(first: &str, own: &str) -> ComposedModule {
        ComposedModule::new([
            ("shaders/first.part".to_owned(), first),
            ("shaders/own.part".to_owned(), own),
        ])
    }

    #[test]
    fn a_syntax_error_names_the_own_file_line_and_column() {
        let common = "const A: f32 = 1.0;\nconst B: f32 = 2.0;\n";
        let own = "fn f() -> f32 {\n    return A\n    let x = 1;\n}\n";
        let err = validate(&composed(common, own), &[], "own").expect_err("missing semicolon");
        assert!(err.starts_with("shaders/own.part:3:5: "), "{err}");
    }

    #[test]
    fn an_error_in_the_first_part_names_it() {
        let err = validate(&composed("const A: f32 = ;\n", ""), &[], "own").expect_err("bad");
        assert!(err.starts_with("shaders/first.part:1:"), "{err}");
    }
}
