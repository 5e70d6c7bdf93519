//! The simulation state and one time step, in the order of docs/method.md §4:
//! neighbours → surface-tension stage → explicit predictor → number density and free
//! surface at r* → PPE → pressure correction → diagnostics.

use crate::kernel::Radii;
use crate::models::surface_tension::classify::WetClass;
use crate::models::{SurfaceContext, SurfaceForce, SurfaceReport};
use crate::neighbors::{Bins, CellGrid, NeighborLists};
use crate::operators::collision::Collision;
use crate::operators::{Cloud, koshizuka_oka1996 as ko};
use crate::particles::{Kind, Liquid, Particles, Vec3};
use crate::pressure::pcg;
use crate::pressure::settings::GradientForm;
use crate::pressure::tanaka_masunaga2010::NO_ROW;
use crate::reduce;
use rayon::prelude::*;
use std::time::Instant;

mod consistent;
mod guard;
mod motion;
mod neighbours;
mod pressure;
mod setup;
mod stats;
use neighbours::Candidates;
pub use setup::{Setup, StepSettings};
pub use stats::{MemoryUse, PpeInputs, PpeSystem, SimError, StepStats};

/// A running simulation.
pub struct Simulation {
    /// What the step reads besides particles and models.
    pub settings: StepSettings,
    /// All particles (fluid first).
    pub particles: Particles,
    /// Radii and lattice constants.
    pub radii: Radii,
    /// Liquid properties.
    pub liquid: Liquid,
    /// Simulated time [s].
    pub time: f64,
    /// Steps done.
    pub steps: u64,
    /// Fluid particles removed so far (left the domain).
    pub removed: usize,
    /// Figures of the last step.
    pub stats: StepStats,
    /// Number density at r* of the last step (0 for particles without a list).
    pub number_density: Vec<f64>,
    /// Dirichlet (free-surface) flag of the last step.
    pub free_surface: Vec<bool>,
    /// Surface-tension stage models.
    pub forces: Vec<Box<dyn SurfaceForce>>,
    /// What the surface-tension stage found at r^k of the last step (wetting classes, α/α0).
    pub surface: SurfaceReport,
    /// Kinds as seen by the pressure operators this step: walls without a PPE row are dummy.
    pressure_kind: Vec<Kind>,
    grid: CellGrid,
    solid_bins: Bins,
    domain: (Vec3, Vec3),
    nl: NeighborLists,
    /// Verlet candidates (fluid, then walls within reach) and when they were built.
    candidates: Candidates,
    slot_of: Vec<u32>,
    row_of: Vec<u32>,
    /// Outward unit normal of each solid particle (zero for fluid), for the consistent
    /// projection's wall term.
    solid_normal: Vec<Vec3>,
    /// Some solid has a prescribed velocity: the solids move each step (`motion.rs`).
    moving: bool,
}

impl Simulation {
    /// Start from built components: sort and bin the static solids once, and prepare the
    /// consistent projection's wall normals when it is the pressure step.
    pub fn new(setup: Setup) -> Result<Self, (String, String)> {
        let Setup {
            fluid,
            solid,
            solid_velocity,
            domain,
            radii,
            liquid,
            settings,
            forces,
        } = setup;
        let size = fluid.len() + solid.len();
        crate::interrupt::check(size, "building the particle store")?;
        let mut particles = Particles::new(&fluid, &solid);
        if !solid_velocity.is_empty() {
            particles.vel[fluid.len()..].copy_from_slice(&solid_velocity);
        }
        let moving = solid_velocity.iter().any(|v| *v != Vec3::zeros());
        // Cells sized for the Verlet candidates' radius: their search scans two cells each side.
        let r_list = radii.max() + settings.neighbour_skin * radii.l0;
        let grid = CellGrid::new(domain.0, domain.1, r_list);
        let nf = particles.n_fluid();
        let mut sim = Simulation {
            liquid,
            time: 0.0,
            steps: 0,
            removed: 0,
            stats: StepStats::default(),
            number_density: vec![0.0; particles.len()],
            free_surface: vec![false; particles.len()],
            forces,
            surface: SurfaceReport::default(),
            pressure_kind: Vec::new(),
            solid_bins: Bins::default(),
            domain,
            nl: NeighborLists::default(),
            candidates: Candidates::default(),
            slot_of: vec![NO_ROW; particles.len()],
            row_of: vec![NO_ROW; particles.len()],
            solid_normal: Vec::new(),
            moving,
            settings,
            radii,
            grid,
            particles,
        };
        // Solids are static: sort them by cell once, bin them once.
        let order: Vec<u32> = Bins::build(&sim.grid, &sim.particles.pos, nf..sim.particles.len())
            .sorted()
            .to_vec();
        let mut full: Vec<u32> = (0..nf as u32).collect();
        full.extend_from_slice(&order);
        crate::interrupt::check(size, "sorting the solid particles")?;
        sim.particles.permute_all(&full);
        sim.solid_bins = Bins::build(&sim.grid, &sim.particles.pos, nf..sim.particles.len());
        crate::interrupt::check(size, "binning the solid particles")?;
        if sim.settings.pressure.gradient_form == GradientForm::Consistent {
            sim.solid_normal = consistent::solid_normals(&sim.particles, sim.radii.grad.re);
        }
        Ok(sim)
    }

    /// The liquid's kinetic energy Σ ½ m u² [J], m = ρ l0³.
    pub fn kinetic_energy(&self) -> f64 {
        let m = self.liquid.density * self.radii.l0.powi(3);
        let v = &self.particles.vel;
        0.5 * m * reduce::sum(self.particles.n_fluid(), |i| v[i].norm_squared())
    }

    /// Largest fluid speed [m/s].
    pub fn max_speed(&self) -> f64 {
        let v = &self.particles.vel;
        reduce::max(self.particles.n_fluid(), |i| v[i].norm()).max(0.0)
    }

    /// Benchmark helper: run steps 1–4 of the next step (neighbours, explicit stage, free
    /// surface) and return what the PPE assembly needs. Leaves the simulation in the middle
    /// of a step (positions at r*): only [`Simulation::assemble_only`] may follow.
    pub fn prepare_ppe(&mut self) -> PpeInputs {
        let dt = self.settings.dt;
        self.search_neighbours();
        let n_k = self.number_density_now();
        self.surface_accelerations();
        self.predict(dt);
        let n_star = self.number_density_now();
        let dirichlet = self.dirichlet_flags(&n_star);
        self.mark_pressure_walls(&dirichlet);
        PpeInputs { n_k, dirichlet }
    }

    /// Benchmark helper: step 5a alone (rows, sources, matrix) from [`Simulation::prepare_ppe`];
    /// returns the system with the warm-start guess.
    pub fn assemble_only(&mut self, inputs: &PpeInputs) -> PpeSystem {
        let dt = self.settings.dt;
        let (a, b, rows) = self.assemble_ppe(&inputs.n_k, &inputs.dirichlet, dt);
        let x0 = rows
            .iter()
            .map(|r| self.particles.press[r.particle as usize])
            .collect();
        PpeSystem { a, b, x0 }
    }

    /// Advance one time step (docs/method.md §4). On divergence the state of the start of the
    /// step is restored and an error returned.
    ///
    /// The step runs on a worker of the current rayon pool (inline if the caller is one
    /// already, as `nureru` commands are): every parallel pass then starts from a worker with
    /// one other thread to wake, instead of from a caller that sleeps and wakes around each of
    /// the ~25 passes (with the pool of `nureru`'s commands, interleaved runs of the paper's
    /// glass drop went from 10.72 to 9.41 ms per step).
    pub fn step(&mut self) -> Result<StepStats, SimError> {
        rayon::scope(|_| self.step_on_pool())
    }

    fn step_on_pool(&mut self) -> Result<StepStats, SimError> {
        let dt = self.settings.dt;
        let nf = self.particles.n_fluid();
        let mut st = StepStats::default();

        // 1. Neighbour search at r^k (it may re-sort the fluid, so the state that a
        // divergence restores is saved after it).
        let t = Instant::now();
        let searches = self.candidates.rebuilds;
        self.search_neighbours();
        // The first search of a big set-up is long: a stop requested meanwhile ends the
        // step here, before anything but the fluid's order has changed.
        if crate::interrupt::stop_after(self.particles.len()) {
            return Err(SimError::Interrupted(self.steps));
        }
        st.neighbours_ms = ms(t);
        st.neighbour_rebuild = self.candidates.rebuilds > searches;
        let mut saved = (
            self.particles.pos[..nf].to_vec(),
            self.particles.vel[..nf].to_vec(),
            self.particles.press.clone(),
        );

        // 2.–4. Explicit stage.
        let t = Instant::now();
        let n_k = self.number_density_now();
        let ts = Instant::now();
        self.surface_accelerations();
        st.surface_ms = ms(ts);
        st.surface_work_j = self.surface_work(dt);
        let [predicted, collided] = self.predict(dt);
        let n_star = self.number_density_now();
        let dirichlet = self.dirichlet_flags(&n_star);
        st.explicit_ms = ms(t);

        // 5. PPE at r*.
        let t = Instant::now();
        st.dirichlet = dirichlet.iter().filter(|&&d| d).count();
        if self.settings.pressure.gradient_form == GradientForm::Consistent {
            // 5.–6. The projection solves and corrects in one (no wall rows to mark).
            // The projection's operator is built at r^k, where the explicit forces were
            // evaluated (docs/departures.md): the step is then symplectic Euler for every
            // force, and central pair forces keep the angular momentum exactly.
            let (info, nrows, corrected) =
                self.consistent_projection(&n_k, &dirichlet, &mut saved.0, dt);
            st.solve_ms = ms(t);
            st.record_solve(&info, nrows);
            let t = Instant::now();
            st.kinetic_gain_j = [predicted, collided, corrected];
            self.record_fields(&n_star, &dirichlet);
            return self.finish_step(st, saved, t, dt);
        }
        self.mark_pressure_walls(&dirichlet);
        let (a, b, rows) = self.assemble_ppe(&n_k, &dirichlet, dt);
        st.assembly_ms = ms(t);
        let t = Instant::now();
        let mut x: Vec<f64> = rows
            .iter()
            .map(|r| self.particles.press[r.particle as usize])
            .collect();
        let p = &self.settings.pressure;
        let info = match p.solver {
            #[cfg(feature = "amg")]
            crate::pressure::settings::Solver::AmgCg => {
                crate::pressure::amg::solve(&a, &b, &mut x, p.tolerance, p.max_iterations)
            }
            _ => pcg::solve(&a, &b, &mut x, p.tolerance, p.max_iterations),
        };
        self.store_pressure(&rows, &x);
        self.release_unpressurised_walls();
        st.solve_ms = ms(t);
        st.record_solve(&info, rows.len());
        st.ppe_nnz = a.nnz();

        // 6. Correction, 8. diagnostics.
        let t = Instant::now();
        let corrected = self.correct(dt);
        st.kinetic_gain_j = [predicted, collided, corrected];
        self.record_fields(&n_star, &dirichlet);
        self.finish_step(st, saved, t, dt)
    }

    fn finish_step(
        &mut self,
        mut st: StepStats,
        saved: (Vec<Vec3>, Vec<Vec3>, Vec<f64>),
        t: Instant,
        dt: f64,
    ) -> Result<StepStats, SimError> {
        let nf = self.particles.n_fluid();
        if let Err(e) = self
            .check_state(dt)
            .and_then(|_| self.boundaries_stay_inside(dt))
        {
            self.particles.pos[..nf].copy_from_slice(&saved.0);
            self.particles.vel[..nf].copy_from_slice(&saved.1);
            self.particles.press = saved.2;
            return Err(e);
        }
        self.move_boundaries(dt);
        st.removed = self.remove_escaped();
        self.removed += st.removed;
        self.time += dt;
        self.steps += 1;
        st.correction_ms = ms(t);
        self.stats = st;
        if self.particles.n_fluid() == 0 {
            return Err(SimError::NoFluid(self.steps));
        }
        Ok(st)
    }

    fn cloud(&self) -> Cloud<'_> {
        Cloud {
            pos: &self.particles.pos,
            kind: &self.particles.kind,
        }
    }

    /// Number density (L1) of every listed particle at the current positions (all kinds).
    fn number_density_now(&self) -> Vec<f64> {
        let (nl, pos, lc) = (&self.nl, &self.particles.pos, &self.radii.nd);
        (0..nl.len())
            .into_par_iter()
            .map(|s| ko::number_density(nl.query[s] as usize, nl.near(s), pos, lc))
            .collect()
    }

    /// Step 2: surface-tension stage (explicit, at r^k). The accelerations per fluid particle
    /// and the models' classification are kept in `self.surface` (the predictor and the
    /// frames read them there).
    fn surface_accelerations(&mut self) {
        let mut acc = vec![Vec3::zeros(); self.particles.n_fluid()];
        let ctx = self.surface_context();
        let mut report = SurfaceReport::default();
        for f in &self.forces {
            let r = f.accumulate(&ctx, &mut acc);
            if !r.class.is_empty() {
                report = SurfaceReport {
                    clamped: report.clamped + r.clamped,
                    ..r
                };
            } else {
                report.clamped += r.clamped;
            }
        }
        report.accel = acc;
        self.surface = report;
    }

    /// What the surface-force models see: the particles and neighbour lists as they stand
    /// (the lists of the last step, or of [`Simulation::refresh_neighbours`]).
    pub fn surface_context(&self) -> SurfaceContext<'_> {
        SurfaceContext {
            cloud: self.cloud(),
            vel: &self.particles.vel,
            nl: &self.nl,
            radii: &self.radii,
            n_fluid: self.particles.n_fluid(),
            rho: self.liquid.density,
            id: &self.particles.id,
        }
    }

    /// The surface energy the models imply [J] (None when no model derives from one).
    pub fn surface_energy(&self) -> Option<f64> {
        let ctx = self.surface_context();
        let e: Vec<f64> = self.forces.iter().filter_map(|f| f.energy(&ctx)).collect();
        (!e.is_empty()).then(|| e.iter().sum())
    }

    /// Gravitational potential energy of the liquid [J], −Σ m g·x (zero at the origin).
    pub fn gravity_energy(&self) -> f64 {
        let m = self.liquid.density * self.radii.l0.powi(3);
        let (p, g) = (&self.particles.pos, self.settings.gravity);
        -m * reduce::sum(self.particles.n_fluid(), |i| g.dot(&p[i]))
    }

    /// The force [N] the liquid exerts on each particle through the surface models' pair
    /// forces (zero on liquid particles; None when no model has pair forces with solids).
    pub fn solid_reaction(&self) -> Option<Vec<Vec3>> {
        let ctx = self.surface_context();
        let mut parts = self.forces.iter().filter_map(|f| f.solid_reaction(&ctx));
        let mut out = parts.next()?;
        for p in parts {
            out.iter_mut().zip(p).for_each(|(a, b)| *a += b);
        }
        Some(out)
    }

    /// The work of the surface force in the coming predictor (see
    /// [`StepStats::surface_work_j`]); pinned particles get no force.
    fn surface_work(&self, dt: f64) -> (f64, f64) {
        if self.forces.is_empty() {
            return (0.0, 0.0); // no surface model (dam break, hydrostatics): no pass at all
        }
        let m = self.liquid.density * self.radii.l0.powi(3);
        let (s, vel) = (&self.surface, &self.particles.vel);
        let mut work = (0.0, 0.0);
        for (i, a) in s.accel.iter().enumerate() {
            if s.pinned.get(i).copied().unwrap_or(false) {
                continue;
            }
            let w = m * a.dot(&vel[i]) * dt;
            match s.class.get(i) {
                Some(WetClass::Target) => work.0 += w,
                _ => work.1 += w,
            }
        }
        work
    }

    /// Step 3: `u* = u + dt (ν lap u + g + F^surf/ρ)` (L8), then `r* = r + dt u*`; pinned
    /// inner particles get the wall's velocity (0, fixed plate) instead (V-pred, docs/method.md §11.3).
    /// Returns the kinetic energy the predictor and the collisions added [J].
    fn predict(&mut self, dt: f64) -> [f64; 2] {
        let nf = self.particles.n_fluid();
        let nu = self.liquid.viscosity / self.liquid.density;
        let (c, nl, lap, g) = (
            self.cloud(),
            &self.nl,
            &self.radii.lap,
            self.settings.gravity,
        );
        let vel = &self.particles.vel;
        let (pinned, acc) = (&self.surface.pinned, &self.surface.accel);
        let u_star: Vec<Vec3> = (0..nf)
            .into_par_iter()
            .map(|i| {
                if pinned.get(i).copied().unwrap_or(false) {
                    return Vec3::zeros();
                }
                vel[i] + (ko::laplacian_vec(i, nl.all(i), &c, vel, lap) * nu + g + acc[i]) * dt
            })
            .collect();
        let m = self.liquid.density * self.radii.l0.powi(3);
        let gain = 0.5 * m * reduce::sum(nf, |i| u_star[i].norm_squared() - vel[i].norm_squared());
        let p = &mut self.particles;
        p.vel[..nf].copy_from_slice(&u_star);
        for (x, u) in p.pos[..nf].iter_mut().zip(&u_star) {
            *x += u * dt;
        }
        [gain, self.collide(dt)]
    }

    /// Step 3b: collisions of particles closer than the collision distance (at r*); returns
    /// the kinetic energy they added [J] (negative where they take it out).
    fn collide(&mut self, dt: f64) -> f64 {
        let pp = &self.settings.pressure;
        if pp.collision_distance <= 0.0 && pp.wall_collision_distance <= 0.0 {
            return 0.0;
        }
        let model = Collision {
            distance: pp.collision_distance * self.radii.l0,
            wall_distance: pp.wall_collision_distance * self.radii.l0,
            restitution: pp.collision_restitution,
        };
        let nf = self.particles.n_fluid();
        let (p, nl) = (&self.particles, &self.nl);
        let du: Vec<Vec3> = (0..nf)
            .into_par_iter()
            .map(|i| model.velocity_change(i, nl.near(i), &p.pos, &p.vel, &p.kind))
            .collect();
        self.apply_velocity_change(&du, dt)
    }

    /// `u += du`, `r += dt du` for every fluid particle; returns the kinetic energy added [J].
    fn apply_velocity_change(&mut self, du: &[Vec3], dt: f64) -> f64 {
        let nf = self.particles.n_fluid();
        let m = self.liquid.density * self.radii.l0.powi(3);
        let vel = &self.particles.vel;
        let gain = 0.5
            * m
            * reduce::sum(nf, |i| {
                (vel[i] + du[i]).norm_squared() - vel[i].norm_squared()
            });
        let p = &mut self.particles;
        for ((v, x), d) in p.vel[..nf].iter_mut().zip(&mut p.pos[..nf]).zip(du) {
            *v += d;
            *x += d * dt;
        }
        gain
    }

    fn record_fields(&mut self, n_star: &[f64], dirichlet: &[bool]) {
        let n = self.particles.len();
        self.number_density.clear();
        self.number_density.resize(n, 0.0);
        self.free_surface.clear();
        self.free_surface.resize(n, false);
        let n0 = self.radii.nd.n0;
        for (s, &i) in self.nl.query.iter().enumerate() {
            self.number_density[i as usize] = n_star[s] / n0;
            self.free_surface[i as usize] = dirichlet[s];
        }
    }
}

fn ms(t: Instant) -> f64 {
    t.elapsed().as_secs_f64() * 1e3
}
