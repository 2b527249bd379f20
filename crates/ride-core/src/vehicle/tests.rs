//! `VehicleDoc::set` against the model's keys.

use super::*;

fn doc(name: &str) -> VehicleDoc {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(format!("../../fixtures/vehicles/{name}.toml"));
    VehicleDoc::read(&p).unwrap()
}

#[test]
fn a_new_key_the_model_reads_is_accepted() {
    // quarter-car-kelvin-voigt.toml leaves the optional top mount out
    let mut d = doc("quarter-car-kelvin-voigt");
    d.set(&Override::number("suspension.top_mount_stiffness", 1.6e5)).unwrap();
    assert!(matches!(d.build().unwrap(), Vehicle::QuarterCar(_)));
}

#[test]
fn a_new_key_the_model_does_not_read_is_refused_by_name() {
    let mut d = doc("quarter-car-kelvin-voigt");
    let e = d.set(&Override::number("suspension.top_mount", 1.6e5)).unwrap_err().to_string();
    assert!(e.contains("suspension.top_mount=160000"), "{e}");
    assert!(e.contains("key `suspension.top_mount`"), "{e}");
}

#[test]
fn a_new_key_of_the_wrong_type_is_refused_where_it_is_set() {
    let mut d = doc("quarter-car-kelvin-voigt");
    let o = Override {
        key: "suspension.top_mount_stiffness".into(),
        value: toml::Value::String("stiff".into()),
    };
    let e = d.set(&o).unwrap_err().to_string();
    assert!(e.contains("key `suspension.top_mount_stiffness`"), "{e}");
}

#[test]
fn an_error_elsewhere_in_the_file_is_left_to_build() {
    // a key already in the file is replaced: set does not judge it, build does
    let mut d = doc("quarter-car-kelvin-voigt");
    let o =
        Override { key: "suspension.damping".into(), value: toml::Value::String("soft".into()) };
    d.set(&o).unwrap();
    let e = d.build().unwrap_err().to_string();
    assert!(e.contains("key `suspension.damping`"), "{e}");
}
