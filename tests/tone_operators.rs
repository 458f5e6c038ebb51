//! The GPU's tone curves (`shaders/tone/operators.wgsl`, after the generated prelude, through
//! the library's embedded shaders) against the CPU's (`shading::tone`), for every operator,
//! over a few hundred inputs: greys from −14 to +10 stops around 1 and tinted colours, each
//! within 1e-4.

mod common;

use glam::Vec3;
use shadelab::render::shaders;
use shadelab::scene::ToneOperator;
use shadelab::shading::tone;
use wgpu::util::DeviceExt;

/// The test-only entry point: one input per invocation, `tone_map` of it.
const ENTRY: &str = "
@group(0) @binding(0) var<storage, read> inputs: array<vec4<f32>>; // rgb, white point
@group(0) @binding(1) var<storage, read> ops: array<u32>;
@group(0) @binding(2) var<storage, read_write> outputs: array<vec4<f32>>;

@compute @workgroup_size(64)
fn cs_tone(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if i >= arrayLength(&inputs) {
        return;
    }
    let input = inputs[i];
    outputs[i] = vec4<f32>(tone_map(ops[i], input.rgb, input.w), 0.0);
}
";

/// (operator, radiance after exposure, white point) for every case.
fn cases() -> Vec<(ToneOperator, Vec3, f32)> {
    let tints = [
        Vec3::new(1.0, 0.5, 0.1),
        Vec3::new(0.05, 0.2, 1.0),
        Vec3::new(0.9, 0.1, 0.6),
        Vec3::new(0.3, 1.0, 0.4),
    ];
    let mut cases = Vec::new();
    for operator in ToneOperator::ALL {
        for (i, white) in [2.0f32, 4.0, 11.2].into_iter().enumerate() {
            cases.push((operator, Vec3::ZERO, white));
            // Greys: −14 .. +10 stops in quarters.
            for step in -56..=40 {
                let grey = (step as f32 / 4.0).exp2();
                if (step + i as i32) % 3 == 0 {
                    cases.push((operator, Vec3::splat(grey), white));
                }
            }
            // Tints from −8 to +6 stops.
            for (t, tint) in tints.iter().enumerate() {
                for stop in (-8..=6).step_by(2) {
                    let ev = stop as f32 + 0.37 * (t + i) as f32;
                    cases.push((operator, *tint * ev.exp2(), white));
                }
            }
        }
    }
    cases
}

fn run_on_gpu(cases: &[(ToneOperator, Vec3, f32)]) -> Vec<Vec3> {
    let gpu = common::gpu();
    let device = &gpu.device;
    let file = shaders::embedded("tone/operators.wgsl").expect("tone/operators.wgsl is embedded");
    let source = format!("{}\n{file}\n{ENTRY}", shaders::prelude());
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("tone_operators_test::module"),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    });
    let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some("tone_operators_test::pipeline"),
        layout: None,
        module: &module,
        entry_point: Some("cs_tone"),
        compilation_options: Default::default(),
        cache: None,
    });
    let inputs: Vec<[f32; 4]> = cases
        .iter()
        .map(|(_, x, white)| [x.x, x.y, x.z, *white])
        .collect();
    let ops: Vec<u32> = cases.iter().map(|(op, _, _)| op.id()).collect();
    let storage = |label: &str, contents: &[u8]| {
        device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(label),
            contents,
            usage: wgpu::BufferUsages::STORAGE,
        })
    };
    let input_buffer = storage("tone_operators_test::inputs", bytemuck::cast_slice(&inputs));
    let op_buffer = storage("tone_operators_test::ops", bytemuck::cast_slice(&ops));
    let size = (cases.len() * 16) as u64;
    let output = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("tone_operators_test::outputs"),
        size,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    let read = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("tone_operators_test::read"),
        size,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("tone_operators_test::group"),
        layout: &pipeline.get_bind_group_layout(0),
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: input_buffer.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: op_buffer.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 2,
                resource: output.as_entire_binding(),
            },
        ],
    });
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
        label: Some("tone_operators_test::encoder"),
    });
    {
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("tone_operators_test::pass"),
            timestamp_writes: None,
        });
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &group, &[]);
        pass.dispatch_workgroups((cases.len() as u32).div_ceil(64), 1, 1);
    }
    encoder.copy_buffer_to_buffer(&output, 0, &read, 0, size);
    gpu.queue.submit([encoder.finish()]);
    let slice = read.slice(..);
    let (sender, receiver) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |result| {
        let _ = sender.send(result);
    });
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .expect("the GPU finishes");
    receiver
        .recv()
        .expect("the map answers")
        .expect("the read-back maps");
    let mapped = slice.get_mapped_range().expect("the mapped range");
    let texels: Vec<[f32; 4]> = bytemuck::cast_slice(&mapped).to_vec();
    texels.iter().map(|t| Vec3::new(t[0], t[1], t[2])).collect()
}

#[test]
fn the_gpu_curves_equal_the_cpu_curves_for_every_operator() {
    let cases = cases();
    assert!(cases.len() >= 300, "{} cases", cases.len());
    let gpu = run_on_gpu(&cases);
    let mut worst = vec![0.0f32; ToneOperator::ALL.len()];
    let mut failures = Vec::new();
    for ((operator, x, white), got) in cases.iter().zip(&gpu) {
        let want = tone::apply(*operator, *x, *white);
        let error = (*got - want).abs().max_element();
        let slot = &mut worst[operator.id() as usize];
        *slot = slot.max(error);
        if error.is_nan() || error > 1e-4 {
            failures.push(format!(
                "{operator:?} at {x} (white {white}): GPU {got}, CPU {want}"
            ));
        }
    }
    for operator in ToneOperator::ALL {
        eprintln!(
            "{operator:?}: worst GPU-CPU difference {:.2e}",
            worst[operator.id() as usize]
        );
    }
    assert!(
        failures.is_empty(),
        "{} of {} differ by more than 1e-4:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}
