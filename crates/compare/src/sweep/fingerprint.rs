//! The sweep's fingerprint: what makes two runs the same sweep.
//!
//! A 64-bit FNV-1a hash (offset basis `0xcbf29ce484222325`, prime
//! `0x100000001b3`, over bytes, as in Fowler, Noll and Vo's definition) of a
//! canonical text of the resolved sweep, written here and so stable across
//! Rust releases and platforms (std's `DefaultHasher` promises neither). The
//! text has one line per item, each ending in `\n`:
//!
//! ```text
//! tricyclic-compare sweep fingerprint 1
//! base <the base case's TOML value, canonical>
//! method <method name>
//! axis <path as a JSON string> values [<value>,...]     one line per axis,
//! axis <path> linspace <start> <stop> <num>             in file order
//! axis <path> logspace <start> <stop> <num>
//! axis <path> random <low> <high>
//! axis <path> latin <low> <high>
//! sampling <num> <seed>                                 only with sampled axes
//! file <name as a JSON string> <its deck keys, canonical>  one line per file
//! ```
//!
//! A canonical value is: a string as a JSON string; an integer in decimal; a
//! float as `f` and the 16 hex digits of its IEEE 754 bits (so bounds and
//! values count bit for bit); a boolean as `true` or `false`; a date-time as
//! `d` and its TOML text as a JSON string; an array as `[a,b,...]`; a table
//! as `{"key":value,...}` with the keys in byte order. The sweep's name and
//! description do not count (they do not change a point), nor does an
//! axis's `per` (how the figures draw it); the base case's file name does
//! not either, only its contents. Nor do the names of the files the axes'
//! values name (`aero.deck.file`), only what was read from them: a `file`
//! line each, in name order, with the grid and columns it gave (a sweep
//! with no such axis has none, and its text is as it was before there were
//! any).

use super::spec::{Axis, SweepFile};
use case::table::Files;

/// FNV-1a, 64 bits.
pub(crate) fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

fn json(s: &str) -> String {
    serde_json::to_string(s).expect("a string serializes to JSON")
}

fn float(x: f64) -> String {
    format!("f{:016x}", x.to_bits())
}

/// Appends the canonical text of `v` to `out`.
pub(crate) fn canonical(v: &toml::Value, out: &mut String) {
    match v {
        toml::Value::String(s) => out.push_str(&json(s)),
        toml::Value::Integer(i) => out.push_str(&i.to_string()),
        toml::Value::Float(x) => out.push_str(&float(*x)),
        toml::Value::Boolean(b) => out.push_str(if *b { "true" } else { "false" }),
        toml::Value::Datetime(d) => {
            out.push('d');
            out.push_str(&json(&d.to_string()));
        }
        toml::Value::Array(a) => {
            out.push('[');
            for (i, x) in a.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                canonical(x, out);
            }
            out.push(']');
        }
        toml::Value::Table(t) => {
            let mut keys: Vec<&String> = t.keys().collect();
            keys.sort();
            out.push('{');
            for (i, k) in keys.into_iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                out.push_str(&json(k));
                out.push(':');
                canonical(&t[k], out);
            }
            out.push('}');
        }
    }
}

/// The canonical text of a sweep (see the module docs).
pub(crate) fn text(file: &SweepFile, base: &toml::Value, files: &Files) -> String {
    let mut s = String::from("tricyclic-compare sweep fingerprint 1\nbase ");
    canonical(base, &mut s);
    s.push_str(&format!("\nmethod {}\n", file.method.name()));
    for a in &file.axes {
        s.push_str(&format!("axis {} {} ", json(&a.path), a.axis.kind()));
        match &a.axis {
            Axis::Values(v) => canonical(&toml::Value::Array(v.clone()), &mut s),
            Axis::Linspace { start, stop, num } | Axis::Logspace { start, stop, num } => {
                s.push_str(&format!("{} {} {num}", float(*start), float(*stop)));
            }
            Axis::Random { low, high } | Axis::Latin { low, high } => {
                s.push_str(&format!("{} {}", float(*low), float(*high)));
            }
        }
        s.push('\n');
    }
    if let Some(sampling) = file
        .sampling
        .filter(|_| file.axes.iter().any(|a| a.axis.is_sampled()))
    {
        s.push_str(&format!("sampling {} {}\n", sampling.num, sampling.seed));
    }
    for (name, deck) in files.read() {
        s.push_str(&format!("file {} ", json(name)));
        canonical(&toml::Value::Table(deck.clone()), &mut s);
        s.push('\n');
    }
    s
}

/// The fingerprint of a sweep as 16 lowercase hex digits.
pub(crate) fn fingerprint(file: &SweepFile, base: &toml::Value, files: &Files) -> String {
    format!("{:016x}", fnv1a64(text(file, base, files).as_bytes()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a64_has_the_published_values() {
        assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a64(b"foobar"), 0x8594_4171_f739_67e8);
    }

    #[test]
    fn tables_are_canonical_whatever_the_key_order() {
        let a: toml::Value = toml::from_str("x = 1\ny = [1.5, \"s\"]\n[t]\nb = true\n").unwrap();
        let b: toml::Value = toml::from_str("[t]\nb = true\n").unwrap();
        let mut b = b;
        b.as_table_mut()
            .unwrap()
            .insert("y".into(), toml::Value::Array(vec![1.5.into(), "s".into()]));
        b.as_table_mut().unwrap().insert("x".into(), 1.into());
        let (mut sa, mut sb) = (String::new(), String::new());
        canonical(&a, &mut sa);
        canonical(&b, &mut sb);
        assert_eq!(sa, sb);
        assert_eq!(
            sa,
            "{\"t\":{\"b\":true},\"x\":1,\"y\":[f3ff8000000000000,\"s\"]}"
        );
    }
}
