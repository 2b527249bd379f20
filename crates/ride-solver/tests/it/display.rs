//! `display_number` prints what a user would type back: the shortest form that reads back to
//! the same value, and zero as `0` whatever its sign (issue 45: zero stop forces printed `-0`).

use proptest::prelude::*;
use ride_solver::display_number;

#[test]
fn zero_is_printed_without_a_sign() {
    assert_eq!(display_number(-0.0), "0");
    assert_eq!(display_number(0.0), "0");
    assert_eq!(display_number(-1.5), "-1.5");
    assert_eq!(display_number(-1e-300), "-1e-300");
}

proptest! {
    #[test]
    fn every_finite_number_reads_back_to_itself(v in proptest::num::f64::NORMAL | proptest::num::f64::SUBNORMAL | proptest::num::f64::ZERO) {
        let text = display_number(v);
        prop_assert_eq!(text.parse::<f64>().ok(), Some(v), "{}", text);
        prop_assert!(!text.starts_with("-0") || text.starts_with("-0."), "{}", text);
    }
}
