//! Progressive refinement: each step shoots the patch with the most unshot power to every
//! patch it sees, with one row of form factors (Cohen, Chen, Wallace & Greenberg 1988).
//!
//! A shot from i gives each patch j `ΔB_j = ρ_j · ΔB_i · F_ij · A_i / A_j` (that is
//! `ρ_j ΔB_i F_ji` by reciprocity), added to j's radiosity and to its unshot radiosity.
//! Power is radiosity times area, summed over patches, as the mean of the three channels.

use std::sync::Arc;

use glam::Vec3;

use super::{FormFactors, Patch, PatchMesh, RadiosityError, RowPart};
use crate::platform::runner::Budget;

/// How far [`Solver::step_part`] got.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StepPart {
    /// The step is done.
    Shot(Shot),
    /// The budget ran out within the shooter's row.
    Partial,
    /// The row waits for the GPU.
    Waiting,
    /// Nothing is left to shoot.
    Exhausted,
}

/// What one step did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shot {
    /// The patch that shot.
    pub shooter: usize,
    /// Σ_j F(shooter → j): 1 in a closed scene, less where light leaves it.
    pub form_factor_sum: f32,
    /// The unshot power left after the shot, as a fraction of the power emitted.
    pub unshot_fraction: f32,
}

/// The unshot fraction after each step, kept at a bounded size: when full, every second point
/// is dropped and the stride doubles, so it always spans the whole solution.
#[derive(Clone, Debug, PartialEq)]
pub struct Convergence {
    /// (step, unshot fraction); step 0 is before any shot (fraction 1).
    points: Vec<(u32, f32)>,
    stride: u32,
}

impl Convergence {
    pub const CAPACITY: usize = 2048;

    fn new() -> Self {
        Self {
            points: vec![(0, 1.0)],
            stride: 1,
        }
    }

    fn record(&mut self, step: u32, fraction: f32) {
        if !step.is_multiple_of(self.stride) {
            return;
        }
        if self.points.len() >= Self::CAPACITY {
            self.stride *= 2;
            let stride = self.stride;
            self.points.retain(|(s, _)| s.is_multiple_of(stride));
            if !step.is_multiple_of(stride) {
                return;
            }
        }
        self.points.push((step, fraction));
    }

    pub fn points(&self) -> &[(u32, f32)] {
        &self.points
    }
}

/// A copy of the solution so far, per patch, for the views and files.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    /// Which [`PatchMesh`] it belongs to (its `revision`).
    pub revision: u64,
    pub steps: u32,
    pub unshot_fraction: f32,
    /// B: emission plus everything received.
    pub radiosity: Vec<Vec3>,
    /// What arrived straight from emitters' first shots (B's direct part).
    pub direct: Vec<Vec3>,
    /// B − E − direct: light that bounced at least once on the way.
    pub indirect: Vec<Vec3>,
}

pub struct Solver {
    mesh: Arc<PatchMesh>,
    radiosity: Vec<Vec3>,
    unshot: Vec<Vec3>,
    /// The part of `unshot` that is the patch's own emission, not yet shot.
    unshot_emission: Vec<Vec3>,
    direct: Vec<Vec3>,
    /// Reused for every shot's row of form factors.
    factors: Vec<f32>,
    emitted_power: f32,
    shot_power: f32,
    steps: u32,
    convergence: Convergence,
    /// The shooter whose row `factors` is being filled in parts ([`Solver::step_part`]).
    row_for: Option<usize>,
}

/// The mean of the channels: how power is measured.
fn mean(v: Vec3) -> f32 {
    (v.x + v.y + v.z) / 3.0
}

impl Solver {
    /// Starts a solution on `mesh`: every patch's radiosity is its emission, all of it unshot.
    /// Refuses a mesh with no patches, nothing that emits, or a reflectance of 1 or more (the
    /// sum of bounces would not converge).
    pub fn new(mesh: Arc<PatchMesh>, object_names: &[String]) -> Result<Self, RadiosityError> {
        if mesh.patches.is_empty() {
            return Err(RadiosityError::NoPatches);
        }
        if let Some(p) = mesh
            .patches
            .iter()
            .find(|p| p.reflectance.is_nan() || p.reflectance.max_element() >= 1.0)
        {
            return Err(RadiosityError::ReflectanceTooHigh {
                index: p.object,
                name: object_names.get(p.object).cloned().unwrap_or_default(),
                reflectance: p.reflectance.max_element(),
            });
        }
        // A patch of infinite area (an object scaled by 1e20) would make the power NaN (0 · ∞)
        // or ∞, and every share of it NaN: named here rather than taken for "nothing emits".
        let power = |p: &Patch| mean(p.emission) * p.area;
        if let Some(p) = mesh
            .patches
            .iter()
            .find(|p| !(p.area.is_finite() && power(p).is_finite()))
        {
            return Err(RadiosityError::NotFinite {
                index: p.object,
                name: object_names.get(p.object).cloned().unwrap_or_default(),
            });
        }
        let emitted_power: f32 = mesh.patches.iter().map(power).sum();
        if !emitted_power.is_finite() {
            // Finite patch by patch, too much together: name the strongest emitter.
            let strongest = mesh
                .patches
                .iter()
                .max_by(|a, b| power(a).total_cmp(&power(b)))
                .map_or(0, |p| p.object);
            return Err(RadiosityError::NotFinite {
                index: strongest,
                name: object_names.get(strongest).cloned().unwrap_or_default(),
            });
        }
        if emitted_power.is_nan() || emitted_power <= 0.0 {
            return Err(RadiosityError::NoEmitter);
        }
        let emission: Vec<Vec3> = mesh.patches.iter().map(|p| p.emission).collect();
        let n = mesh.patches.len();
        Ok(Self {
            radiosity: emission.clone(),
            unshot: emission.clone(),
            unshot_emission: emission,
            direct: vec![Vec3::ZERO; n],
            factors: vec![0.0; n],
            emitted_power,
            shot_power: 0.0,
            steps: 0,
            convergence: Convergence::new(),
            row_for: None,
            mesh,
        })
    }

    pub fn mesh(&self) -> &Arc<PatchMesh> {
        &self.mesh
    }

    /// Shoots the patch with the most unshot power. `None` once nothing is left to shoot.
    pub fn step(&mut self, source: &mut dyn FormFactors) -> Result<Option<Shot>, RadiosityError> {
        let Some(shooter) = self.next_shooter() else {
            return Ok(None);
        };
        self.factors.fill(0.0);
        source.row(shooter, &mut self.factors)?;
        Ok(Some(self.shoot(shooter)))
    }

    /// [`Solver::step`] in parts within `budget` (work in slices of a frame): the shooter's
    /// row is filled over as many calls as it takes ([`FormFactors::row_part`]), then shot
    /// exactly as `step` shoots it.
    pub fn step_part(
        &mut self,
        source: &mut dyn FormFactors,
        budget: &mut Budget,
    ) -> Result<StepPart, RadiosityError> {
        let shooter = match self.row_for {
            Some(shooter) => shooter,
            None => {
                let Some(shooter) = self.next_shooter() else {
                    return Ok(StepPart::Exhausted);
                };
                self.factors.fill(0.0);
                self.row_for = Some(shooter);
                shooter
            }
        };
        Ok(match source.row_part(shooter, &mut self.factors, budget)? {
            RowPart::Complete => {
                self.row_for = None;
                StepPart::Shot(self.shoot(shooter))
            }
            RowPart::Partial => StepPart::Partial,
            RowPart::Waiting => StepPart::Waiting,
        })
    }

    /// The patch with the most unshot power, if it has any.
    fn next_shooter(&self) -> Option<usize> {
        let (shooter, power) = self
            .unshot
            .iter()
            .zip(&self.mesh.patches)
            .map(|(u, p)| mean(*u) * p.area)
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(&b.1))?;
        (!power.is_nan() && power > 0.0).then_some(shooter)
    }

    /// Shoots `shooter`'s unshot radiosity with the row of form factors in `self.factors`.
    fn shoot(&mut self, shooter: usize) -> Shot {
        let patches = &self.mesh.patches;
        let power = mean(self.unshot[shooter]) * patches[shooter].area;
        let shot = self.unshot[shooter];
        let shot_emission = self.unshot_emission[shooter];
        let area = patches[shooter].area;
        let mut form_factor_sum = 0.0;
        for (j, (&f, receiver)) in self.factors.iter().zip(patches).enumerate() {
            if j == shooter || f <= 0.0 {
                continue;
            }
            form_factor_sum += f;
            let k = receiver.reflectance * (f * area / receiver.area);
            let received = k * shot;
            self.radiosity[j] += received;
            self.unshot[j] += received;
            self.direct[j] += k * shot_emission;
        }
        self.unshot[shooter] = Vec3::ZERO;
        self.unshot_emission[shooter] = Vec3::ZERO;
        self.shot_power += power;
        self.steps += 1;
        let unshot_fraction = self.unshot_fraction();
        self.convergence.record(self.steps, unshot_fraction);
        Shot {
            shooter,
            form_factor_sum,
            unshot_fraction,
        }
    }

    pub fn steps(&self) -> u32 {
        self.steps
    }

    /// Unshot power over the power emitted: 1 before the first shot, falling towards 0.
    pub fn unshot_fraction(&self) -> f32 {
        self.unshot_power() / self.emitted_power
    }

    /// Σ unshot radiosity × area.
    pub fn unshot_power(&self) -> f32 {
        self.unshot
            .iter()
            .zip(&self.mesh.patches)
            .map(|(u, p)| mean(*u) * p.area)
            .sum()
    }

    /// Σ emission × area.
    pub fn emitted_power(&self) -> f32 {
        self.emitted_power
    }

    /// The power shot so far, summed over steps.
    pub fn shot_power(&self) -> f32 {
        self.shot_power
    }

    pub fn radiosity(&self) -> &[Vec3] {
        &self.radiosity
    }

    pub fn convergence(&self) -> &Convergence {
        &self.convergence
    }

    /// A copy of the solution so far.
    pub fn solution(&self) -> Solution {
        let indirect = self
            .radiosity
            .iter()
            .zip(&self.direct)
            .zip(&self.mesh.patches)
            .map(|((b, d), p)| (*b - p.emission - *d).max(Vec3::ZERO))
            .collect();
        Solution {
            revision: self.mesh.revision,
            steps: self.steps,
            unshot_fraction: self.unshot_fraction(),
            radiosity: self.radiosity.clone(),
            direct: self.direct.clone(),
            indirect,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn convergence_history_stays_bounded_and_spans_the_solution() {
        let mut c = Convergence::new();
        for step in 1..=100_000u32 {
            c.record(step, 1.0 / step as f32);
        }
        assert!(c.points().len() <= Convergence::CAPACITY);
        assert!(c.points().len() > Convergence::CAPACITY / 2);
        assert_eq!(c.points()[0], (0, 1.0));
        let last = c.points().last().expect("points").0;
        assert!(
            last > 100_000 - 2 * c.stride,
            "ends near the last step: {last}"
        );
    }
}
