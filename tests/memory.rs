//! The memory account of a simulation (summary.json `memory_mb`): each part holds at least
//! the data it stores, and the parts together fit in the process's peak resident memory.

use nureru::io::memory::peak_memory_mb;
use nureru::scenario::builtin;

#[test]
fn memory_account_covers_the_lists_and_fits_in_the_peak() {
    let sc = builtin::load("hydrostatic", &[]).expect("scenario");
    let mut sim = nureru::run::simulation(&sc).expect("geometry");
    for _ in 0..5 {
        sim.step().expect("step");
    }
    let m = sim.memory_use();
    let ctx = sim.surface_context();
    // Every listed pair is a u32, every list a start and a near end, every query an index.
    let listed = 4 * (ctx.nl.pairs() + 3 * ctx.nl.len());
    assert!(ctx.nl.pairs() > 100_000, "{} pairs", ctx.nl.pairs());
    assert!(
        m.neighbour_lists >= listed,
        "{} < {listed}",
        m.neighbour_lists
    );
    // The candidates (radius + skin) hold more pairs than the exact lists.
    assert!(m.verlet_candidates > m.neighbour_lists, "{m:?}");
    // Positions and velocities alone: 48 bytes a particle.
    assert!(m.particles >= 48 * sim.particles.len(), "{m:?}");
    assert!(m.ppe_matrix > 12 * ctx.nl.len(), "{m:?}");
    let peak = peak_memory_mb().expect("VmHWM on Linux");
    let total = m.total() as f64 / 1048576.0;
    assert!(
        total <= peak,
        "accounted {total:.1} MB above the peak {peak:.1} MB"
    );
}
