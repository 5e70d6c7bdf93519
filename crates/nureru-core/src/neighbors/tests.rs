use super::*;

/// Verlet candidates within 3.1 + 0.6 built once on a grid made for 3.1 (as in a run),
/// particles moved by less than half the skin, then filtered: exactly the brute-force
/// lists at the new positions, near part first.
#[test]
fn filtered_candidates_match_brute_force_after_a_move() {
    let mut u = crate::test_rng::uniform(987654321);
    let mut rnd = || u() - 0.5;
    let mut pos = Vec::new();
    for i in 0..9 {
        for j in 0..8 {
            for k in 0..7 {
                let jitter = Vec3::new(0.6 * rnd(), 0.6 * rnd(), 0.6 * rnd());
                pos.push(Vec3::new(i as f64, j as f64, k as f64) + jitter);
            }
        }
    }
    // The grid is made for 3.1, as in a run; the candidates reach further.
    let grid = CellGrid::new(Vec3::new(-2.0, -2.0, -2.0), Vec3::new(11.0, 10.0, 9.0), 3.1);
    let bins = Bins::build(&grid, &pos, 0..pos.len());
    let q: Vec<u32> = (0..pos.len() as u32).collect();
    let cand = NeighborLists::build(&grid, &pos, &[&bins], q, 3.7 * 3.7, 3.7 * 3.7);
    // Each coordinate moves by at most 0.17, so each particle by < 0.3 = skin / 2.
    let moved: Vec<Vec3> = pos
        .iter()
        .map(|p| p + Vec3::new(0.34 * rnd(), 0.34 * rnd(), 0.34 * rnd()))
        .collect();
    let slots: Vec<u32> = (0..pos.len() as u32).step_by(2).collect();
    let nl = cand.filtered(&slots, &moved, 2.1 * 2.1, 3.1 * 3.1);
    assert_eq!(nl.len(), slots.len());
    for (k, &qi) in nl.query.iter().enumerate() {
        let bf = |lo: f64, hi: f64| -> Vec<u32> {
            (0..moved.len() as u32)
                .filter(|&j| {
                    let d = (moved[j as usize] - moved[qi as usize]).norm();
                    j != qi && d >= lo && d < hi
                })
                .collect()
        };
        let mut near = nl.near(k).to_vec();
        near.sort();
        assert_eq!(near, bf(0.0, 2.1));
        let mut far = nl.all(k)[nl.near(k).len()..].to_vec();
        far.sort();
        assert_eq!(far, bf(2.1, 3.1));
    }
}

/// A query near the bottom of its cell and a partner 3.3 below it: the cells within
/// two of the query's reach only 3.1 down, so a candidate radius of 3.7 must scan
/// further. After the partner moves up by 0.25 it is a 3.05 neighbour.
#[test]
fn candidates_beyond_the_grid_radius_are_found() {
    let grid = CellGrid::new(Vec3::zeros(), Vec3::new(10.0, 10.0, 10.0), 3.1);
    let mut pos = vec![Vec3::new(5.0, 5.0, 3.0 * 1.55 + 0.01)];
    pos.push(pos[0] - Vec3::new(0.0, 0.0, 3.3));
    let bins = Bins::build(&grid, &pos, 0..2);
    let cand = NeighborLists::build(&grid, &pos, &[&bins], vec![0], 3.7 * 3.7, 3.7 * 3.7);
    assert_eq!(cand.all(0), &[1]);
    pos[1].z += 0.25;
    let nl = cand.filtered(&[0], &pos, 2.1 * 2.1, 3.1 * 3.1);
    assert_eq!((nl.near(0).len(), nl.all(0)), (0, &[1u32][..]));
}

#[test]
fn cell_lists_match_brute_force() {
    // Perturbed lattice, deterministic pseudo-random offsets.
    let mut pos = Vec::new();
    let mut u = crate::test_rng::uniform(12345);
    let mut rnd = || u() - 0.5;
    for i in 0..9 {
        for j in 0..8 {
            for k in 0..7 {
                pos.push(Vec3::new(
                    i as f64 + 0.3 * rnd(),
                    j as f64 + 0.3 * rnd(),
                    k as f64 + 0.3 * rnd(),
                ));
            }
        }
    }
    let grid = CellGrid::new(Vec3::new(-1.0, -1.0, -1.0), Vec3::new(10.0, 9.0, 8.0), 3.1);
    let half = pos.len() / 2;
    let a = Bins::build(&grid, &pos, 0..half);
    let b = Bins::build(&grid, &pos, half..pos.len());
    let q: Vec<u32> = (0..pos.len() as u32).step_by(3).collect();
    let nl = NeighborLists::build(&grid, &pos, &[&a, &b], q.clone(), 2.1 * 2.1, 3.1 * 3.1);
    for (slot, &qi) in q.iter().enumerate() {
        let mut near: Vec<u32> = nl.near(slot).to_vec();
        let mut all: Vec<u32> = nl.all(slot).to_vec();
        near.sort();
        all.sort();
        let bf = |r: f64| -> Vec<u32> {
            (0..pos.len() as u32)
                .filter(|&j| j != qi && (pos[j as usize] - pos[qi as usize]).norm() < r)
                .collect()
        };
        assert_eq!(near, bf(2.1));
        assert_eq!(all, bf(3.1));
    }
}

/// The transposed lists of some target particles hold, in query order, exactly the query
/// particles within the radius of each target (what a search from the targets among the
/// queries would find).
#[test]
fn transposed_lists_match_brute_force() {
    let mut u = crate::test_rng::uniform(777);
    let pos: Vec<Vec3> = (0..400)
        .map(|_| Vec3::new(8.0 * u(), 8.0 * u(), 6.0 * u()))
        .collect();
    let grid = CellGrid::new(Vec3::repeat(-1.0), Vec3::new(9.0, 9.0, 7.0), 3.5);
    let bins = Bins::build(&grid, &pos, 0..pos.len());
    let r2 = 3.5 * 3.5;
    let queries: Vec<u32> = (0..300).collect();
    let nl = NeighborLists::build(&grid, &pos, &[&bins], queries, r2, r2);
    let targets: Vec<u32> = (250..400).step_by(7).collect();
    let t = nl.transposed(targets.clone(), pos.len());
    assert_eq!(t.query, targets);
    for (slot, &ti) in targets.iter().enumerate() {
        let expect: Vec<u32> = (0..300u32)
            .filter(|&q| q != ti && (pos[q as usize] - pos[ti as usize]).norm_squared() < r2)
            .collect();
        assert!(!expect.is_empty());
        assert_eq!(t.all(slot), expect.as_slice(), "target {ti}");
        assert_eq!(t.near(slot), t.all(slot));
    }
}
