//! Tolerance (Monte Carlo) studies and sharded runs, end to end on the fixtures.

#![allow(clippy::float_cmp, clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use ride_core::vehicle::{Override, VehicleDoc};
use ride_spectral::RoadMetric;
use ride_study::{Shard, Study, StudyOutput, merge};
use std::path::{Path, PathBuf};

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}

/// A tolerance study of the Table 1 quarter car written to a temporary folder: `tolerances`
/// are `[[study.tolerance]]` tables, `extra` more TOML after them.
fn quarter_car_study(name: &str, samples: usize, tolerances: &str, extra: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ride-mc-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = fixtures();
    let text = format!(
        "[study]\nvehicle = \"{}\"\nstevens = \"{}\"\nf_min = 2.0\nf_max = 8.0\npoints = 7\n\
         metrics = [\"seat_accel_rms_wk\", \"suspension_travel_rms\"]\n\
         [study.road]\nclass = \"C\"\nspeed = 20.0\n\
         [study.monte_carlo]\nsamples = {samples}\nseed = 11\n{tolerances}\n{extra}",
        f.join("vehicles/quarter-car-kelvin-voigt.toml").display(),
        f.join("stevens/synthetic-params.csv").display(),
    );
    let p = dir.join(format!("{name}.toml"));
    std::fs::write(&p, text).unwrap();
    p
}

const TWO_KEYS: &str = "[[study.tolerance]]\nkey = \"suspension.damping\"\ndistribution = \"normal\"\nsd = 0.005\n\
     [[study.tolerance]]\nkey = \"suspension.stiffness\"\ndistribution = \"uniform\"\nrange = 0.008\n";

fn run(st: &Study, shard: Shard) -> StudyOutput {
    st.run(shard, &|| {}).unwrap()
}

#[test]
fn samples_are_the_same_whatever_the_thread_count_and_the_split() {
    let st = Study::read(&quarter_car_study("threads", 24, TWO_KEYS, "")).unwrap();
    let pool = |n| rayon::ThreadPoolBuilder::new().num_threads(n).build().unwrap();
    let one = pool(1).install(|| run(&st, Shard::WHOLE));
    let two = pool(2).install(|| run(&st, Shard::WHOLE));
    assert_eq!(one, two);
    assert_eq!(one.samples.len(), 24);
    assert!(one.samples.iter().enumerate().all(|(i, s)| s.index == i));
    // three shards, given out of order, merge into the whole run
    let parts = [3, 1, 2]
        .map(|k| (PathBuf::from(format!("s{k}.json")), run(&st, Shard { index: k, count: 3 })));
    assert_eq!(parts[1].1.variants.len(), 1, "the baseline is in the first shard");
    assert!(parts[0].1.variants.is_empty());
    let merged = merge(parts.to_vec()).unwrap();
    assert_eq!(merged, one);
    assert_eq!(merged.summary(), one.summary());
    // a missing or repeated shard is named
    let e = merge(parts[..2].to_vec()).unwrap_err().to_string();
    assert!(e.contains("shards missing: 2/3"), "{e}");
    let e = merge(vec![parts[0].clone(), parts[0].clone()]).unwrap_err().to_string();
    assert!(e.contains("shard 3/3 is also s3.json"), "{e}");
    // a shard of another study (another seed) is refused
    let other = Study::read(&quarter_car_study("threads2", 24, TWO_KEYS, "")).unwrap();
    let mut foreign = parts.to_vec();
    let text =
        std::fs::read_to_string(&other.info.study).unwrap().replace("seed = 11", "seed = 12");
    std::fs::write(&other.info.study, text).unwrap();
    let other = Study::read(&other.info.study).unwrap();
    foreign[0].1 = run(&other, Shard { index: 3, count: 3 });
    let e = merge(foreign).unwrap_err().to_string();
    assert!(e.contains("s3.json") && e.contains("another study"), "{e}");
}

#[test]
fn sensitivities_of_a_near_linear_metric_match_its_gradient() {
    // tolerances of 0.5 % and 0.8 %: the metric is linear in the keys to O(δ²), so the
    // regression's slopes are its gradient, computed here independently by central differences
    let path = quarter_car_study("src", 60, TWO_KEYS, "");
    let st = Study::read(&path).unwrap();
    let out = run(&st, Shard::WHOLE);
    let stats = out.statistics().unwrap();
    let mc = st.monte_carlo.as_ref().unwrap();
    let metric = "seat_accel_rms_wk";
    let road = &st.metrics.as_ref().unwrap().roads[0].1;
    let value = |over: &[(&str, f64)]| {
        let mut d: VehicleDoc = st.vehicle.clone();
        for (k, v) in over {
            d.set(&Override::number(k, *v)).unwrap();
        }
        let r = ride_spectral::road_metrics(&d.build().unwrap(), road).unwrap();
        metric.parse::<ride_core::metrics::Metric>().unwrap().of_road(&r).unwrap()
    };
    let nominal: Vec<f64> = mc.tolerances.iter().map(|t| t.nominal).collect();
    let keys: Vec<&str> = mc.tolerances.iter().map(|t| t.key.as_str()).collect();
    let y: Vec<f64> = out.samples.iter().map(|s| s.metrics[metric]).collect();
    let sd = |v: &[f64]| {
        let m = v.iter().sum::<f64>() / v.len() as f64;
        (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt()
    };
    let s = &stats[metric];
    for (j, key) in keys.iter().enumerate() {
        let h = 1e-4 * nominal[j];
        let at = |dx: f64| {
            let mut o: Vec<(&str, f64)> = keys.iter().copied().zip(nominal.clone()).collect();
            o[j].1 += dx;
            value(&o)
        };
        let g = (at(h) - at(-h)) / (2.0 * h);
        let xj: Vec<f64> = out.samples.iter().map(|s| s.values[j]).collect();
        let want = g * sd(&xj) / sd(&y);
        let got = s.src.as_ref().unwrap()[*key];
        assert!((got - want).abs() < 0.01 * want.abs().max(0.05), "{key}: {got} against {want}");
    }
    assert!(s.r2.unwrap() > 0.999, "{:?}", s.r2);
}

#[test]
fn each_sample_varies_only_its_keys_from_the_baseline() {
    let tol = "[[study.tolerance]]\nkey = \"body.mass\"\ndistribution = \"lognormal\"\nsd = 0.1\n";
    let base = "[[variant]]\nname = \"heavy\"\nset = { \"body.mass\" = 300.0 }\n";
    let st = Study::read(&quarter_car_study("base", 4, tol, base)).unwrap();
    let mc = st.monte_carlo.as_ref().unwrap();
    assert_eq!(mc.tolerances[0].nominal, 300.0, "the baseline's value is the nominal");
    assert!((mc.tolerances[0].spread - 30.0).abs() < 1e-12);
    let out = run(&st, Shard::WHOLE);
    assert_eq!(out.variants[0].name, "heavy");
    for s in &out.samples {
        assert!(s.values[0] > 0.0 && s.values[0] != 300.0);
        assert!(s.metrics.contains_key("peak_dci") && s.metrics.contains_key("mean_dci"));
    }
}

#[test]
fn bad_tolerance_studies_are_refused_with_the_key() {
    let good =
        "[[study.tolerance]]\nkey = \"suspension.damping\"\ndistribution = \"normal\"\nsd = 0.1\n";
    for (name, tol, extra, needle) in [
        ("nokey", good.replace("suspension.damping", "suspension.dumping"), "", "holds no number"),
        ("dist", good.replace("normal", "gauss"), "", "expected normal, uniform or lognormal"),
        ("range", good.replace("sd = 0.1", "range = 0.1"), "", "takes `sd`"),
        ("twice", format!("{good}{good}"), "", "toleranced twice"),
        (
            "factor",
            good.into(),
            "[[factor]]\nkey = \"body.mass\"\nvalues = [1.0]\n",
            "no [[factor]]",
        ),
        ("unknown", good.replace("sd = 0.1", "sd = 0.1\nspread = 2"), "", "unknown field `spread`"),
        ("none", String::new(), "", "at least one [[study.tolerance]]"),
    ] {
        let e = Study::read(&quarter_car_study(name, 10, &tol, extra)).unwrap_err().to_string();
        assert!(e.contains(needle) && e.contains(&format!("{name}.toml")), "{name}: {e}");
    }
    let e = Study::read(&quarter_car_study("few", 1, good, "")).unwrap_err().to_string();
    assert!(e.contains("samples = 1: expected 2 to"), "{e}");
    // a sample that cannot be built names itself and its values
    let wide = good.replace("sd = 0.1", "sd = 3.0");
    let st = Study::read(&quarter_car_study("wide", 40, &wide, "")).unwrap();
    let e = st.run(Shard::WHOLE, &|| {}).unwrap_err().to_string();
    assert!(e.contains("sample ") && e.contains("suspension.damping=-"), "{e}");
}

#[test]
fn a_variant_study_shards_every_variant_once_against_one_baseline() {
    let st = Study::read(&fixtures().join("studies/seat-variants.toml")).unwrap();
    let whole = run(&st, Shard::WHOLE);
    let parts: Vec<_> = (1..=2)
        .map(|k| (PathBuf::from(format!("{k}")), run(&st, Shard { index: k, count: 2 })))
        .collect();
    assert_eq!(parts[0].1.variants.len() + parts[1].1.variants.len(), 3);
    assert_eq!(merge(parts).unwrap(), whole);
}

#[test]
fn time_domain_metrics_of_a_sample_equal_its_own_simulation() {
    let dir = std::env::temp_dir().join(format!("ride-mc-{}-td", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = fixtures();
    let text = format!(
        "[study]\nvehicle = \"{}\"\nstevens = \"{}\"\nf_min = 2.0\nf_max = 8.0\npoints = 4\n\
         [study.simulate]\nprofile = \"{}\"\nspeed = 10.0\ndt = 0.002\n\
         metrics = [\"seat_accel.a_w\", \"suspension_travel_max_abs.max\", \"wheel_lift.max.time_lifted_s\"]\n\
         [study.monte_carlo]\nsamples = 3\nseed = 1\n\
         [[study.tolerance]]\nkey = \"suspension.stiffness\"\ndistribution = \"uniform\"\nrange = 0.3\n",
        f.join("vehicles/quarter-car-nonlinear.toml").display(),
        f.join("stevens/synthetic-params.csv").display(),
        f.join("../docs/time-domain/bump.csv").display(),
    );
    let p = dir.join("td.toml");
    std::fs::write(&p, &text).unwrap();
    let st = Study::read(&p).unwrap();
    let out = run(&st, Shard::WHOLE);
    let profile = ride_time::read_profile(&f.join("../docs/time-domain/bump.csv")).unwrap();
    let settings = ride_time::SimSettings::new(10.0, 0.002, None);
    for s in &out.samples {
        let mut d = st.vehicle.clone();
        d.set(&Override::number("suspension.stiffness", s.values[0])).unwrap();
        // the kept run, summarised after the fact: the other formulation of the streamed one
        let sim = ride_time::simulate(&d.build().unwrap(), &profile, &settings).unwrap();
        let sum = sim.summary(None).unwrap();
        assert_eq!(s.metrics["seat_accel.a_w"], sum.seat_accel.as_ref().unwrap().a_w);
        let travel = sum.suspension_travel_max_abs.values().copied().fold(0.0, f64::max);
        assert_eq!(s.metrics["suspension_travel_max_abs.max"], travel);
        let lifted = sum.wheel_lift.values().map(|l| l.time_lifted_s).fold(0.0, f64::max);
        assert_eq!(s.metrics["wheel_lift.max.time_lifted_s"], lifted);
    }
    assert!(out.statistics().unwrap()["seat_accel.a_w"].sd > 0.0);
    // a metric the summary does not hold is refused, with the keys it does hold
    std::fs::write(&p, text.replace("seat_accel.a_w", "seat_accel.aw")).unwrap();
    let e = Study::read(&p).unwrap_err().to_string();
    assert!(e.contains("`seat_accel.aw` is not a number") && e.contains("seat_accel,"), "{e}");
}

#[test]
fn a_damper_curve_is_toleranced_by_one_factor_on_its_forces() {
    let dir = std::env::temp_dir().join(format!("ride-mc-{}-curve", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = fixtures();
    let text = format!(
        "[study]\nvehicle = \"{}\"\nstevens = \"{}\"\nf_min = 2.0\nf_max = 8.0\npoints = 4\n\
         [study.monte_carlo]\nsamples = 4\nseed = 9\n\
         [[study.tolerance]]\nkey = \"suspension.damper.force\"\ndistribution = \"uniform\"\nrange = 0.15\n",
        f.join("vehicles/quarter-car-nonlinear.toml").display(),
        f.join("stevens/synthetic-params.csv").display(),
    );
    let p = dir.join("curve.toml");
    std::fs::write(&p, &text).unwrap();
    let st = Study::read(&p).unwrap();
    let t = &st.monte_carlo.as_ref().unwrap().tolerances[0];
    assert_eq!(t.nominal, 1.0);
    assert_eq!(t.points, st.vehicle.number_list("suspension.damper.force"));
    let o = t.set(1.1);
    let want: Vec<toml::Value> =
        t.points.as_ref().unwrap().iter().map(|x| toml::Value::Float(x * 1.1)).collect();
    assert_eq!(o.value, toml::Value::Array(want));
    let out = run(&st, Shard::WHOLE);
    assert!(out.samples.iter().all(|s| (0.85..=1.15).contains(&s.values[0])));
    // the damper's secant, and so the DCI, moves with the factor
    let dci: Vec<f64> = out.samples.iter().map(|s| s.metrics["mean_dci"]).collect();
    assert!(dci.windows(2).any(|w| w[0] != w[1]));
    std::fs::write(&p, text.replace("range = 0.15", "range = 100.0\nrelative = false")).unwrap();
    let e = Study::read(&p).unwrap_err().to_string();
    assert!(e.contains("scaled by one factor"), "{e}");
}

#[test]
fn study_conditions_report_each_metric_per_road() {
    let dir = std::env::temp_dir().join(format!("ride-cond-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = fixtures();
    let text = format!(
        "[study]\nvehicle = \"{}\"\nstevens = \"{}\"\nf_min = 2.0\nf_max = 8.0\npoints = 7\n\
         metrics = [\"seat_accel_rms_wk\"]\n\
         [[study.condition]]\nname = \"town\"\nclass = \"C\"\nspeed = 12.0\n\
         [[study.condition]]\nname = \"motorway\"\nclass = \"B\"\nspeed = 33.0\n\
         [[variant]]\nname = \"baseline\"\n",
        f.join("vehicles/quarter-car-kelvin-voigt.toml").display(),
        f.join("stevens/synthetic-params.csv").display(),
    );
    let p = dir.join("conditions.toml");
    std::fs::write(&p, text).unwrap();
    let st = Study::read(&p).unwrap();
    let out = run(&st, Shard::WHOLE);
    let m = &out.variants[0].metrics;
    let v = st.vehicle.build().unwrap();
    for (name, class, speed) in [("town", "C", 12.0), ("motorway", "B", 33.0)] {
        let road = ride_spectral::RoadSpec::new(class, speed).check().unwrap();
        let alone = ride_spectral::road_rms(&v, &road).unwrap().seat_accel_rms_wk;
        assert_eq!(m[&format!("seat_accel_rms_wk@{name}")], alone, "{name}");
    }
    // a condition without a name, and both forms at once, are refused
    let bad = std::fs::read_to_string(&p).unwrap().replace("name = \"town\"\n", "");
    std::fs::write(&p, bad).unwrap();
    assert!(Study::read(&p).unwrap_err().to_string().contains("study.condition[0].name"));
}
