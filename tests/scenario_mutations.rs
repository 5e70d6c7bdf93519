//! Random mutations of every built-in scenario fed to the parser and validator (issue 28's
//! property test): extreme and nonsense values, deleted, duplicated and truncated lines.
//! Nothing panics, nothing hangs, and every rejection names a key or a line.

use nureru::scenario::{Scenario, builtin};

/// Deterministic 64-bit LCG (Knuth's MMIX constants).
struct Rng(u64);

impl Rng {
    fn below(&mut self, n: usize) -> usize {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 33) % n.max(1) as u64) as usize
    }
}

/// Values a hostile user might type.
const VALUES: &[&str] = &[
    "nan",
    "inf",
    "-inf",
    "0",
    "-1",
    "-0.0",
    "1e300",
    "1e-300",
    "-1e300",
    "5e-324",
    "18446744073709551615",
    "-9223372036854775808",
    "4294967295",
    "1000000",
    "0.5",
    "\"x\"",
    "[]",
    "[nan, nan, nan]",
    "[1e300, 1e300, 1e300]",
    "[-1.0, -1.0, -1.0]",
    "[0, 0]",
    "[1000000, 1000000]",
    "[4294967295, 4294967295]",
    "true",
    "{}",
    "2",
    "1e-6",
    "1e-7",
];

/// One mutation of `text`.
fn mutate(text: &str, rng: &mut Rng) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    if lines.is_empty() {
        return format!("{text}x = 1\n");
    }
    let i = rng.below(lines.len());
    match rng.below(6) {
        // Replace a value (most mutations: the validator is what is under test).
        0..=2 => {
            let assigns: Vec<usize> = (0..lines.len())
                .filter(|&k| lines[k].contains('=') && !lines[k].trim_start().starts_with('#'))
                .collect();
            if let Some(&k) = assigns.get(rng.below(assigns.len().max(1))) {
                let key = lines[k].split('=').next().unwrap_or("").to_string();
                lines[k] = format!("{key}= {}", VALUES[rng.below(VALUES.len())]);
            }
        }
        3 => {
            lines.remove(i);
        }
        4 => {
            let l = lines[i].clone();
            lines.insert(i, l);
        }
        _ => {
            let cut = rng.below(text.len().max(1));
            let mut end = cut;
            while !text.is_char_boundary(end) {
                end -= 1;
            }
            return text[..end].to_string();
        }
    }
    lines.join("\n") + "\n"
}

#[test]
fn mutated_builtin_scenarios_never_panic_and_every_error_names_a_key_or_line() {
    let mut rng = Rng(0x5eed);
    let mut rejected = 0;
    let started = std::time::Instant::now();
    for (name, text) in builtin::SCENARIOS {
        for m in 0..300 {
            // Up to three mutations on top of each other.
            let mut t = text.to_string();
            for _ in 0..=rng.below(3) {
                t = mutate(&t, &mut rng);
            }
            let origin = format!("{name}-{m}.toml");
            let result = std::panic::catch_unwind(|| Scenario::from_toml(&t, &origin));
            let Ok(result) = result else {
                panic!("the validator panicked on mutation {m} of {name}:\n{t}");
            };
            if let Err(e) = result {
                rejected += 1;
                let msg = e.to_string();
                assert!(
                    e.line().is_some() && msg.starts_with(&origin),
                    "no line for mutation {m} of {name}: {msg}\n{t}"
                );
                assert!(msg.len() < 2000, "overlong message: {msg}");
            }
        }
    }
    // Most mutations break something; a test that rejects nothing tests nothing.
    assert!(rejected > 1000, "only {rejected} rejections");
    assert!(started.elapsed().as_secs() < 60, "{:?}", started.elapsed());
}
