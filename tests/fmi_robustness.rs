//! Robustness of the FMU through its C ABI, besides the fuzzer (`fmi_fuzz.rs`):
//! - numerical faults: a run made unstable with legal parameters ends its step with
//!   fmi2Discard and a log line naming the vehicle or coupler and the quantity; no step that
//!   returned fmi2OK leaves a NaN or an infinity in any output;
//! - absurd step sizes and communication points are refused at once;
//! - 8 instances stepped from 8 threads at once match each run alone, bit for bit, at every
//!   step; instantiating and freeing 10⁴ times keeps the resident set flat;
//! - a long run (one hour of simulated time, brake/release cycles and traction) never
//!   returns anything but fmi2OK and keeps memory flat;
//! - serialized states: every bit flip, every truncation, wrong versions, other formations
//!   and forged values are refused with a message; states serialized at random points
//!   continue bit-identically in a fresh instance;
//! - FMU-state pointers: a double free, a state of another instance, a state freed with its
//!   instance are refused; states left unfreed go with their instance.
//!
//! The tests of this file run one at a time (they share the `SERIAL` lock) so that the
//! resident-set measurements see only their own allocations.

mod fmi_support;

use std::sync::{Barrier, Mutex, MutexGuard, OnceLock};
use std::time::Instant;

use fmi_support::*;
use heavy_haul_train::fmi::*;
use heavy_haul_train::hash::fnv1a_64;
use heavy_haul_train::variables::VarType;

static SERIAL: Mutex<()> = Mutex::new(());

fn serial() -> MutexGuard<'static, ()> {
    SERIAL.lock().unwrap_or_else(|e| e.into_inner())
}

fn root() -> std::path::PathBuf {
    tmp_root("fmi_robustness")
}

fn default() -> &'static Formation {
    static F: OnceLock<Formation> = OnceLock::new();
    F.get_or_init(|| default_formation(&root().join("default")))
}

fn small() -> &'static Formation {
    static F: OnceLock<Formation> = OnceLock::new();
    F.get_or_init(|| {
        Formation::make(
            &root().join("small"),
            &formation_toml("small", &[("HXD1", 1), ("C80_loaded", 4)], &[1, 3, 5]),
        )
    })
}

fn env_f64(name: &str) -> Option<f64> {
    std::env::var(name).ok()?.trim().parse().ok()
}

/// The names of the Real variables (in value-reference order of `Fmu::real_vrs`).
fn real_names(f: &Formation) -> Vec<String> {
    f.vrs(VarType::Real)
        .iter()
        .map(|&vr| f.table.variables[vr as usize].name.clone())
        .collect()
}

fn assert_finite(f: &Formation, snap: &Snapshot, when: &str) {
    if let Some(i) = snap
        .reals
        .iter()
        .position(|&b| !f64::from_bits(b).is_finite())
    {
        panic!(
            "{when}: {} = {}",
            real_names(f)[i],
            f64::from_bits(snap.reals[i])
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Numerical faults

/// Legal parameters at the ends of their ranges once made the explicit part of the scheme
/// unstable past full draft-gear stroke: the stiffest chassis (10¹⁰ N/m) with the longest
/// internal step (10 ms) is far beyond ω·h < 2 for a 20 t wagon; no switching band, the most
/// slack, the top speed and a fully braked head then drove the gears home, and the run
/// diverged within seconds (an fmi2Discard). Since issue 23 the model steps no longer than
/// half the stability limit of its stiffest connection on its lightest vehicle: the same runs,
/// with communication steps of 10 ms to 0.5 s, stay finite at every step for 20 s. (The
/// discard life cycle itself is tested on a state made non-finite by hand:
/// `a_non_finite_step_gives_discard_terminated_and_step_failed` in src/fmi/instance.rs.)
#[test]
fn parameters_at_the_ends_of_their_ranges_run_stably() {
    let _s = serial();
    let f = Formation::make(
        &root().join("unstable"),
        &formation_toml(
            "unstable",
            &[("HXD1", 1), ("C80_empty", 2), ("C80_loaded", 8)],
            &[1],
        ),
    );
    for h in [0.01, 0.05, 0.5] {
        for ks in [1e10, 3e9] {
            let fmu = Fmu::new(&f);
            unsafe {
                fmu.ok(fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0), "setup");
                fmu.ok(fmi2EnterInitializationMode(fmu.c), "enter");
            }
            for (name, v) in [
                ("solver.step_size", 0.01),
                ("coupler.chassis_stiffness", ks),
                ("coupler.slack", 0.2),
                ("coupler.switching_speed", 1e-6),
                ("v0", 50.0),
                ("brake.shoe_friction_scale", 5.0),
            ] {
                fmu.ok(fmu.set_reals(&[f.vr(name)], &[v]), name);
            }
            unsafe { fmu.ok(fmi2ExitInitializationMode(fmu.c), "exit") };
            fmu.ok(
                fmu.set_reals(
                    &[f.vr("vehicle[1].bc_pressure"), f.vr("loco[1].force")],
                    &[1e6, -461e3],
                ),
                "inputs",
            );
            let mut t = 0.0;
            for _ in 0..(20.0 / h) as usize {
                fmu.ok(fmu.step(t, h), &format!("h = {h}, K_s = {ks}, t = {t}"));
                t += h;
                assert_finite(
                    &f,
                    &fmu.snapshot(),
                    &format!("h = {h}, K_s = {ks}, t = {t}"),
                );
                assert!(fmu.log.take().is_empty());
            }
            // The gears were driven home: past full stroke, on the chassis stiffness.
            let peak = (1..=10)
                .map(|j| fmu.reals(&[f.vr(&format!("coupler[{j}].max_compression"))])[0])
                .fold(0.0, f64::max);
            println!("h = {h}, K_s = {ks}: peak compression {:.0} kN", peak / 1e3);
            assert!(peak > 2.27e6, "h = {h}, K_s = {ks}: {peak} N");
        }
    }
}

#[test]
fn absurd_step_sizes_and_communication_points_are_refused_at_once() {
    let _s = serial();
    let f = default();
    let fmu = Fmu::new(f);
    fmu.init(0.0);
    fmu.ok(fmu.step(0.0, 0.5), "step");
    let before = fmu.snapshot();
    let started = Instant::now();
    for (t, h, needle) in [
        // Past 2⁶⁴ internal steps, the step count used to saturate: an endless loop.
        (0.5, 1e300, "at most"),
        (0.5, f64::MAX, "at most"),
        (0.5, 1e8, "at most"),
        // A NaN communication point used to be taken (the comparison was false).
        (f64::NAN, 0.1, "currentCommunicationPoint = NaN"),
        (f64::INFINITY, 0.1, "currentCommunicationPoint = inf"),
        (0.5, f64::NAN, "communicationStepSize = NaN"),
        (0.5, -5e-324, "communicationStepSize"),
        (0.5, 0.0, "communicationStepSize"),
    ] {
        assert_eq!(fmu.step(t, h), fmi2Error, "t = {t}, h = {h}");
        let records = fmu.log.take();
        assert_eq!(records.len(), 1);
        assert!(records[0].message.contains(needle), "{records:#?}");
        assert_eq!(fmu.last_successful_time(), 0.5);
        assert_eq!(fmu.snapshot(), before);
    }
    assert!(started.elapsed().as_secs_f64() < 5.0);
    // Tiny steps are steps.
    let mut t = 0.5;
    for h in [5e-324, 1e-300, f64::MIN_POSITIVE, 1e-12] {
        fmu.ok(fmu.step(t, h), "tiny step");
        t += h;
        assert_eq!(fmu.last_successful_time(), t);
        assert_finite(f, &fmu.snapshot(), &format!("after h = {h}"));
    }
}

// ---------------------------------------------------------------------------------------------
// Threads and memory

/// Instance `which`'s inputs at communication step k: a brake wave from the head whose speed,
/// level and timing depend on `which`, gradients and locomotive forces.
fn scenario(f: &Formation, which: usize, k: usize, h: f64) -> (Vec<u32>, Vec<f64>) {
    let t = k as f64 * h;
    let n = f.vehicles();
    let mut vrs = Vec::with_capacity(2 * n + 2);
    let mut values = Vec::with_capacity(2 * n + 2);
    let w = which as f64;
    for i in 1..=n {
        vrs.push(f.vr(&format!("vehicle[{i}].bc_pressure")));
        let arrival = 0.3 * w + i as f64 / (150.0 + 20.0 * w);
        values.push(if t < arrival {
            0.0
        } else {
            (120e3 * (t - arrival) + 50e3).min(300e3 + 15e3 * w)
        });
        vrs.push(f.vr(&format!("vehicle[{i}].gradient")));
        values.push(((i + which) % 7) as f64 * 0.001 - 0.003);
    }
    for k in 1..=f.config.locomotives.len() {
        vrs.push(f.vr(&format!("loco[{k}].force")));
        values.push(-50e3 * w);
    }
    (vrs, values)
}

/// Runs `steps` steps of instance `which`'s scenario; the hash of every variable after each.
fn run_and_hash(fmu: &Fmu, f: &Formation, which: usize, steps: usize, h: f64) -> Vec<u64> {
    fmu.init(0.0);
    (0..steps)
        .map(|k| {
            let (vrs, values) = scenario(f, which, k, h);
            fmu.ok(fmu.set_reals(&vrs, &values), "inputs");
            fmu.ok(fmu.step(k as f64 * h, h), "step");
            snapshot_hash(&fmu.snapshot())
        })
        .collect()
}

fn snapshot_hash(s: &Snapshot) -> u64 {
    let mut bytes = Vec::with_capacity(8 * s.reals.len() + 4 * s.integers.len());
    s.reals.iter().for_each(|x| bytes.extend(x.to_le_bytes()));
    s.integers
        .iter()
        .for_each(|x| bytes.extend(x.to_le_bytes()));
    s.booleans
        .iter()
        .for_each(|x| bytes.extend(x.to_le_bytes()));
    fnv1a_64(&bytes)
}

#[test]
fn eight_instances_on_eight_threads_match_each_run_alone_at_every_step() {
    let _s = serial();
    let f = default();
    const N: usize = 8;
    let (steps, h) = (100, 0.05);
    let alone: Vec<Vec<u64>> = (0..N)
        .map(|w| run_and_hash(&Fmu::new(f), f, w, steps, h))
        .collect();
    // Different scenarios give different runs (so that mixing them up would show).
    for w in 1..N {
        assert_ne!(alone[w].last(), alone[0].last());
    }
    let barrier = Barrier::new(N);
    let together: Vec<Vec<u64>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..N)
            .map(|w| {
                let fmu = Fmu::new(f);
                let barrier = &barrier;
                s.spawn(move || {
                    barrier.wait();
                    run_and_hash(&fmu, f, w, steps, h)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for w in 0..N {
        assert_eq!(together[w], alone[w], "instance {w}");
    }
}

/// One life of an instance, leaving FMU states unfreed for fmi2FreeInstance to free.
fn instance_life(f: &Formation, k: usize) {
    let fmu = Fmu::new(f);
    fmu.init(0.0);
    fmu.ok(fmu.step(0.0, 0.01 + (k % 5) as f64 * 0.01), "step");
    let s = fmu.get_state();
    let bytes = fmu.serialize(s);
    let (status, t) = fmu.deserialize(&bytes);
    fmu.ok(status, "deserialize");
    if k % 2 == 0 {
        fmu.free_state(s);
    }
    // t (and s for odd k) stay: fmi2FreeInstance must free them.
    let _ = t;
    assert_eq!(fmu.set_reals(&[0], &[f64::NAN]), fmi2Error);
    assert_eq!(fmu.log.take().len(), 1);
    drop(fmu);
}

fn rss_growth(f: &Formation, warm_up: usize, lives: usize) -> (u64, u64) {
    for k in 0..warm_up {
        instance_life(f, k);
    }
    let before = rss_bytes();
    for k in 0..lives {
        instance_life(f, k);
    }
    let after = rss_bytes();
    (before, after)
}

/// Bound on the growth of the resident set over the loops [bytes]. A leak of one small FMU
/// state per life (≈ 1.3 kB for the 5-vehicle train) would add 13 MB over 10⁴ lives, one
/// default-formation state (≈ 40 kB) 12 MB over 300; the allocator's own slack (arenas that
/// keep freed pages, fragmentation) stays well below 4 MB.
const RSS_BOUND: u64 = 4 << 20;

#[test]
fn instantiating_and_freeing_ten_thousand_times_keeps_memory_flat() {
    let _s = serial();
    let lives = env_f64("HHT_INSTANCE_LIVES").map_or(10_000, |x| x as usize);
    let (before, after) = rss_growth(small(), 500, lives);
    println!(
        "{lives} lives of a 5-vehicle instance: RSS {:.1} MiB -> {:.1} MiB",
        before as f64 / 1048576.0,
        after as f64 / 1048576.0
    );
    assert!(
        after <= before + RSS_BOUND,
        "RSS grew from {before} to {after} bytes"
    );
    let lives = lives / 33;
    let (before, after) = rss_growth(default(), 30, lives);
    println!(
        "{lives} lives of a 212-vehicle instance: RSS {:.1} MiB -> {:.1} MiB",
        before as f64 / 1048576.0,
        after as f64 / 1048576.0
    );
    assert!(
        after <= before + RSS_BOUND,
        "RSS grew from {before} to {after} bytes"
    );
}

// ---------------------------------------------------------------------------------------------
// A long run

/// Inputs of the long run at time t: cycles of 300 s — traction (both locomotives, 60 s),
/// coasting, a service brake application travelling from the head (150 kPa), release, dynamic
/// braking — on an undulating gradient.
fn long_run_inputs(f: &Formation, t: f64, vrs: &[u32], values: &mut [f64]) {
    let n = f.vehicles();
    let c = t % 300.0;
    let cycle = (t / 300.0).floor();
    let mut k = 0;
    for i in 0..n {
        let arrival = 60.0 + 90.0 + i as f64 / 250.0;
        let p = if (150.0..220.0).contains(&c) && c >= arrival - 60.0 {
            (100e3 * (c - (arrival - 60.0)) + 60e3).min(150e3)
        } else {
            0.0
        };
        values[k] = p;
        values[k + 1] = 0.004 * ((t / 400.0 + i as f64 / 50.0).sin()) + 0.002 * (cycle % 3.0 - 1.0);
        k += 2;
    }
    for _ in &f.config.locomotives {
        values[k] = if c < 60.0 {
            400e3
        } else if (240.0..280.0).contains(&c) {
            -200e3
        } else {
            0.0
        };
        k += 1;
    }
    assert_eq!(k, vrs.len());
}

#[test]
fn an_hour_of_brake_and_traction_cycles_stays_ok_and_keeps_memory_flat() {
    let _s = serial();
    let f = default();
    let seconds = env_f64("HHT_LONG_RUN_SECONDS").unwrap_or(3600.0);
    let h = 0.1;
    let fmu = Fmu::new(f);
    fmu.init(0.0);
    let (vrs, mut values) = scenario(f, 0, 0, h);
    let speeds: Vec<u32> = (1..=f.vehicles())
        .map(|i| f.vr(&format!("vehicle[{i}].v")))
        .collect();
    let started = Instant::now();
    let steps = (seconds / h).round() as usize;
    let mut rss_at_5_min = 0;
    let (mut min_v, mut max_v) = (f64::INFINITY, 0.0f64);
    let mut stops = 0;
    let mut was_stopped = false;
    let stopped = f.vr("train.stopped");
    for k in 0..steps {
        let t = k as f64 * h;
        long_run_inputs(f, t, &vrs, &mut values);
        fmu.ok(fmu.set_reals(&vrs, &values), "inputs");
        let status = fmu.step(t, h);
        assert_eq!(status, fmi2OK, "t = {t}: {:#?}", fmu.log.take());
        let v = fmu.reals(&speeds);
        assert!(v.iter().all(|x| x.is_finite()));
        min_v = min_v.min(v[0]);
        max_v = max_v.max(v[0]);
        let s = fmu.booleans(&[stopped])[0] == fmi2True;
        stops += usize::from(s && !was_stopped);
        was_stopped = s;
        if k % 600 == 0 {
            assert_finite(f, &fmu.snapshot(), &format!("t = {t}"));
        }
        if k == 3000 {
            rss_at_5_min = rss_bytes();
        }
    }
    let rss_end = rss_bytes();
    assert_eq!(fmu.last_successful_time(), steps as f64 * h);
    assert!(fmu.log.take().is_empty());
    let wall = started.elapsed().as_secs_f64();
    println!(
        "long run: {seconds} s simulated in {wall:.1} s ({:.0}x real time), head speed {min_v:.2}..{max_v:.2} m/s, {stops} stops, RSS at 5 min {:.1} MiB, at the end {:.1} MiB",
        seconds / wall,
        rss_at_5_min as f64 / 1048576.0,
        rss_end as f64 / 1048576.0
    );
    if steps > 3000 {
        // Flat: the stepping allocates nothing that stays (a leak of 100 bytes a step would
        // be 3 MB over the hour).
        assert!(
            rss_end <= rss_at_5_min + (1 << 20),
            "RSS {rss_at_5_min} -> {rss_end}"
        );
    }
    // The cycles did something: the train sped up, slowed down, stopped and started again.
    assert!(max_v > min_v + 2.0, "{min_v}..{max_v}");
}

// ---------------------------------------------------------------------------------------------
// Serialized states

/// A small instance's serialized state after a few steps, with its instance.
fn small_state() -> (Fmu, Vec<u8>) {
    let f = small();
    let fmu = Fmu::new(f);
    fmu.init(0.0);
    for k in 0..4 {
        let (vrs, values) = scenario(f, 1, k, 0.1);
        fmu.ok(fmu.set_reals(&vrs, &values), "inputs");
        fmu.ok(fmu.step(k as f64 * 0.1, 0.1), "step");
    }
    let bytes = fmu.serialized_state();
    (fmu, bytes)
}

/// Rewrites both checksums (as in fmi_abi.rs), so that only an edit itself can be detected.
fn reseal(bytes: &mut [u8]) {
    let n = bytes.len();
    let inner = &mut bytes[36..n - 8];
    let m = inner.len();
    let sum = fnv1a_64(&inner[..m - 8]);
    inner[m - 8..].copy_from_slice(&sum.to_le_bytes());
    let sum = fnv1a_64(&bytes[..n - 8]);
    bytes[n - 8..].copy_from_slice(&sum.to_le_bytes());
}

fn refused(fmu: &Fmu, bytes: &[u8], what: &str) -> String {
    let (status, s) = fmu.deserialize(bytes);
    assert_eq!(status, fmi2Error, "{what}");
    assert!(s.is_null(), "{what}");
    let records = fmu.log.take();
    assert_eq!(records.len(), 1, "{what}: {records:#?}");
    let r = &records[0];
    assert!(
        r.category == "logStatusError"
            && r.format == "%s"
            && r.message.starts_with("fmi2DeSerializeFMUstate: ")
            && r.message.len() > 40,
        "{what}: {r:?}"
    );
    r.message.clone()
}

#[test]
fn every_bit_flip_and_every_truncation_of_a_small_state_is_refused() {
    let _s = serial();
    let (fmu, good) = small_state();
    let before = fmu.snapshot();
    let bits = good.len() * 8;
    for bit in 0..bits {
        let mut b = good.clone();
        b[bit / 8] ^= 1 << (bit % 8);
        let m = refused(&fmu, &b, &format!("bit {bit}"));
        assert!(
            m.contains("checksum")
                || m.contains("marker")
                || m.contains("version")
                || m.contains("truncated"),
            "bit {bit}: {m}"
        );
    }
    for len in 0..good.len() {
        refused(&fmu, &good[..len], &format!("truncated to {len}"));
    }
    assert_eq!(fmu.snapshot(), before);
    println!(
        "{} bytes: {bits} bit flips and {} truncations refused",
        good.len(),
        good.len()
    );
}

#[test]
fn resealed_bit_flips_are_refused_or_give_a_sound_state() {
    let _s = serial();
    let (fmu, good) = small_state();
    let f = small();
    let n = good.len();
    let (mut accepted, mut refused_count) = (0, 0);
    // Every bit but those of the two checksums, with the checksums recomputed.
    for bit in 0..(n - 16) * 8 {
        let at = bit / 8;
        let at = if at >= n - 16 { at + 8 } else { at };
        let mut b = good.clone();
        b[at] ^= 1 << (bit % 8);
        reseal(&mut b);
        let (status, s) = fmu.deserialize(&b);
        let records = fmu.log.take();
        if status == fmi2OK {
            accepted += 1;
            assert!(records.is_empty());
            // A state the FMU takes is one it can run: restore it into a fresh instance, step.
            let g = Fmu::new(f);
            g.set_state(s);
            fmu.free_state(s);
            let mut t = f64::NAN;
            if unsafe { fmi2GetRealStatus(g.c, fmi2LastSuccessfulTime, &mut t) } == fmi2OK {
                let status = g.step(t, 0.05);
                assert!(status == fmi2OK || status == fmi2Discard || status == fmi2Error);
                if status == fmi2OK {
                    assert_finite(f, &g.snapshot(), &format!("after restoring flip {bit}"));
                }
            }
        } else {
            refused_count += 1;
            assert_eq!(status, fmi2Error);
            assert!(s.is_null());
            assert_eq!(records.len(), 1, "{records:#?}");
            assert!(records[0].message.starts_with("fmi2DeSerializeFMUstate: "));
        }
    }
    println!("resealed bit flips: {accepted} accepted (sound), {refused_count} refused");
    assert!(refused_count > 0 && accepted > 0);
}

/// Where the fields of a serialized state of `f` are: the payload starts at 64 (envelope and
/// model-state headers); `stations` is the number of brake stations.
struct Layout {
    stations: usize,
}

impl Layout {
    const PAYLOAD: usize = 36 + 28;
    /// Offset of the scalar parameter `k` after the station list: 0 profile.source,
    /// 1–4 profile, 5 v0, 6 slack, 7 switching speed, 8 chassis stiffness, 9 shoe friction
    /// scale, 10 step size, 11 wheel–rail friction, 12 irregularity scale, 13 focus.enabled,
    /// 14 irregularity.enabled, 15 track.elastic (state format 4).
    fn scalar(&self, k: usize) -> usize {
        Self::PAYLOAD + 8 + 8 + 8 + 8 * self.stations + 8 * k
    }
    fn first_station(&self) -> usize {
        Self::PAYLOAD + 8 + 8 + 8
    }
    /// The first item of list `k` after the scalars: 0 bc pressures, 1 gradients, 2 station
    /// pressures, 3 loco forces, 4 displacements, 5 speeds …; `lens` are the list lengths.
    fn list_item(&self, lens: &[usize], k: usize) -> usize {
        let mut at = self.scalar(16);
        for len in &lens[..k] {
            at += 8 + 8 * len;
        }
        at + 8
    }
}

#[test]
fn wrong_versions_other_formations_and_forged_values_are_refused_with_a_message() {
    let _s = serial();
    let (fmu, good) = small_state();
    let f = small();
    let put = |at: usize, v: &[u8]| {
        let mut b = good.clone();
        b[at..at + v.len()].copy_from_slice(v);
        reseal(&mut b);
        b
    };
    let layout = Layout {
        stations: f.config.stations.len(),
    };
    let n = f.vehicles();
    let lens = [
        n,
        n,
        f.config.stations.len(),
        f.config.locomotives.len(),
        n,
        n,
    ];
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        (
            "envelope version 2",
            put(8, &2u32.to_le_bytes()),
            "version 2",
        ),
        (
            "envelope version 0",
            put(8, &0u32.to_le_bytes()),
            "version 0",
        ),
        (
            "model state version 9",
            put(36 + 8, &9u32.to_le_bytes()),
            "version 9",
        ),
        ("unknown mode", put(12, &6u32.to_le_bytes()), "mode"),
        ("unknown flags", put(16, &8u32.to_le_bytes()), "flags"),
        (
            "NaN start time",
            put(20, &f64::NAN.to_le_bytes()),
            "start time",
        ),
        ("NaN model time", put(64, &f64::NAN.to_le_bytes()), "time"),
        (
            "zero step size",
            put(layout.scalar(10), &0.0f64.to_le_bytes()),
            "solver.step_size",
        ),
        (
            "negative slack",
            put(layout.scalar(6), &(-1.0f64).to_le_bytes()),
            "coupler.slack",
        ),
        (
            "infinite stiffness",
            put(layout.scalar(8), &f64::INFINITY.to_le_bytes()),
            "coupler.chassis_stiffness",
        ),
        (
            "v0 of 1000 m/s",
            put(layout.scalar(5), &1000.0f64.to_le_bytes()),
            "'v0'",
        ),
        (
            "brake source 4",
            put(Layout::PAYLOAD + 8, &4u64.to_le_bytes()),
            "brake.source",
        ),
        (
            "station beyond the train",
            put(layout.first_station(), &99u64.to_le_bytes()),
            "beyond",
        ),
        (
            "stations out of order",
            put(layout.first_station(), &4u64.to_le_bytes()),
            "increase",
        ),
        (
            "negative pressure",
            put(layout.list_item(&lens, 0), &(-5.0f64).to_le_bytes()),
            "bc_pressure",
        ),
        (
            "gradient 80 per mille",
            put(layout.list_item(&lens, 1) + 8, &0.08f64.to_le_bytes()),
            "gradient",
        ),
        (
            "NaN displacement",
            put(layout.list_item(&lens, 4), &f64::NAN.to_le_bytes()),
            "non-finite displacement",
        ),
        (
            "infinite speed",
            put(
                layout.list_item(&lens, 5) + 16,
                &f64::INFINITY.to_le_bytes(),
            ),
            "non-finite speed",
        ),
        (
            "list too long",
            put(
                layout.list_item(&lens, 0) - 8,
                &(n as u64 + 1).to_le_bytes(),
            ),
            "serialized",
        ),
    ];
    // Sanity of the layout: the good bytes hold the values where the cases write.
    let f64_at = |at: usize| f64::from_le_bytes(good[at..at + 8].try_into().unwrap());
    assert_eq!(f64_at(layout.scalar(10)), 5e-3);
    assert_eq!(f64_at(layout.scalar(5)), 80.0 / 3.6);
    for (what, bytes, needle) in &cases {
        let m = refused(&fmu, bytes, what);
        assert!(m.contains(needle), "{what}: {m}");
    }
    // Every other formation's states.
    for (name, groups, stations) in [
        ("one", &[("HXD1", 1)][..], &[1][..]),
        ("three", &[("HXD1", 1), ("C80_loaded", 2)][..], &[1, 3][..]),
        (
            "empties",
            &[("HXD1", 1), ("C80_empty", 4)][..],
            &[1, 3, 5][..],
        ),
    ] {
        let other = Formation::make(&root().join(name), &formation_toml(name, groups, stations));
        let o = Fmu::new(&other);
        o.init(0.0);
        let m = refused(&fmu, &o.serialized_state(), name);
        assert!(m.contains("another formation"), "{m}");
    }
    let d = Fmu::new(default());
    let m = refused(&fmu, &d.serialized_state(), "default formation");
    assert!(m.contains("another formation"), "{m}");
    // The good bytes still work.
    let (status, s) = fmu.deserialize(&good);
    fmu.ok(status, "the good bytes");
    fmu.free_state(s);
    println!(
        "{} forged or foreign states refused, each with its message",
        cases.len() + 4
    );
}

#[test]
fn states_serialized_at_random_points_continue_bit_identically_in_a_fresh_instance() {
    let _s = serial();
    let f = default();
    let (steps, h) = (240, 0.05);
    let mut rng = Rng::new(0x5eed_5747);
    // The reference run, serialized after every step, and the hash of every variable.
    let reference = Fmu::new(f);
    let mut before_init = vec![reference.serialized_state()];
    unsafe {
        reference.ok(
            fmi2SetupExperiment(reference.c, 0, 0.0, 0.0, 0, 0.0),
            "setup",
        );
        reference.ok(fmi2EnterInitializationMode(reference.c), "enter");
    }
    reference.ok(reference.set_reals(&[f.vr("v0")], &[17.5]), "v0");
    before_init.push(reference.serialized_state());
    unsafe { reference.ok(fmi2ExitInitializationMode(reference.c), "exit") };
    let mut bytes = vec![reference.serialized_state()];
    let mut hashes = Vec::new();
    for k in 0..steps {
        let (vrs, values) = scenario(f, 3, k, h);
        reference.ok(reference.set_reals(&vrs, &values), "inputs");
        reference.ok(reference.step(k as f64 * h, h), "step");
        hashes.push(snapshot_hash(&reference.snapshot()));
        bytes.push(reference.serialized_state());
    }
    // Random points: restore into a fresh instance, continue, compare at every step.
    let mut points: Vec<usize> = (0..10).map(|_| rng.below(steps)).collect();
    points.extend([0, steps - 1]);
    for &k in &points {
        let g = Fmu::new(f);
        let (status, s) = g.deserialize(&bytes[k]);
        g.ok(status, "deserialize");
        g.set_state(s);
        g.free_state(s);
        assert_eq!(g.serialized_state(), bytes[k], "re-serialized at {k}");
        for (j, &hash) in hashes.iter().enumerate().skip(k) {
            let (vrs, values) = scenario(f, 3, j, h);
            g.ok(g.set_reals(&vrs, &values), "inputs");
            g.ok(g.step(j as f64 * h, h), "step");
            assert_eq!(
                snapshot_hash(&g.snapshot()),
                hash,
                "from point {k}, step {j}"
            );
        }
    }
    // States from before and during initialization go on with the same calls.
    for (i, b) in before_init.iter().enumerate() {
        let g = Fmu::new(f);
        let (status, s) = g.deserialize(b);
        g.ok(status, "deserialize");
        g.set_state(s);
        g.free_state(s);
        unsafe {
            if i == 0 {
                g.ok(fmi2SetupExperiment(g.c, 0, 0.0, 0.0, 0, 0.0), "setup");
                g.ok(fmi2EnterInitializationMode(g.c), "enter");
                g.ok(g.set_reals(&[f.vr("v0")], &[17.5]), "v0");
            }
            g.ok(fmi2ExitInitializationMode(g.c), "exit");
        }
        assert_eq!(
            g.serialized_state(),
            bytes[0],
            "state {i} before the first step"
        );
    }
    println!(
        "{} restore points, {} steps compared",
        points.len(),
        points.iter().map(|k| steps - k).sum::<usize>()
    );
}

// ---------------------------------------------------------------------------------------------
// FMU-state pointers

#[test]
fn misused_state_pointers_are_refused_with_a_message() {
    let _s = serial();
    let f = small();
    let a = Fmu::new(f);
    let b = Fmu::new(f);
    a.init(0.0);
    b.init(0.0);
    let error = |fmu: &Fmu, status: fmi2Status, needle: &str| {
        assert_eq!(status, fmi2Error);
        let r = fmu.log.take();
        assert_eq!(r.len(), 1, "{r:#?}");
        assert!(r[0].message.contains(needle), "{}", r[0].message);
    };
    // A double free through a copy of the pointer.
    let s = a.get_state();
    let mut copy = s;
    a.free_state(s);
    error(
        &a,
        unsafe { fmi2FreeFMUstate(a.c, &mut copy) },
        "has been freed",
    );
    error(&a, unsafe { fmi2SetFMUstate(a.c, copy) }, "has been freed");
    let mut size = 0;
    error(
        &a,
        unsafe { fmi2SerializedFMUstateSize(a.c, copy, &mut size) },
        "has been freed",
    );
    // fmi2GetFMUstate into a slot that holds a freed (or never issued) pointer.
    error(
        &a,
        unsafe { fmi2GetFMUstate(a.c, &mut copy) },
        "has been freed",
    );
    // Memory that looks like a state: every word is the FMU's state tag.
    let mut word = [0x4848_5446_4d55_7374u64; 32];
    let mut forged = word.as_mut_ptr() as fmi2FMUstate;
    error(
        &a,
        unsafe { fmi2SetFMUstate(a.c, forged) },
        "not made by this FMU",
    );
    error(
        &a,
        unsafe { fmi2FreeFMUstate(a.c, &mut forged) },
        "not made by this FMU",
    );
    // A state of another instance: it may be set (same formation), not freed.
    let t = a.get_state();
    b.set_state(t);
    let mut t2 = t;
    error(
        &b,
        unsafe { fmi2FreeFMUstate(b.c, &mut t2) },
        "another instance",
    );
    // A state freed with its instance is refused, not used.
    drop(a);
    error(&b, unsafe { fmi2SetFMUstate(b.c, t) }, "has been freed");
    // b goes on.
    b.ok(b.step(0.0, 0.1), "step");
}
