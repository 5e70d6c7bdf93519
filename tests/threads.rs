//! `nureru --threads N`: the command runs on N worker threads (summary.json `threads`), the
//! default solver gives the same frames bit for bit on one thread and on two, and N = 0 is
//! refused as bad input.

mod common;

use common::{BASE, nureru, scratch};

fn summary(dir: &std::path::Path) -> serde_json::Value {
    let text = std::fs::read_to_string(dir.join("summary.json")).expect("summary.json");
    serde_json::from_str(&text).expect("summary.json is JSON")
}

#[test]
fn threads_sets_the_pool_and_the_frames_do_not_depend_on_it() {
    let dir = scratch("threads");
    let sc = BASE.replace("steps = 1\n", "steps = 30\n")
        + "\n[output]\nframe_interval = 1.5e-4\nseries_every = 5\n";
    std::fs::write(dir.join("s.toml"), sc).unwrap();
    let mut frames = Vec::new();
    for n in ["1", "2"] {
        let out = format!("out{n}");
        let (o, _) = nureru(
            &dir,
            &["--threads", n, "run", "s.toml", "--out", &out, "-q"],
        );
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let s = summary(&dir.join(&out));
        assert_eq!(s["threads"].as_u64(), Some(n.parse().unwrap()), "{s}");
        assert_eq!(s["steps"].as_u64(), Some(30), "{s}");
        let last = std::fs::read(dir.join(&out).join("frames/fluid_000002.vtu")).expect("frame");
        frames.push(last);
    }
    assert!(frames[0].len() > 1000, "{} bytes", frames[0].len());
    assert!(
        frames[0] == frames[1],
        "the last frame differs between 1 and 2 threads"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn zero_threads_is_bad_input() {
    let dir = scratch("threads0");
    let (o, _) = nureru(&dir, &["--threads", "0", "scenarios"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("--threads"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}
