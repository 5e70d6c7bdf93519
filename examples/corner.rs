use nureru::scenario::Scenario;
use nureru::step::Simulation;
fn main() {
    let text = std::fs::read_to_string("/tmp/hs12.toml").unwrap();
    let sc = Scenario::from_toml(&text, "x").unwrap();
    let mut sim = Simulation::new(sc).unwrap();
    let l0 = 1e-3;
    let stop: u64 = std::env::args()
        .nth(1)
        .map(|s| s.parse().unwrap())
        .unwrap_or(100);
    let id: u32 = std::env::args()
        .nth(2)
        .map(|s| s.parse().unwrap())
        .unwrap_or(1584);
    for k in 0..stop + 1 {
        let r = sim.step();
        if k + 2 >= stop {
            let p = &sim.particles;
            let i = p.id.iter().position(|&x| x == id).unwrap();
            let x = p.pos[i] / l0;
            println!(
                "step {} {:?}: ({:.3},{:.3},{:.3}) P={:.3} n={:.4} fs={} u={:?}",
                sim.steps,
                r.is_ok(),
                x.x,
                x.y,
                x.z,
                p.press[i],
                sim.number_density[i],
                sim.free_surface[i] as u8,
                p.vel[i].as_slice()
            );
            for j in 0..p.len() {
                let d = (p.pos[j] - p.pos[i]) / l0;
                if j != i && d.norm() < 1.3 {
                    println!(
                        "   nbr {:?} d=({:.3},{:.3},{:.3}) |d|={:.3} P={:.3} fs={}",
                        p.kind[j],
                        d.x,
                        d.y,
                        d.z,
                        d.norm(),
                        p.press[j],
                        sim.free_surface[j] as u8
                    );
                }
            }
        }
        if r.is_err() {
            break;
        }
    }
}
