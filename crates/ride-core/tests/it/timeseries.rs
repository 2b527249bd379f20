//! The streamed reader of measured records against the whole-file one: the same step, values
//! and errors.
#![allow(clippy::unwrap_used, clippy::float_cmp)] // tests: a panic is the failure report

use ride_core::timeseries::{for_each_row, read, stream_sampling};

fn file(text: &str) -> tempfile::NamedTempFile {
    let mut f = tempfile::NamedTempFile::new().unwrap();
    std::io::Write::write_all(&mut f, text.as_bytes()).unwrap();
    f
}

#[test]
fn streaming_reads_what_read_reads() {
    // the streamed pass gives the same step and values as the whole-file reader, and the
    // same error, line included, for an uneven step
    let names = ["az".to_string()];
    let text: String = std::iter::once("time_s,az\n".to_string())
        .chain((0..50).map(|i| format!("{:.3},{}\n", i as f64 * 0.005, (i as f64).sin())))
        .collect();
    let f = file(&text);
    let whole = read(f.path(), &names).unwrap();
    let (dt, rows) = stream_sampling(f.path(), &names).unwrap();
    assert_eq!((1.0 / dt, rows), (whole.fs_hz, 50));
    let mut streamed = vec![];
    for_each_row(f.path(), &names, &mut |_, _, v| {
        streamed.push(v[0]);
        Ok(())
    })
    .unwrap();
    assert_eq!(streamed, whole.columns[0].1);
    let uneven = file("time_s,az\n0,0\n0.005,1\n0.010,0\n0.020,1\n0.025,0\n0.030,1\n");
    let a = read(uneven.path(), &names).unwrap_err().to_string();
    let b = stream_sampling(uneven.path(), &names).unwrap_err().to_string();
    assert_eq!(a, b);
    // the mean step is 0.006 s with the gap, so the first 0.005 s step is already uneven
    assert!(a.contains("line 3: time_s steps by 0.005 s where the mean step is 0.006 s"), "{a}");
    for text in ["time_s,az\n0,1\n", "time_s,az\n0,1\n0,1\n", "time_s,az\n0,1\n1e-9,1\n"] {
        let f = file(text);
        let (a, b) = (read(f.path(), &names), stream_sampling(f.path(), &names));
        assert_eq!(a.unwrap_err().to_string(), b.unwrap_err().to_string(), "{text}");
    }
    let bad = file("time_s,az\n0,1\n0.005,x\n");
    let e = stream_sampling(bad.path(), &names).unwrap_err().to_string();
    assert!(e.contains("line 3: az = `x`"), "{e}");
}
