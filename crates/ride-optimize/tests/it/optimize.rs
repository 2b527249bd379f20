//! `ride_optimize` against brute force on the Maxwell quarter car (Table 2) on a class C road at
//! 20 m/s: an optimum on an active constraint, an optimum on a bound, an infeasible problem, and
//! the trade-off front against a dense grid of designs.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use ride_core::vehicle::{Override, VehicleDoc};
use ride_optimize::{
    Aggregate, Condition, Constraint, Evaluator, FreeKey, Method, Problem, optimize, pareto,
};
use ride_road::spectrum::{Iso8608, RoadClass};
use ride_spectral::RoadSettings;
use ride_spectral::{RoadSpec, road_rms_each, road_rms_of};
use std::path::Path;

fn doc() -> VehicleDoc {
    VehicleDoc::read(
        &Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../fixtures/vehicles/quarter-car-maxwell.toml"),
    )
    .unwrap()
}

fn evaluator() -> Evaluator {
    let road =
        RoadSettings { points: 150, ..RoadSettings::new(Iso8608::class(RoadClass::C), 20.0) };
    Evaluator { road, stevens: None }
}

fn problem(lo: f64, hi: f64, objective: &str, constraints: Vec<Constraint>) -> Problem {
    Problem::new(
        doc(),
        vec![FreeKey { key: "suspension.damping".into(), lo, hi }],
        objective.parse().unwrap(),
        constraints,
        evaluator(),
    )
}

/// Brute force: (damping, seat_accel_rms, suspension_travel_rms) on a grid.
fn grid(lo: f64, hi: f64, n: usize) -> Vec<(f64, f64, f64)> {
    let e = evaluator();
    (0..n)
        .map(|i| {
            let c = lo + (hi - lo) * i as f64 / (n - 1) as f64;
            let mut d = doc();
            d.set(&Override::number("suspension.damping", c)).unwrap();
            let m = e
                .evaluate(
                    &d.build().unwrap(),
                    &["seat_accel_rms".parse().unwrap(), "suspension_travel_rms".parse().unwrap()],
                )
                .unwrap();
            (c, m[0], m[1])
        })
        .collect()
}

#[test]
fn the_optimum_on_an_active_constraint_beats_the_best_feasible_grid_design() {
    let limit = 0.01;
    let p = problem(
        300.0,
        6000.0,
        "seat_accel_rms",
        vec![Constraint { metric: "suspension_travel_rms".parse().unwrap(), limit }],
    );
    let o = optimize(&p).unwrap();
    assert!(
        o.constraints[0].satisfied && (o.constraints[0].value / limit - 1.0).abs() < 1e-4,
        "active: {:?}",
        o.constraints
    );
    let best = grid(300.0, 6000.0, 120)
        .into_iter()
        .filter(|g| g.2 <= limit)
        .map(|g| g.1)
        .fold(f64::INFINITY, f64::min);
    assert!(
        o.objective.value <= best * (1.0 + 1e-6),
        "{} against the grid's {best}",
        o.objective.value
    );
    assert!(
        o.objective.value >= best * (1.0 - 0.01),
        "the grid is fine enough that the optimum is close"
    );
}

#[test]
fn an_optimum_on_a_bound_is_found_there() {
    // more damping, less travel: the unconstrained optimum is the upper bound
    let o = optimize(&problem(300.0, 3000.0, "suspension_travel_rms", vec![])).unwrap();
    let g = grid(300.0, 3000.0, 28);
    assert!(g.windows(2).all(|w| w[1].2 < w[0].2), "travel falls with damping on the grid");
    assert!((o.values[0].1 - 3000.0).abs() < 1e-6 * 3000.0, "{:?}", o.values);
}

#[test]
fn infeasible_constraints_say_how_close_the_search_came() {
    let p = problem(
        300.0,
        6000.0,
        "seat_accel_rms",
        vec![Constraint { metric: "suspension_travel_rms".parse().unwrap(), limit: 1e-4 }],
    );
    let e = optimize(&p).unwrap_err().to_string();
    assert!(e.contains("cannot be met") && e.contains("suspension_travel_rms reached"), "{e}");
}

#[test]
fn bad_keys_and_metrics_are_errors_naming_them() {
    let mut p = problem(300.0, 6000.0, "seat_accel_rms", vec![]);
    p.free[0].key = "suspension.dampng".into();
    assert!(optimize(&p).unwrap_err().to_string().contains("suspension.dampng"));
    // an unknown metric is refused where it is named, listing the valid ones
    let e = "comfort".parse::<ride_core::metrics::Metric>().unwrap_err().to_string();
    assert!(e.contains("metric `comfort`") && e.contains("tyre_load_ratio"), "{e}");
    // a corner selector on the quarter car's one corner is refused on the base design
    let p = problem(300.0, 6000.0, "suspension_travel_rms.fl", vec![]);
    assert!(optimize(&p).unwrap_err().to_string().contains("suspension_travel_rms.fl"));
    assert!(FreeKey::parse("a=2:1").is_err() && Constraint::parse("x<=nan").is_err());
}

#[test]
fn the_front_is_dense_and_no_grid_design_dominates_it() {
    let p = problem(300.0, 6000.0, "seat_accel_rms", vec![]);
    let (front, _) =
        pareto(&p, "seat_accel_rms".parse().unwrap(), "suspension_travel_rms".parse().unwrap(), 8)
            .unwrap();
    assert!(front.len() >= 7, "{} points", front.len());
    let g = grid(300.0, 6000.0, 120);
    for f in &front {
        let beaten = g
            .iter()
            .any(|x| x.1 < f.metrics[0] * (1.0 - 1e-3) && x.2 < f.metrics[1] * (1.0 - 1e-3));
        assert!(!beaten, "a grid design dominates {:?}", f);
    }
    // dense: no gap in travel wider than a quarter of the front's span
    let span = front.last().unwrap().metrics[1] - front[0].metrics[1];
    assert!(front.windows(2).all(|w| w[1].metrics[1] - w[0].metrics[1] < 0.3 * span));
    // the ends are the two single-metric optima of the grid, to its resolution
    let min_a = g.iter().map(|x| x.1).fold(f64::INFINITY, f64::min);
    assert!(front.last().unwrap().metrics[0] <= min_a * (1.0 + 1e-6));
}

#[test]
fn the_optimum_is_the_same_whatever_the_thread_count() {
    let p = problem(
        300.0,
        6000.0,
        "seat_accel_rms",
        vec![Constraint { metric: "suspension_travel_rms".parse().unwrap(), limit: 0.01 }],
    );
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| optimize(&p).unwrap())
    };
    let (a, b) = (run(1), run(3));
    assert_eq!(a.values[0].1.to_bits(), b.values[0].1.to_bits());
    assert_eq!(a.objective.value.to_bits(), b.objective.value.to_bits());
}

#[test]
fn designs_that_cannot_be_built_are_skipped_and_reported() {
    // half the range of the seat mass is negative: those designs fail their check, are skipped,
    // and the optimum is found among the others (never a NaN)
    let mut p = problem(300.0, 6000.0, "seat_accel_rms", vec![]);
    p.free = vec![FreeKey { key: "seat.mass".into(), lo: -60.0, hi: 60.0 }];
    let o = optimize(&p).unwrap();
    assert!(!o.skipped.is_empty() && o.skipped[0].contains("seat.mass"), "{:?}", o.skipped.first());
    assert!(o.values[0].1 > 0.0 && o.objective.value.is_finite());
}

#[test]
fn the_default_front_covers_a_dense_reference_front_within_2_percent() {
    // seat acceleration against road holding, where the front is steep at its comfort end
    // (issue 24: 2.88 → 2.24 m/s² between the first two of 15 evenly spaced ε)
    let (a, b) = ("seat_accel_rms", "tyre_load_ratio");
    let p = problem(300.0, 6000.0, a, vec![]);
    let (front, _) = pareto(&p, a.parse().unwrap(), b.parse().unwrap(), 15).unwrap();
    // the reference: 400 dampings between the front's ends, each evaluated directly
    let (lo, hi) = (
        front[0].values[0].1.min(front.last().unwrap().values[0].1),
        front[0].values[0].1.max(front.last().unwrap().values[0].1),
    );
    let e = evaluator();
    let names = [a.parse().unwrap(), b.parse().unwrap()];
    for i in 0..400 {
        let c = lo + (hi - lo) * i as f64 / 399.0;
        let mut d = doc();
        d.set(&Override::number("suspension.damping", c)).unwrap();
        let m = e.evaluate(&d.build().unwrap(), &names).unwrap();
        let near = |f: &ride_optimize::FrontPoint| {
            (f.metrics[0] / m[0] - 1.0).abs() <= 0.02 && (f.metrics[1] / m[1] - 1.0).abs() <= 0.02
        };
        assert!(front.iter().any(near), "no design within 2 % of {c} N·s/m: {m:?}");
    }
}

/// The three conditions of issue 24's example.
fn conditions() -> Vec<Condition> {
    let base = RoadSpec::new("C", f64::NAN);
    ["class=C,speed=15", "class=C,speed=25", "class=B,speed=35"]
        .iter()
        .map(|s| Condition::parse(s, &base).unwrap())
        .collect()
}

#[test]
fn several_roads_at_once_equal_each_road_alone() {
    let v = doc().build().unwrap();
    let roads: Vec<_> = conditions().into_iter().map(|c| c.road).collect();
    let each = road_rms_each(&v, &roads, None).unwrap();
    for (r, s) in each.iter().zip(&roads) {
        assert_eq!(r, &road_rms_of(&v, s, None).unwrap());
    }
}

#[test]
fn a_multi_condition_optimum_beats_every_feasible_grid_design_and_holds_in_each_condition() {
    let travel: ride_core::metrics::Metric = "suspension_travel_rms".parse().unwrap();
    let mut p =
        problem(300.0, 6000.0, "seat_accel_rms", vec![Constraint { metric: travel, limit: 0.01 }]);
    p.conditions = conditions();
    p.aggregate = Aggregate::Weighted(vec![0.3, 0.5, 0.2]);
    let o = optimize(&p).unwrap();
    // brute force: each condition's single-road evaluator, combined here by hand
    let names = ["seat_accel_rms".parse().unwrap(), travel];
    let mut best = f64::INFINITY;
    for i in 0..400 {
        let c = 300.0 + 5700.0 * i as f64 / 399.0;
        let mut d = doc();
        d.set(&ride_core::vehicle::Override::number("suspension.damping", c)).unwrap();
        let v = d.build().unwrap();
        let m: Vec<Vec<f64>> = p
            .conditions
            .iter()
            .map(|k| {
                Evaluator { road: k.road.clone(), stevens: None }.evaluate(&v, &names).unwrap()
            })
            .collect();
        let weighted = 0.3 * m[0][0] + 0.5 * m[1][0] + 0.2 * m[2][0];
        if m.iter().all(|x| x[1] <= 0.01) {
            best = best.min(weighted);
        }
    }
    assert!(
        o.objective.value <= best * (1.0 + 1e-9),
        "{} against the grid's {best}",
        o.objective.value
    );
    assert!(
        o.objective.value >= best * (1.0 - 2e-3),
        "{} far below the grid's {best}",
        o.objective.value
    );
    assert_eq!(o.conditions.len(), 3);
    assert!(o.conditions.iter().all(|k| k.constraints[0].satisfied));
    let by_hand: f64 =
        [0.3, 0.5, 0.2].iter().zip(&o.conditions).map(|(w, k)| w * k.objective).sum();
    assert!((by_hand / o.objective.value - 1.0).abs() < 1e-12);
    // the worst case is the largest condition's objective
    p.aggregate = Aggregate::Worst;
    let w = optimize(&p).unwrap();
    let worst = w.conditions.iter().map(|k| k.objective).fold(0.0, f64::max);
    assert!((worst / w.objective.value - 1.0).abs() < 1e-12);
}

/// The Table 2 car's damping and spring rate, travel ≤ 10 mm: a two-key problem whose optimum
/// lies on the constraint.
fn two_keys(method: Method) -> ride_optimize::Optimum {
    let mut p = problem(
        300.0,
        6000.0,
        "seat_accel_rms",
        vec![Constraint { metric: "suspension_travel_rms".parse().unwrap(), limit: 0.01 }],
    );
    p.free.push(FreeKey { key: "suspension.stiffness".into(), lo: 20000.0, hi: 80000.0 });
    p.method = method;
    optimize(&p).unwrap()
}

#[test]
fn the_gradient_search_finds_nelder_meads_optimum_in_fewer_designs() {
    // two independent searches of the same problem: their optima agree to the 1e-4 issue 24
    // asks (the constraint is active in both to the search's 1e-6)
    let (g, n) = (two_keys(Method::Gradient), two_keys(Method::NelderMead));
    assert_eq!((g.method, n.method), ("gradient", "nelder-mead"));
    assert!((g.objective.value / n.objective.value - 1.0).abs() < 1e-4, "{g:?} against {n:?}");
    for (a, b) in g.values.iter().zip(&n.values) {
        assert!((a.1 / b.1 - 1.0).abs() < 1e-3, "{a:?} against {b:?}");
    }
    assert!(g.constraints[0].satisfied && (g.constraints[0].value / 0.01 - 1.0).abs() < 1e-5);
    assert!(g.evaluations * 3 < n.evaluations, "{} against {}", g.evaluations, n.evaluations);
    // the default takes the gradient search for this smooth problem
    assert_eq!(two_keys(Method::Auto).method, "gradient");
}

#[test]
fn the_gradient_search_is_refused_where_the_objective_is_not_smooth() {
    let mut p = problem(300.0, 6000.0, "seat_accel_rms", vec![]);
    p.conditions = conditions();
    p.aggregate = Aggregate::Worst;
    p.method = Method::Gradient;
    let e = optimize(&p).unwrap_err();
    assert!(e.to_string().contains("gradient method") && e.setting_key() == Some("method"), "{e}");
    // the default falls back to Nelder–Mead for the worst condition
    p.method = Method::Auto;
    assert_eq!(optimize(&p).unwrap().method, "nelder-mead");
    assert!("simplex".parse::<Method>().is_err() && "nelder-mead".parse::<Method>().is_ok());
}

#[test]
fn a_front_over_several_conditions_holds_its_second_metric_in_each() {
    let (a, b): (ride_core::metrics::Metric, ride_core::metrics::Metric) =
        ("seat_accel_rms".parse().unwrap(), "tyre_load_ratio".parse().unwrap());
    let mut p = problem(300.0, 6000.0, "seat_accel_rms", vec![]);
    p.conditions = conditions()[..2].to_vec();
    let (front, _) = pareto(&p, a, b, 6).unwrap();
    assert!(front.len() >= 5, "{} points", front.len());
    // each point by hand: a's mean over the two roads, b's worst
    let by_hand = |c: f64| {
        let mut d = doc();
        d.set(&Override::number("suspension.damping", c)).unwrap();
        let v = d.build().unwrap();
        let m: Vec<Vec<f64>> = p
            .conditions
            .iter()
            .map(|k| Evaluator { road: k.road.clone(), stevens: None }.evaluate(&v, &[a, b]))
            .collect::<Result<_, _>>()
            .unwrap();
        [(m[0][0] + m[1][0]) / 2.0, m[0][1].max(m[1][1])]
    };
    for f in &front {
        let m = by_hand(f.values[0].1);
        assert!(
            (m[0] / f.metrics[0] - 1.0).abs() < 1e-12 && (m[1] / f.metrics[1] - 1.0).abs() < 1e-12
        );
    }
    // no design of a 200-point grid beats a point of the front in both
    for i in 0..200 {
        let m = by_hand(300.0 + 5700.0 * i as f64 / 199.0);
        let beaten = |f: &&ride_optimize::FrontPoint| {
            m[0] < f.metrics[0] * (1.0 - 1e-3) && m[1] < f.metrics[1] * (1.0 - 1e-3)
        };
        assert!(front.iter().find(beaten).is_none(), "the grid's {m:?} dominates the front");
    }
}

#[test]
fn each_end_of_a_front_is_the_best_in_the_other_metric_where_its_own_is_flat() {
    // near its minimum a metric is flat to first order: the designs within the search's 1e-6
    // of the least seat acceleration span several N·s/m of damping, whose load ratios differ
    // by 5e-4; the front's end must be the best of them, or it is dominated
    let (a, b): (ride_core::metrics::Metric, ride_core::metrics::Metric) =
        ("seat_accel_rms".parse().unwrap(), "tyre_load_ratio".parse().unwrap());
    let p = problem(300.0, 6000.0, "seat_accel_rms", vec![]);
    let (front, _) = pareto(&p, a, b, 5).unwrap();
    let (low_b, low_a) = (&front[0], front.last().unwrap());
    // independently: the least b with a no worse than the comfort end's, and the reverse
    let at_most = |objective: &str, m, limit: f64| {
        let mut q = problem(300.0, 6000.0, objective, vec![Constraint { metric: m, limit }]);
        q.method = Method::NelderMead;
        optimize(&q).unwrap().objective.value
    };
    let best_b = at_most("tyre_load_ratio", a, low_a.metrics[0]);
    assert!(low_a.metrics[1] <= best_b * (1.0 + 1e-5), "{low_a:?} against {best_b}");
    let best_a = at_most("seat_accel_rms", b, low_b.metrics[1]);
    assert!(low_b.metrics[0] <= best_a * (1.0 + 1e-5), "{low_b:?} against {best_a}");
}

#[test]
fn a_gradient_search_that_meets_a_failing_design_is_completed_by_nelder_mead() {
    // seat masses ≤ 0 fail their check, and the least seat acceleration is at the lightest
    // seat: the gradient search's differences step over the edge, and Nelder–Mead takes over
    // from that start
    let mut p = problem(300.0, 6000.0, "seat_accel_rms", vec![]);
    p.free = vec![FreeKey { key: "seat.mass".into(), lo: -60.0, hi: 60.0 }];
    let o = optimize(&p).unwrap();
    assert_eq!(o.method, "gradient, and nelder-mead from a start where a design failed");
    assert!(o.values[0].1 > 0.0 && o.objective.value.is_finite(), "{o:?}");
    p.method = Method::NelderMead;
    let n = optimize(&p).unwrap();
    assert!(o.objective.value <= n.objective.value * (1.0 + 1e-9), "{o:?} against {n:?}");
}

#[test]
fn on_four_keys_and_two_constraints_the_two_searches_agree() {
    // the suspension and the seat of the Table 2 car, Wk-weighted seat acceleration, travel and
    // road holding held: the optimum sits on a constraint and on two bounds
    let mut p = problem(
        300.0,
        6000.0,
        "seat_accel_rms_wk",
        vec![
            Constraint { metric: "suspension_travel_rms".parse().unwrap(), limit: 0.009 },
            Constraint { metric: "tyre_load_ratio".parse().unwrap(), limit: 0.28 },
        ],
    );
    for (key, lo, hi) in [
        ("suspension.stiffness", 20000.0, 80000.0),
        ("seat.damping", 100.0, 3000.0),
        ("seat.stiffness", 10000.0, 80000.0),
    ] {
        p.free.push(FreeKey { key: key.into(), lo, hi });
    }
    let g = optimize(&p).unwrap();
    p.method = Method::NelderMead;
    let n = optimize(&p).unwrap();
    assert_eq!(g.method, "gradient");
    assert!((g.objective.value / n.objective.value - 1.0).abs() < 1e-5, "{g:?} against {n:?}");
    assert!(g.constraints.iter().all(|c| c.satisfied), "{:?}", g.constraints);
    assert!((g.constraints[0].value / 0.009 - 1.0).abs() < 1e-5, "travel is active");
}
