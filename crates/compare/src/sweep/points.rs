//! The points of a sweep, generated lazily from their index: the grid axes
//! (values, linspace, logspace) are decoded from the index in mixed radix
//! (the last grid axis fastest), and the sampled axes (random, latin) read
//! from per-axis columns of `sampling.num` values, the sample index varying
//! fastest of all. Nothing per point is stored.

use super::MAX_POINTS;
use super::spec::{Axis, SweepFile};
use anyhow::{Result, anyhow, bail};

/// SplitMix64: a tiny generator with a fixed, documented sequence, so that a
/// seed gives the same samples on every machine and in every version (the
/// `rand` crate does not promise that across releases). The fuzz test
/// draws its mutations from it too.
#[derive(Debug, Clone)]
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub(crate) fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Value `k` of `n` evenly spaced from a to b inclusive.
fn linspace(a: f64, b: f64, n: usize, k: usize) -> f64 {
    if n == 1 {
        a
    } else {
        a + (b - a) * k as f64 / (n - 1) as f64
    }
}

/// One grid axis: its values, computed from their index when asked.
#[derive(Debug, Clone)]
enum GridAxis {
    Values(Vec<toml::Value>),
    Linspace(f64, f64, usize),
    Logspace(f64, f64, usize),
}

impl GridAxis {
    fn len(&self) -> usize {
        match self {
            GridAxis::Values(v) => v.len(),
            GridAxis::Linspace(.., n) | GridAxis::Logspace(.., n) => *n,
        }
    }

    fn value(&self, k: usize) -> toml::Value {
        match self {
            GridAxis::Values(v) => v[k].clone(),
            GridAxis::Linspace(a, b, n) => toml::Value::Float(linspace(*a, *b, *n, k)),
            GridAxis::Logspace(a, b, n) => {
                toml::Value::Float(linspace(a.ln(), b.ln(), *n, k).exp())
            }
        }
    }
}

/// The points of a sweep, by index.
#[derive(Debug, Clone)]
pub(crate) struct Points {
    /// Axis paths in column order: the grid axes in file order, then the
    /// sampled ones.
    paths: Vec<String>,
    grid: Vec<GridAxis>,
    /// One column of `num` samples per sampled axis.
    samples: Vec<Vec<f64>>,
    /// Number of samples (1 without sampled axes).
    num: usize,
    len: usize,
}

impl Points {
    /// The points of `file` (already [checked](SweepFile::check)). Refuses a
    /// point count above [`MAX_POINTS`] before drawing any sample.
    pub(crate) fn new(file: &SweepFile) -> Result<Self> {
        let mut paths = Vec::new();
        let mut grid = Vec::new();
        for a in file.axes.iter().filter(|a| !a.axis.is_sampled()) {
            paths.push(a.path.clone());
            grid.push(match &a.axis {
                Axis::Values(v) => GridAxis::Values(v.clone()),
                &Axis::Linspace { start, stop, num } => GridAxis::Linspace(start, stop, num),
                &Axis::Logspace { start, stop, num } => GridAxis::Logspace(start, stop, num),
                Axis::Random { .. } | Axis::Latin { .. } => unreachable!("a grid axis"),
            });
        }
        let sampled: Vec<&Axis> = file
            .axes
            .iter()
            .filter(|a| a.axis.is_sampled())
            .map(|a| {
                paths.push(a.path.clone());
                &a.axis
            })
            .collect();
        let num = match (sampled.is_empty(), file.sampling) {
            (true, _) => 1,
            (false, Some(s)) => usize::try_from(s.num)
                .map_err(|_| anyhow!("sampling.num {} is too large", s.num))?,
            (false, None) => bail!("random and latin axes need a [sampling] table"),
        };
        let too_many = || {
            anyhow!(
                "the sweep has more than {MAX_POINTS} points (the product of the axes' lengths{})",
                if sampled.is_empty() {
                    ""
                } else {
                    " and sampling.num"
                }
            )
        };
        let len = grid
            .iter()
            .try_fold(num, |n, g| n.checked_mul(g.len()))
            .filter(|&n| n <= MAX_POINTS)
            .ok_or_else(too_many)?;
        let samples = match file.sampling {
            Some(s) if !sampled.is_empty() => sample(&sampled, num, s.seed),
            _ => Vec::new(),
        };
        Ok(Self {
            paths,
            grid,
            samples,
            num,
            len,
        })
    }

    /// Number of points.
    pub(crate) fn len(&self) -> usize {
        self.len
    }

    /// Whether there are no points (never, for a loaded sweep).
    pub(crate) fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Axis paths in column order.
    pub(crate) fn paths(&self) -> &[String] {
        &self.paths
    }

    /// Point `k`'s axis values, in column order.
    pub(crate) fn values(&self, k: usize) -> Vec<toml::Value> {
        assert!(k < self.len, "point {k} of {}", self.len);
        let (mut g, s) = (k / self.num, k % self.num);
        let mut out = vec![toml::Value::Boolean(false); self.grid.len()];
        for (slot, axis) in out.iter_mut().zip(&self.grid).rev() {
            *slot = axis.value(g % axis.len());
            g /= axis.len();
        }
        out.extend(self.samples.iter().map(|c| toml::Value::Float(c[s])));
        out
    }
}

/// The samples of the random and Latin-hypercube axes: one column of `num`
/// values per axis, drawn axis after axis from one generator.
fn sample(sampled: &[&Axis], num: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = SplitMix64(seed);
    sampled
        .iter()
        .map(|axis| match **axis {
            Axis::Latin { low, high } => {
                // One sample in each of num equal strata, in a shuffled order.
                let mut strata: Vec<usize> = (0..num).collect();
                for i in (1..num).rev() {
                    let j = (rng.next_u64() % (i as u64 + 1)) as usize;
                    strata.swap(i, j);
                }
                strata
                    .into_iter()
                    .map(|s| low + (high - low) * (s as f64 + rng.next_f64()) / num as f64)
                    .collect()
            }
            Axis::Random { low, high } => (0..num)
                .map(|_| low + (high - low) * rng.next_f64())
                .collect(),
            _ => unreachable!("a sampled axis"),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(text: &str) -> SweepFile {
        toml::from_str(&format!("name = \"t\"\nbase = \"b.toml\"\n{text}")).unwrap()
    }

    #[test]
    fn the_last_grid_axis_varies_fastest_and_samples_faster_still() {
        let f = file(
            "[[axes]]\npath = \"a\"\nvalues = [1, 2]\n\
             [[axes]]\npath = \"r\"\nrandom = [0.0, 1.0]\n\
             [[axes]]\npath = \"b\"\nlinspace = [0.0, 1.0, 3]\n\
             [sampling]\nnum = 2\nseed = 3\n",
        );
        let p = Points::new(&f).unwrap();
        assert_eq!(p.len(), 12);
        assert_eq!(p.paths(), ["a", "b", "r"]);
        let v = |k| p.values(k);
        assert_eq!(
            v(0)[..2],
            [toml::Value::Integer(1), toml::Value::Float(0.0)]
        );
        assert_eq!(v(1)[..2], v(0)[..2]);
        assert_ne!(v(1)[2], v(0)[2]);
        assert_eq!(v(2)[1], toml::Value::Float(0.5));
        assert_eq!(v(2)[2], v(0)[2]);
        assert_eq!(v(6)[0], toml::Value::Integer(2));
        assert_eq!(v(11)[1], toml::Value::Float(1.0));
    }

    #[test]
    fn huge_products_are_refused_without_allocating() {
        let f = file(
            "[[axes]]\npath = \"a\"\nlinspace = [0.0, 1.0, 10000000]\n\
             [[axes]]\npath = \"b\"\nlinspace = [0.0, 1.0, 10000000]\n\
             [[axes]]\npath = \"c\"\nlinspace = [0.0, 1.0, 10000000]\n",
        );
        let e = Points::new(&f).unwrap_err().to_string();
        assert!(e.contains("more than 10000000 points"), "{e}");
    }
}
